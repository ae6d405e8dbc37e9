#include "particles/particle_set.hpp"

#include <stdexcept>

namespace tfsph {

const char* species_name(Species s) { return s == Species::kFilm ? "film" : "bulk"; }

ParticleSet::ParticleSet(Species species, FieldRegistry registry)
    : species_(species), registry_(std::move(registry)), data_(static_cast<size_t>(registry_.size())) {}

void ParticleSet::resize_all(size_t n_total) {
  for (int f = 0; f < registry_.size(); ++f)
    data_[static_cast<size_t>(f)].resize(n_total * static_cast<size_t>(registry_.spec(f).components), 0.0);
  id_.resize(n_total, 0);
}

void ParticleSet::resize_owned(size_t n) {
  resize_all(n_owned_);  // drop ghosts
  resize_all(n);
  n_owned_ = n;
}

void ParticleSet::reserve(size_t n) {
  for (int f = 0; f < registry_.size(); ++f)
    data_[static_cast<size_t>(f)].reserve(n * static_cast<size_t>(registry_.spec(f).components));
  id_.reserve(n);
}

size_t ParticleSet::add_owned(std::uint64_t id) {
  if (n_ghost() != 0) throw std::logic_error("add_owned with ghosts present");
  resize_owned(n_owned_ + 1);
  id_[n_owned_ - 1] = id;
  return n_owned_ - 1;
}

void ParticleSet::resize_ghosts(size_t n) { resize_all(n_owned_ + n); }

void ParticleSet::compact_owned(const std::vector<char>& keep) {
  drop_ghosts();
  size_t out = 0;
  for (size_t i = 0; i < n_owned_; ++i) {
    if (!keep[i]) continue;
    if (out != i) {
      for (int f = 0; f < registry_.size(); ++f) {
        const size_t c = static_cast<size_t>(registry_.spec(f).components);
        auto& d = data_[static_cast<size_t>(f)];
        for (size_t k = 0; k < c; ++k) d[out * c + k] = d[i * c + k];
      }
      id_[out] = id_[i];
    }
    ++out;
  }
  n_owned_ = out;
  resize_all(out);
}

void ParticleSet::permute_owned(const std::vector<size_t>& order) {
  drop_ghosts();
  for (int f = 0; f < registry_.size(); ++f) {
    const size_t c = static_cast<size_t>(registry_.spec(f).components);
    auto& d = data_[static_cast<size_t>(f)];
    std::vector<double> tmp(d.size());
    for (size_t k = 0; k < order.size(); ++k)
      for (size_t j = 0; j < c; ++j) tmp[k * c + j] = d[order[k] * c + j];
    d.swap(tmp);
  }
  std::vector<std::uint64_t> tmp(order.size());
  for (size_t k = 0; k < order.size(); ++k) tmp[k] = id_[order[k]];
  id_.swap(tmp);
}

size_t ParticleSet::bytes() const {
  size_t b = id_.capacity() * sizeof(std::uint64_t);
  for (const auto& d : data_) b += d.capacity() * sizeof(double);
  return b;
}

}  // namespace tfsph
