// Good decks: defaults, typed access, overrides, the resolved deck and the physics hash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "config/deck.hpp"
#include "core/error.hpp"

namespace {

using tfsph::Deck;

const std::string kMinimal =
    "schema_version: 1\n"
    "run: {end_time: 1}\n"
    "scene: {type: bubble}\n";

// Non-default values of every type, including strings that need quoting and reals that need all
// 17 digits to round-trip.
const std::string kRich = R"(schema_version: 1
run:
  name: "my \"quoted\" run: ünïcode"
  end_time: 2.5
  frame_interval: 0.1
  seed: 42
  cfl: 0.30000000000000004
scene:
  type: flat_film
  center: [0.1, -2e-300, 1e300]
  film_particles: 20000
  mesh_file: 'meshes/blob.obj'
film:
  gamma0: 1e-5
  rest_half_thickness: 400e-9
  tangential_terms: no
  gravity: [0, 0, -9.81]
  vortices: {count: 20, strength: -3.5, radius: 0.05}
  impulses:
    - {center: [0, 0, 1], radius: 0.1, acceleration: -5, end: 1}
    - center: [0, 0, -1]
      radius: 0.2
      direction: [0, 0, 1]
      acceleration: 2
      start: 0.5
      end: 0.75
output:
  frame_fields: [h, velocity, "odd name"]
  precision: float64
  colour: {n_film: 1.333}
petsc:
  ksp_type: cg
  -ksp_rtol: 1e-10
  log_view:
  ksp_monitor: yes
  quoted_flag: "yes"
)";

TEST(DeckValues, DefaultsFillEveryKey) {
  Deck d = Deck::from_text(kMinimal, "decks/bubble.yaml");
  EXPECT_EQ(d.integer("schema_version"), 1);
  EXPECT_EQ(d.real("run.end_time"), 1.0);
  EXPECT_EQ(d.real("run.frame_interval"), 0.02);
  EXPECT_EQ(d.real("run.dt_min"), 1e-12);
  EXPECT_EQ(d.string("scene.type"), "bubble");
  EXPECT_EQ(d.integer("scene.film_particles"), 10000);
  EXPECT_EQ(d.vector3("scene.center"), (tfsph::Vector3{0, 0, 0}));
  EXPECT_EQ(d.string("kinematic.film_velocity"), "rotation");
  EXPECT_EQ(d.vector3("kinematic.box_min"), (tfsph::Vector3{-1, -1, -1}));
  EXPECT_EQ(d.real("film.gamma0"), 0.072);
  EXPECT_EQ(d.real("film.rest_half_thickness"), 250e-9);
  EXPECT_TRUE(d.boolean("film.tangential_terms"));
  EXPECT_FALSE(d.boolean("film.closed_bubble"));
  EXPECT_EQ(d.integer("film.vortices.count"), 0);
  EXPECT_EQ(d.real("film.periodic_force.period"), 1.0);
  EXPECT_TRUE(d.table("film.impulses").empty());
  EXPECT_EQ(d.real("parallel.rebalance_threshold"), 1.2);
  EXPECT_TRUE(d.strings("output.frame_fields").empty());
  EXPECT_EQ(d.string("output.precision"), "float32");
  EXPECT_EQ(d.real("output.colour.exposure"), 9.5);
  EXPECT_EQ(d.integer("checkpoint.keep"), 3);
  EXPECT_TRUE(d.petsc_options().empty());
  // Empty run name and folder come from the source name.
  EXPECT_EQ(d.string("run.name"), "bubble");
  EXPECT_EQ(d.string("run.output_dir"), "out/bubble");
  EXPECT_EQ(d.source_name(), "decks/bubble.yaml");
  // is_set tells given from defaulted.
  EXPECT_TRUE(d.is_set("run.end_time"));
  EXPECT_FALSE(d.is_set("run.name"));
  EXPECT_FALSE(d.is_set("film.gamma0"));
  EXPECT_TRUE(d.is_set("run"));
  EXPECT_FALSE(d.is_set("film"));
  EXPECT_EQ(d.origin("run.end_time"), "decks/bubble.yaml:2:17");
  EXPECT_EQ(d.origin("film.gamma0"), "decks/bubble.yaml");
}

TEST(DeckValues, GivenValuesOfEveryType) {
  Deck d = Deck::from_text(kRich, "rich.yaml");
  EXPECT_EQ(d.string("run.name"), "my \"quoted\" run: ünïcode");
  EXPECT_EQ(d.string("run.output_dir"), "out/my \"quoted\" run: ünïcode");
  EXPECT_EQ(d.integer("run.seed"), 42);
  EXPECT_EQ(d.real("run.cfl"), 0.1 + 0.2);
  EXPECT_EQ(d.vector3("scene.center"), (tfsph::Vector3{0.1, -2e-300, 1e300}));
  EXPECT_EQ(d.real("film.rest_half_thickness"), 400e-9);
  EXPECT_FALSE(d.boolean("film.tangential_terms"));
  EXPECT_EQ(d.real("film.vortices.strength"), -3.5);
  EXPECT_EQ(d.strings("output.frame_fields"), (std::vector<std::string>{"h", "velocity", "odd name"}));
  EXPECT_EQ(d.string("output.precision"), "float64");

  auto impulses = d.table("film.impulses");
  ASSERT_EQ(impulses.size(), 2u);
  EXPECT_EQ(impulses[0].vector3("center"), (tfsph::Vector3{0, 0, 1}));
  EXPECT_EQ(impulses[0].vector3("direction"), (tfsph::Vector3{0, 0, 0}));  // default
  EXPECT_FALSE(impulses[0].is_set("direction"));
  EXPECT_EQ(impulses[0].real("start"), 0.0);
  EXPECT_EQ(impulses[0].real("acceleration"), -5.0);
  EXPECT_EQ(impulses[0].origin(), "rich.yaml:20:7");
  EXPECT_TRUE(impulses[1].is_set("direction"));
  EXPECT_EQ(impulses[1].real("start"), 0.5);
  EXPECT_EQ(impulses[1].real("end"), 0.75);
  EXPECT_EQ(impulses[1].origin(), "rich.yaml:21:7");

  // petsc: '-' added, deck order kept, an empty value for a flag, unquoted booleans as true/false.
  std::vector<std::pair<std::string, std::string>> expected = {
      {"-ksp_type", "cg"}, {"-ksp_rtol", "1e-10"}, {"-log_view", ""}, {"-ksp_monitor", "true"}, {"-quoted_flag", "yes"}};
  EXPECT_EQ(d.petsc_options(), expected);
  EXPECT_EQ(d.path_relative_to_deck("scene.mesh_file"), "meshes/blob.obj");
  Deck in_folder = Deck::from_text(kRich, "/data/decks/rich.yaml");
  EXPECT_EQ(in_folder.path_relative_to_deck("scene.mesh_file"), "/data/decks/meshes/blob.obj");
  EXPECT_EQ(in_folder.path_relative_to_deck("run.output_dir"), "/data/decks/out/my \"quoted\" run: ünïcode");
}

TEST(DeckValues, OverridesReplaceDeckValues) {
  Deck d = Deck::from_text(kRich, "rich.yaml",
                           {"film.gamma0=0.03", "film.vortices.count=100", "scene.center=[1, 2, 3]",
                            "output.frame_fields=[h]", "film.tangential_terms=true", "run.name=",
                            "petsc.ksp_rtol=1e-6", "petsc.-pc_type=jacobi", "film.impulses=[]", "film.gamma0=0.04"});
  EXPECT_EQ(d.real("film.gamma0"), 0.04);  // the last override wins
  EXPECT_EQ(d.integer("film.vortices.count"), 100);
  EXPECT_EQ(d.vector3("scene.center"), (tfsph::Vector3{1, 2, 3}));
  EXPECT_EQ(d.strings("output.frame_fields"), (std::vector<std::string>{"h"}));
  EXPECT_TRUE(d.boolean("film.tangential_terms"));
  EXPECT_EQ(d.string("run.name"), "rich");  // emptied, then filled from the source name
  EXPECT_TRUE(d.table("film.impulses").empty());
  EXPECT_EQ(d.origin("film.gamma0"), "command line: -set film.gamma0=0.04");
  auto options = d.petsc_options();
  ASSERT_EQ(options.size(), 6u);
  EXPECT_EQ(options[1], (std::pair<std::string, std::string>{"-ksp_rtol", "1e-6"}));  // replaced in place
  EXPECT_EQ(options[5], (std::pair<std::string, std::string>{"-pc_type", "jacobi"}));

  // An override may supply a required key and give a table as a flow sequence.
  Deck e = Deck::from_text("schema_version: 1\nscene: {type: disk_film}\n", "d.yaml",
                           {"run.end_time=3", "film.impulses=[{center: [0,0,0], radius: 1, acceleration: 2, end: 1}]"});
  EXPECT_EQ(e.real("run.end_time"), 3.0);
  ASSERT_EQ(e.table("film.impulses").size(), 1u);
  EXPECT_EQ(e.table("film.impulses")[0].real("radius"), 1.0);
  EXPECT_TRUE(e.is_set("run.end_time"));
}

TEST(DeckValues, ResolvedYamlRoundTrips) {
  for (const std::string& text : {kMinimal, kRich}) {
    Deck d = Deck::from_text(text, "deck.yaml", {"film.vortices.count=7"});
    std::string resolved = d.resolved_yaml();
    Deck again = Deck::from_text(resolved, "used.yaml");
    EXPECT_TRUE(again == d) << resolved;
    EXPECT_EQ(again.physics_hash(), d.physics_hash());
    EXPECT_TRUE(again.physics_differences(d).empty());
    EXPECT_EQ(again.resolved_yaml(), resolved);  // a fixed point: the text is a function of the values
    // Every key appears with its value, so nothing in `again` is a default.
    for (const tfsph::KeySpec& k : tfsph::deck_schema()) EXPECT_TRUE(again.is_set(k.path)) << k.path;
  }
  Deck d = Deck::from_text(kRich, "deck.yaml");
  std::string resolved = d.resolved_yaml();
  // Shortest round-trip numbers, not printf artefacts; a comment line carries the unit.
  EXPECT_NE(resolved.find("  cfl: 0.30000000000000004\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("  rest_half_thickness: 4e-07\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("  gamma0: 1e-05\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("  # end of the simulation [s]\n  end_time: 2.5\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("  center: [0.1, -2e-300, 1e+300]\n"), std::string::npos) << resolved;
}

TEST(DeckValues, EqualityIgnoresHowValuesWereWritten) {
  Deck a = Deck::from_text("schema_version: 1\nrun: {end_time: 1}\nscene: {type: bubble}\nfilm: {viscosity: 1e-3}\n", "a.yaml");
  Deck b = Deck::from_text("scene:\n  type: bubble\nfilm:\n  viscosity: 0.0010\nrun:\n  end_time: +1.0\nschema_version: 1\n", "a.yaml");
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.physics_hash(), b.physics_hash());
  EXPECT_EQ(a.physics_hash().size(), 16u);
}

TEST(DeckValues, PhysicsDifferencesNameChangedKeys) {
  Deck base = Deck::from_text(kRich, "deck.yaml");
  Deck changed = Deck::from_text(kRich, "deck.yaml",
                                 {"film.gamma0=2e-5", "film.vortices.count=21", "output.colour.exposure=3",
                                  "film.impulses=[{center: [0, 0, 1], radius: 0.1, acceleration: -5, end: 1.5}]"});
  EXPECT_EQ(base.physics_differences(changed),
            (std::vector<std::string>{"film.gamma0", "film.vortices.count", "film.impulses"}));
  EXPECT_NE(base.physics_hash(), changed.physics_hash());
  EXPECT_FALSE(base == changed);
  // One physics key alone changes the hash.
  EXPECT_NE(base.physics_hash(), Deck::from_text(kRich, "deck.yaml", {"run.seed=43"}).physics_hash());
  EXPECT_NE(base.physics_hash(), Deck::from_text(kRich, "deck.yaml", {"run.frame_interval=0.05"}).physics_hash());
}

TEST(DeckValues, ControlKeysDoNotChangeTheHash) {
  Deck base = Deck::from_text(kRich, "deck.yaml");
  Deck changed = Deck::from_text(
      kRich, "other.yaml",
      {"run.end_time=10", "run.name=x", "run.output_dir=/scratch/x", "run.max_steps=5", "run.verbosity=2",
       "parallel.skin=0.5", "parallel.rebalance_threshold=2", "parallel.rebalance_check_interval=10",
       "output.frames=false", "output.frame_fields=[]", "output.precision=float32", "output.diagnostics=false",
       "output.colour.clipping=clamp", "output.colour.incidence_angle=30", "checkpoint.step_interval=100",
       "checkpoint.time_interval=1", "checkpoint.wall_interval=3600", "checkpoint.keep=1",
       "checkpoint.on_signal=false", "petsc={}"});
  EXPECT_FALSE(base == changed);
  EXPECT_EQ(base.physics_hash(), changed.physics_hash());
  EXPECT_TRUE(base.physics_differences(changed).empty());
}

TEST(DeckValues, ProgrammingErrorsAreLogicErrors) {
  Deck d = Deck::from_text(kRich, "deck.yaml");
  EXPECT_THROW(d.real("film.gamma"), std::logic_error);       // undeclared
  EXPECT_THROW(d.real("film"), std::logic_error);             // a section
  EXPECT_THROW(d.integer("film.gamma0"), std::logic_error);   // a real
  EXPECT_THROW(d.vector3("scene.radius"), std::logic_error);
  EXPECT_THROW(d.boolean("scene.type"), std::logic_error);
  EXPECT_THROW(d.strings("run.name"), std::logic_error);
  EXPECT_THROW(d.table("petsc"), std::logic_error);
  EXPECT_THROW(d.is_set("film.nothing"), std::logic_error);
  EXPECT_NO_THROW(d.string("scene.type"));  // string() serves choices
  auto impulses = d.table("film.impulses");
  EXPECT_THROW(impulses[0].real("centre"), std::logic_error);
  EXPECT_THROW(impulses[0].real("center"), std::logic_error);
  EXPECT_THROW(impulses[0].is_set("centre"), std::logic_error);
}

TEST(DeckValues, FromFileUsesThePathAsSourceName) {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "tfsph_test_config_good.yaml";
  std::ofstream(path) << kMinimal;
  Deck d = Deck::from_file(path.string(), {"film.gamma0=0.05"});
  EXPECT_EQ(d.source_name(), path.string());
  EXPECT_EQ(d.string("run.name"), "tfsph_test_config_good");
  EXPECT_EQ(d.real("film.gamma0"), 0.05);
  EXPECT_TRUE(d == Deck::from_text(kMinimal, path.string(), {"film.gamma0=0.05"}));
  std::filesystem::remove(path);
}

TEST(DeckValues, SuggestionsNeedACloseName) {
  EXPECT_EQ(tfsph::closest_name("surface_tensoin", {"surface_tension", "density"}), "surface_tension");  // swap
  EXPECT_EQ(tfsph::closest_name("Densty", {"density", "viscosity"}), "density");  // case, deletion
  EXPECT_EQ(tfsph::closest_name("xyz", {"density", "viscosity"}), "");
  EXPECT_EQ(tfsph::closest_name("run", {"run", "scene"}), "run");
  EXPECT_EQ(tfsph::closest_name("sceen", {"run", "scene"}), "scene");
}

}  // namespace
