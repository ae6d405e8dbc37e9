#include "parallel/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfsph {

Decomposition::Decomposition(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
  // Before the first build there are no particles: every cut lies at +infinity, so rank 0 owns
  // all of space (collective, like build()).
  std::vector<std::uint32_t> none;
  build_node(0, size_, none, {}, {});
}

void Decomposition::build(std::span<const double> positions, std::span<const std::uint64_t> weights) {
  nodes_.clear();
  std::vector<std::uint32_t> members(weights.size());
  for (size_t i = 0; i < members.size(); ++i) members[i] = static_cast<std::uint32_t>(i);
  build_node(0, size_, members, positions, weights);
  ++builds_;
}

int Decomposition::build_node(int rank_lo, int rank_hi, std::vector<std::uint32_t>& members,
                              std::span<const double> positions, std::span<const std::uint64_t> weights) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{rank_lo, rank_hi, -1, 0, -1, -1});
  if (rank_hi - rank_lo == 1) return index;

  // Global bounding box and total weight of this node's particles (every rank takes part).
  double extent[6];
  for (int k = 0; k < 3; ++k) {
    extent[k] = std::numeric_limits<double>::infinity();
    extent[3 + k] = std::numeric_limits<double>::infinity();  // stores -max
  }
  std::uint64_t total = 0;
  for (std::uint32_t p : members) {
    for (int k = 0; k < 3; ++k) {
      extent[k] = std::min(extent[k], positions[3 * p + k]);
      extent[3 + k] = std::min(extent[3 + k], -positions[3 * p + k]);
    }
    total += weights[p];
  }
  MPI_Allreduce(MPI_IN_PLACE, extent, 6, MPI_DOUBLE, MPI_MIN, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_UINT64_T, MPI_SUM, comm_);

  const int rank_mid = rank_lo + (rank_hi - rank_lo) / 2;
  int axis = 0;
  double cut = std::numeric_limits<double>::infinity();  // no particles: all space goes left
  if (total > 0) {
    double longest = -1;
    for (int k = 0; k < 3; ++k) {
      double length = -extent[3 + k] - extent[k];
      if (length > longest) longest = length, axis = k;
    }
    // Weighted median by bisection on the cut coordinate; weights are integers, so the
    // global sums are exact and every rank takes the same decisions.
    const long double target = static_cast<long double>(total) * (rank_mid - rank_lo) / (rank_hi - rank_lo);
    double lo = extent[axis], hi = -extent[3 + axis];
    if (hi <= lo) {
      cut = lo;
    } else {
      for (int iteration = 0; iteration < 60 && hi > lo; ++iteration) {
        double mid = lo + 0.5 * (hi - lo);
        if (mid <= lo || mid >= hi) break;
        std::uint64_t below = 0;
        for (std::uint32_t p : members)
          if (positions[3 * p + axis] < mid) below += weights[p];
        MPI_Allreduce(MPI_IN_PLACE, &below, 1, MPI_UINT64_T, MPI_SUM, comm_);
        if (static_cast<long double>(below) < target) lo = mid; else hi = mid;
      }
      cut = hi;
    }
  }
  nodes_[static_cast<size_t>(index)].axis = axis;
  nodes_[static_cast<size_t>(index)].cut = cut;

  std::vector<std::uint32_t> left_members, right_members;
  for (std::uint32_t p : members) (positions[3 * p + axis] < cut ? left_members : right_members).push_back(p);
  members.clear();
  members.shrink_to_fit();
  int left = build_node(rank_lo, rank_mid, left_members, positions, weights);
  int right = build_node(rank_mid, rank_hi, right_members, positions, weights);
  nodes_[static_cast<size_t>(index)].left = left;
  nodes_[static_cast<size_t>(index)].right = right;
  return index;
}

int Decomposition::owner(const double* x) const {
  int node = 0;
  while (nodes_[static_cast<size_t>(node)].axis >= 0) {
    const Node& n = nodes_[static_cast<size_t>(node)];
    node = x[n.axis] < n.cut ? n.left : n.right;
  }
  return nodes_[static_cast<size_t>(node)].rank_lo;
}

void Decomposition::touch(int node, const Box& box, std::vector<int>& ranks) const {
  const Node& n = nodes_[static_cast<size_t>(node)];
  if (n.axis < 0) {
    ranks.push_back(n.rank_lo);
    return;
  }
  if (box.lo[n.axis] < n.cut) touch(n.left, box, ranks);
  if (box.hi[n.axis] >= n.cut) touch(n.right, box, ranks);
}

void Decomposition::ranks_touching(const Box& box, std::vector<int>& ranks) const {
  ranks.clear();
  touch(0, box, ranks);  // depth-first left-to-right visits ranks in ascending order
}

Box Decomposition::region(int rank) const {
  const double inf = std::numeric_limits<double>::infinity();
  Box b{{-inf, -inf, -inf}, {inf, inf, inf}};
  int node = 0;
  while (nodes_[static_cast<size_t>(node)].axis >= 0) {
    const Node& n = nodes_[static_cast<size_t>(node)];
    if (rank < nodes_[static_cast<size_t>(n.left)].rank_hi) {
      b.hi[n.axis] = std::min(b.hi[n.axis], n.cut);
      node = n.left;
    } else {
      b.lo[n.axis] = std::max(b.lo[n.axis], n.cut);
      node = n.right;
    }
  }
  return b;
}

}  // namespace tfsph
