#include "film_test_support.hpp"

#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph::testing {

SerialFilmContext::SerialFilmContext(ParticleSet particles, double list_radius)
    : particles_(std::move(particles)), list_radius_(list_radius) {}

const NeighborList& SerialFilmContext::neighbors(Species) {
  if (dirty_) {
    const size_t n = particles_.n_owned();
    const FieldId position = particles_.fields().require("position");
    list_ = build_neighbor_list(std::span<const double>(particles_.data(position), 3 * n), n, particles_.ids(),
                                list_radius_);
    dirty_ = false;
    ++builds_;
  }
  return list_;
}

Layout square_patch(int n, double dx, double rim_width, double jitter, std::uint64_t seed) {
  Layout layout;
  layout.spacing = dx;
  layout.area_per_particle = dx * dx;
  const CounterRandom random(seed);
  const double half = 0.5 * (n - 1) * dx;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const auto id = static_cast<std::uint64_t>(a * n + b);
      double x = -half + a * dx, y = -half + b * dx;
      const double edge = std::min(half - std::fabs(x), half - std::fabs(y));
      const bool rim = edge < rim_width - 1e-9 * dx;
      if (jitter > 0.0 && !rim) {
        x += jitter * dx * (2.0 * random.uniform(id, 0, RandomStream::kTest, 0) - 1.0);
        y += jitter * dx * (2.0 * random.uniform(id, 0, RandomStream::kTest, 1) - 1.0);
      }
      layout.x.insert(layout.x.end(), {x, y, 0.0});
      layout.normal.insert(layout.normal.end(), {0.0, 0.0, 1.0});
      layout.rim.push_back(rim ? 1 : 0);
    }
  return layout;
}

Layout hexagonal_patch(int n, double dx, double rim_width, double jitter, std::uint64_t seed) {
  Layout layout;
  const double a = dx * std::sqrt(2.0 / std::sqrt(3.0)), row = a * std::sqrt(3.0) / 2.0;
  layout.spacing = dx;
  layout.area_per_particle = dx * dx;
  const CounterRandom random(seed);
  const double half = 0.5 * n * dx;
  const int rows = static_cast<int>(std::floor(2.0 * half / row));
  const int columns = static_cast<int>(std::floor(2.0 * half / a));
  std::uint64_t id = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c, ++id) {
      double x = -half + (c + 0.25 + 0.5 * (r % 2)) * a, y = -half + (r + 0.5) * row;
      const double edge = std::min(half - std::fabs(x), half - std::fabs(y));
      const bool rim = edge < rim_width;
      if (jitter > 0.0 && !rim) {
        x += jitter * dx * (2.0 * random.uniform(id, 0, RandomStream::kTest, 0) - 1.0);
        y += jitter * dx * (2.0 * random.uniform(id, 0, RandomStream::kTest, 1) - 1.0);
      }
      layout.x.insert(layout.x.end(), {x, y, 0.0});
      layout.normal.insert(layout.normal.end(), {0.0, 0.0, 1.0});
      layout.rim.push_back(rim ? 1 : 0);
    }
  return layout;
}

Layout disk_with_rim(double radius, double dx, double rim_width, double jitter, std::uint64_t seed) {
  Layout layout;
  layout.spacing = dx;
  layout.area_per_particle = dx * dx;
  const CounterRandom random(seed);
  const int n = static_cast<int>(std::ceil((radius + rim_width) / dx));
  std::uint64_t id = 0;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b, ++id) {
      double x = a * dx, y = b * dx;
      const double r = std::hypot(x, y);
      if (r > radius + rim_width) continue;
      const bool rim = r > radius;
      if (jitter > 0.0 && !rim) {
        x += jitter * dx * (2.0 * random.uniform(id, 0, RandomStream::kTest, 0) - 1.0);
        y += jitter * dx * (2.0 * random.uniform(id, 0, RandomStream::kTest, 1) - 1.0);
      }
      layout.x.insert(layout.x.end(), {x, y, 0.0});
      layout.normal.insert(layout.normal.end(), {0.0, 0.0, 1.0});
      layout.rim.push_back(rim ? 1 : 0);
    }
  return layout;
}

Layout fibonacci_sphere(size_t n, double radius, std::array<double, 3> centre) {
  Layout layout;
  layout.area_per_particle = 4.0 * std::numbers::pi * radius * radius / static_cast<double>(n);
  layout.spacing = std::sqrt(layout.area_per_particle);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (size_t k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * static_cast<double>(k) + 1.0) / static_cast<double>(n);
    const double rho = std::sqrt(1.0 - z * z), phi = golden * static_cast<double>(k);
    const double nx = rho * std::cos(phi), ny = rho * std::sin(phi);
    layout.x.insert(layout.x.end(), {centre[0] + radius * nx, centre[1] + radius * ny, centre[2] + radius * z});
    layout.normal.insert(layout.normal.end(), {nx, ny, z});
    layout.rim.push_back(0);
  }
  return layout;
}

ParticleSet make_film_particles(FilmSolver& solver, const Layout& layout, double h0, double bubble_index) {
  FieldRegistry registry;
  const FilmFields f = solver.declare_fields(registry);
  ParticleSet ps(Species::kFilm, registry);
  const size_t n = layout.size();
  ps.resize_owned(n);
  for (size_t i = 0; i < n; ++i) {
    ps.ids()[i] = i;
    for (int k = 0; k < 3; ++k) {
      ps.data(f.position)[3 * i + k] = layout.x[3 * i + k];
      ps.data(f.normal)[3 * i + k] = layout.normal[3 * i + k];
    }
    ps.data(f.half_volume)[i] = h0 * layout.area_per_particle;
    ps.data(f.boundary)[i] = layout.rim[i];
    ps.data(f.bubble)[i] = bubble_index;
  }
  return ps;
}

std::unique_ptr<SerialFilmContext> make_context(FilmSolver& solver, const Layout& layout, double h0,
                                                double bubble_index) {
  return std::make_unique<SerialFilmContext>(make_film_particles(solver, layout, h0, bubble_index),
                                             solver.params().kernel_radius * layout.spacing);
}

NeighborList all_pairs_list(const std::vector<double>& x, double radius) {
  const size_t n = x.size() / 3;
  std::vector<std::uint32_t> offset(n + 1, 0), index;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
      if (dx * dx + dy * dy + dz * dz < radius * radius) index.push_back(static_cast<std::uint32_t>(j));
    }
    offset[i + 1] = static_cast<std::uint32_t>(index.size());
  }
  return NeighborList::from_csr(offset, index);
}

}  // namespace tfsph::testing
