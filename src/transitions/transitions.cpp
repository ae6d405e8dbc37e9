#include "transitions/transitions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "config/deck.hpp"
#include "core/error.hpp"
#include "core/exact_sum.hpp"
#include "film/edge_tension.hpp"
#include "film/transport.hpp"
#include "geometry/vec3.hpp"
#include "neighbors/cross_neighbors.hpp"

namespace tfsph {

namespace {
constexpr Species kFilm = Species::kFilm;
constexpr Species kBulk = Species::kBulk;

// Every rank's `local` values, concatenated in rank order, on every rank.
std::vector<double> gather_on_all_ranks(MPI_Comm comm, const std::vector<double>& local) {
  int size = 1;
  check_mpi(MPI_Comm_size(comm, &size), "MPI_Comm_size (gather_on_all_ranks)");
  const int count = static_cast<int>(local.size());
  std::vector<int> counts(static_cast<size_t>(size)), offsets(static_cast<size_t>(size), 0);
  check_mpi(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm), "MPI_Allgather (gather_on_all_ranks)");
  for (size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(static_cast<size_t>(offsets.back() + counts.back()));
  check_mpi(MPI_Allgatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm),
            "MPI_Allgatherv (gather_on_all_ranks)");
  return all;
}
}  // namespace

TransitionParams transition_params_from_deck(const Deck& deck) {
  TransitionParams p;
  p.film_to_bulk = deck.boolean("transitions.film_to_bulk");
  p.bulk_to_film = deck.boolean("transitions.bulk_to_film");
  p.curvature_threshold = deck.real("transitions.curvature_threshold");
  p.min_neighbors = static_cast<int>(deck.integer("transitions.min_neighbors"));
  p.max_half_thickness = deck.real("transitions.max_half_thickness");
  p.max_thickness_ratio = deck.real("transitions.max_thickness_ratio");
  p.edge_erosion_speed = deck.real("transitions.edge_erosion_speed");
  p.edge_threshold = deck.real("film.edge_threshold");
  p.seed = static_cast<std::uint64_t>(deck.integer("run.seed"));
  p.merge_radius = deck.real("transitions.merge_radius");
  p.merge_distance = deck.real("transitions.merge_distance");
  p.puncture.time = deck.real("transitions.puncture.time");
  p.puncture.center = deck.vector3("transitions.puncture.center");
  p.puncture.radius = deck.real("transitions.puncture.radius");
  p.puncture.speed = deck.real("transitions.puncture.speed");
  p.perforation.rate = deck.real("transitions.perforation.rate");
  p.perforation.radius = deck.real("transitions.perforation.radius");
  p.perforation.time = deck.real("transitions.perforation.time");
  p.perforation.front_speed = deck.real("transitions.perforation.front_speed");
  // A rate with no hole size would silently do nothing; name the radius's line if it was given.
  if (p.perforation.rate > 0.0 && !(p.perforation.radius > 0.0))
    throw Error(deck.origin(deck.is_set("transitions.perforation.radius") ? "transitions.perforation.radius"
                                                                          : "transitions.perforation.rate") +
                ": transitions.perforation.radius (" + std::to_string(p.perforation.radius) +
                " m) must be > 0 when transitions.perforation.rate (" + std::to_string(p.perforation.rate) +
                " 1/(m²·s)) is: a hole of radius 0 takes no particle");
  // The front spreads from the puncture: without one its centre would be a default point.
  if (p.perforation.rate > 0.0 && p.perforation.front_speed > 0.0 && p.puncture.time < 0.0)
    throw Error(deck.origin("transitions.perforation.front_speed") + ": transitions.perforation.front_speed (" +
                std::to_string(p.perforation.front_speed) +
                " m/s) spreads the holes from the puncture, but there is none (transitions.puncture.time < 0); "
                "set a puncture or front_speed: 0");
  if (p.perforation.rate > 0.0 && !p.film_to_bulk)
    throw Error(deck.origin("transitions.perforation.rate") +
                ": transitions.perforation.rate needs transitions.film_to_bulk: true (the hole's particles go to the bulk)");
  // 0 < r <= 1 would take a film of uniform h (h̄ = h) whole, and every step after it the thickest
  // part of what is left: the film empties in a cascade.
  if (!(p.max_thickness_ratio == 0.0 || p.max_thickness_ratio > 1.0))
    throw Error(deck.origin("transitions.max_thickness_ratio") + ": transitions.max_thickness_ratio (" +
                std::to_string(p.max_thickness_ratio) +
                ") must be 0 (off) or > 1: a ratio <= 1 sends the film's average particle to the bulk, and then the next");
  // The erosion is a film → bulk criterion: with that direction off it would silently do nothing.
  if (p.edge_erosion_speed > 0.0 && !p.film_to_bulk)
    throw Error(deck.origin("transitions.edge_erosion_speed") + ": transitions.edge_erosion_speed (" +
                std::to_string(p.edge_erosion_speed) +
                " m/s) needs transitions.film_to_bulk: true (the eroded particles go to the bulk); set it to 0 or enable film_to_bulk");
  if (p.merge_distance > p.merge_radius)
    throw Error(deck.origin("transitions.merge_distance") + ": transitions.merge_distance (" +
                std::to_string(p.merge_distance) + " bulk spacings) exceeds transitions.merge_radius (" +
                std::to_string(p.merge_radius) + "): the normal offset can never be larger than the distance");
  return p;
}

double relative_thickness_limit(double ratio, double h_total, double count) {
  if (!(ratio > 0.0) || !(count > 0.0)) return std::numeric_limits<double>::infinity();
  return ratio * h_total / count;
}

void mark_film_to_bulk(size_t n_owned, const double* x, const double* normal, const double* two_kappa_c,
                       const double* boundary, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double curvature_threshold, int min_neighbors, std::vector<char>& out,
                       const double* h, double max_half_thickness) {
  out.assign(n_owned, 0);
  for (size_t i = 0; i < n_owned; ++i) {
    if (boundary[i] != 0.0) continue;
    if (h != nullptr && max_half_thickness > 0.0 && h[i] > max_half_thickness) {
      out[i] = 1;
      continue;
    }
    if (curvature_threshold > 0.0 && std::fabs(two_kappa_c[i]) > curvature_threshold) {
      out[i] = 1;
      continue;
    }
    int count = 0;
    for (std::uint32_t j : neighbors.within(i, rule.support)) {
      if (is_film_neighbor(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j]) && ++count >= min_neighbors) break;
    }
    if (count < min_neighbors) out[i] = 1;
  }
}

void mark_edge_erosion(size_t n_owned, const std::uint64_t* ids, const double* offset, const double* half_volume,
                       const double* h, const double* boundary, double straight_edge_offset, double threshold,
                       double speed, double dt, std::uint64_t step, const CounterRandom& random,
                       std::vector<char>& out) {
  if (out.size() < n_owned) out.resize(n_owned, 0);
  if (!(speed > 0.0) || !(dt > 0.0)) return;
  for (size_t i = 0; i < n_owned; ++i) {
    if (boundary[i] != 0.0) continue;
    const double w = edge_weight(offset[i], straight_edge_offset, threshold);
    if (w == 0.0) continue;
    // A Poisson rate w v_e/ℓ: the edge row of width ℓ goes in ℓ/v_e on average.
    const double width = std::sqrt(half_volume[i] / h[i]);
    const double p = -std::expm1(-w * speed * dt / width);
    if (random.uniform(ids[i], step, RandomStream::kTransition) < p) out[i] = 1;
  }
}

void mark_perforation_sites(size_t n_owned, const std::uint64_t* ids, const double* x, const double* half_volume,
                            const double* h, const double* boundary, double rate, double dt, std::uint64_t step,
                            const CounterRandom& random, const std::array<double, 3>& front_centre,
                            double front_radius, std::vector<char>& site) {
  site.assign(n_owned, 0);
  if (!(rate > 0.0) || !(dt > 0.0)) return;
  const double front2 = front_radius * front_radius;
  for (size_t i = 0; i < n_owned; ++i) {
    if (boundary[i] != 0.0) continue;
    if (front_radius >= 0.0 && !(vec3::distance2(&x[3 * i], front_centre.data()) < front2)) continue;
    const double p = -std::expm1(-rate * (half_volume[i] / h[i]) * dt);
    if (random.uniform(ids[i], step, RandomStream::kTransition, 1) < p) site[i] = 1;
  }
}

void mark_within_sites(size_t n_owned, const double* x, const double* boundary, const std::vector<double>& sites,
                       double radius, std::vector<char>& out) {
  if (out.size() < n_owned) out.resize(n_owned, 0);
  const double r2 = radius * radius;
  for (size_t i = 0; i < n_owned; ++i) {
    if (boundary[i] != 0.0) continue;
    for (size_t s = 0; s + 2 < sites.size(); s += 3) {
      if (vec3::distance2(&x[3 * i], &sites[s]) < r2) {
        out[i] = 1;
        break;
      }
    }
  }
}

void find_merge_targets(size_t n_bulk, const double* xb, const double* ub, const double* xf, const double* nf,
                        const double* uf, const std::uint64_t* film_ids, const NeighborList& cross,
                        double merge_radius, double merge_distance, std::vector<long>& target) {
  target.assign(n_bulk, -1);
  const double r2 = merge_radius * merge_radius;
  for (size_t b = 0; b < n_bulk; ++b) {
    // The nearest film particle (ties: lower id; the list is in ascending id, so keep the first).
    long best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::uint32_t s : cross.of(b)) {
      const double d2 = vec3::distance2(&xb[3 * b], &xf[3 * s]);
      if (d2 < r2 && d2 < best_d2) {
        best_d2 = d2;
        best = s;
      }
    }
    (void)film_ids;  // the ascending-id order of `cross` already breaks ties by id
    if (best < 0) continue;
    const auto s = static_cast<size_t>(best);
    double offset = 0.0, approach = 0.0;
    for (int k = 0; k < 3; ++k) {
      offset += (xb[3 * b + k] - xf[3 * s + k]) * nf[3 * s + k];
      approach += (ub[3 * b + k] - uf[3 * s + k]) * nf[3 * s + k];
    }
    if (!(std::fabs(offset) < merge_distance)) continue;
    if (offset * approach > 0.0) continue;  // moving away from the film
    target[b] = best;
  }
}

void puncture_film(size_t n_owned, const double* x, const double* normal, const double* boundary, const Puncture& p,
                   double* velocity, std::vector<char>& out) {
  out.assign(n_owned, 0);
  for (size_t i = 0; i < n_owned; ++i) {
    if (boundary[i] != 0.0) continue;
    const double d = std::sqrt(vec3::distance2(&x[3 * i], p.center.data()));
    if (d < p.radius) out[i] = 1;
    if (d < 2.0 * p.radius) {
      const double push = p.speed * (1.0 - d / (2.0 * p.radius));
      for (int k = 0; k < 3; ++k) velocity[3 * i + k] -= push * normal[3 * i + k];
    }
  }
}

CoupledTotals coupled_totals(StepContext& context, const FilmSolver& film, const BulkSolver& bulk) {
  const FilmFields& ff = film.fields();
  const BulkFields& bf = bulk.fields();
  ParticleSet& F = context.particles(kFilm);
  ParticleSet& B = context.particles(kBulk);
  enum { kMass, kPx, kPy, kPz, kFilmSurfactant, kBulkSurfactant, kSums };
  std::vector<ExactAccumulator> sums(kSums);
  {
    const double* m = F.data(ff.mass);
    const double* u = F.data(ff.velocity);
    const double* V = F.data(ff.half_volume);
    const double* h = F.data(ff.h);
    const double* G = F.data(ff.surfactant);
    for (size_t i = 0; i < F.n_owned(); ++i) {
      const double whole = 2.0 * m[i];
      sums[kMass].add(whole);
      for (int k = 0; k < 3; ++k) sums[kPx + k].add(whole * u[3 * i + k]);
      sums[kFilmSurfactant].add(V[i] / h[i] * G[i]);
    }
  }
  {
    const double* m = B.data(bf.mass);
    const double* u = B.data(bf.velocity);
    const double* a = B.data(bf.surfactant);
    for (size_t i = 0; i < B.n_owned(); ++i) {
      sums[kMass].add(m[i]);
      for (int k = 0; k < 3; ++k) sums[kPx + k].add(m[i] * u[3 * i + k]);
      sums[kBulkSurfactant].add(a[i]);
    }
  }
  context.sum(sums);
  CoupledTotals t;
  t.mass = sums[kMass].value();
  for (int k = 0; k < 3; ++k) t.momentum[k] = sums[kPx + k].value();
  t.film_surfactant = sums[kFilmSurfactant].value();
  t.bulk_surfactant = sums[kBulkSurfactant].value();
  return t;
}

namespace {

// Values of a new film particle (from a bulk particle b merging at film particle s).
struct NewFilm {
  std::uint64_t id;
  double x[3], u[3], n[3];
  double mass, half_volume, h, h_adv, surfactant, bubble;
};

struct NewBulk {
  std::uint64_t id;
  double x[3], u[3];
  double mass, surfactant, thickness_nm;
};

}  // namespace

TransitionCounts run_transitions(StepContext& context, FilmSolver& film, BulkSolver& bulk, const TransitionParams& params,
                                 double skin_fraction, bool puncture_now, CoupledTotals* before, CoupledTotals* after,
                                 double dt, std::uint64_t step, double time) {
  const FilmFields& ff = film.fields();
  const BulkFields& bf = bulk.fields();
  ParticleSet& F = context.particles(kFilm);
  ParticleSet& B = context.particles(kBulk);

  // Film → bulk decisions (owned film particles; neighbours' x and n).
  std::vector<char> leave(F.n_owned(), 0);
  const Perforation& perforation = params.perforation;
  const bool perforate_now = params.film_to_bulk && perforation.rate > 0.0 && time + dt >= perforation.time;
  std::uint64_t perforated_here = 0;
  if (puncture_now || params.film_to_bulk) {
    const FieldId reads[] = {ff.position, ff.normal};
    context.update_ghosts(kFilm, reads);
  }
  if (params.film_to_bulk) {
    // The thickness limit: the absolute one and/or r × the film's mean h (exact sums, so the same
    // limit on every rank count).
    double limit = params.max_half_thickness > 0.0 ? params.max_half_thickness : std::numeric_limits<double>::infinity();
    if (params.max_thickness_ratio > 0.0) {
      // h̄ over the free particles only: pinned rim particles (boundary != 0) never leave, and a
      // wire's meniscus would bias the mean of the film that can.
      ExactAccumulator h_sum[2];
      const double* h = F.data(ff.h);
      const double* boundary = F.data(ff.boundary);
      for (size_t i = 0; i < F.n_owned(); ++i) {
        if (boundary[i] != 0.0) continue;
        h_sum[0].add(h[i]);
        h_sum[1].add(1.0);
      }
      context.sum(h_sum);
      limit = std::min(limit, relative_thickness_limit(params.max_thickness_ratio, h_sum[0].value(), h_sum[1].value()));
    }
    mark_film_to_bulk(F.n_owned(), F.data(ff.position), F.data(ff.normal), F.data(ff.two_kappa_c), F.data(ff.boundary),
                      context.neighbors(kFilm), film.neighbor_rule(), params.curvature_threshold, params.min_neighbors,
                      leave, F.data(ff.h), std::isfinite(limit) ? limit : 0.0);
    if (params.edge_erosion_speed > 0.0) {
      if (!(dt > 0.0)) fail("transitions.edge_erosion_speed > 0 needs the step's dt (run_transitions called with dt <= 0)");
      // The edge detector of film/edge_tension.hpp on the step's new positions, normals and h.
      const FieldId reads[] = {ff.position, ff.normal, ff.half_volume, ff.h};
      context.update_ghosts(kFilm, reads);
      std::vector<double> offset(F.n_owned());
      edge_offset(F.n_owned(), F.data(ff.position), F.data(ff.normal), F.data(ff.half_volume), F.data(ff.h),
                  context.neighbors(kFilm), film.neighbor_rule(), offset.data());
      mark_edge_erosion(F.n_owned(), F.ids().data(), offset.data(), F.data(ff.half_volume), F.data(ff.h),
                        F.data(ff.boundary), straight_edge_offset(film.params().kernel_radius), params.edge_threshold,
                        params.edge_erosion_speed, dt, step, CounterRandom(params.seed), leave);
    }
  }
  if (perforate_now) {
    if (!(dt > 0.0)) fail("transitions.perforation.rate > 0 needs the step's dt (run_transitions called with dt <= 0)");
    std::vector<char> site;
    const double front_radius =
        perforation.front_speed > 0.0 ? perforation.front_speed * std::max(0.0, time + dt - perforation.time) : -1.0;
    mark_perforation_sites(F.n_owned(), F.ids().data(), F.data(ff.position), F.data(ff.half_volume), F.data(ff.h),
                           F.data(ff.boundary), perforation.rate, dt, step, CounterRandom(params.seed),
                           params.puncture.center, front_radius, site);
    std::vector<double> local;
    for (size_t i = 0; i < site.size(); ++i)
      if (site[i])
        for (int k = 0; k < 3; ++k) local.push_back(F.data(ff.position)[3 * i + k]);
    // Every rank tests its particles against all sites (few per step), so a hole across a rank
    // boundary opens on both sides.
    const std::vector<double> sites = gather_on_all_ranks(context.comm(), local);
    if (!sites.empty()) {
      std::vector<char> holed(F.n_owned(), 0);
      mark_within_sites(F.n_owned(), F.data(ff.position), F.data(ff.boundary), sites, perforation.radius, holed);
      for (size_t i = 0; i < holed.size(); ++i) {
        perforated_here += holed[i];
        leave[i] = leave[i] || holed[i];
      }
    }
  }
  if (puncture_now) {
    std::vector<char> punctured;
    puncture_film(F.n_owned(), F.data(ff.position), F.data(ff.normal), F.data(ff.boundary), params.puncture,
                  F.data(ff.velocity), punctured);
    context.mark_written(kFilm, std::span<const FieldId>(&ff.velocity, 1));
    for (size_t i = 0; i < leave.size(); ++i) leave[i] = leave[i] || punctured[i];
  }

  // Bulk → film decisions (owned bulk particles; film ghosts within the merge radius).
  std::vector<long> target;
  std::vector<NewFilm> new_film;
  if (params.bulk_to_film && B.n_owned() + F.n_owned() > 0) {
    const double radius = params.merge_radius * bulk.spacing();
    const double limit = max_cross_radius(bulk.support_radius(), film.support_radius(), skin_fraction);
    if (radius > limit)
      fail("transitions.merge_radius: " + std::to_string(radius) + " m exceeds the film ghost layer's reach " +
           std::to_string(limit) + " m (neighbors/cross_neighbors.hpp); lower it or raise film.kernel_radius");
    const FieldId reads[] = {ff.position, ff.normal, ff.velocity, ff.h, ff.h_adv, ff.bubble};
    context.update_ghosts(kFilm, reads);
    const NeighborList cross = build_cross_neighbor_list(
        std::span<const double>(B.data(bf.position), 3 * B.n_owned()), B.n_owned(),
        std::span<const double>(F.data(ff.position), 3 * F.n_total()), F.ids(), radius);
    find_merge_targets(B.n_owned(), B.data(bf.position), B.data(bf.velocity), F.data(ff.position), F.data(ff.normal),
                       F.data(ff.velocity), F.ids().data(), cross, radius, params.merge_distance * bulk.spacing(), target);
    const double rho = film.params().density;
    for (size_t b = 0; b < B.n_owned(); ++b) {
      if (target[b] < 0) continue;
      const auto s = static_cast<size_t>(target[b]);
      NewFilm p{};
      p.id = B.ids()[b];
      for (int k = 0; k < 3; ++k) {
        p.x[k] = B.data(bf.position)[3 * b + k];
        p.u[k] = B.data(bf.velocity)[3 * b + k];
        p.n[k] = F.data(ff.normal)[3 * s + k];
      }
      p.mass = 0.5 * B.data(bf.mass)[b];
      p.half_volume = p.mass / rho;
      p.h = F.data(ff.h)[s];
      const double thickness = B.data(bf.thickness_nm)[b];
      p.h_adv = thickness > 0.0 ? thickness * 0.5e-9 : F.data(ff.h_adv)[s];
      p.surfactant = B.data(bf.surfactant)[b] / (p.half_volume / p.h);
      p.bubble = F.data(ff.bubble)[s];
      new_film.push_back(p);
    }
  }
  if (target.empty()) target.assign(B.n_owned(), -1);

  ExactAccumulator counts[3];
  counts[0].add(static_cast<double>(std::count(leave.begin(), leave.end(), 1)));
  counts[1].add(static_cast<double>(new_film.size()));
  counts[2].add(static_cast<double>(perforated_here));
  context.sum(counts);
  TransitionCounts result;
  result.film_to_bulk = static_cast<std::uint64_t>(counts[0].value());
  result.bulk_to_film = static_cast<std::uint64_t>(counts[1].value());
  result.perforated = static_cast<std::uint64_t>(counts[2].value());
  if (result.film_to_bulk + result.bulk_to_film == 0) return result;

  if (before) *before = coupled_totals(context, film, bulk);

  // Film particles leaving, as bulk values (h of the transfer time gives the amount (V/h)Γ).
  std::vector<NewBulk> new_bulk;
  for (size_t i = 0; i < F.n_owned(); ++i) {
    if (!leave[i]) continue;
    NewBulk p{};
    p.id = F.ids()[i];
    for (int k = 0; k < 3; ++k) {
      p.x[k] = F.data(ff.position)[3 * i + k];
      p.u[k] = F.data(ff.velocity)[3 * i + k];
    }
    p.mass = 2.0 * F.data(ff.mass)[i];
    p.surfactant = F.data(ff.half_volume)[i] / F.data(ff.h)[i] * F.data(ff.surfactant)[i];
    p.thickness_nm = thickness_nm_of(F.data(ff.h_adv)[i]);
    new_bulk.push_back(p);
  }

  // Move: drop the leavers, append the arrivals (ghosts are dropped by compact_owned).
  std::vector<char> keep_film(F.n_owned()), keep_bulk(B.n_owned());
  for (size_t i = 0; i < keep_film.size(); ++i) keep_film[i] = !leave[i];
  for (size_t b = 0; b < keep_bulk.size(); ++b) keep_bulk[b] = target[b] < 0;
  F.compact_owned(keep_film);
  B.compact_owned(keep_bulk);
  for (const NewFilm& p : new_film) {
    const size_t i = F.add_owned(p.id);
    for (int k = 0; k < 3; ++k) {
      F.data(ff.position)[3 * i + k] = p.x[k];
      F.data(ff.velocity)[3 * i + k] = p.u[k];
      F.data(ff.normal)[3 * i + k] = p.n[k];
    }
    F.data(ff.mass)[i] = p.mass;
    F.data(ff.half_volume)[i] = p.half_volume;
    F.data(ff.h)[i] = p.h;
    F.data(ff.h_adv)[i] = p.h_adv;
    F.data(ff.surfactant)[i] = p.surfactant;
    // γ(Γ) now, so a frame written right after the merge shows it (the film's derived pass
    // recomputes it from Γ before the next step's forces read it).
    compute_surface_tension(1, &F.data(ff.surfactant)[i], film.params().gamma0, film.params().gamma_a, &F.data(ff.gamma)[i]);
    F.data(ff.vorticity)[i] = 0.0;
    F.data(ff.bubble)[i] = p.bubble;
    F.data(ff.boundary)[i] = 0.0;
  }
  for (const NewBulk& p : new_bulk) {
    const size_t i = B.add_owned(p.id);
    for (int k = 0; k < 3; ++k) {
      B.data(bf.position)[3 * i + k] = p.x[k];
      B.data(bf.velocity)[3 * i + k] = p.u[k];
    }
    B.data(bf.mass)[i] = p.mass;
    B.data(bf.surfactant)[i] = p.surfactant;
    B.data(bf.thickness_nm)[i] = p.thickness_nm;
  }
  context.particles_changed(kFilm);
  context.particles_changed(kBulk);
  if (after) *after = coupled_totals(context, film, bulk);
  // Derived fields of the new particle sets: the film's h, the bulk's ρ, p, n.
  film.refresh_after_particles_changed(context);
  bulk.restore(context, bulk.spacing());
  return result;
}

}  // namespace tfsph
