#pragma once
// A loaded, validated deck: every schema key with its effective value (given or default).
//
// The app reads the deck file on rank 0 and broadcasts the text; every rank calls from_text on
// the same text, so every rank gets the same Deck or the same tfsph::Error. Errors name the
// place ("deck.yaml:12:3: ...", "command line: -set ...: ..."); only the first is reported.
// Asking for an undeclared path or with the wrong type is a programming error: std::logic_error.
#include <array>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "config/deck_schema.hpp"

namespace tfsph {

class DeckTable;
using Vector3 = std::array<double, 3>;
using PetscEntries = std::vector<std::pair<std::string, std::string>>;
// Choices are held as std::string; the KeySpec says which type a value has.
using DeckValue = std::variant<double, long long, bool, std::string, Vector3,
                               std::vector<std::string>, std::vector<DeckTable>, PetscEntries>;

// One entry of a table key (e.g. one of film.impulses), with typed access to its sub-keys.
class DeckTable {
 public:
  double real(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::string string(const std::string& name) const;
  Vector3 vector3(const std::string& name) const;
  std::vector<std::string> strings(const std::string& name) const;
  bool is_set(const std::string& name) const;  // given in the entry, not defaulted
  const std::string& origin() const { return origin_; }  // "deck.yaml:20:7" of the entry

 private:
  friend class Deck;
  friend struct DeckLoader;
  const DeckValue& get(const std::string& name, ValueType type) const;

  const KeySpec* spec_ = nullptr;  // the table key; values_ follow spec_->columns
  std::vector<DeckValue> values_;
  std::vector<bool> given_;
  std::string origin_;
};

class Deck {
 public:
  // Parse and validate. `source_name` prefixes error messages (normally the deck's path);
  // `overrides` are "section.key=value" strings from `-set`, applied in order after the deck.
  static Deck from_text(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<std::string>& overrides = {});
  // Read the file, then from_text with its path as source name.
  static Deck from_file(const std::string& path, const std::vector<std::string>& overrides = {});

  double real(const std::string& path) const;
  long long integer(const std::string& path) const;
  bool boolean(const std::string& path) const;
  std::string string(const std::string& path) const;  // string and choice keys
  Vector3 vector3(const std::string& path) const;
  std::vector<std::string> strings(const std::string& path) const;
  std::vector<DeckTable> table(const std::string& path) const;
  // The `petsc:` map as ("-name", "value") in deck order; a leading '-' is added when missing.
  std::vector<std::pair<std::string, std::string>> petsc_options() const;

  // Given explicitly in the deck or by an override (run.name/run.output_dir filled in from the
  // source name still count as not set).
  bool is_set(const std::string& path) const;
  // Where the value came from, to prefix errors found later: "deck.yaml:5:12",
  // "command line: -set film.gamma0=0.03", or the source name for a default.
  std::string origin(const std::string& path) const;
  const std::string& source_name() const { return source_name_; }
  // A path relative to the deck's folder (for scene.mesh_file): "" stays "", absolute stays.
  std::string path_relative_to_deck(const std::string& key_path) const;

  // Every key with its effective value in schema order, a comment line per key; numbers in
  // shortest round-trip form. from_text(resolved_yaml()) gives an equal Deck.
  std::string resolved_yaml() const;
  // The canonical text of one value (YAML flow form), e.g. "0.072", "[0, 0, 1]", "\"out/a\"".
  std::string canonical_value(const std::string& path) const;
  // FNV-1a 64 (16 hex digits) of "path=canonical value" of the physics keys, in schema order.
  std::string physics_hash() const;
  // Paths of the physics keys whose values differ, in schema order.
  std::vector<std::string> physics_differences(const Deck& other) const;

  // Same effective values for every key (where they were given does not matter).
  friend bool operator==(const Deck& a, const Deck& b);

 private:
  friend struct DeckLoader;
  struct Slot {
    DeckValue value;
    bool given = false;
    std::string origin;
  };
  const Slot& slot(const std::string& path, ValueType type) const;

  std::string source_name_;
  std::vector<Slot> slots_;  // one per deck_schema() entry
};

}  // namespace tfsph
