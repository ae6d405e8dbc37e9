#include "film/reseeding.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/random.hpp"
#include "geometry/local_frame.hpp"
#include "geometry/vec3.hpp"
#include "particles/particle_ids.hpp"

namespace tfsph {

std::uint64_t reseed_id(std::uint64_t rim_id, std::uint64_t step) {
  using namespace particle_ids;
  if (rim_id >= kReseedRimLimit)
    fail("reseeding: rim particle id " + std::to_string(rim_id) + " does not fit the " +
         std::to_string(kReseedRimBits) + " bits of the reseeded-id scheme (rim ids must be < " +
         std::to_string(kReseedRimLimit) + ")");
  if (step >= kReseedStepLimit)
    fail("reseeding: step " + std::to_string(step) + " does not fit the " + std::to_string(kReseedStepBits) +
         " bits of the reseeded-id scheme");
  return kReseededFilmKind | (step << kReseedRimBits) | rim_id;
}

bool is_reseeding_step(double time, double dt, double interval) {
  if (interval == 0.0) return true;
  return std::floor((time + dt) / interval) > std::floor(time / interval);
}

std::vector<ReseedChild> find_reseed_children(const ReseedInput& in) {
  std::vector<ReseedChild> children;
  const std::vector<ImplicitSolid> none;
  const std::vector<ImplicitSolid>& solids = in.solids ? *in.solids : none;
  const CounterRandom random(in.seed);
  const double skip_distance = 0.05 * in.spacing;
  for (size_t i = 0; i < in.n_owned; ++i) {
    if (in.boundary[i] == 0.0) continue;
    const double* xi = &in.x[3 * i];
    const double* ni = &in.normal[3 * i];
    const ImplicitSolid* solid = solid_of(solids, in.boundary[i]);
    bool found = false;
    size_t nearest = 0;
    double best = 0.0;
    for (std::uint32_t j : in.neighbors->within(i, in.rule.support)) {
      if (in.boundary[j] != 0.0) continue;
      const double* xj = &in.x[3 * j];
      if (!is_film_neighbor(in.rule, xi, ni, xj, &in.normal[3 * j])) continue;
      if (!solids.empty() && nearest_solid(solids, xj, in.time).phi < skip_distance) continue;
      double d[3];
      vec3::sub(xj, xi, d);
      const double d2 = vec3::dot(d, d);
      if (!found || d2 < best) {
        found = true;
        best = d2;
        nearest = j;
      }
    }
    if (!found) continue;
    const double* xj = &in.x[3 * nearest];
    const double gap = solid ? solid_distance(*solid, xj, in.time).phi : std::sqrt(best);
    if (!(gap > in.settings.threshold * in.spacing)) continue;
    const std::uint64_t rim_id = in.ids[i];
    if (random.uniform(rim_id, in.step, RandomStream::kReseeding, 0) >= in.settings.probability) continue;
    ReseedChild child;
    child.id = reseed_id(rim_id, in.step);
    child.rim = i;
    child.parent = nearest;
    double t1[3], t2[3];
    tangent_basis(&in.normal[3 * nearest], t1, t2);  // geometry/local_frame.hpp: a function of n_j only
    const double s = in.settings.perturbation * in.spacing;
    const double a = s * (2.0 * random.uniform(rim_id, in.step, RandomStream::kReseeding, 1) - 1.0);
    const double b = s * (2.0 * random.uniform(rim_id, in.step, RandomStream::kReseeding, 2) - 1.0);
    for (int c = 0; c < 3; ++c) child.x[c] = 0.5 * (xi[c] + xj[c]) + a * t1[c] + b * t2[c];
    if (solid) {
      const SolidDistance d = solid_distance(*solid, child.x, in.time);
      if (d.phi < in.wall_margin)
        for (int c = 0; c < 3; ++c) child.x[c] += (in.wall_margin - d.phi) * d.normal[c];
    }
    children.push_back(child);
  }
  return children;
}

}  // namespace tfsph
