#include "kernels/kernel_kind.hpp"

#include "core/error.hpp"
#include "kernels/kernels2d.hpp"
#include "kernels/kernels3d.hpp"

namespace tfsph::kernels {

KernelKind parse_kernel_kind(std::string_view name) {
  if (name == "quintic") return KernelKind::kQuintic;
  if (name == "spiky") return KernelKind::kSpiky;
  if (name == "poly6") return KernelKind::kPoly6;
  fail("unknown kernel '" + std::string(name) + "': expected one of quintic, spiky, poly6");
}

std::string kernel_name(KernelKind kind) {
  switch (kind) {
    case KernelKind::kQuintic: return "quintic";
    case KernelKind::kSpiky: return "spiky";
    case KernelKind::kPoly6: return "poly6";
  }
  return "?";
}

double value2d(KernelKind kind, double r, double H) {
  switch (kind) {
    case KernelKind::kQuintic: return quintic2d(r, H);
    case KernelKind::kSpiky: return spiky2d(r, H);
    case KernelKind::kPoly6: return poly6_2d(r, H);
  }
  return 0.0;
}

double derivative2d(KernelKind kind, double r, double H) {
  switch (kind) {
    case KernelKind::kQuintic: return quintic2d_derivative(r, H);
    case KernelKind::kSpiky: return spiky2d_derivative(r, H);
    case KernelKind::kPoly6: return poly6_2d_derivative(r, H);
  }
  return 0.0;
}

double value3d(KernelKind kind, double r, double H) {
  switch (kind) {
    case KernelKind::kQuintic: return quintic3d(r, H);
    case KernelKind::kSpiky: return spiky3d(r, H);
    case KernelKind::kPoly6: return poly6_3d(r, H);
  }
  return 0.0;
}

double derivative3d(KernelKind kind, double r, double H) {
  switch (kind) {
    case KernelKind::kQuintic: return quintic3d_derivative(r, H);
    case KernelKind::kSpiky: return spiky3d_derivative(r, H);
    case KernelKind::kPoly6: return poly6_3d_derivative(r, H);
  }
  return 0.0;
}

}  // namespace tfsph::kernels
