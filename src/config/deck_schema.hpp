#pragma once
// The deck schema: every deck key declared once (deck_schema.cpp). Validation, the resolved deck,
// the physics hash and the deck reference (docs/deck.md, `tfsph --help-deck`) all come from it.
#include <functional>
#include <string>
#include <vector>

namespace tfsph {

class Deck;

// The deck format this build reads.
inline constexpr int kDeckSchemaVersion = 1;

enum class ValueType {
  real,      // a finite double
  integer,   // a long long written in decimal
  boolean,   // true/false (also yes/no, on/off)
  string,    // any scalar
  vector3,   // [x, y, z] of reals
  choice,    // one name from KeySpec::choices
  strings,   // a list of strings
  table,     // a list of maps whose sub-keys are KeySpec::columns
  free_map,  // a map of scalars passed on unchecked (the `petsc:` options)
};

// "real", "integer", "vector3", "list of strings", ...
std::string value_type_name(ValueType type);

// physics: changes results, so a restart refuses a deck that differs in it.
// control: output, run length, checkpointing, parallel tuning; may change on restart.
enum class Role { physics, control };

// An allowed range written as text in the schema: "> 0", ">= 0", "< 1", "<= 1", "= 1",
// or an interval "[0, 1]", "(0, 1]", "[0, 1)", "(0, 1)". Empty text allows every value.
struct Range {
  std::string text;
  bool has_min = false, has_max = false;
  bool min_inclusive = false, max_inclusive = false;
  double min = 0, max = 0;

  static Range parse(const std::string& text);  // throws std::logic_error on a malformed text
  bool contains(double value) const;
  // "> 0" or "in (0, 1]", for "expected ..." in error messages.
  std::string expectation() const;
};

struct KeySpec {
  std::string path;          // dotted, e.g. "film.vortices.count"; a table column: just its name
  ValueType type = ValueType::real;
  std::string unit;          // SI unit, "1" for dimensionless, "" when not a quantity
  std::string default_yaml;  // the default as YAML text, or "required"
  Range range;               // reals and integers only
  std::string symbol;        // paper symbol or equation, e.g. "γ₀", "α_h, eq. (20)"
  std::string description;   // one line
  Role role = Role::physics;
  std::vector<std::string> choices;  // ValueType::choice
  std::vector<KeySpec> columns;      // ValueType::table

  bool required() const { return default_yaml == "required"; }
  std::string name() const;  // last component of the path
  // "a real number (N/m)", "an integer", "one of a, b", ... for error messages.
  std::string type_phrase() const;
  std::string type_name() const { return value_type_name(type); }
};

// Every key in declaration order: sections are contiguous, nested sections inside their parent.
const std::vector<KeySpec>& deck_schema();
// The key with this dotted path, or nullptr.
const KeySpec* find_deck_key(const std::string& path);
// Section paths in declaration order, "" (the top level) first, e.g. "", "run", ..., "film.vortices".
const std::vector<std::string>& deck_sections();
// One-line description of a section.
std::string deck_section_description(const std::string& section);
// Immediate children (key and section names) of a section, in declaration order.
const std::vector<std::string>& deck_section_children(const std::string& section);
bool is_deck_section(const std::string& path);

// A rule between keys, checked after the whole deck and all overrides are read. check() returns ""
// when the deck satisfies it, else the complete error message (with the place of the value).
struct DeckConstraint {
  std::string rule;  // for the reference, e.g. "run.frame_interval <= run.end_time"
  std::function<std::string(const Deck&)> check;
};
const std::vector<DeckConstraint>& deck_constraints();

// A small valid deck, shown in the reference (and loaded by the tests).
std::string deck_minimal_example();

// The deck reference, generated from the schema: docs/deck.md is exactly deck_reference_markdown()
// (`tfsph --help-deck=markdown > docs/deck.md`); deck_reference_text() is for `tfsph --help-deck`.
std::string deck_reference_markdown();
std::string deck_reference_text();

// The shortest text that reads back as exactly `value` (std::to_chars), e.g. "0.072", "2.5e-07".
std::string shortest_real(double value);

// Edit-distance suggestion: the candidate closest to `word` when it is close enough, else "".
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace tfsph
