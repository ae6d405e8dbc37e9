#pragma once
// The one declaration of a species' particle fields. Every consumer (ghost exchange, migration,
// checkpoint, frame output, diagnostics) iterates this registry, so a new field is one line in
// the module that owns it.
#include <cstdint>
#include <string>
#include <vector>

namespace tfsph {

enum FieldFlags : unsigned {
  kGhosted = 1u << 0,       // may be brought up to date on ghosts (forward exchange)
  kCheckpointed = 1u << 1,  // evolving state: written to and read from checkpoints (float64)
  kOutput = 1u << 2,        // may be written to frame files (float32 by default)
  kMigrated = 1u << 3,      // travels with the particle when it changes owner
};

// Evolving state travels, is checkpointed and may be shown; scratch fields are recomputed.
inline constexpr unsigned kStateField = kGhosted | kCheckpointed | kOutput | kMigrated;

struct FieldSpec {
  std::string name;         // e.g. "velocity"
  int components = 1;       // 1 scalar, 3 vector in world coordinates
  unsigned flags = 0;       // FieldFlags
  std::string unit;         // SI unit, "1" when dimensionless
  std::string description;  // one line, shown in output metadata and docs
  bool has(unsigned flag) const { return (flags & flag) == flag; }
};

using FieldId = int;

class FieldRegistry {
 public:
  // Declare a field. Declaring the same name twice with the same shape returns the same id;
  // with a different shape it is a programming error (throws std::logic_error).
  FieldId declare(const FieldSpec& spec);
  FieldId find(const std::string& name) const;  // -1 when absent
  FieldId require(const std::string& name) const;  // throws tfsph::Error when absent
  const FieldSpec& spec(FieldId id) const { return specs_.at(static_cast<size_t>(id)); }
  int size() const { return static_cast<int>(specs_.size()); }
  std::vector<FieldId> with(unsigned flags) const;
  const std::vector<FieldSpec>& specs() const { return specs_; }

 private:
  std::vector<FieldSpec> specs_;
};

}  // namespace tfsph
