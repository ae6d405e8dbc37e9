// Full-size curvature validation (paper Appendix B, Fig. 16), driven by tools/validate_curvature.py:
//   curvature_validation --surface sphere|torus|trig [--n 10000] [--kernel-radius 4] [--seed 1]
//       [--min-normal-dot 0.2] [--scheme fit|normalised|paper] [--metric] [--exact-normals] [--jitter J]
//       [--csv out.csv]
// Prints one summary line of key=value pairs; --csv writes x,y,z,kappa_exact,kappa_numeric,interior.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

#include "core/error.hpp"
#include "curvature_pipeline.hpp"

namespace {

[[noreturn]] void usage(const std::string& message) {
  std::cerr << "curvature_validation: " << message << "\n"
            << "usage: curvature_validation --surface sphere|torus|trig [--n N] [--kernel-radius K] [--seed S]\n"
            << "       [--min-normal-dot D] [--scheme fit|normalised|paper] [--metric] [--exact-normals] [--jitter J]\n"
            << "       [--csv FILE]\n";
  std::exit(tfsph::kExitUsage);
}

double number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0') usage("bad number '" + std::string(text) + "' for " + flag);
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tfsph;
  validation::CurvatureCase c;
  std::string csv;
  bool surface_given = false;
  for (int a = 1; a < argc; ++a) {
    const std::string flag = argv[a];
    auto value = [&]() -> const char* {
      if (a + 1 >= argc) usage(flag + " needs a value");
      return argv[++a];
    };
    try {
      if (flag == "--surface") {
        c.surface = parse_analytic_surface(value());
        surface_given = true;
      } else if (flag == "--n") {
        const double n = number(flag, value());
        if (!(n >= 10 && n <= 1e7)) usage("--n must be between 10 and 10^7");
        c.n = static_cast<size_t>(n);
      } else if (flag == "--kernel-radius") {
        c.kernel_radius = number(flag, value());
        if (!(c.kernel_radius >= 1 && c.kernel_radius <= 20)) usage("--kernel-radius must be between 1 and 20");
      } else if (flag == "--seed") {
        c.seed = static_cast<std::uint64_t>(number(flag, value()));
      } else if (flag == "--min-normal-dot") {
        c.min_normal_dot = number(flag, value());
      } else if (flag == "--scheme") {
        c.options.scheme = parse_curvature_scheme(value());
      } else if (flag == "--metric") {
        c.options.metric = true;
      } else if (flag == "--jitter") {
        c.normal_jitter = number(flag, value());
      } else if (flag == "--exact-normals") {
        c.exact_normals = true;
      } else if (flag == "--csv") {
        csv = value();
      } else {
        usage("unknown option " + flag);
      }
    } catch (const Error& e) {
      usage(e.what());
    }
  }
  if (!surface_given) usage("--surface is required");
  try {
    const validation::CurvatureResult r = validation::run_curvature_case(c);
    std::cout << std::setprecision(6) << "surface=" << analytic_surface_name(c.surface) << " n=" << c.n
              << " scheme=" << curvature_scheme_name(c.options.scheme) << " metric=" << c.options.metric
              << " exact_normals=" << c.exact_normals << " jitter=" << c.normal_jitter << " kernel_radius=" << c.kernel_radius << " seed=" << c.seed << " spacing=" << r.spacing
              << " support=" << r.support << " interior=" << r.n_interior << " neighbors=" << r.mean_neighbors
              << " mean_error=" << r.mean_error << " rms_error=" << r.rms_error << " max_error=" << r.max_abs_error
              << " max_kappa=" << r.max_abs_kappa << " rms_relative=" << r.rms_relative
              << " normal_rms_angle=" << r.normal_rms_angle << " h_rms_relative=" << r.h_rms_relative << "\n";
    if (!csv.empty()) {
      std::ofstream out(csv);
      if (!out) fail("cannot write " + csv);
      out << std::setprecision(10) << "x,y,z,kappa_exact,kappa_numeric,interior\n";
      for (size_t i = 0; i < r.points.size(); ++i)
        out << r.points.position[3 * i] << ',' << r.points.position[3 * i + 1] << ',' << r.points.position[3 * i + 2]
            << ',' << r.points.mean_curvature[i] << ',' << r.kappa[i] << ',' << int(r.interior[i]) << '\n';
      if (!out) fail("write error on " + csv);
    }
  } catch (const std::exception& e) {
    std::cerr << "curvature_validation: " << e.what() << "\n";
    return kExitError;
  }
  return kExitOk;
}
