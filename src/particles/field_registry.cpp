#include "particles/field_registry.hpp"

#include <stdexcept>

#include "core/error.hpp"

namespace tfsph {

FieldId FieldRegistry::declare(const FieldSpec& spec) {
  if (find_computed(spec.name).index >= 0)
    throw std::logic_error("field '" + spec.name + "' declared both stored and computed on output");
  FieldId existing = find(spec.name);
  if (existing >= 0) {
    const FieldSpec& old = specs_[static_cast<size_t>(existing)];
    if (old.components != spec.components || old.flags != spec.flags)
      throw std::logic_error("field '" + spec.name + "' declared twice with different shape or flags");
    return existing;
  }
  specs_.push_back(spec);
  return static_cast<FieldId>(specs_.size() - 1);
}

FieldId FieldRegistry::find(const std::string& name) const {
  for (size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return static_cast<FieldId>(i);
  return -1;
}

FieldId FieldRegistry::require(const std::string& name) const {
  FieldId id = find(name);
  if (id < 0) fail("no particle field named '" + name + "'");
  return id;
}

std::vector<FieldId> FieldRegistry::with(unsigned flags) const {
  std::vector<FieldId> ids;
  for (size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].has(flags)) ids.push_back(static_cast<FieldId>(i));
  return ids;
}

ComputedFieldId FieldRegistry::declare_computed(const FieldSpec& spec, FieldCompute compute) {
  if (spec.flags != kOutput)
    throw std::logic_error("computed field '" + spec.name + "' must have exactly the kOutput flag");
  if (find(spec.name) >= 0) throw std::logic_error("field '" + spec.name + "' declared both stored and computed on output");
  ComputedFieldId existing = find_computed(spec.name);
  if (existing.index >= 0) {
    ComputedField& old = computed_[static_cast<size_t>(existing.index)];
    if (old.spec.components != spec.components)
      throw std::logic_error("computed field '" + spec.name + "' declared twice with different shape");
    if (compute) old.compute = std::move(compute);
    return existing;
  }
  computed_.push_back({spec, std::move(compute)});
  return ComputedFieldId{static_cast<int>(computed_.size() - 1)};
}

void FieldRegistry::set_compute(ComputedFieldId id, FieldCompute compute) {
  computed_.at(static_cast<size_t>(id.index)).compute = std::move(compute);
}

ComputedFieldId FieldRegistry::find_computed(const std::string& name) const {
  for (size_t i = 0; i < computed_.size(); ++i)
    if (computed_[i].spec.name == name) return ComputedFieldId{static_cast<int>(i)};
  return ComputedFieldId{};
}

}  // namespace tfsph
