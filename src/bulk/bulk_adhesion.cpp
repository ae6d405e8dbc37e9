#include "bulk/bulk_adhesion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bulk/bulk_kernels.hpp"
#include "core/error.hpp"

namespace tfsph {

namespace bulk {

double akinci_adhesion_kernel(double r, double H) {
  if (!(2.0 * r > H) || r > H) return 0.0;
  const double q = -4.0 * r * r / H + 6.0 * r - 2.0 * H;
  return q > 0.0 ? 0.007 / std::pow(H, 3.25) * std::pow(q, 0.25) : 0.0;
}

// 2π σ H² ∫_0^1 w(q) q dq with σ = 8/(π H³), ∫ = 0.06875 + 0.01875 (the two spline pieces).
double plane_kernel_integral(double H) { return 1.4 / H; }
// 2 σ H ∫_0^1 w(q) dq, ∫ = 0.34375 + 0.03125.
double line_kernel_integral(double H) { return 6.0 / (std::numbers::pi * H * H); }

}  // namespace bulk

namespace {

constexpr int kTableIntervals = 256;
constexpr int kLineCells = 4000;  // midpoint cells in r or t: ~1e-5 relative against A's quarter-power ends
constexpr int kSurfaceCells = 128;  // per direction (ψ and t) on a cylinder

// Plane: g(φ) = 2π φ/w_s ∫_{max(φ,H/2)}^H A(r) dr.
double plane_g(double phi, double H) {
  const double lo = std::max(phi, 0.5 * H);
  if (lo >= H || phi <= 0.0) return 0.0;
  const double dr = (H - lo) / kLineCells;
  double sum = 0.0;
  for (int c = 0; c < kLineCells; ++c) sum += bulk::akinci_adhesion_kernel(lo + (c + 0.5) * dr, H);
  return 2.0 * std::numbers::pi * phi / bulk::plane_kernel_integral(H) * sum * dr;
}

// Line (zero-radius wire): g(φ) = 2φ/w_l ∫_0^{√(H²−φ²)} A(r)/r dt, r² = φ² + t².
double line_g(double phi, double H) {
  if (phi <= 0.0 || phi >= H) return 0.0;
  const double t_max = std::sqrt(H * H - phi * phi), dt = t_max / kLineCells;
  double sum = 0.0;
  for (int c = 0; c < kLineCells; ++c) {
    const double t = (c + 0.5) * dt, r = std::sqrt(phi * phi + t * t);
    sum += bulk::akinci_adhesion_kernel(r, H) / r;
  }
  return 2.0 * phi / bulk::line_kernel_integral(H) * sum * dt;
}

// ∫ f(ψ, t) a dψ dt over the part of the cylinder of radius a within H of a point at distance D
// from its axis (ψ = 0 towards the point), f(planar², cos ψ, t) — symmetric in ±ψ and ±t, so a
// quarter of the range, times 4.
template <class F>
double cylinder_integral(double D, double a, double H, F f) {
  const double c_min = std::clamp((D * D + a * a - H * H) / (2.0 * D * a), -1.0, 1.0);
  if (c_min >= 1.0) return 0.0;
  const double psi_max = std::acos(c_min), d_psi = psi_max / kSurfaceCells;
  double sum = 0.0;
  for (int ip = 0; ip < kSurfaceCells; ++ip) {
    const double c = std::cos((ip + 0.5) * d_psi);
    const double planar2 = D * D + a * a - 2.0 * D * a * c;
    if (planar2 >= H * H) continue;
    const double t_max = std::sqrt(H * H - planar2), dt = t_max / kSurfaceCells;
    double row = 0.0;
    for (int it = 0; it < kSurfaceCells; ++it) {
      const double t = (it + 0.5) * dt;
      row += f(planar2 + t * t, c);
    }
    sum += row * dt;
  }
  return 4.0 * sum * d_psi * a;
}

// Cylinder (wire of radius a > 0): g(φ) = ∫_S A(r)(D − a cos ψ)/r dA / w_s, D = a + φ.
double cylinder_g(double phi, double a, double H) {
  const double D = a + std::max(phi, 0.0);
  const double w = cylinder_integral(a, a, H, [H](double r2, double) { return bulk::cubic_spline3d(std::sqrt(r2), H); });
  const double pull = cylinder_integral(D, a, H, [D, a, H](double r2, double c) {
    const double r = std::sqrt(r2);
    return bulk::akinci_adhesion_kernel(r, H) * (D - a * c) / r;
  });
  return w > 0.0 ? pull / w : 0.0;
}

}  // namespace

SolidAdhesionTable::SolidAdhesionTable(const ImplicitSolid& solid, double H) : H_(H), g_(kTableIntervals + 1, 0.0) {
  if (!(H > 0.0 && std::isfinite(H))) fail("adhesion table: the bulk support radius must be > 0");
  const bool wire = solid.type == SolidType::kCircularRim || solid.type == SolidType::kSquareFrame;
  for (int k = 0; k <= kTableIntervals; ++k) {
    const double phi = H * k / kTableIntervals;
    double g = 0.0;
    if (!wire)
      g = plane_g(phi, H);
    else if (solid.wire_radius > 0.0)
      g = cylinder_g(phi, solid.wire_radius, H);
    else
      g = line_g(phi, H);
    g_[static_cast<size_t>(k)] = g;
  }
  g_.back() = 0.0;  // exactly zero at the support's edge
}

double SolidAdhesionTable::operator()(double phi) const {
  if (!(phi < H_)) return 0.0;
  const double u = std::max(phi, 0.0) / H_ * kTableIntervals;
  const auto k = std::min(static_cast<size_t>(u), static_cast<size_t>(kTableIntervals - 1));
  const double f = u - static_cast<double>(k);
  return (1.0 - f) * g_[k] + f * g_[k + 1];
}

std::vector<SolidAdhesionTable> make_adhesion_tables(const std::vector<ImplicitSolid>& solids, double H) {
  std::vector<SolidAdhesionTable> tables;
  tables.reserve(solids.size());
  for (const ImplicitSolid& s : solids) tables.emplace_back(s, H);
  return tables;
}

std::vector<std::string> adhesion_warnings(const std::vector<ImplicitSolid>& solids, double H) {
  std::vector<std::string> out;
  for (const ImplicitSolid& s : solids) {
    if (s.type == SolidType::kPlane || !(s.radius < 10.0 * H)) continue;
    const char* model = s.type == SolidType::kTube ? "its tangent plane"
                        : s.type == SolidType::kCircularRim ? "a straight wire"
                                                            : "the nearest side alone";
    std::ostringstream m;
    m << "bulk.adhesion: " << s.name << " has radius " << s.radius << " m < 10 × the bulk support H = " << H
      << " m; its adhesion is modelled by " << model << ", which is coarse at this curvature";
    out.push_back(m.str());
  }
  return out;
}

void add_solid_adhesion(size_t n, const double* x, const std::vector<ImplicitSolid>& solids,
                        const std::vector<SolidAdhesionTable>& tables, double time, double coefficient,
                        double* acceleration) {
  if (coefficient == 0.0 || solids.empty()) return;
  if (tables.size() != solids.size()) throw std::logic_error("add_solid_adhesion: one table per solid");
  for (size_t i = 0; i < n; ++i) {
    for (size_t s = 0; s < solids.size(); ++s) {
      const SolidDistance d = solid_distance(solids[s], &x[3 * i], time);
      const double g = tables[s](d.phi);
      if (g == 0.0) continue;
      for (int k = 0; k < 3; ++k) acceleration[3 * i + k] -= coefficient * g * d.normal[k];
    }
  }
}

}  // namespace tfsph
