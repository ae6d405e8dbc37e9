#pragma once
// The one declaration of a species' particle fields. Every consumer (ghost exchange, migration,
// checkpoint, frame output, diagnostics) iterates this registry, so a new field is one line in
// the module that owns it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tfsph {

class ParticleSet;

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

// An output field computed from the stored fields while a frame is written: it has no
// per-particle storage (the memory per particle), so it is not a FieldId and ParticleSet has no
// array for it. compute(set, first, count, out) fills out[0, count × components) for the owned
// particles first .. first + count − 1.
struct ComputedFieldId {
  int index = -1;
  bool operator==(const ComputedFieldId&) const = default;
};
using FieldCompute = std::function<void(const ParticleSet&, std::size_t first, std::size_t count, double* out)>;
struct ComputedField {
  FieldSpec spec;  // flags exactly kOutput
  FieldCompute compute;
};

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

  // Computed output fields (see ComputedField); their names share the namespace of the stored
  // fields. Declaring the same name twice with the same shape returns the same id (a non-empty
  // compute replaces the old one); flags other than kOutput, or a stored field of that name, is a
  // programming error (std::logic_error). The compute may be attached later (set_compute), e.g.
  // by a physics that owns the colour settings; the frame writer refuses a field without one.
  ComputedFieldId declare_computed(const FieldSpec& spec, FieldCompute compute = {});
  void set_compute(ComputedFieldId id, FieldCompute compute);
  ComputedFieldId find_computed(const std::string& name) const;  // index -1 when absent
  const ComputedField& computed(ComputedFieldId id) const { return computed_.at(static_cast<size_t>(id.index)); }
  const std::vector<ComputedField>& computed() const { return computed_; }

 private:
  std::vector<FieldSpec> specs_;
  std::vector<ComputedField> computed_;
};

}  // namespace tfsph
