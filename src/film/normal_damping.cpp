#include "film/normal_damping.hpp"

namespace tfsph {

void add_normal_damping(size_t n_owned, double rate, const double* normal, const double* velocity,
                        const double* boundary, double* acceleration) {
  if (rate == 0.0) return;
  for (size_t i = 0; i < n_owned; ++i) {
    if (boundary != nullptr && boundary[i] != 0.0) continue;
    const double* n = normal + 3 * i;
    const double* u = velocity + 3 * i;
    const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] -= rate * un * n[k];
  }
}

}  // namespace tfsph
