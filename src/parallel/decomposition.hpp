#pragma once
// Recursive coordinate bisection (RCB) of space over the ranks, shared by both species.
// Every rank holds the whole cut tree, so "who owns this point" and "which ranks does this box
// touch" are local queries. Cuts are placed at the weighted median of the particles, with
// integer weights so the global sums, and hence the cuts, are exact and deterministic.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace tfsph {

struct Box {
  std::array<double, 3> lo, hi;
};

class Decomposition {
 public:
  // A single region holding all of space (valid before the first build).
  explicit Decomposition(MPI_Comm comm);

  // Collective. positions: 3 per local particle; weights: cost per particle (>= 1).
  void build(std::span<const double> positions, std::span<const std::uint64_t> weights);

  int owner(const double* x) const;
  // Ranks whose region intersects the closed box [lo, hi], ascending.
  void ranks_touching(const Box& box, std::vector<int>& ranks) const;
  // The region of a rank (unbounded sides are +-infinity).
  Box region(int rank) const;

  int rank() const { return rank_; }
  int size() const { return size_; }
  MPI_Comm comm() const { return comm_; }
  int builds() const { return builds_; }

 private:
  struct Node {
    int rank_lo = 0, rank_hi = 1;  // ranks [lo, hi) live below this node
    int axis = -1;                 // -1: leaf (rank_hi == rank_lo + 1)
    double cut = 0;                // x[axis] < cut goes left
    int left = -1, right = -1;
  };
  int build_node(int rank_lo, int rank_hi, std::vector<std::uint32_t>& members, std::span<const double> positions,
                 std::span<const std::uint64_t> weights);
  void touch(int node, const Box& box, std::vector<int>& ranks) const;

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  int builds_ = 0;
  std::vector<Node> nodes_;
};

}  // namespace tfsph
