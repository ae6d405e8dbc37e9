// Bad decks and bad overrides: each must give exactly one clear message naming the place.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config/deck.hpp"
#include "core/error.hpp"

namespace {

using tfsph::Deck;

// The smallest valid deck (lines 1-3); the cases append sections from line 4 on.
const std::string kHead =
    "schema_version: 1\n"
    "run: {end_time: 1}\n"
    "scene: {type: bubble}\n";

struct BadDeck {
  const char* what;
  std::string text;
  std::vector<std::string> overrides;
  std::string message;
};

std::string error_of(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    Deck::from_text(text, "deck.yaml", overrides);
  } catch (const tfsph::Error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::vector<BadDeck> kBadDecks = {
  // Unknown names, with a suggestion only when one is close.
  {"unknown key, suggestion", kHead + "film:\n  density: 1000\n  viscosty: 1e-3\n", {},
   "deck.yaml:6:3: unknown key 'viscosty' in 'film' (did you mean 'viscosity'?)"},
  {"unknown key, nothing close", kHead + "film:\n  surface_tensoin: 0.07\n", {},
   "deck.yaml:5:3: unknown key 'surface_tensoin' in 'film'"},
  {"unknown section", kHead + "flim:\n  gamma0: 0.07\n", {},
   "deck.yaml:4:1: unknown section 'flim' (did you mean 'film'?)"},
  {"unknown key in a nested section", kHead + "film:\n  vortices:\n    cout: 3\n", {},
   "deck.yaml:6:5: unknown key 'cout' in 'film.vortices' (did you mean 'count'?)"},
  // One wrong type per value type.
  {"real", kHead + "film:\n  gamma0: abc\n", {},
   "deck.yaml:5:11: 'film.gamma0' expects a real number (N/m), got 'abc'"},
  {"real, not finite", kHead + "film:\n  density: inf\n", {},
   "deck.yaml:5:12: 'film.density' expects a real number (kg/m³), got 'inf'"},
  {"real, nothing given", kHead + "film:\n  gamma0:\n", {},
   "deck.yaml:5:3: 'film.gamma0' expects a real number (N/m), got nothing"},
  {"integer", "schema_version: 1\nrun: {end_time: 1, seed: 1.5}\nscene: {type: bubble}\n", {},
   "deck.yaml:2:26: 'run.seed' expects an integer, got '1.5'"},
  {"integer written as a real", "schema_version: 1\nscene: {type: bubble, film_particles: 1e4}\nrun: {end_time: 1}\n", {},
   "deck.yaml:2:39: 'scene.film_particles' expects an integer, got '1e4'"},
  {"boolean", kHead + "film:\n  tangential_terms: maybe\n", {},
   "deck.yaml:5:21: 'film.tangential_terms' expects true or false, got 'maybe'"},
  {"string given a list", "schema_version: 1\nrun: {end_time: 1, name: [a, b]}\nscene: {type: bubble}\n", {},
   "deck.yaml:2:26: 'run.name' expects a string, got a list"},
  {"vector3 given a scalar", kHead + "film:\n  gravity: -9.81\n", {},
   "deck.yaml:5:12: 'film.gravity' expects a list of 3 real numbers (m/s²), got '-9.81'"},
  {"vector3 of the wrong length", kHead + "kinematic: {box_min: [1, 2]}\n", {},
   "deck.yaml:4:22: 'kinematic.box_min' expects a list of 3 real numbers (m), got 2 values"},
  {"vector3 with a bad component", kHead + "kinematic: {box_min: [1, x, 2]}\n", {},
   "deck.yaml:4:26: 'kinematic.box_min[1]' expects a real number (m), got 'x'"},
  {"list of strings given a scalar", kHead + "output:\n  frame_fields: h\n", {},
   "deck.yaml:5:17: 'output.frame_fields' expects a list of strings, got 'h'"},
  {"list of strings with a map inside", kHead + "output:\n  frame_fields: [h, {a: 1}]\n", {},
   "deck.yaml:5:21: 'output.frame_fields[1]' expects a string, got a map"},
  {"choice, with suggestion", "schema_version: 1\nrun:\n  end_time: 1\nscene:\n  type: bubbel\n", {},
   "deck.yaml:5:9: 'scene.type' expects one of kinematic, bubble, mesh_bubble, flat_film, disk_film, rim_disk, square_frame, catenoid, half_bubble, hanging_hemisphere, bulk_block; got 'bubbel' "
   "(did you mean 'bubble'?)"},
  {"choice, nothing close", kHead + "output:\n  colour: {clipping: none}\n", {},
   "deck.yaml:5:22: 'output.colour.clipping' expects one of colorpy, clamp; got 'none'"},
  {"section given a scalar", kHead + "film: 3\n", {}, "deck.yaml:4:1: 'film' expects a map of keys, got '3'"},
  {"deck given a list", "- schema_version\n- 1\n", {}, "deck.yaml:1:1: a deck is a map of sections, got a list"},
  {"two documents", kHead + "---\nrun: {end_time: 2}\n", {},
   "deck.yaml:5:1: a deck is one YAML document; this text holds 2"},
  // Tables.
  {"table given a scalar", kHead + "film:\n  impulses: 3\n", {},
   "deck.yaml:5:13: 'film.impulses' expects a list of maps, got '3'"},
  {"table entry not a map", kHead + "film:\n  impulses: [3]\n", {},
   "deck.yaml:5:14: 'film.impulses[0]' expects a map with keys center, radius, direction, acceleration, start, end, "
   "got '3'"},
  {"table entry, unknown sub-key", kHead + "film:\n  impulses:\n    - {center: [0, 0, 1], radus: 0.1, acceleration: 2, end: 1}\n", {},
   "deck.yaml:6:27: unknown key 'radus' in 'film.impulses[0]' (did you mean 'radius'?)"},
  {"table entry, missing sub-key", kHead + "film:\n  impulses:\n    - {center: [0, 0, 1], radius: 0.1, end: 1}\n"
   "    - {center: [0, 0, 1], radius: 0.1}\n", {},
   "deck.yaml:6:7: missing required key 'acceleration' in 'film.impulses[0]' "
   "(acceleration of the particles in the region, m/s²)"},
  {"table entry, duplicate sub-key", kHead + "film:\n  impulses:\n    - center: [0, 0, 1]\n      center: [0, 0, 2]\n", {},
   "deck.yaml:7:7: duplicate key 'center' in 'film.impulses[0]' (first at line 6)"},
  {"table entry, value out of range", kHead + "film:\n  impulses:\n    - {center: [0, 0, 1], radius: 0, acceleration: 2, end: 1}\n", {},
   "deck.yaml:6:35: 'film.impulses[0].radius' = 0 is out of range: expected > 0"},
  // Ranges.
  {"out of range, open bound", kHead + "film:\n  gamma0: -1\n", {},
   "deck.yaml:5:11: 'film.gamma0' = -1 is out of range: expected > 0"},
  {"out of range, interval", kHead + "film: {kernel_radius: 12}\n", {},
   "deck.yaml:4:23: 'film.kernel_radius' = 12 is out of range: expected in [2, 10]"},
  {"out of range, half-open interval", "schema_version: 1\nrun: {end_time: 1, cfl: 0}\nscene: {type: bubble}\n", {},
   "deck.yaml:2:25: 'run.cfl' = 0 is out of range: expected in (0, 1]"},
  {"out of range, integer", "schema_version: 1\nrun: {end_time: 1, verbosity: 3}\nscene: {type: bubble}\n", {},
   "deck.yaml:2:31: 'run.verbosity' = 3 is out of range: expected in [0, 2]"},
  {"out of range, keep", kHead + "checkpoint:\n  keep: 0\n", {},
   "deck.yaml:5:9: 'checkpoint.keep' = 0 is out of range: expected >= 1"},
  // Missing and duplicate keys.
  {"missing required key", "schema_version: 1\nscene: {type: bubble}\n", {},
   "deck.yaml: missing required key 'run.end_time' (end of the simulation, s)"},
  {"missing required choice", "schema_version: 1\nrun: {end_time: 1}\n", {},
   "deck.yaml: missing required key 'scene.type' (scene that makes the initial particles: one of kinematic, bubble, "
   "mesh_bubble, flat_film, disk_film, rim_disk, square_frame, catenoid, half_bubble, hanging_hemisphere, bulk_block)"},
  {"duplicate key", kHead + "film:\n  density: 1000\n  gamma0: 0.07\n  density: 900\n", {},
   "deck.yaml:7:3: duplicate key 'density' in 'film' (first at line 5)"},
  {"duplicate section", kHead + "scene: {type: flat_film}\n", {},
   "deck.yaml:4:1: duplicate section 'scene' (first at line 3)"},
  {"duplicate in a flow map", "schema_version: 1\nrun: {end_time: 1, end_time: 2}\nscene: {type: bubble}\n", {},
   "deck.yaml:2:20: duplicate key 'end_time' in 'run' (first at line 2)"},
  // Syntax and version.
  {"YAML syntax", "schema_version: 1\nrun: {end_time: 1\nscene: {type: bubble}\n", {},
   "deck.yaml:3:6: YAML syntax error: end of map flow not found"},
  {"YAML syntax, bad indentation", "schema_version: 1\nrun:\n  end_time: 1\n   cfl: 0.2\n", {},
   "deck.yaml:4:7: YAML syntax error: illegal map value"},
  {"schema_version too new", "schema_version: 2\nrun: {end_time: 1}\n", {},
   "deck.yaml:1:17: schema_version 2 is not supported: this tfsph reads schema_version 1"},
  {"schema_version not a number", "run: {end_time: 1}\nschema_version: one\n", {},
   "deck.yaml:2:17: schema_version one is not supported: this tfsph reads schema_version 1"},
  {"schema_version missing", "run: {end_time: 1}\nscene: {type: bubble}\n", {},
   "deck.yaml: missing schema_version: this tfsph reads schema_version 1 (start the deck with 'schema_version: 1')"},
  {"empty deck", "# nothing yet\n", {},
   "deck.yaml: missing schema_version: this tfsph reads schema_version 1 (start the deck with 'schema_version: 1')"},
  // petsc map.
  {"petsc option given twice", kHead + "petsc:\n  ksp_rtol: 1e-8\n  -ksp_rtol: 1e-9\n", {},
   "deck.yaml:6:3: duplicate key '-ksp_rtol' in 'petsc' (first at line 5)"},
  {"petsc value a list", kHead + "petsc:\n  ksp_type: [cg]\n", {},
   "deck.yaml:5:13: 'petsc.ksp_type' expects a scalar value, got a list"},
  // Overrides.
  {"override, unknown key", kHead, {"film.gama0=0.03"},
   "command line: -set film.gama0=0.03: unknown key 'gama0' in 'film' (did you mean 'gamma0'?)"},
  {"override, unknown section", kHead, {"film.gamma0=0.03", "flm.gamma0=1"},
   "command line: -set flm.gamma0=1: unknown section 'flm' (did you mean 'film'?)"},
  {"override, wrong type", kHead, {"film.gamma0=abc"},
   "command line: -set film.gamma0=abc: 'film.gamma0' expects a real number (N/m), got 'abc'"},
  {"override, out of range", kHead, {"film.vortices.count=-5"},
   "command line: -set film.vortices.count=-5: 'film.vortices.count' = -5 is out of range: expected >= 0"},
  {"override, vector3 length", kHead, {"scene.center=[0, 1]"},
   "command line: -set scene.center=[0, 1]: 'scene.center' expects a list of 3 real numbers (m), got 2 values"},
  {"override names a section", kHead, {"film=1"}, "command line: -set film=1: 'film' is a section, not a key"},
  {"override of a key's sub-key", kHead, {"film.gamma0.x=1"}, "command line: -set film.gamma0.x=1: 'film.gamma0' has no sub-keys"},
  {"override without '='", kHead, {"film.gamma0"}, "command line: -set film.gamma0: expected section.key=value"},
  {"override, YAML syntax", kHead, {"scene.center=[1, 2"},
   "command line: -set scene.center=[1, 2: YAML syntax error: end of sequence flow not found"},
  {"deck errors come before override errors", kHead + "film: {gamma0: x}\n", {"film.gamma0=y"},
   "deck.yaml:4:16: 'film.gamma0' expects a real number (N/m), got 'x'"},
  // Rules between keys.
  {"frame interval longer than the run, override", kHead, {"run.frame_interval=2"},
   "command line: -set run.frame_interval=2: 'run.frame_interval' = 2 s is longer than 'run.end_time' = 1 s"},
  {"frame interval longer than the run, deck", "schema_version: 1\nrun: {end_time: 0.01}\nscene: {type: bubble}\n", {},
   "deck.yaml:2:17: 'run.frame_interval' = 0.02 s is longer than 'run.end_time' = 0.01 s"},
  {"dt_min above dt_max", "schema_version: 1\nrun: {end_time: 1, dt_min: 0.1}\nscene: {type: bubble}\n", {},
   "deck.yaml:2:28: 'run.dt_min' = 0.1 s is larger than 'run.dt_max' = 0.01 s"},
  {"empty kinematic box", kHead + "kinematic:\n  box_max: [1, -1, 1]\n", {},
   "deck.yaml:5:12: 'kinematic.box_min' must be below 'kinematic.box_max' in y (-1 >= -1)"},
  {"impulse ends before it starts", kHead + "film:\n  impulses:\n    - {center: [0, 0, 1], radius: 0.1, acceleration: 2, start: 2, end: 1}\n", {},
   "deck.yaml:6:7: 'film.impulses[0]' starts at 2 s, not before its end 1 s"},
  {"mesh bubble without a mesh", "schema_version: 1\nrun: {end_time: 1}\nscene: {type: mesh_bubble}\n", {},
   "deck.yaml:3:15: scene type mesh_bubble needs 'scene.mesh_file'"},
};

TEST(DeckErrors, EachBadDeckGivesItsMessage) {
  ASSERT_GE(kBadDecks.size(), 30u);
  for (const BadDeck& bad : kBadDecks) {
    SCOPED_TRACE(bad.what);
    EXPECT_EQ(error_of(bad.text, bad.overrides), bad.message) << "deck:\n" << bad.text;
  }
}

TEST(DeckErrors, TheHeadAloneIsValid) {
  // Every case above fails only because of what it adds to kHead.
  EXPECT_NO_THROW(Deck::from_text(kHead, "deck.yaml"));
}

TEST(DeckErrors, SourceNamePrefixesMessages) {
  EXPECT_EQ(error_of(kHead + "film: {gamma0: x}\n", {}), "deck.yaml:4:16: 'film.gamma0' expects a real number (N/m), got 'x'");
  try {
    Deck::from_text(kHead + "film: {gamma0: x}\n", "decks/bubble.yaml");
    FAIL() << "no error";
  } catch (const tfsph::Error& e) {
    EXPECT_EQ(std::string(e.what()), "decks/bubble.yaml:4:16: 'film.gamma0' expects a real number (N/m), got 'x'");
    EXPECT_EQ(e.exit_code(), tfsph::kExitError);
  }
}

TEST(DeckErrors, MissingFile) {
  try {
    Deck::from_file("/nonexistent/x.yaml");
    FAIL() << "no error";
  } catch (const tfsph::Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read deck '/nonexistent/x.yaml': No such file or directory");
  }
}

TEST(DeckErrors, DirectoryIsNotADeck) {
  std::string dir = std::filesystem::temp_directory_path().string();
  try {
    Deck::from_file(dir);
    FAIL() << "no error";
  } catch (const tfsph::Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read deck '" + dir + "': it is a directory");
  }
}

TEST(DeckErrors, FileErrorsNameTheFile) {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "tfsph_test_config_bad.yaml";
  std::ofstream(path) << kHead << "film:\n  viscosty: 1\n";
  try {
    Deck::from_file(path.string());
    FAIL() << "no error";
  } catch (const tfsph::Error& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":5:3: unknown key 'viscosty' in 'film' (did you mean 'viscosity'?)");
  }
  std::filesystem::remove(path);
}

}  // namespace
