#pragma once
// Structure-of-arrays storage for one species. Owned particles come first (indices
// [0, n_owned)), then ghosts ([n_owned, n_total)). Every field is an array of doubles with
// `components` values per particle; ids are 64-bit and global.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "particles/field_registry.hpp"

namespace tfsph {

enum class Species : int { kFilm = 0, kBulk = 1 };
const char* species_name(Species s);

class ParticleSet {
 public:
  ParticleSet(Species species, FieldRegistry registry);

  Species species() const { return species_; }
  const FieldRegistry& fields() const { return registry_; }

  size_t n_owned() const { return n_owned_; }
  size_t n_ghost() const { return id_.size() - n_owned_; }
  size_t n_total() const { return id_.size(); }

  // Field access by id: a span over all particles (owned and ghosts).
  std::span<double> field(FieldId f) { return data_[static_cast<size_t>(f)]; }
  std::span<const double> field(FieldId f) const { return data_[static_cast<size_t>(f)]; }
  double* data(FieldId f) { return data_[static_cast<size_t>(f)].data(); }
  const double* data(FieldId f) const { return data_[static_cast<size_t>(f)].data(); }
  std::span<double> field(const std::string& name) { return field(registry_.require(name)); }

  std::span<std::uint64_t> ids() { return id_; }
  std::span<const std::uint64_t> ids() const { return id_; }

  // Owned particles: drop ghosts, then resize (new particles are zero-initialised).
  void resize_owned(size_t n);
  // Make room for n particles in every field (no copying growth when a scene adds its
  // particles one at a time: the set-up peak memory).
  void reserve(size_t n);
  // Append one owned particle (ghosts must have been dropped); returns its index.
  size_t add_owned(std::uint64_t id);
  // Ghosts: keep the owned particles and make room for n ghosts after them.
  void resize_ghosts(size_t n);
  void drop_ghosts() { resize_ghosts(0); }
  // Keep only the owned particles for which keep[i] is true, in order.
  void compact_owned(const std::vector<char>& keep);
  // Reorder owned particles: new index k holds old particle order[k].
  void permute_owned(const std::vector<size_t>& order);

  // Bytes held by the field arrays and ids (for the memory report).
  size_t bytes() const;

 private:
  void resize_all(size_t n_total);
  Species species_;
  FieldRegistry registry_;
  std::vector<std::vector<double>> data_;
  std::vector<std::uint64_t> id_;
  size_t n_owned_ = 0;
};

}  // namespace tfsph
