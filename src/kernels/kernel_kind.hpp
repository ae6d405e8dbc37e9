#pragma once
// Kernels chosen by name at run time (deck keys), dispatching to the inline forms of
// kernels2d.hpp / kernels3d.hpp. Hot loops should call those directly.
#include <string>
#include <string_view>

namespace tfsph::kernels {

enum class KernelKind { kQuintic, kSpiky, kPoly6 };

// "quintic", "spiky" or "poly6"; anything else throws tfsph::Error listing the valid names.
KernelKind parse_kernel_kind(std::string_view name);
std::string kernel_name(KernelKind kind);

double value2d(KernelKind kind, double r, double H);
double derivative2d(KernelKind kind, double r, double H);
double value3d(KernelKind kind, double r, double H);
double derivative3d(KernelKind kind, double r, double H);

}  // namespace tfsph::kernels
