#pragma once
// Friends-of-friends pieces of a set of bulk particles, for the tests that watch a patch tear.
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace tfsph::testing {

// x holds (x, y, z) per particle. Two particles closer than `linking` are in the same piece. The
// piece index of each particle, pieces numbered in the order of their first particle.
inline std::vector<size_t> piece_labels(const std::vector<double>& x, double linking) {
  const size_t n = x.size() / 3;
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), size_t{0});
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (std::hypot(x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1], x[3 * i + 2] - x[3 * j + 2]) < linking)
        parent[root(i)] = root(j);
  std::vector<size_t> label(n), index(n, n);
  size_t pieces = 0;
  for (size_t i = 0; i < n; ++i) {
    const size_t r = root(i);
    if (index[r] == n) index[r] = pieces++;
    label[i] = index[r];
  }
  return label;
}

}  // namespace tfsph::testing
