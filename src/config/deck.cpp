#include "config/deck.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace tfsph {
namespace {

std::string join_path(const std::string& section, const std::string& name) {
  return section.empty() ? name : section + "." + name;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best = closest_name(word, candidates);
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

// What the user wrote, for "got ..." in messages.
std::string got(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

std::optional<double> parse_real(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);  // from_chars takes no '+'
  double v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// YAML 1.1 spellings, as yaml-cpp reads them, minus the single letters y/n.
std::optional<bool> parse_boolean(const std::string& s) {
  for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"})
    if (s == t) return true;
  for (const char* f : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"})
    if (s == f) return false;
  return std::nullopt;
}

// A YAML double-quoted string: reads back as exactly `s`.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string petsc_name(const std::string& name) { return name.empty() || name[0] != '-' ? "-" + name : name; }

size_t schema_index_of(const KeySpec* spec) { return static_cast<size_t>(spec - deck_schema().data()); }

// string() serves choice keys too.
bool type_matches(ValueType declared, ValueType asked) {
  return declared == asked || (asked == ValueType::string && declared == ValueType::choice);
}

const std::map<const KeySpec*, DeckValue>& schema_defaults();

}  // namespace

// ---------------------------------------------------------------------------------------------
// Reading YAML into a Deck. One loader per from_text call; the first error throws.
struct DeckLoader {
  // The canonical text of values lives here because it reads DeckTable internals.
  static std::string table_entry_text(const KeySpec& spec, const DeckTable& row) {
    std::string out = "{";
    for (size_t c = 0; c < spec.columns.size(); ++c)
      out += (c ? ", " : "") + spec.columns[c].path + ": " + flow_text(spec.columns[c], row.values_[c]);
    return out + "}";
  }

  // Canonical YAML flow text of a value: the resolved deck, equality and the physics hash use it.
  static std::string flow_text(const KeySpec& spec, const DeckValue& value) {
    switch (spec.type) {
      case ValueType::real: return shortest_real(std::get<double>(value));
      case ValueType::integer: return std::to_string(std::get<long long>(value));
      case ValueType::boolean: return std::get<bool>(value) ? "true" : "false";
      case ValueType::string: return quoted(std::get<std::string>(value));
      case ValueType::choice: return std::get<std::string>(value);  // choices are plain identifiers
      case ValueType::vector3: {
        const Vector3& v = std::get<Vector3>(value);
        return "[" + shortest_real(v[0]) + ", " + shortest_real(v[1]) + ", " + shortest_real(v[2]) + "]";
      }
      case ValueType::strings: {
        std::vector<std::string> items;
        for (const std::string& s : std::get<std::vector<std::string>>(value)) items.push_back(quoted(s));
        return "[" + join(items, ", ") + "]";
      }
      case ValueType::table: {
        std::vector<std::string> items;
        for (const DeckTable& row : std::get<std::vector<DeckTable>>(value)) items.push_back(table_entry_text(spec, row));
        return "[" + join(items, ", ") + "]";
      }
      case ValueType::free_map: {
        std::vector<std::string> items;
        for (const auto& [name, v] : std::get<PetscEntries>(value)) items.push_back(quoted(name) + ": " + quoted(v));
        return "{" + join(items, ", ") + "}";
      }
    }
    return "";
  }

  std::string source;            // "deck.yaml": prefix of messages about the deck text
  std::string override_context;  // "command line: -set k=v" while applying that override
  Deck deck;
  std::vector<bool> present;     // a value exists (given or defaulted) for each schema key

  std::string at(const YAML::Mark& mark) const {
    if (!override_context.empty()) return override_context;
    if (mark.line < 0) return source;
    return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }
  [[noreturn]] void fail_at(const YAML::Mark& mark, const std::string& what) const { fail(at(mark) + ": " + what); }

  // Iterate a map, rejecting non-scalar and duplicate keys. `normalize` maps a name to the
  // identity used for duplicates (petsc options with and without '-' are the same option).
  template <class F>
  void for_each_entry(const YAML::Node& map, const std::string& where, F&& body,
                      std::string (*normalize)(const std::string&) = nullptr) const {
    std::map<std::string, int> first_line;
    for (const auto& entry : map) {
      const YAML::Node& key = entry.first;
      if (!key.IsScalar()) fail_at(key.Mark(), "expected a key name in " + where + ", got " + got(key));
      std::string name = key.Scalar();
      std::string identity = normalize ? normalize(name) : name;
      auto [it, inserted] = first_line.emplace(identity, key.Mark().line + 1);
      if (!inserted)
        fail_at(key.Mark(), "duplicate " + describe(where, name) + " (first at line " + std::to_string(it->second) + ")");
      body(key, name, entry.second);
    }
  }

  // "key 'density' in 'film'", or at the top level "section 'film'" / "key 'schema_version'".
  static std::string describe(const std::string& where, const std::string& name) {
    if (where == "the deck") return (is_deck_section(name) || !find_deck_key(name) ? "section '" : "key '") + name + "'";
    return "key '" + name + "' in " + where;
  }
  static std::string where_of(const std::string& section) {
    return section.empty() ? "the deck" : "'" + section + "'";
  }

  [[noreturn]] void unknown(const YAML::Mark& mark, const std::string& section, const std::string& name) const {
    std::string what = section.empty() ? "unknown section '" + name + "'" : "unknown key '" + name + "' in '" + section + "'";
    fail_at(mark, what + did_you_mean(name, deck_section_children(section)));
  }

  void check_range(const KeySpec& spec, double value, const YAML::Node& node, const std::string& label) const {
    if (!spec.range.contains(value))
      fail_at(node.Mark(), "'" + label + "' = " + node.Scalar() + " is out of range: expected " + spec.range.expectation());
  }

  DeckValue parse_value(const KeySpec& spec, const YAML::Node& node, const YAML::Mark& key_mark,
                        const std::string& label) const {
    const YAML::Mark mark = node.IsNull() ? key_mark : node.Mark();  // a null node's own mark is the next token
    auto wrong_type = [&]() { fail_at(mark, "'" + label + "' expects " + spec.type_phrase() + ", got " + got(node)); };
    switch (spec.type) {
      case ValueType::real: {
        std::optional<double> v = node.IsScalar() ? parse_real(node.Scalar()) : std::nullopt;
        if (!v) wrong_type();
        check_range(spec, *v, node, label);
        return *v;
      }
      case ValueType::integer: {
        std::optional<long long> v = node.IsScalar() ? parse_integer(node.Scalar()) : std::nullopt;
        if (!v) wrong_type();
        check_range(spec, static_cast<double>(*v), node, label);
        return *v;
      }
      case ValueType::boolean: {
        std::optional<bool> v = node.IsScalar() ? parse_boolean(node.Scalar()) : std::nullopt;
        if (!v) wrong_type();
        return *v;
      }
      case ValueType::string:
        if (!node.IsScalar()) wrong_type();
        return node.Scalar();
      case ValueType::choice: {
        if (node.IsScalar())
          for (const std::string& c : spec.choices)
            if (node.Scalar() == c) return c;
        fail_at(mark, "'" + label + "' expects one of " + join(spec.choices, ", ") + "; got " + got(node) +
                          (node.IsScalar() ? did_you_mean(node.Scalar(), spec.choices) : ""));
      }
      case ValueType::vector3: {
        if (!node.IsSequence()) wrong_type();
        if (node.size() != 3)
          fail_at(mark, "'" + label + "' expects " + spec.type_phrase() + ", got " + std::to_string(node.size()) +
                            (node.size() == 1 ? " value" : " values"));
        KeySpec component = spec;
        component.type = ValueType::real;
        Vector3 v{};
        for (size_t i = 0; i < 3; ++i)
          v[i] = std::get<double>(parse_value(component, node[i], mark, label + "[" + std::to_string(i) + "]"));
        return v;
      }
      case ValueType::strings: {
        std::vector<std::string> items;
        if (node.IsNull()) return items;
        if (!node.IsSequence()) wrong_type();
        KeySpec item = spec;
        item.type = ValueType::string;
        for (size_t i = 0; i < node.size(); ++i)
          items.push_back(std::get<std::string>(parse_value(item, node[i], mark, label + "[" + std::to_string(i) + "]")));
        return items;
      }
      case ValueType::table: {
        std::vector<DeckTable> rows;
        if (node.IsNull()) return rows;
        if (!node.IsSequence()) wrong_type();
        for (size_t i = 0; i < node.size(); ++i) rows.push_back(parse_table_entry(spec, node[i], mark, label, i));
        return rows;
      }
      case ValueType::free_map: {
        PetscEntries entries;
        if (node.IsNull()) return entries;
        if (!node.IsMap()) wrong_type();
        for_each_entry(
            node, "'" + label + "'",
            [&](const YAML::Node& key, const std::string& name, const YAML::Node& value) {
              set_free_map_entry(entries, key.Mark(), label, name, value);
            },
            [](const std::string& name) { return petsc_name(name); });
        return entries;
      }
    }
    throw std::logic_error("deck: unhandled value type");
  }

  void set_free_map_entry(PetscEntries& entries, const YAML::Mark& mark, const std::string& label,
                          const std::string& name, const YAML::Node& value) const {
    if (name.empty() || name == "-") fail_at(mark, "empty option name in '" + label + "'");
    std::string text;
    if (value.IsScalar()) {
      std::optional<bool> b = value.Tag() == "?" ? parse_boolean(value.Scalar()) : std::nullopt;  // unquoted only
      text = b ? (*b ? "true" : "false") : value.Scalar();
    } else if (!value.IsNull()) {
      fail_at(value.Mark(), "'" + label + "." + name + "' expects a scalar value, got " + got(value));
    }
    for (auto& entry : entries) {
      if (petsc_name(entry.first) == petsc_name(name)) {
        entry = {name, text};
        return;
      }
    }
    entries.emplace_back(name, text);
  }

  DeckTable parse_table_entry(const KeySpec& spec, const YAML::Node& node, const YAML::Mark& list_mark,
                              const std::string& label, size_t index) const {
    const std::string entry_label = label + "[" + std::to_string(index) + "]";
    const YAML::Mark mark = node.IsNull() ? list_mark : node.Mark();
    std::vector<std::string> names;
    for (const KeySpec& c : spec.columns) names.push_back(c.path);
    if (!node.IsMap())
      fail_at(mark, "'" + entry_label + "' expects a map with keys " + join(names, ", ") + ", got " + got(node));
    DeckTable row;
    row.spec_ = &spec;
    row.origin_ = at(mark);
    row.given_.assign(spec.columns.size(), false);
    for (const KeySpec& c : spec.columns) row.values_.push_back(c.required() ? DeckValue{} : schema_defaults().at(&c));
    for_each_entry(node, "'" + entry_label + "'", [&](const YAML::Node& key, const std::string& name, const YAML::Node& value) {
      for (size_t c = 0; c < spec.columns.size(); ++c) {
        if (spec.columns[c].path != name) continue;
        row.values_[c] = parse_value(spec.columns[c], value, key.Mark(), entry_label + "." + name);
        row.given_[c] = true;
        return;
      }
      fail_at(key.Mark(), "unknown key '" + name + "' in '" + entry_label + "'" + did_you_mean(name, names));
    });
    for (size_t c = 0; c < spec.columns.size(); ++c)
      if (spec.columns[c].required() && !row.given_[c])
        fail_at(mark, "missing required key '" + spec.columns[c].path + "' in '" + entry_label + "' (" +
                          purpose(spec.columns[c]) + ")");
    return row;
  }

  // "(end of the simulation, s)" in missing-key messages.
  static std::string purpose(const KeySpec& spec) {
    std::string text = spec.description;
    if (spec.type == ValueType::choice) text += ": one of " + join(spec.choices, ", ");
    if (!spec.unit.empty() && spec.unit != "1") text += ", " + spec.unit;
    return text;
  }

  void set(const KeySpec& spec, DeckValue value, const std::string& origin) {
    size_t i = schema_index_of(&spec);
    deck.slots_[i].value = std::move(value);
    deck.slots_[i].given = true;
    deck.slots_[i].origin = origin;
    present[i] = true;
  }

  void walk_section(const YAML::Node& node, const std::string& section, const YAML::Mark& key_mark) {
    if (node.IsNull()) return;  // "film:" with nothing under it
    if (!node.IsMap()) fail_at(key_mark, "'" + section + "' expects a map of keys, got " + got(node));
    for_each_entry(node, where_of(section), [&](const YAML::Node& key, const std::string& name, const YAML::Node& value) {
      std::string path = join_path(section, name);
      if (is_deck_section(path)) {
        walk_section(value, path, key.Mark());
      } else if (const KeySpec* spec = find_deck_key(path)) {
        const YAML::Mark value_mark = value.IsNull() ? key.Mark() : value.Mark();
        set(*spec, parse_value(*spec, value, key.Mark(), path), at(value_mark));
      } else {
        unknown(key.Mark(), section, name);
      }
    });
  }

  // Checked before anything else: the rest of a deck of another version means nothing to us.
  void check_schema_version(const YAML::Node& root) const {
    const std::string supported = "this tfsph reads schema_version " + std::to_string(kDeckSchemaVersion);
    for (const auto& entry : root) {
      if (!entry.first.IsScalar() || entry.first.Scalar() != "schema_version") continue;
      const YAML::Node& v = entry.second;
      if (!v.IsScalar()) fail_at(v.IsNull() ? entry.first.Mark() : v.Mark(), "schema_version must be a number, got " + got(v) + ": " + supported);
      std::optional<long long> version = parse_integer(v.Scalar());
      if (!version || *version != kDeckSchemaVersion)
        fail_at(v.Mark(), "schema_version " + v.Scalar() + " is not supported: " + supported);
      return;
    }
    fail(source + ": missing schema_version: " + supported + " (start the deck with 'schema_version: " +
         std::to_string(kDeckSchemaVersion) + "')");
  }

  void load_text(const std::string& text) {
    std::vector<YAML::Node> documents;
    try {
      documents = YAML::LoadAll(text);
    } catch (const YAML::Exception& e) {
      fail_at(e.mark, "YAML syntax error: " + e.msg);
    }
    if (documents.size() > 1)
      fail_at(documents[1].Mark(), "a deck is one YAML document; this text holds " + std::to_string(documents.size()));
    YAML::Node root = documents.empty() ? YAML::Node() : documents[0];
    if (!root.IsNull() && !root.IsMap()) fail_at(root.Mark(), "a deck is a map of sections, got " + got(root));
    check_schema_version(root);
    walk_section(root, "", YAML::Mark::null_mark());
  }

  // "film.gamma0=0.03", "film.vortices.count=100", "petsc.ksp_rtol=1e-8".
  void apply_override(const std::string& item) {
    override_context = "command line: -set " + item;
    size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0) fail(override_context + ": expected section.key=value");
    const std::string path = item.substr(0, equals), value_text = item.substr(equals + 1);

    // Find the key, component by component, so an unknown name gets the same suggestion as in a deck.
    std::string section;
    const KeySpec* spec = nullptr;
    std::string petsc_option;
    size_t begin = 0;
    while (true) {
      size_t dot = path.find('.', begin);
      std::string name = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
      std::string child = join_path(section, name);
      bool last = dot == std::string::npos;
      if (is_deck_section(child)) {
        if (last) fail(override_context + ": '" + child + "' is a section, not a key");
        section = child;
      } else if ((spec = find_deck_key(child))) {
        if (!last) {
          if (spec->type != ValueType::free_map) fail(override_context + ": '" + child + "' has no sub-keys");
          petsc_option = path.substr(dot + 1);
        }
        break;
      } else {
        unknown(YAML::Mark::null_mark(), section, name);
      }
      begin = dot + 1;
    }

    YAML::Node value;
    try {
      value = YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      fail(override_context + ": YAML syntax error: " + e.msg);
    }
    size_t i = schema_index_of(spec);
    if (!petsc_option.empty()) {
      PetscEntries entries = present[i] ? std::get<PetscEntries>(deck.slots_[i].value) : PetscEntries{};
      set_free_map_entry(entries, YAML::Mark::null_mark(), spec->path, petsc_option, value);
      set(*spec, std::move(entries), override_context);
    } else if (spec->type == ValueType::string && value.IsNull()) {
      set(*spec, std::string(), override_context);  // "-set run.name=" empties a string
    } else {
      set(*spec, parse_value(*spec, value, YAML::Mark::null_mark(), spec->path), override_context);
    }
    override_context.clear();
  }

  void finish() {
    const auto& schema = deck_schema();
    for (size_t i = 0; i < schema.size(); ++i)
      if (!present[i]) fail(source + ": missing required key '" + schema[i].path + "' (" + purpose(schema[i]) + ")");
    for (const DeckConstraint& rule : deck_constraints()) {
      std::string error = rule.check(deck);
      if (!error.empty()) fail(error);
    }
    // Empty run name and folder are filled in here so every reader sees the same values.
    Deck::Slot& name = deck.slots_[schema_index_of(find_deck_key("run.name"))];
    if (std::get<std::string>(name.value).empty()) {
      std::string stem = std::filesystem::path(source).stem().string();
      name.value = stem.empty() ? std::string("tfsph") : stem;
    }
    Deck::Slot& folder = deck.slots_[schema_index_of(find_deck_key("run.output_dir"))];
    if (std::get<std::string>(folder.value).empty()) folder.value = "out/" + std::get<std::string>(name.value);
  }
};

namespace {

const std::map<const KeySpec*, DeckValue>& schema_defaults() {
  static const std::map<const KeySpec*, DeckValue> defaults = [] {
    std::map<const KeySpec*, DeckValue> d;
    DeckLoader loader;
    auto add = [&](const KeySpec& spec) {
      if (spec.required()) return;
      loader.source = "deck schema default of '" + spec.path + "'";
      try {
        d.emplace(&spec, loader.parse_value(spec, YAML::Load(spec.default_yaml), YAML::Mark::null_mark(), spec.path));
      } catch (const std::exception& e) {
        throw std::logic_error(std::string("deck schema: bad default: ") + e.what());
      }
    };
    for (const KeySpec& spec : deck_schema()) {
      for (const KeySpec& column : spec.columns) add(column);
      add(spec);  // a table's default is [], parsed after its columns' defaults
    }
    return d;
  }();
  return defaults;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
Deck Deck::from_text(const std::string& yaml_text, const std::string& source_name,
                     const std::vector<std::string>& overrides) {
  DeckLoader loader;
  loader.source = source_name;
  loader.deck.source_name_ = source_name;
  const auto& schema = deck_schema();
  loader.deck.slots_.resize(schema.size());
  loader.present.assign(schema.size(), false);
  for (size_t i = 0; i < schema.size(); ++i) {
    if (schema[i].required()) continue;
    loader.deck.slots_[i].value = schema_defaults().at(&schema[i]);
    loader.present[i] = true;
  }
  loader.load_text(yaml_text);
  for (const std::string& item : overrides) loader.apply_override(item);
  loader.finish();
  return loader.deck;
}

Deck Deck::from_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail("cannot read deck '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read deck '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail("cannot read deck '" + path + "': read error");
  return from_text(text.str(), path, overrides);
}

const Deck::Slot& Deck::slot(const std::string& path, ValueType type) const {
  const KeySpec* spec = find_deck_key(path);
  if (!spec) throw std::logic_error("deck: no key '" + path + "' in the schema");
  if (!type_matches(spec->type, type))
    throw std::logic_error("deck: '" + path + "' is a " + value_type_name(spec->type) + ", not a " + value_type_name(type));
  return slots_.at(schema_index_of(spec));
}

double Deck::real(const std::string& path) const { return std::get<double>(slot(path, ValueType::real).value); }
long long Deck::integer(const std::string& path) const {
  return std::get<long long>(slot(path, ValueType::integer).value);
}
bool Deck::boolean(const std::string& path) const { return std::get<bool>(slot(path, ValueType::boolean).value); }
std::string Deck::string(const std::string& path) const {
  return std::get<std::string>(slot(path, ValueType::string).value);
}
Vector3 Deck::vector3(const std::string& path) const { return std::get<Vector3>(slot(path, ValueType::vector3).value); }
std::vector<std::string> Deck::strings(const std::string& path) const {
  return std::get<std::vector<std::string>>(slot(path, ValueType::strings).value);
}
std::vector<DeckTable> Deck::table(const std::string& path) const {
  return std::get<std::vector<DeckTable>>(slot(path, ValueType::table).value);
}

std::vector<std::pair<std::string, std::string>> Deck::petsc_options() const {
  std::vector<std::pair<std::string, std::string>> options;
  for (const auto& [name, value] : std::get<PetscEntries>(slot("petsc", ValueType::free_map).value))
    options.emplace_back(petsc_name(name), value);
  return options;
}

bool Deck::is_set(const std::string& path) const {
  if (is_deck_section(path) && !path.empty()) {
    for (const KeySpec& k : deck_schema())
      if (k.path.rfind(path + ".", 0) == 0 && slots_[schema_index_of(&k)].given) return true;
    return false;
  }
  const KeySpec* spec = find_deck_key(path);
  if (!spec) throw std::logic_error("deck: no key '" + path + "' in the schema");
  return slots_[schema_index_of(spec)].given;
}

std::string Deck::origin(const std::string& path) const {
  const KeySpec* spec = find_deck_key(path);
  if (!spec) throw std::logic_error("deck: no key '" + path + "' in the schema");
  const Slot& s = slots_[schema_index_of(spec)];
  return s.given ? s.origin : source_name_;
}

std::string Deck::path_relative_to_deck(const std::string& key_path) const {
  std::filesystem::path value = string(key_path);
  if (value.empty() || value.is_absolute()) return value.string();
  return (std::filesystem::path(source_name_).parent_path() / value).lexically_normal().string();
}

std::string Deck::canonical_value(const std::string& path) const {
  const KeySpec* spec = find_deck_key(path);
  if (!spec) throw std::logic_error("deck: no key '" + path + "' in the schema");
  return DeckLoader::flow_text(*spec, slots_[schema_index_of(spec)].value);
}

std::string Deck::resolved_yaml() const {
  std::ostringstream out;
  out << "# Resolved tfsph deck: every key with its effective value. Units are SI; [1] = dimensionless.\n";
  std::function<void(const std::string&, const std::string&)> emit = [&](const std::string& section,
                                                                          const std::string& indent) {
    for (const std::string& name : deck_section_children(section)) {
      std::string path = join_path(section, name);
      if (section.empty() && path != deck_section_children("").front()) out << "\n";
      if (is_deck_section(path)) {
        out << indent << "# " << deck_section_description(path) << "\n" << indent << name << ":\n";
        emit(path, indent + "  ");
        continue;
      }
      const KeySpec& spec = *find_deck_key(path);
      out << indent << "# " << spec.description << (spec.unit.empty() ? "" : " [" + spec.unit + "]");
      if (spec.type == ValueType::table) {
        std::vector<std::string> columns;
        for (const KeySpec& c : spec.columns) columns.push_back(c.path + (c.unit.empty() ? "" : " [" + c.unit + "]"));
        out << "; each entry: " << join(columns, ", ");
      }
      out << "\n";
      const DeckValue& value = slots_[schema_index_of(&spec)].value;
      if (spec.type == ValueType::table && !std::get<std::vector<DeckTable>>(value).empty()) {
        out << indent << name << ":\n";
        for (const DeckTable& row : std::get<std::vector<DeckTable>>(value))
          out << indent << "  - " << DeckLoader::table_entry_text(spec, row) << "\n";
      } else if (spec.type == ValueType::free_map && !std::get<PetscEntries>(value).empty()) {
        out << indent << name << ":\n";
        for (const auto& [option, text] : std::get<PetscEntries>(value))
          out << indent << "  " << quoted(option) << ": " << quoted(text) << "\n";
      } else {
        out << indent << name << ": " << DeckLoader::flow_text(spec, value) << "\n";
      }
    }
  };
  emit("", "");
  return out.str();
}

std::string Deck::physics_hash() const {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (const KeySpec& spec : deck_schema()) {
    if (spec.role != Role::physics) continue;
    for (unsigned char c : spec.path + "=" + DeckLoader::flow_text(spec, slots_[schema_index_of(&spec)].value) + "\n") {
      hash ^= c;
      hash *= 1099511628211ull;  // FNV-1a 64 prime
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::vector<std::string> Deck::physics_differences(const Deck& other) const {
  std::vector<std::string> paths;
  for (const KeySpec& spec : deck_schema())
    if (spec.role == Role::physics && canonical_value(spec.path) != other.canonical_value(spec.path))
      paths.push_back(spec.path);
  return paths;
}

bool operator==(const Deck& a, const Deck& b) {
  for (const KeySpec& spec : deck_schema())
    if (a.canonical_value(spec.path) != b.canonical_value(spec.path)) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
const DeckValue& DeckTable::get(const std::string& name, ValueType type) const {
  for (size_t c = 0; c < spec_->columns.size(); ++c) {
    const KeySpec& column = spec_->columns[c];
    if (column.path != name) continue;
    if (!type_matches(column.type, type))
      throw std::logic_error("deck: '" + spec_->path + "." + name + "' is a " + value_type_name(column.type) + ", not a " +
                             value_type_name(type));
    return values_[c];
  }
  throw std::logic_error("deck: table '" + spec_->path + "' has no key '" + name + "'");
}

double DeckTable::real(const std::string& name) const { return std::get<double>(get(name, ValueType::real)); }
long long DeckTable::integer(const std::string& name) const {
  return std::get<long long>(get(name, ValueType::integer));
}
bool DeckTable::boolean(const std::string& name) const { return std::get<bool>(get(name, ValueType::boolean)); }
std::string DeckTable::string(const std::string& name) const {
  return std::get<std::string>(get(name, ValueType::string));
}
Vector3 DeckTable::vector3(const std::string& name) const { return std::get<Vector3>(get(name, ValueType::vector3)); }
std::vector<std::string> DeckTable::strings(const std::string& name) const {
  return std::get<std::vector<std::string>>(get(name, ValueType::strings));
}
bool DeckTable::is_set(const std::string& name) const {
  for (size_t c = 0; c < spec_->columns.size(); ++c)
    if (spec_->columns[c].path == name) return given_[c];
  throw std::logic_error("deck: table '" + spec_->path + "' has no key '" + name + "'");
}

}  // namespace tfsph
