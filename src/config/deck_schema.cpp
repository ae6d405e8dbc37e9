#include "config/deck_schema.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "config/deck.hpp"

namespace tfsph {
namespace {

const std::string kRequired = "required";

// Builders, so that the schema below reads as a table.
KeySpec key(std::string path, ValueType type, std::string unit, std::string default_yaml,
            std::string range, std::string symbol, std::string description) {
  KeySpec k;
  k.path = std::move(path);
  k.type = type;
  k.unit = std::move(unit);
  k.default_yaml = std::move(default_yaml);
  k.range = Range::parse(range);
  k.symbol = std::move(symbol);
  k.description = std::move(description);
  return k;
}
KeySpec real(std::string path, std::string unit, std::string def, std::string range,
             std::string symbol, std::string description) {
  return key(std::move(path), ValueType::real, std::move(unit), std::move(def), std::move(range),
             std::move(symbol), std::move(description));
}
KeySpec integer(std::string path, std::string def, std::string range, std::string description) {
  return key(std::move(path), ValueType::integer, "1", std::move(def), std::move(range), "",
             std::move(description));
}
KeySpec boolean(std::string path, std::string def, std::string description) {
  return key(std::move(path), ValueType::boolean, "", std::move(def), "", "", std::move(description));
}
KeySpec text(std::string path, std::string def, std::string description) {
  return key(std::move(path), ValueType::string, "", std::move(def), "", "", std::move(description));
}
KeySpec vector3(std::string path, std::string unit, std::string def, std::string symbol,
                std::string description) {
  return key(std::move(path), ValueType::vector3, std::move(unit), std::move(def), "",
             std::move(symbol), std::move(description));
}
KeySpec choice(std::string path, std::vector<std::string> choices, std::string def,
               std::string description) {
  KeySpec k = key(std::move(path), ValueType::choice, "", std::move(def), "", "", std::move(description));
  k.choices = std::move(choices);
  return k;
}
KeySpec strings(std::string path, std::string def, std::string description) {
  return key(std::move(path), ValueType::strings, "", std::move(def), "", "", std::move(description));
}
KeySpec table(std::string path, std::vector<KeySpec> columns, std::string description) {
  KeySpec k = key(std::move(path), ValueType::table, "", "[]", "", "", std::move(description));
  k.columns = std::move(columns);
  return k;
}
KeySpec free_map(std::string path, std::string description) {
  return key(std::move(path), ValueType::free_map, "", "{}", "", "", std::move(description));
}
KeySpec control(KeySpec k) {
  k.role = Role::control;
  return k;
}
std::vector<KeySpec> control(std::vector<KeySpec> keys) {
  for (KeySpec& k : keys) k.role = Role::control;
  return keys;
}

// clang-format off
std::vector<KeySpec> declare_schema() {
  std::vector<KeySpec> s = {
    integer("schema_version", kRequired, "= 1", "version of the deck format; this tfsph reads 1"),

    control(text   ("run.name",       "\"\"", "run name; empty means the deck file's stem")),
    control(text   ("run.output_dir", "\"\"", "output folder; empty means out/<name>")),
    control(real   ("run.end_time",   "s", kRequired, "> 0", "", "end of the simulation")),
    real           ("run.frame_interval", "s", "0.02", "> 0", "", "time between output frames; frame times are hit exactly, so it shapes Δt"),
    control(integer("run.max_steps",  "0", ">= 0", "stop after this many steps; 0 = no limit")),
    integer        ("run.seed",       "1", ">= 0", "seed of the counter-based random numbers (jitter, vortex seeds)"),
    real           ("run.cfl",        "1", "0.1", "(0, 1]", "C", "CFL number of the time step (dimensionless)"),
    real           ("run.dt_max",     "s", "0.01", "> 0", "Δt_max", "largest time step"),
    real           ("run.dt_min",     "s", "1e-12", "> 0", "Δt_min", "smallest time step; a step below it stops the run"),
    real           ("run.max_speed",  "m/s", "100", "> 0", "", "a particle faster than this stops the run"),
    control(integer("run.verbosity",  "1", "[0, 2]", "0 quiet, 1 normal, 2 verbose")),

    choice ("scene.type", {"kinematic", "bubble", "mesh_bubble", "flat_film", "disk_film", "rim_disk", "square_frame", "catenoid", "half_bubble", "hanging_hemisphere", "bulk_block"}, kRequired, "scene that makes the initial particles"),
    real   ("scene.radius",             "m", "1", "> 0", "R", "radius of the bubble, disk, circular rim, catenoid rims or half bubble"),
    vector3("scene.center",             "m", "[0, 0, 0]", "c", "centre of the bubble or disk"),
    integer("scene.film_particles",     "10000", ">= 0", "number of film particles"),
    integer("scene.bulk_particles",     "0", ">= 0", "number of bulk (volumetric SPH) particles"),
    real   ("scene.spacing",            "m", "0", ">= 0", "Δx", "particle spacing; 0 = derived from the particle count"),
    real   ("scene.size",               "m", "1", "> 0", "", "side of a flat film or of a square frame"),
    text   ("scene.mesh_file",          "\"\"", "surface mesh of a mesh_bubble, relative to the deck's folder"),
    real   ("scene.jitter",             "1", "0", "[0, 0.5]", "", "random offset of the initial positions, as a fraction of the spacing"),
    real   ("scene.bump_amplitude",     "1", "0", ">= 0", "", "relative height of a Gaussian thickness bump"),
    real   ("scene.bump_width",         "m", "0.1", "> 0", "", "width of the thickness bump"),
    real   ("scene.centripetal_rate",   "1/s", "0", "", "", "initial velocity −rate·(x − c) inside centripetal_radius (Fig. 19)"),
    real   ("scene.centripetal_radius", "1", "0.7", "[0, 1]", "", "extent of the centripetal velocity, as a fraction of the radius"),
    vector3("scene.axis",               "1", "[0, 0, 1]", "", "rim scenes: normal of the film plane (rim_disk, square_frame), axis of the catenoid rims, normal of the half bubble's plane; must match the `boundaries` table"),
    vector3("scene.edge_direction",     "1", "[1, 0, 0]", "", "rim scenes: first in-plane direction (lattice rows, square edges; projected perpendicular to scene.axis)"),
    choice ("scene.lattice", {"hexagonal", "square"}, "hexagonal", "lattice of the rim_disk and square_frame films (a square lattice is unstable under the background pressure unless jittered)"),
    integer("scene.rim_rows",           "1", "[1, 20]", "rows of fixed rim particles (field boundary >= 1), from the rim outward into the solid"),
    real   ("scene.separation",         "m", "0.1", "> 0", "d", "catenoid: initial distance between the two rims"),
    boolean("scene.mirror_closure",     "true", "half_bubble: close the bubble below its plane with a fixed mirror hemisphere, so the gas volume is the plane-closed volume"),
    vector3("scene.up",                 "1", "[0, 0, 1]", "", "rim_disk: direction of the upper half for the two-half factors"),
    real   ("scene.upper_density_factor", "1", "1", "> 0", "", "rim_disk: mass factor of the upper half (Rayleigh–Taylor, Fig. 9: 4)"),
    real   ("scene.lower_height_factor",  "1", "1", "> 0", "", "rim_disk: volume (height) factor of the lower half (Fig. 9: 1.5)"),
    real   ("scene.interface_amplitude", "m", "0", ">= 0", "A, none: tfsph addition", "rim_disk: rms displacement (along scene.up) of the interface between the two halves, a sum of cosine modes with phases drawn from run.seed (Rayleigh–Taylor seed); must stay below half the rim radius"),
    integer("scene.interface_mode_min",  "4", "[1, 1000]", "rim_disk: lowest interface mode n (wavelength 2R/n across the disk's diameter)"),
    integer("scene.interface_mode_max",  "8", "[1, 1000]", "rim_disk: highest interface mode n; equal to interface_mode_min for a single mode"),
    real   ("scene.perlin.volume_amplitude",  "1", "0", "[0, 0.9]", "", "relative Perlin-noise perturbation of the particle volumes V (Fig. 8)"),
    real   ("scene.perlin.density_amplitude", "1", "0", "[0, 0.9]", "", "relative Perlin-noise perturbation of the particle masses (density, Fig. 8)"),
    real   ("scene.perlin.frequency",         "1/m", "5", "> 0", "", "spatial frequency of the Perlin noise (noise lattice cells per metre)"),

    choice ("kinematic.film_velocity",  {"rotation", "swirl"}, "rotation", "prescribed velocity field of the film particles"),
    choice ("kinematic.bulk_velocity",  {"rotation", "swirl"}, "swirl", "prescribed velocity field of the bulk particles"),
    vector3("kinematic.angular_velocity", "rad/s", "[0, 0, 1]", "ω", "angular velocity of the rotation field"),
    vector3("kinematic.box_min",        "m", "[-1, -1, -1]", "", "lower corner of the domain"),
    vector3("kinematic.box_max",        "m", "[1, 1, 1]", "", "upper corner of the domain"),
    real   ("kinematic.swirl_period",   "s", "2", "> 0", "", "period of the swirl field"),
    real   ("kinematic.support_radius", "m", "0.1", "> 0", "", "neighbour search radius"),

    real   ("film.density",             "kg/m³", "1000", "> 0", "ρ", "density of the film liquid"),
    real   ("film.viscosity",           "Pa·s", "1e-3", ">= 0", "μ", "dynamic viscosity"),
    real   ("film.gamma0",              "N/m", "0.072", "> 0", "γ₀", "surface tension of the clean film; γ = γ₀ − γ_a Γ (§5)"),
    real   ("film.gamma_a",             "N/m", "0.070", ">= 0", "γ_a", "drop of surface tension per unit surfactant concentration (§5)"),
    real   ("film.surfactant_diffusivity", "m²/s", "0", ">= 0", "α_c, eq. (9)", "diffusion coefficient of the surfactant"),
    real   ("film.initial_surfactant",  "1", "0", "[0, 1]", "Γ", "surfactant concentration added to every particle at the start"),
    real   ("film.rest_half_thickness", "m", "250e-9", "> 0", "h₀", "rest half-thickness; the film is 2h thick"),
    real   ("film.alpha_h",             "1", "1", ">= 0", "α_h, eq. (20)", "thickness term of the state equation (dimensionless stiffness)"),
    real   ("film.alpha_k",             "1", "1", ">= 0", "α_k, eq. (20)", "curvature term of the state equation (dimensionless stiffness)"),
    real   ("film.alpha_d",             "1", "1", ">= 0", "α_d, eq. (20)", "divergence term of the state equation (dimensionless stiffness)"),
    real   ("film.kernel_radius",       "1", "4", "[2, 10]", "", "kernel support radius in particle spacings"),
    real   ("film.neighbor_normal_dot", "1", "0.2", "[-1, 1]", "n_i·n_j", "a neighbour j is used only when n_i·n_j is at least this"),
    boolean("film.tangential_terms",    "true", "include the tangential forces (pressure, Marangoni, viscosity, vorticity confinement); false leaves the normal forces only"),
    vector3("film.gravity",             "m/s²", "[0, 0, 0]", "g", "gravitational acceleration"),
    real   ("film.normal_damping",      "1/s", "0", ">= 0", "none: tfsph addition", "air drag on the motion normal to the film, a −= c (u·n) n (film/normal_damping.hpp), explicit, so keep c·dt ≪ 1; 0 = off"),
    boolean("film.closed_bubble",       "false", "add the pressure of the enclosed gas, p_b V_b = const (§7.2)"),
    boolean("film.edge_tension",        "false", "pull free film edges into the film with 2γ per unit length (Taylor–Culick; not in the paper, film/edge_tension.hpp)"),
    real   ("film.edge_threshold",      "1", "0.5", "[0, 1]", "t", "edge weight clamp((e/e_edge − t)/(1 − t), 0, 1) of the neighbourhood offset e (film/edge_tension.hpp; dimensionless)"),
    real   ("film.ambient_pressure",    "Pa", "0", ">= 0", "p_a, §7.2", "air pressure outside; 0 means 10× the Laplace jump 4γ̄/R_eq (γ̄ the area-weighted mean γ, R_eq from the gas volume); 101325 Pa makes the breathing mode very stiff"),
    real   ("film.advected_height_blend_rate", "1/s", "0", ">= 0", "none (authors' blend_h)", "relaxation rate r of the colour height ĥ towards h: each step ĥ = (1 − α) ĥ + α h with α = 1 − exp(−r dt), before the volume renormalisation; 0 = off. A rate, not the authors' per-step α, so the smoothing does not change with dt (resolution); their α ≈ r·dt"),
    real   ("film.vorticity_confinement", "1", "0", ">= 0", "c_ζ, §6.4", "strength of the vorticity confinement force"),
    real   ("film.vorticity_diffusivity", "m²/s", "0", ">= 0", "", "diffusion coefficient of the carried vorticity ζ (§6.4)"),
    integer("film.vortices.count",      "0", ">= 0", "number of vortices seeded at random positions at the start (§9)"),
    real   ("film.vortices.strength",   "1/s", "0", "", "ζ", "vorticity at the centre of each seeded vortex"),
    real   ("film.vortices.radius",     "m", "0", ">= 0", "", "radius of each seeded vortex"),
    real   ("film.periodic_force.amplitude", "m/s²", "0", "", "β, §9", "strength of F = β[(cos α, sin α, 0) + (0, cos 2α, sin 2α)]"),
    real   ("film.periodic_force.period",    "s", "1", "> 0", "T, §9", "period of the rotating force, α = 2πt/T"),
    table  ("film.impulses", {
      vector3("center",       "m", kRequired, "", "centre of the pushed region"),
      real   ("radius",       "m", kRequired, "> 0", "", "radius of the pushed region"),
      vector3("direction",    "1", "[0, 0, 0]", "", "direction of the push; zero = along the inward normal"),
      real   ("acceleration", "m/s²", kRequired, "", "", "acceleration of the particles in the region"),
      real   ("start",        "s", "0", ">= 0", "", "when the push starts"),
      real   ("end",          "s", kRequired, "> 0", "", "when the push ends"),
    }, "pushes applied to the film inside a sphere during a time window (Fig. 4, 18)"),
    boolean("film.boundary.velocity_correction", "true", "correct fluid velocities against the `boundaries` solids so no particle enters a wall (§7.4)"),
    real   ("film.boundary.wall_margin", "1", "0.5", "[0, 2]", "", "distance from a wall, in particle spacings Δx, at which the velocity correction stops particles (φ = margin·Δx)"),
    boolean("film.boundary.compensation", "true", "clone-stamp compensation of the numerical height h next to rim particles (§7.4, Fig. 12)"),
    choice ("film.boundary.near_wall_gradient", {"difference", "symmetric"}, "difference", "pressure gradient of fluid particles near a wall: the difference form of eq. (13) over fluid neighbours (§6.2, §7.4), or the symmetric form used elsewhere"),
    real   ("film.boundary.near_wall_distance", "1", "1", "[0, 3]", "", "fluid particles with wall distance φ below this many support radii H use the near-wall gradient (dimensionless)"),
    boolean("film.reseeding.enabled", "false", "add particles between rim particles and a fluid film that has pulled away from them (§7.3); needs solids in 'boundaries'"),
    real   ("film.reseeding.threshold", "1", "1.5", "> 0", "", "a rim particle reseeds when its gap to the nearest fluid particle exceeds this many spacings Δx; with reseeding on it must exceed film.boundary.wall_margin + 0.5"),
    real   ("film.reseeding.probability", "1", "1", "[0, 1]", "", "probability that a rim particle whose gap is too wide reseeds in a reseeding step"),
    real   ("film.reseeding.perturbation", "1", "0.3", "[0, 1]", "σ, §7.3", "size of the random tangential offset of a new particle, in spacings Δx"),
    real   ("film.reseeding.interval", "s", "1e-3", ">= 0", "", "time between reseeding steps (a step reseeds when it crosses a multiple of the interval); 0 = every step"),
    table  ("boundaries", {
      choice ("type", {"plane", "circular_rim", "square_frame", "tube"}, kRequired, "shape of the solid"),
      vector3("center", "m", "[0, 0, 0]", "c", "a point of the plane, or the centre of the rim, frame or tube, at t = 0"),
      vector3("axis", "1", "[0, 0, 1]", "", "plane normal towards the fluid, or the normal of the rim's or frame's plane, or the tube's axis (normalised)"),
      vector3("edge_direction", "1", "[1, 0, 0]", "", "square_frame: direction of one edge, perpendicular to axis"),
      real   ("radius", "m", "1", "> 0", "R", "ring radius of the rim's centre line, half the frame's side, or the tube's radius"),
      real   ("wire_radius", "m", "0", ">= 0", "a", "radius of the rim's or frame's wire (φ = distance to the centre line − a)"),
      boolean("inside", "true", "tube: the fluid is inside (true) or outside (false)"),
      vector3("velocity", "m/s", "[0, 0, 0]", "", "rigid translation of the solid; its rim particles move with it"),
    }, "solid walls and rims (§7.4); film particles with boundary = k + 1 are rim particles of entry k"),
  };
  auto append = [&s](std::vector<KeySpec> keys) { s.insert(s.end(), keys.begin(), keys.end()); };
  // The volumetric solver (§7.1, bulk/bulk_params.hpp) and its cube scene.
  append({
    real   ("scene.bulk.edge_length",  "m", "0.01", "> 0", "L", "edge of the bulk_block cube of fluid"),
    real   ("scene.bulk.spacing",      "m", "0.0005", "> 0", "Δx", "lattice spacing of the bulk particles"),
    vector3("scene.bulk.center",       "m", "[0, 0, 0]", "", "centre of the bulk_block cube"),
    real   ("bulk.density",            "kg/m³", "1000", "> 0", "ρ₀", "rest density of the bulk liquid"),
    real   ("bulk.sound_speed",        "m/s", "10", "> 0", "c", "numerical sound speed; take it >= 10× the largest flow speed"),
    choice ("bulk.state_equation",     {"linear", "tait"}, "linear", "linear: p = ρ₀c²(ρ/ρ₀ − 1), eq. (18) with α_p = ρ₀c²; tait: p = (ρ₀c²/k)((ρ/ρ₀)^k − 1)"),
    real   ("bulk.tait_exponent",      "1", "7", ">= 1", "k", "exponent of the Tait state equation (dimensionless)"),
    boolean("bulk.clamp_negative_pressure", "true", "clamp negative pressures to zero (free surfaces have a density deficit)"),
    real   ("bulk.tensile_pressure_limit", "1", "1", "[0, 1]", "τ", "without the clamp, p >= −τ ρ₀c² (dimensionless fraction of the stiffness ρ₀c²; a tfsph addition, docs/validation/rupture.md); 1: no limit; below 1 needs bulk.clamp_negative_pressure: false"),
    real   ("bulk.viscosity",          "Pa·s", "1e-3", ">= 0", "μ", "dynamic viscosity (Morris et al. 1997 form); a bulk at a stand-in density ρ₀ for a liquid of density ρ, viscosity μ_l and the same surface tension keeps that liquid's Ohnesorge number at μ_l (ρ₀/ρ)^⅓ (docs/validation/rupture.md, \"The bulk's viscosity\")"),
    real   ("bulk.surface_tension",    "N/m", "0.072", ">= 0", "γ", "surface tension (Akinci et al. 2013 cohesion + curvature)"),
    real   ("bulk.surface_tension_calibration", "1", "0.49", "> 0", "s", "Akinci's γ_A = s·γ/(4ρ₀²H²J), J = 21/28160 (Kirkwood–Buff); s is calibrated by the Laplace test, docs/validation/bulk.md (dimensionless)"),
    real   ("bulk.curvature_weight",   "1", "0.005", ">= 0", "w_c", "weight of Akinci's curvature term −γ_A w_c (m_j/H³)(n_i − n_j) (dimensionless)"),
    real   ("bulk.adhesion",           "1", "0", ">= 0", "β", "Akinci adhesion of bulk particles to the surfaces of the solids of `boundaries` (planes, tubes, rims), β_A = β γ_A (dimensionless; needs bulk.surface_tension > 0, an error otherwise); Akinci's boundary-sample sum in its surface continuum limit, a = −β γ_A ρ0 g(φ) ∇φ within the bulk support, src/bulk/bulk_adhesion.hpp"),
    real   ("bulk.kernel_radius",      "1", "2.3", "[1.5, 6]", "", "kernel support radius in particle spacings (2.3: about 50 neighbours)"),
    vector3("bulk.gravity",            "m/s²", "[0, 0, 0]", "g", "gravitational acceleration of the bulk particles"),
  });

  // Codimension transitions film <-> bulk (§7.1, transitions/transitions.hpp) and the bulk drops
  // of the coupled scenes (scenes/coupled_scene.hpp).
  append({
    boolean("transitions.enabled",            "false", "run the film scene coupled to the bulk solver, with codimension transitions (§7.1)"),
    boolean("transitions.film_to_bulk",       "true", "film particles meeting the criteria below become bulk particles"),
    boolean("transitions.bulk_to_film",       "true", "bulk particles reaching the film become film particles"),
    real   ("transitions.curvature_threshold", "1/m", "0", ">= 0", "κ₀", "a film particle with |2κ_c| above this goes to the bulk; 0 switches the criterion off"),
    integer("transitions.min_neighbors",      "2", ">= 0", "a film particle with fewer film neighbours within the support H goes to the bulk (the paper's n_i < 2)"),
    real   ("transitions.max_half_thickness", "m", "0", ">= 0", "h", "a film particle whose half-thickness h exceeds this goes to the bulk (the authors' dripping mode, Fig. 14); 0 switches the criterion off"),
    real   ("transitions.max_thickness_ratio", "1", "0", ">= 0", "", "a film particle whose half-thickness h exceeds this many times the mean h of the film's free (not rim-pinned) particles goes to the bulk (the thickened rim of a retracting hole, Fig. 5; a tfsph addition, docs/validation/rupture.md; dimensionless); 0 switches the criterion off, otherwise it must be > 1"),
    real   ("transitions.edge_erosion_speed", "m/s", "0", ">= 0", "v_e", "not in the paper (tfsph addition): a film particle on a free edge (weight w of the film.edge_tension detector, film.edge_threshold) goes to the bulk with probability 1 − exp(−w v_e Δt/ℓ) per step, ℓ = √(V/h) its width. v_e is a rate scale, not the front speed: a straight edge's front moves at 0.8–0.9 v_e on a static lattice (measured, lattice- and step-dependent), ≈ 0.5 v_e on the bubble_rupture deck's retracting edge (docs/validation/rupture.md); needs transitions.film_to_bulk; 0 switches the criterion off"),
    real   ("transitions.merge_radius",       "1", "2", "> 0", "", "a bulk particle merges with its nearest film particle within this many bulk spacings ..."),
    real   ("transitions.merge_distance",     "1", "0.5", "> 0", "", "... when its offset along that particle's normal is below this many bulk spacings (dimensionless)"),
    real   ("transitions.puncture.time",      "s", "-1", "", "", "time of the scripted puncture (Fig. 5); negative: none"),
    vector3("transitions.puncture.center",    "m", "[0, 0, 0]", "", "centre of the punctured region"),
    real   ("transitions.puncture.radius",    "m", "0", ">= 0", "", "film particles within this distance of the centre go to the bulk at the puncture"),
    real   ("transitions.puncture.speed",     "m/s", "0", ">= 0", "", "inward push (along −n) at the puncture, tapering linearly to 0 at twice the radius"),
    real   ("transitions.perforation.rate",   "1/(m²·s)", "0", ">= 0", "", "not in the paper (tfsph addition): holes nucleate in the film at this rate per unit film area from transitions.perforation.time on; at each nucleation the free film particles within transitions.perforation.radius of the site go to the bulk, and the first hole opens a closed bubble (a perforated sheet, whose holes' rims meet in a web of ligaments, docs/validation/rupture.md); 0 switches it off"),
    real   ("transitions.perforation.radius", "m", "0", ">= 0", "", "radius of a nucleated hole; must be > 0 when the rate is"),
    real   ("transitions.perforation.time",   "s", "0", "", "", "time from which holes nucleate"),
    real   ("transitions.perforation.front_speed", "m/s", "0", ">= 0", "", "> 0: holes nucleate only within v_f (t − transitions.perforation.time) of transitions.puncture.center, a front that spreads the bursting from the puncture across the film (needs a puncture, transitions.puncture.time >= 0); 0: on the whole film from the start"),
    real   ("scene.pinned_band_width",        "m", "0", ">= 0", "", "coupled scenes: film particles farther than scene.radius minus this from scene.center are fixed (boundary = 1), a stand-in for the rims of §7.3; make it >= 2H"),
    integer("scene.drops.count",              "0", "[0, 64]", "bulk drops placed above the film, evenly on a circle"),
    real   ("scene.drops.radius",             "m", "0.01", "> 0", "", "radius of each drop (a lattice of spacing scene.bulk.spacing inside the sphere)"),
    real   ("scene.drops.height",             "m", "0.05", "", "", "height of the drop centres above scene.center, along +z"),
    real   ("scene.drops.ring_radius",        "m", "0", ">= 0", "", "radius of the circle (about scene.center, in the z plane) the drop centres lie on"),
    real   ("scene.drops.particle_mass",      "kg", "0", ">= 0", "", "mass of each drop particle; 0: the bulk lattice mass ρ₀/ΣW. A film can absorb only particles of about its own particle mass 2ρh₀Δx_f²"),
    real   ("scene.drops.speed",              "m/s", "0", "", "", "initial velocity of the drops along −z"),
    real   ("scene.drops.surfactant",         "1", "0", ">= 0", "Γ_d", "surfactant concentration of the drops: a drop particle of mass m carries the amount Γ_d·m/(2ρh₀) m², the Γ_d it has when it lies in the film at h₀"),
  });

  append(control({
    real   ("parallel.skin",                "1", "0.1", "[0, 1]", "", "Verlet skin, as a fraction of the support radius"),
    real   ("parallel.rebalance_threshold", "1", "1.2", ">= 1", "", "rebalance when the slowest rank's cost exceeds the mean by this factor"),
    integer("parallel.rebalance_check_interval", "50", ">= 1", "steps between load-balance checks"),
  }));
  append(control({
    boolean("output.frames",          "true", "write output frames"),
    strings("output.frame_fields",    "[]", "fields written in frames; empty = all output fields"),
    choice ("output.precision",       {"float32", "float64"}, "float32", "precision of the frame data"),
    boolean("output.diagnostics",     "true", "write the diagnostics file"),
    real   ("output.colour.exposure", "1", "9.5", "> 0", "", "brightness multiplier of the interference colour"),
    choice ("output.colour.clipping", {"colorpy", "clamp"}, "colorpy", "how out-of-gamut colours are brought into sRGB"),
    real   ("output.colour.n_film",   "1", "1.33", ">= 1", "n_film", "refractive index of the film"),
    real   ("output.colour.n_out",    "1", "1.0", ">= 1", "n_out", "refractive index of the medium around the film"),
    real   ("output.colour.incidence_angle", "deg", "0", "[0, 89]", "θ", "angle between the view ray and the film normal"),
  }));
  append(control({
    integer("checkpoint.step_interval", "0", ">= 0", "steps between checkpoints; 0 = off"),
    real   ("checkpoint.time_interval", "s", "0", ">= 0", "", "simulated time between checkpoints; 0 = off"),
    real   ("checkpoint.wall_interval", "s", "0", ">= 0", "", "wall-clock time between checkpoints; 0 = off"),
    integer("checkpoint.keep",          "3", ">= 1", "number of checkpoints kept"),
    boolean("checkpoint.on_signal",     "true", "write a checkpoint and stop on SIGTERM or SIGUSR1"),
  }));
  s.push_back(control(free_map("petsc", "PETSc options: option name (the leading '-' optional) and a scalar value, empty for a flag")));
  return s;
}

const std::vector<std::pair<std::string, std::string>> kSectionDescriptions = {
  {"", "Top level"},
  {"run", "Run length, time step and limits"},
  {"scene", "The initial particles"},
  {"scene.perlin", "Perlin-noise perturbation of the initial volumes and masses (§9, Fig. 8)"},
  {"kinematic", "Prescribed velocity fields of the kinematic test scene"},
  {"film", "Thin-film physics (paper §5–§7)"},
  {"film.vortices", "Vortices seeded at the start (§9, Fig. 4)"},
  {"film.periodic_force", "Rotating external force (§9, Fig. 8)"},
  {"film.boundary", "Solid walls and rims (§7.4)"},
  {"film.reseeding", "Reseeding at rims (§7.3)"},
  {"scene.bulk", "The cube of the bulk_block scene"},
  {"bulk", "Volumetric SPH (§7.1): droplets, Akinci surface tension"},
  {"transitions", "Codimension transitions film ↔ bulk (§7.1)"},
  {"transitions.puncture", "Scripted puncture of a bubble (Fig. 5)"},
  {"transitions.perforation", "Random hole nucleation in the film (a tfsph addition)"},
  {"scene.drops", "Bulk drops above the film of a coupled scene (Fig. 15)"},
  {"parallel", "Parallel tuning"},
  {"output", "Frames and diagnostics"},
  {"output.colour", "Thin-film interference colour (§8)"},
  {"checkpoint", "Checkpoints for restart"},
};
// clang-format on

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

std::string parent_of(const std::string& path) {
  size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

struct SchemaIndex {
  std::map<std::string, size_t> key_index;
  std::vector<std::string> sections;
  std::map<std::string, std::vector<std::string>> children;
};

const SchemaIndex& schema_index() {
  static const SchemaIndex index = [] {
    SchemaIndex ix;
    ix.sections.push_back("");
    ix.children[""];
    const auto& schema = deck_schema();
    for (size_t i = 0; i < schema.size(); ++i) {
      const std::string& path = schema[i].path;
      if (!ix.key_index.emplace(path, i).second) throw std::logic_error("deck schema: '" + path + "' declared twice");
      // Each component's name goes under its parent; every proper prefix is a section.
      std::string parent;
      size_t begin = 0;
      while (true) {
        size_t dot = path.find('.', begin);
        std::string prefix = path.substr(0, dot);
        auto& names = ix.children[parent];
        std::string name = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
        if (dot == std::string::npos) break;
        if (!ix.children.count(prefix)) {
          ix.sections.push_back(prefix);
          ix.children[prefix];
        }
        parent = prefix;
        begin = dot + 1;
      }
    }
    for (const std::string& section : ix.sections)
      if (ix.key_index.count(section)) throw std::logic_error("deck schema: '" + section + "' is both a key and a section");
    return ix;
  }();
  return index;
}

// Display width of UTF-8 text (code points), for aligned plain-text columns.
size_t display_width(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}
std::string pad(const std::string& s, size_t width) {
  size_t w = display_width(s);
  return w >= width ? s + " " : s + std::string(width - w, ' ');
}

std::string shown_unit(const KeySpec& k) { return k.unit.empty() ? "—" : k.unit; }
std::string shown_range(const KeySpec& k) {
  if (k.type == ValueType::choice) return join(k.choices, ", ");
  return k.range.text;
}
std::string role_name(Role r) { return r == Role::physics ? "physics" : "control"; }

std::string markdown_cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}
std::string code(const std::string& s) { return s.empty() ? "" : "`" + s + "`"; }

std::string markdown_table(const std::vector<const KeySpec*>& keys, const std::string& prefix_to_strip) {
  std::ostringstream out;
  out << "| key | type | unit | default | range | symbol | role | description |\n";
  out << "|---|---|---|---|---|---|---|---|\n";
  for (const KeySpec* k : keys) {
    std::string name = k->path.substr(prefix_to_strip.empty() ? 0 : prefix_to_strip.size() + 1);
    out << "| " << code(name) << " | " << k->type_name() << " | " << markdown_cell(shown_unit(*k)) << " | "
        << (k->required() ? "**required**" : code(k->default_yaml)) << " | " << markdown_cell(shown_range(*k))
        << " | " << markdown_cell(k->symbol) << " | " << role_name(k->role) << " | "
        << markdown_cell(k->description) << " |\n";
  }
  return out.str();
}

std::vector<const KeySpec*> keys_directly_in(const std::string& section) {
  std::vector<const KeySpec*> keys;
  for (const KeySpec& k : deck_schema())
    if (parent_of(k.path) == section) keys.push_back(&k);
  return keys;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions), case-insensitive.
size_t edit_distance(const std::string& a, const std::string& b) {
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

// ---------------------------------------------------------------------------------------------
Range Range::parse(const std::string& text) {
  Range r;
  r.text = text;
  if (text.empty()) return r;
  auto number = [&text](std::string s) {
    s.erase(0, s.find_first_not_of(' '));
    s.erase(s.find_last_not_of(' ') + 1);
    double v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty())
      throw std::logic_error("deck schema: malformed range '" + text + "'");
    return v;
  };
  char open = text.front(), close = text.back();
  if ((open == '[' || open == '(') && (close == ']' || close == ')')) {
    size_t comma = text.find(',');
    if (comma == std::string::npos) throw std::logic_error("deck schema: malformed range '" + text + "'");
    r.has_min = r.has_max = true;
    r.min_inclusive = open == '[';
    r.max_inclusive = close == ']';
    r.min = number(text.substr(1, comma - 1));
    r.max = number(text.substr(comma + 1, text.size() - comma - 2));
  } else if (text.rfind(">=", 0) == 0 || text.rfind("<=", 0) == 0) {
    bool lower = text[0] == '>';
    (lower ? r.has_min : r.has_max) = true;
    (lower ? r.min_inclusive : r.max_inclusive) = true;
    (lower ? r.min : r.max) = number(text.substr(2));
  } else if (open == '>' || open == '<') {
    bool lower = open == '>';
    (lower ? r.has_min : r.has_max) = true;
    (lower ? r.min : r.max) = number(text.substr(1));
  } else if (open == '=') {
    r.has_min = r.has_max = r.min_inclusive = r.max_inclusive = true;
    r.min = r.max = number(text.substr(1));
  } else {
    throw std::logic_error("deck schema: malformed range '" + text + "'");
  }
  return r;
}

bool Range::contains(double v) const {
  if (has_min && (min_inclusive ? v < min : v <= min)) return false;
  if (has_max && (max_inclusive ? v > max : v >= max)) return false;
  return true;
}

std::string Range::expectation() const {
  bool interval = !text.empty() && (text.front() == '[' || text.front() == '(');
  return interval ? "in " + text : text;
}

std::string KeySpec::name() const {
  size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string KeySpec::type_phrase() const {
  std::string unit_note = unit.empty() ? "" : unit == "1" ? " (dimensionless)" : " (" + unit + ")";
  switch (type) {
    case ValueType::real: return "a real number" + unit_note;
    case ValueType::integer: return "an integer";
    case ValueType::boolean: return "true or false";
    case ValueType::string: return "a string";
    case ValueType::vector3: return "a list of 3 real numbers" + unit_note;
    case ValueType::choice: return "one of " + join(choices, ", ");
    case ValueType::strings: return "a list of strings";
    case ValueType::table: return "a list of maps";
    case ValueType::free_map: return "a map of option names to values";
  }
  return "";
}

std::string value_type_name(ValueType type) {
  switch (type) {
    case ValueType::real: return "real";
    case ValueType::integer: return "integer";
    case ValueType::boolean: return "boolean";
    case ValueType::string: return "string";
    case ValueType::vector3: return "vector3";
    case ValueType::choice: return "choice";
    case ValueType::strings: return "list of strings";
    case ValueType::table: return "table";
    case ValueType::free_map: return "map";
  }
  return "";
}

const std::vector<KeySpec>& deck_schema() {
  static const std::vector<KeySpec> schema = declare_schema();
  return schema;
}

const KeySpec* find_deck_key(const std::string& path) {
  const auto& ix = schema_index().key_index;
  auto it = ix.find(path);
  return it == ix.end() ? nullptr : &deck_schema()[it->second];
}

const std::vector<std::string>& deck_sections() { return schema_index().sections; }

std::string deck_section_description(const std::string& section) {
  for (const auto& [name, text] : kSectionDescriptions)
    if (name == section) return text;
  return "";
}

const std::vector<std::string>& deck_section_children(const std::string& section) {
  const auto& children = schema_index().children;
  auto it = children.find(section);
  if (it == children.end()) throw std::logic_error("deck schema: no section '" + section + "'");
  return it->second;
}

bool is_deck_section(const std::string& path) { return schema_index().children.count(path) > 0; }

std::string shortest_real(double value) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const std::string& c : candidates) {
    size_t d = edit_distance(word, c);
    // Close enough: one edit per three letters, at most three (typos, not different words).
    size_t allowed = std::clamp<size_t>(c.size() / 3, 1, 3);
    if (d <= allowed && d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Rules between keys. An error points at the first of the keys that the deck gives.
static std::string where(const Deck& d, const std::string& first, const std::string& second) {
  return d.origin(d.is_set(first) || !d.is_set(second) ? first : second);
}

const std::vector<DeckConstraint>& deck_constraints() {
  static const std::vector<DeckConstraint> rules = {
    {"run.frame_interval <= run.end_time",
     [](const Deck& d) -> std::string {
       if (d.real("run.frame_interval") <= d.real("run.end_time")) return "";
       return where(d, "run.frame_interval", "run.end_time") + ": 'run.frame_interval' = " + shortest_real(d.real("run.frame_interval")) +
              " s is longer than 'run.end_time' = " + shortest_real(d.real("run.end_time")) + " s";
     }},
    {"run.dt_min <= run.dt_max",
     [](const Deck& d) -> std::string {
       if (d.real("run.dt_min") <= d.real("run.dt_max")) return "";
       return where(d, "run.dt_min", "run.dt_max") + ": 'run.dt_min' = " +
              shortest_real(d.real("run.dt_min")) + " s is larger than 'run.dt_max' = " +
              shortest_real(d.real("run.dt_max")) + " s";
     }},
    {"kinematic.box_min < kinematic.box_max in x, y and z",
     [](const Deck& d) -> std::string {
       Vector3 lo = d.vector3("kinematic.box_min"), hi = d.vector3("kinematic.box_max");
       for (int a = 0; a < 3; ++a) {
         if (lo[a] < hi[a]) continue;
         return where(d, "kinematic.box_min", "kinematic.box_max") +
                ": 'kinematic.box_min' must be below 'kinematic.box_max' in " + std::string(1, "xyz"[a]) +
                " (" + shortest_real(lo[a]) + " >= " + shortest_real(hi[a]) + ")";
       }
       return "";
     }},
    {"scene.mesh_file is given when scene.type is mesh_bubble",
     [](const Deck& d) -> std::string {
       if (d.string("scene.type") != "mesh_bubble" || !d.string("scene.mesh_file").empty()) return "";
       return d.origin("scene.type") + ": scene type mesh_bubble needs 'scene.mesh_file'";
     }},
    {"bulk.tensile_pressure_limit < 1 needs bulk.clamp_negative_pressure: false",
     [](const Deck& d) -> std::string {
       // Under the clamp (p >= 0) a tension limit would silently do nothing.
       if (d.real("bulk.tensile_pressure_limit") >= 1.0 || !d.boolean("bulk.clamp_negative_pressure")) return "";
       return where(d, "bulk.tensile_pressure_limit", "bulk.clamp_negative_pressure") +
              ": 'bulk.tensile_pressure_limit' = " + shortest_real(d.real("bulk.tensile_pressure_limit")) +
              " limits negative pressures, but 'bulk.clamp_negative_pressure' is true (p >= 0): set it to false";
     }},
    {"start < end in every entry of film.impulses",
     [](const Deck& d) -> std::string {
       auto impulses = d.table("film.impulses");
       for (size_t i = 0; i < impulses.size(); ++i) {
         if (impulses[i].real("start") < impulses[i].real("end")) continue;
         return impulses[i].origin() + ": 'film.impulses[" + std::to_string(i) + "]' starts at " +
                shortest_real(impulses[i].real("start")) + " s, not before its end " +
                shortest_real(impulses[i].real("end")) + " s";
       }
       return "";
     }},
  };
  return rules;
}

std::string deck_minimal_example() {
  return "schema_version: 1\n"
         "run:\n"
         "  end_time: 2          # s\n"
         "scene:\n"
         "  type: bubble\n"
         "  radius: 0.05         # m\n"
         "film:\n"
         "  gamma0: 0.03         # N/m\n"
         "  vortices:\n"
         "    count: 100\n"
         "    strength: 20       # 1/s\n"
         "    radius: 0.01       # m\n"
         "  impulses:\n"
         "    - {center: [0, 0, 0.05], radius: 0.01, acceleration: 2, end: 0.1}\n"
         "petsc:\n"
         "  log_view: \"\"\n";
}

// ---------------------------------------------------------------------------------------------
std::string deck_reference_markdown() {
  std::ostringstream out;
  out << "# Deck reference\n\n"
      << "<!-- Generated from src/config/deck_schema.cpp by `build/tfsph --help-deck=markdown > docs/deck.md`; "
         "do not edit by hand. -->\n\n"
      << "A deck is a YAML file of sections. Every key below is optional unless marked **required**; "
         "unknown keys, wrong types and values out of range are errors that name the file, line and column. "
         "The deck starts with `schema_version: " << kDeckSchemaVersion << "`.\n\n"
      << "- **Units** are SI. `1` marks a dimensionless number; the stiffnesses α_h, α_k, α_d of eq. (20), the CFL "
         "number and the kernel radius (in particle spacings) are the only dimensionless model knobs.\n"
      << "- **Role**: changing a `physics` key changes the results, so a restart refuses a deck whose physics keys "
         "differ from the checkpoint's (their hash is stored in it; keys added to tfsph since the checkpoint take their defaults, which keep "
         "the earlier results). `control` keys (output, run length, "
         "checkpointing, parallel tuning) may change on restart.\n"
      << "- **Overrides**: `-set section.key=value` sets any key from the command line, e.g. "
         "`-set film.gamma0=0.03`, `-set film.vortices.count=100`, `-set scene.center=[0,0,1]`, "
         "`-set petsc.ksp_rtol=1e-8`. The value is read as YAML and checked like a deck value.\n"
      << "- **Nested sections** are YAML maps inside a section (`film: {vortices: {count: 100}}`) and are named "
         "with dotted paths.\n"
      << "- The run writes the resolved deck (every key with its effective value) to its output folder.\n\n"
      << "Minimal deck:\n\n```yaml\n" << deck_minimal_example() << "```\n";
  for (const std::string& section : deck_sections()) {
    std::vector<const KeySpec*> keys;
    for (const KeySpec* k : keys_directly_in(section))
      if (k->type != ValueType::free_map) keys.push_back(k);  // the petsc map has its own paragraph
    if (keys.empty()) continue;
    out << "\n## " << (section.empty() ? "" : "`" + section + "`: ") << deck_section_description(section) << "\n\n"
        << markdown_table(keys, section);
    for (const KeySpec* k : keys) {
      if (k->type != ValueType::table) continue;
      out << "\nEach entry of `" << k->path << "` is a map with these keys:\n\n";
      std::vector<const KeySpec*> columns;
      for (const KeySpec& c : k->columns) columns.push_back(&c);
      out << markdown_table(columns, "");
    }
  }
  out << "\n## `petsc`\n\n"
      << "A free map of PETSc options, passed to PETSc as given (control): the option name with or without its "
         "leading `-`, and a scalar value (empty for a flag), e.g. `petsc: {ksp_type: cg, log_view: \"\"}`.\n";
  out << "\n## Rules between keys\n\n";
  for (const DeckConstraint& c : deck_constraints()) out << "- " << c.rule << "\n";
  return out.str();
}

std::string deck_reference_text() {
  std::ostringstream out;
  out << "Deck reference (schema_version " << kDeckSchemaVersion << "). SI units; 1 = dimensionless.\n"
      << "physics keys must match on restart; control keys may change. Override: -set section.key=value\n";
  auto print_key = [&out](const KeySpec& k, const std::string& name, const std::string& indent) {
    // Choices go on the description line: they are too long for a column.
    bool is_choice = k.type == ValueType::choice;
    out << indent << pad(name, 26) << pad(k.type_name(), 16) << pad(k.unit.empty() ? "-" : k.unit, 7)
        << pad(k.required() ? "required" : "= " + k.default_yaml, 15) << pad(is_choice ? "" : k.range.text, 9)
        << pad(k.symbol, 14) << role_name(k.role) << "\n"
        << indent << "    " << k.description << (is_choice ? "; one of " + join(k.choices, ", ") : "") << "\n";
  };
  for (const std::string& section : deck_sections()) {
    auto keys = keys_directly_in(section);
    if (keys.empty()) continue;
    out << "\n[" << (section.empty() ? "top level" : section) << "] " << deck_section_description(section) << "\n";
    for (const KeySpec* k : keys) {
      print_key(*k, k->name(), "  ");
      for (const KeySpec& c : k->columns) print_key(c, c.path, "      ");
    }
  }
  out << "\nRules between keys:\n";
  for (const DeckConstraint& c : deck_constraints()) out << "  " << c.rule << "\n";
  out << "\nMinimal deck:\n" << deck_minimal_example();
  return out.str();
}

}  // namespace tfsph
