#include "bulk/bulk_adhesion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace tfsph {

namespace bulk {

double akinci_adhesion_kernel(double r, double H) {
  if (!(2.0 * r > H) || r > H) return 0.0;
  const double q = -4.0 * r * r / H + 6.0 * r - 2.0 * H;
  return q > 0.0 ? 0.007 / std::pow(H, 3.25) * std::pow(q, 0.25) : 0.0;
}

}  // namespace bulk

namespace {

constexpr int kTableIntervals = 256;

// Half-space g(δ), δ = φ/H, by the midpoint rule in s (the integrand is continuous; 4000 cells
// give ~1e-5 relative accuracy against the quarter-power ends).
double half_space_g(double delta) {
  const double lo = std::max(delta, 0.5);
  if (lo >= 1.0) return 0.0;
  const int cells = 4000;
  const double ds = (1.0 - lo) / cells;
  double sum = 0.0;
  for (int c = 0; c < cells; ++c) {
    const double s = lo + (c + 0.5) * ds;
    const double q = -4.0 * s * s + 6.0 * s - 2.0;
    if (q > 0.0) sum += std::pow(q, 0.25) * (s * s - delta * delta);
  }
  return std::numbers::pi * 0.007 * sum * ds;
}

// Straight wire of radius a, particle at distance D from its axis: g = ∫_cyl A(r) (D − ρ cos ψ)/r dV
// over the disk ρ <= a (polar cells) and the length |t| <= H, by the midpoint rule (symmetric in
// ψ and t, so half of each range, doubled twice).
double wire_g(double D, double a, double H) {
  const double rho_lo = std::max(0.0, D - H);
  if (rho_lo >= a) return 0.0;
  const int n_rho = 16, n_psi = 32, n_t = 64;
  const double d_rho = (a - rho_lo) / n_rho, d_psi = std::numbers::pi / n_psi, d_t = H / n_t;
  double sum = 0.0;
  for (int ir = 0; ir < n_rho; ++ir) {
    const double rho = rho_lo + (ir + 0.5) * d_rho;
    for (int ip = 0; ip < n_psi; ++ip) {
      const double c = std::cos((ip + 0.5) * d_psi);
      const double planar2 = D * D + rho * rho - 2.0 * D * rho * c;  // squared distance in the cross-section
      if (planar2 >= H * H) continue;
      const double along = D - rho * c;
      for (int it = 0; it < n_t; ++it) {
        const double t = (it + 0.5) * d_t;
        const double r2 = planar2 + t * t;
        if (r2 >= H * H) break;
        const double r = std::sqrt(r2);
        sum += bulk::akinci_adhesion_kernel(r, H) * along / r * rho;
      }
    }
  }
  return 4.0 * sum * d_rho * d_psi * d_t;
}

}  // namespace

SolidAdhesionTable::SolidAdhesionTable(const ImplicitSolid& solid, double H) : H_(H), g_(kTableIntervals + 1, 0.0) {
  if (!(H > 0.0 && std::isfinite(H))) fail("adhesion table: the bulk support radius must be > 0");
  // A wire much thicker than the support looks like its tangent plane (and the polar cells of
  // wire_g would not resolve the thin sliver within reach).
  const bool wire = (solid.type == SolidType::kCircularRim || solid.type == SolidType::kSquareFrame) &&
                    solid.wire_radius < 4.0 * H;
  for (int k = 0; k <= kTableIntervals; ++k) {
    const double phi = H * k / kTableIntervals;
    g_[static_cast<size_t>(k)] = wire ? wire_g(phi + solid.wire_radius, solid.wire_radius, H) : half_space_g(phi / H);
  }
  g_.back() = 0.0;  // exactly zero at the support's edge
}

double SolidAdhesionTable::operator()(double phi) const {
  if (!(phi < H_)) return 0.0;
  const double u = std::max(phi, 0.0) / H_ * kTableIntervals;
  const auto k = std::min(static_cast<size_t>(u), static_cast<size_t>(kTableIntervals - 1));
  const double f = u - static_cast<double>(k);
  return (1.0 - f) * g_[k] + f * g_[k + 1];
}

std::vector<SolidAdhesionTable> make_adhesion_tables(const std::vector<ImplicitSolid>& solids, double H) {
  std::vector<SolidAdhesionTable> tables;
  tables.reserve(solids.size());
  for (const ImplicitSolid& s : solids) tables.emplace_back(s, H);
  return tables;
}

void add_solid_adhesion(size_t n, const double* x, const std::vector<ImplicitSolid>& solids,
                        const std::vector<SolidAdhesionTable>& tables, double time, double coefficient,
                        double* acceleration) {
  if (coefficient == 0.0 || solids.empty()) return;
  if (tables.size() != solids.size()) throw std::logic_error("add_solid_adhesion: one table per solid");
  for (size_t i = 0; i < n; ++i) {
    for (size_t s = 0; s < solids.size(); ++s) {
      const SolidDistance d = solid_distance(solids[s], &x[3 * i], time);
      const double g = tables[s](d.phi);
      if (g == 0.0) continue;
      for (int k = 0; k < 3; ++k) acceleration[3 * i + k] -= coefficient * g * d.normal[k];
    }
  }
}

}  // namespace tfsph
