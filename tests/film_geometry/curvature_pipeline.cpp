#include "curvature_pipeline.hpp"

#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/random.hpp"
#include "film/height.hpp"
#include "film/normals.hpp"
#include "geometry/vec3.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph::validation {

CurvatureResult run_curvature_case(const CurvatureCase& c) {
  if (!(c.kernel_radius > 0.0)) fail("kernel radius must be positive");
  CurvatureResult res;
  res.points = sample_random(c.surface, c.n, c.seed);
  SurfacePoints& p = res.points;
  const size_t n = p.size();
  res.spacing = p.mean_spacing();
  if (c.normal_jitter != 0.0) {
    const CounterRandom rng(c.seed);
    for (size_t i = 0; i < n; ++i) {
      const double offset = c.normal_jitter * res.spacing * (2 * rng.uniform(i, 1, RandomStream::kTest) - 1);
      for (int k = 0; k < 3; ++k) p.position[3 * i + k] += offset * p.normal[3 * i + k];
    }
  }
  res.support = c.kernel_radius * res.spacing;
  res.h0 = 1e-6;  // any rest half-height: the curvature is independent of it
  std::vector<std::uint64_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::uint64_t{0});
  const NeighborList list = build_neighbor_list(p.position, n, ids, res.support);
  const FilmNeighborRule rule{res.support, c.min_normal_dot};

  res.normal.assign(3 * n, 0.0);
  if (c.exact_normals) {
    res.normal = p.normal;
  } else {
    // Bootstrap: no previous normals, so accept all orientations once, take the sign from the
    // surface's known side (only the sign: a convention, not accuracy), then refit with the rule.
    compute_normals(n, p.position.data(), list, FilmNeighborRule{res.support, -1.0}, res.normal.data());
    for (size_t i = 0; i < n; ++i)
      if (vec3::dot(&res.normal[3 * i], &p.normal[3 * i]) < 0.0)
        for (int k = 0; k < 3; ++k) res.normal[3 * i + k] = -res.normal[3 * i + k];
    compute_normals(n, p.position.data(), list, rule, res.normal.data());
  }

  const std::vector<double> half_volume(n, res.h0 * p.area / static_cast<double>(n));
  res.h.assign(n, 0.0);
  compute_numerical_height(n, p.position.data(), res.normal.data(), half_volume.data(), list, rule, res.h.data());
  std::vector<double> two_kappa(n, 0.0);
  compute_mean_curvature(n, p.position.data(), res.normal.data(), half_volume.data(), res.h.data(), list, rule,
                         two_kappa.data(), c.options);

  res.kappa.resize(n);
  res.interior.resize(n);
  double sum = 0, sum2 = 0, angle2 = 0, hdev2 = 0, neighbours = 0;
  for (size_t i = 0; i < n; ++i) {
    res.kappa[i] = 0.5 * two_kappa[i];
    res.interior[i] = p.edge_distance[i] >= res.support;
    if (!res.interior[i]) continue;
    ++res.n_interior;
    const double err = res.kappa[i] - p.mean_curvature[i];
    sum += err;
    sum2 += err * err;
    res.max_abs_error = std::max(res.max_abs_error, std::fabs(err));
    res.max_abs_kappa = std::max(res.max_abs_kappa, std::fabs(p.mean_curvature[i]));
    const double cosine = std::min(1.0, std::fabs(vec3::dot(&res.normal[3 * i], &p.normal[3 * i])));
    angle2 += std::pow(std::acos(cosine), 2);
    hdev2 += std::pow(res.h[i] / res.h0 - 1.0, 2);
    for (std::uint32_t j : list.of(i))
      neighbours += is_film_neighbor(rule, &p.position[3 * i], &res.normal[3 * i], &p.position[3 * j], &res.normal[3 * j]);
  }
  const double m = static_cast<double>(std::max<size_t>(res.n_interior, 1));
  res.mean_error = sum / m;
  res.rms_error = std::sqrt(sum2 / m);
  res.rms_relative = res.max_abs_kappa > 0 ? res.rms_error / res.max_abs_kappa : 0.0;
  res.normal_rms_angle = std::sqrt(angle2 / m);
  res.h_rms_relative = std::sqrt(hdev2 / m);
  res.mean_neighbors = neighbours / m;
  return res;
}

}  // namespace tfsph::validation
