#pragma once
// Shared helpers for the io tests: particle sets with values every rank can regenerate from the
// id, scratch directories per rank count, and "same error on every rank" checks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "particles/particle_set.hpp"

namespace tfsph::test {

inline int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}
inline int size_of(MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  return size;
}

inline FieldRegistry film_registry() {
  FieldRegistry r;
  r.declare({"position", 3, kStateField, "m", "particle position"});
  r.declare({"velocity", 3, kStateField, "m/s", "velocity"});
  r.declare({"half_thickness", 1, kStateField, "m", "numerical half thickness h"});
  r.declare({"surfactant", 1, kStateField, "1", "surfactant concentration"});
  r.declare({"pressure_scratch", 1, kGhosted, "Pa", "recomputed every step"});
  r.declare({"colour", 3, kOutput, "1", "interference colour (sRGB)"});
  return r;
}

inline FieldRegistry bulk_registry() {
  FieldRegistry r;
  r.declare({"position", 3, kStateField, "m", "particle position"});
  r.declare({"velocity", 3, kStateField, "m/s", "velocity"});
  r.declare({"density", 1, kStateField, "kg/m^3", "density"});
  return r;
}

// The value of component k of field `field` for particle `id`: a spread of magnitudes and the
// awkward doubles (signed zero, subnormals, huge values), so bitwise round trips are tested.
inline double known_value(std::uint64_t id, int field, int k) {
  switch ((id + static_cast<std::uint64_t>(3 * field + k)) % 9) {
    case 0: return -0.0;
    case 1: return std::numeric_limits<double>::denorm_min() * static_cast<double>(id % 1000 + 1);
    case 2: return 1.0e300 * static_cast<double>(k + 1);
    case 3: return -1.0 / 3.0 - static_cast<double>(id);
    default:
      return std::sin(0.1 * static_cast<double>(id) + 1.3 * field + 0.7 * k) *
             std::pow(10.0, static_cast<double>(id % 13) - 6.0);
  }
}

// Global id of the k-th particle of a species: sparse and not starting at zero.
inline std::uint64_t species_id(Species s, std::uint64_t k) {
  return (s == Species::kFilm ? 1000 : 5000000000ULL) + 7 * k;
}

inline void fill_known(ParticleSet& set, std::size_t i) {
  const std::uint64_t id = set.ids()[i];
  for (int f = 0; f < set.fields().size(); ++f) {
    const int c = set.fields().spec(f).components;
    for (int k = 0; k < c; ++k) set.field(f)[i * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)] = known_value(id, f, k);
  }
}

// This rank's share of `total` particles of species s: an interleaved, reversed subset, and
// none on the last rank when there are several (an empty rank must work too). Ghosts with junk
// values are appended: they must never be written.
inline ParticleSet make_species(MPI_Comm comm, Species s, std::uint64_t total) {
  ParticleSet set(s, s == Species::kFilm ? film_registry() : bulk_registry());
  const int rank = rank_of(comm), size = size_of(comm);
  const int holders = size > 1 ? size - 1 : 1;
  std::vector<std::uint64_t> mine;
  for (std::uint64_t k = 0; k < total; ++k)
    if (static_cast<int>((k * 2654435761ULL) % static_cast<std::uint64_t>(holders)) == rank) mine.push_back(k);
  set.resize_owned(mine.size());
  for (std::size_t i = 0; i < mine.size(); ++i) {
    set.ids()[i] = species_id(s, mine[mine.size() - 1 - i]);
    fill_known(set, i);
  }
  set.resize_ghosts(4);
  for (std::size_t g = set.n_owned(); g < set.n_total(); ++g) {
    set.ids()[g] = 42 + g;
    for (int f = 0; f < set.fields().size(); ++f)
      for (int k = 0; k < set.fields().spec(f).components; ++k)
        set.field(f)[g * static_cast<std::size_t>(set.fields().spec(f).components) + static_cast<std::size_t>(k)] = 999.0;
  }
  return set;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A fresh directory for this test and rank count, under the build tree; created by rank 0.
inline std::string scratch_directory(MPI_Comm comm, const std::string& name) {
  const std::string path = std::string(TFSPH_IO_TEST_DIR) + "/np" + std::to_string(size_of(comm)) + "/" + name;
  if (rank_of(comm) == 0) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  MPI_Barrier(comm);
  return path;
}

// `body` must throw a tfsph::Error whose message contains `expected` on every rank.
inline void expect_error_everywhere(MPI_Comm comm, const std::function<void()>& body, const std::string& expected) {
  std::string message;
  bool threw = false;
  try {
    body();
  } catch (const Error& e) {
    threw = true;
    message = e.what();
  }
  EXPECT_TRUE(threw) << "expected an error containing: " << expected;
  if (threw) {
    EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message << "\nexpected: " << expected;
  }
  // Every rank reached here, so nothing is left waiting in a collective.
  MPI_Barrier(comm);
}

}  // namespace tfsph::test
