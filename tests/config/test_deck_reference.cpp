// The deck reference and the schema it comes from.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "config/deck.hpp"

namespace {

TEST(DeckReference, DocsMatchTheSchema) {
  const std::string path = std::string(TFSPH_SOURCE_DIR) + "/docs/deck.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "missing " << path << "; regenerate it with: build/tfsph --help-deck=markdown > docs/deck.md";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == tfsph::deck_reference_markdown())
      << path << " is out of date with src/config/deck_schema.cpp; regenerate it with: "
      << "build/tfsph --help-deck=markdown > docs/deck.md";
}

TEST(DeckReference, EveryKeyIsDocumented) {
  const std::string markdown = tfsph::deck_reference_markdown(), text = tfsph::deck_reference_text();
  for (const tfsph::KeySpec& k : tfsph::deck_schema()) {
    EXPECT_FALSE(k.description.empty()) << k.path;
    EXPECT_NE(text.find(k.name()), std::string::npos) << k.path;
    if (k.type == tfsph::ValueType::free_map) continue;  // described in its own paragraph
    EXPECT_NE(markdown.find("| `" + k.name() + "` |"), std::string::npos) << k.path;
    if (k.type == tfsph::ValueType::real) {
      EXPECT_FALSE(k.unit.empty()) << k.path << " needs a unit (1 if dimensionless)";
    }
    for (const tfsph::KeySpec& c : k.columns) EXPECT_NE(markdown.find("| `" + c.path + "` |"), std::string::npos) << c.path;
  }
  for (const std::string& section : tfsph::deck_sections())
    EXPECT_FALSE(tfsph::deck_section_description(section).empty()) << section;
}

TEST(DeckReference, SchemaIsConsistent) {
  // Every default passes its own validation (a deck of defaults plus the required keys loads), and
  // the minimal example in the reference is a valid deck.
  EXPECT_NO_THROW(tfsph::Deck::from_text(tfsph::deck_minimal_example(), "example.yaml"));
  std::set<std::string> paths;
  for (const tfsph::KeySpec& k : tfsph::deck_schema()) {
    EXPECT_TRUE(paths.insert(k.path).second) << k.path << " declared twice";
    if (k.type == tfsph::ValueType::choice && !k.required()) {
      EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), k.default_yaml), k.choices.end()) << k.path;
    }
  }
  // Section roles as the restart rules need them.
  for (const char* prefix : {"parallel.", "output.", "checkpoint."})
    for (const tfsph::KeySpec& k : tfsph::deck_schema())
      if (k.path.rfind(prefix, 0) == 0) {
        EXPECT_EQ(k.role, tfsph::Role::control) << k.path;
      }
  for (const char* prefix : {"scene.", "kinematic.", "film."})
    for (const tfsph::KeySpec& k : tfsph::deck_schema())
      if (k.path.rfind(prefix, 0) == 0) {
        EXPECT_EQ(k.role, tfsph::Role::physics) << k.path;
      }
}

TEST(DeckReference, RangesParse) {
  tfsph::Range half_open = tfsph::Range::parse("(0, 1]");
  EXPECT_FALSE(half_open.contains(0));
  EXPECT_TRUE(half_open.contains(1));
  EXPECT_TRUE(half_open.contains(1e-300));
  EXPECT_FALSE(half_open.contains(1.0000000000000002));
  EXPECT_EQ(half_open.expectation(), "in (0, 1]");
  tfsph::Range at_least = tfsph::Range::parse(">= 1");
  EXPECT_TRUE(at_least.contains(1));
  EXPECT_FALSE(at_least.contains(0.9999999999999999));
  EXPECT_EQ(at_least.expectation(), ">= 1");
  EXPECT_TRUE(tfsph::Range::parse("").contains(-1e300));
  EXPECT_THROW(tfsph::Range::parse("positive"), std::logic_error);
  EXPECT_THROW(tfsph::Range::parse("[0 1]"), std::logic_error);
}

}  // namespace
