#include "particles/field_registry.hpp"

#include <stdexcept>

#include "core/error.hpp"

namespace tfsph {

FieldId FieldRegistry::declare(const FieldSpec& spec) {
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

}  // namespace tfsph
