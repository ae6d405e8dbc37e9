#include "io/interference_colour.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "io/cie_tables.hpp"

namespace tfsph {
namespace {

// Shortest text that reads back as v (so messages show "1.33", not "1.3300000000000001").
std::string number(double v) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, v);
  return std::string(text, result.ptr);
}

// D65 × (x̄, ȳ, z̄) / Σ D65·ȳ per wavelength sample: XYZ = Σ_λ R(λ) w(λ) (colour.md step 5).
struct SpectralWeights {
  std::array<double, cie::kSampleCount> x, y, z;
};

const SpectralWeights& spectral_weights() {
  static const SpectralWeights weights = [] {
    double white_y = 0.0;
    for (int k = 0; k < cie::kSampleCount; ++k) white_y += cie::kD65[k] * cie::kYBar[k];
    SpectralWeights w{};
    for (int k = 0; k < cie::kSampleCount; ++k) {
      w.x[k] = cie::kD65[k] * cie::kXBar[k] / white_y;
      w.y[k] = cie::kD65[k] * cie::kYBar[k] / white_y;
      w.z[k] = cie::kD65[k] * cie::kZBar[k] / white_y;
    }
    return w;
  }();
  return weights;
}

}  // namespace

void validate_colour_settings(const ColourSettings& s) {
  if (!std::isfinite(s.exposure) || s.exposure <= 0.0)
    fail("output.colour.exposure must be a positive number, got " + number(s.exposure));
  if (!std::isfinite(s.n_film) || s.n_film <= 0.0)
    fail("output.colour.n_film must be a positive refractive index, got " + number(s.n_film));
  if (!std::isfinite(s.n_out) || s.n_out <= 0.0)
    fail("output.colour.n_out must be a positive refractive index, got " + number(s.n_out));
  if (!std::isfinite(s.incidence_deg) || s.incidence_deg < 0.0 || s.incidence_deg >= 90.0)
    fail("output.colour.incidence_angle must be in [0, 90) degrees, got " + number(s.incidence_deg));
  const double sin_film = s.n_out * std::sin(s.incidence_deg * std::numbers::pi / 180.0) / s.n_film;
  if (sin_film >= 1.0)
    fail("output.colour.incidence_angle " + number(s.incidence_deg) +
         " degrees is at or beyond the critical angle for n_out = " + number(s.n_out) +
         ", n_film = " + number(s.n_film) + " (total internal reflection, no interference colour)");
}

ClipMode parse_clip_mode(std::string_view name) {
  if (name == "colorpy") return ClipMode::kColorPy;
  if (name == "clamp") return ClipMode::kClamp;
  fail("output.colour.clipping must be 'colorpy' or 'clamp', got '" + std::string(name) + "'");
}

std::string_view clip_mode_name(ClipMode mode) {
  return mode == ClipMode::kColorPy ? "colorpy" : "clamp";
}

FresnelCoefficients fresnel_outer_face(const ColourSettings& s) {
  validate_colour_settings(s);
  const double theta1 = s.incidence_deg * std::numbers::pi / 180.0;
  const double cos1 = std::cos(theta1);
  const double sin_film = s.n_out * std::sin(theta1) / s.n_film;
  const double cos2 = std::sqrt(1.0 - sin_film * sin_film);
  FresnelCoefficients f;
  f.cos_film = cos2;
  f.r_s = (s.n_out * cos1 - s.n_film * cos2) / (s.n_out * cos1 + s.n_film * cos2);
  f.r_p = (s.n_film * cos1 - s.n_out * cos2) / (s.n_film * cos1 + s.n_out * cos2);
  return f;
}

double airy_reflectance(double r, double round_trip_phase) {
  // |r(1 − e^{iδ})|² = 4r² sin²(δ/2) and |1 − r² e^{iδ}|² = (1 − r²)² + 4r² sin²(δ/2): the classic
  // Airy form F s²/(1 + F s²), written without 1 − cos δ so thin films keep their relative accuracy.
  const double half_sin = std::sin(0.5 * round_trip_phase);
  const double r2 = r * r;
  const double numerator = 4.0 * r2 * half_sin * half_sin;
  const double one_minus_r2 = 1.0 - r2;
  return numerator / (one_minus_r2 * one_minus_r2 + numerator);
}

double film_reflectance(double wavelength_nm, double thickness_nm, const ColourSettings& s,
                        Polarisation polarisation) {
  if (!std::isfinite(wavelength_nm) || wavelength_nm <= 0.0)
    fail("film_reflectance: wavelength must be positive, got " + number(wavelength_nm) + " nm");
  if (!std::isfinite(thickness_nm) || thickness_nm < 0.0)
    fail("film_reflectance: film thickness must be finite and non-negative, got " + number(thickness_nm) + " nm");
  const FresnelCoefficients f = fresnel_outer_face(s);
  const double delta = 4.0 * std::numbers::pi * s.n_film * thickness_nm * f.cos_film / wavelength_nm;
  switch (polarisation) {
    case Polarisation::kS: return airy_reflectance(f.r_s, delta);
    case Polarisation::kP: return airy_reflectance(f.r_p, delta);
    case Polarisation::kUnpolarised: break;
  }
  return 0.5 * (airy_reflectance(f.r_s, delta) + airy_reflectance(f.r_p, delta));
}

Xyz xyz_from_reflectance(std::span<const double, cie::kSampleCount> reflectance) {
  const SpectralWeights& w = spectral_weights();
  Xyz xyz;
  for (int k = 0; k < cie::kSampleCount; ++k) {
    xyz.X += reflectance[k] * w.x[k];
    xyz.Y += reflectance[k] * w.y[k];
    xyz.Z += reflectance[k] * w.z[k];
  }
  return xyz;
}

Xyz film_reflectance_xyz(double thickness_nm, const ColourSettings& s, Polarisation polarisation) {
  if (!std::isfinite(thickness_nm) || thickness_nm < 0.0)
    fail("interference colour: film thickness must be finite and non-negative, got " + number(thickness_nm) + " nm");
  const FresnelCoefficients f = fresnel_outer_face(s);
  // δ = 4π n_film d cos θ₂ / λ (colour.md step 2), the same phase for both polarisations.
  const double phase_nm = 4.0 * std::numbers::pi * s.n_film * thickness_nm * f.cos_film;
  std::array<double, cie::kSampleCount> reflectance;
  for (int k = 0; k < cie::kSampleCount; ++k) {
    const double delta = phase_nm / cie::wavelength_nm(k);
    switch (polarisation) {
      case Polarisation::kS: reflectance[k] = airy_reflectance(f.r_s, delta); break;
      case Polarisation::kP: reflectance[k] = airy_reflectance(f.r_p, delta); break;
      case Polarisation::kUnpolarised:
        reflectance[k] = 0.5 * (airy_reflectance(f.r_s, delta) + airy_reflectance(f.r_p, delta));
        break;
    }
  }
  return xyz_from_reflectance(reflectance);
}

std::array<double, 3> linear_srgb_from_xyz(const Xyz& c) {
  // IEC 61966-2-1 (sRGB), D65 white.
  return {3.2406 * c.X - 1.5372 * c.Y - 0.4986 * c.Z,
          -0.9689 * c.X + 1.8758 * c.Y + 0.0415 * c.Z,
          0.0557 * c.X - 0.2040 * c.Y + 1.0570 * c.Z};
}

double srgb_encode(double linear) {
  if (linear <= 0.0031308) return 12.92 * linear;
  return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

std::array<double, 3> display_srgb(const std::array<double, 3>& linear, ClipMode clip) {
  std::array<double, 3> c = linear;
  if (clip == ClipMode::kColorPy) {
    const double lowest = std::min({0.0, c[0], c[1], c[2]});
    const double highest = std::max({c[0], c[1], c[2]});
    if (lowest < 0.0) {
      if (highest <= 0.0) {
        c = {0.0, 0.0, 0.0};  // nothing displayable (cannot come from a non-negative spectrum)
      } else {
        // Add white (−lowest) and rescale so the largest component keeps its value.
        const double scale = highest / (highest - lowest);
        for (double& v : c) v = scale * (v - lowest);
      }
    }
    // An 8-bit channel overflows only above 255.5/255, so ColorPy scales to that, not to 1.
    const double cutoff = 1.0 + 0.5 / 255.0;
    const double peak = std::max({c[0], c[1], c[2]});
    if (peak > cutoff)
      for (double& v : c) v *= cutoff / peak;
  } else {
    for (double& v : c) v = std::clamp(v, 0.0, 1.0);
  }
  for (double& v : c) v = std::clamp(srgb_encode(v), 0.0, 1.0);
  return c;
}

std::array<double, 3> film_colour_rgb(double thickness_nm, const ColourSettings& s) {
  std::array<double, 3> linear = linear_srgb_from_xyz(film_reflectance_xyz(thickness_nm, s));
  for (double& v : linear) v *= s.exposure;
  return display_srgb(linear, s.clip);
}

std::array<std::uint8_t, 3> to_8bit(const std::array<double, 3>& rgb) {
  std::array<std::uint8_t, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const double v = std::isnan(rgb[i]) ? 0.0 : std::clamp(rgb[i], 0.0, 1.0);
    out[i] = static_cast<std::uint8_t>(std::lround(255.0 * v));
  }
  return out;
}

ColourTable::ColourTable(const ColourSettings& settings, double max_thickness_nm, double step_nm)
    : settings_(settings) {
  validate_colour_settings(settings);
  if (!std::isfinite(step_nm) || step_nm <= 0.0)
    fail("ColourTable: thickness step must be positive, got " + number(step_nm) + " nm");
  if (!std::isfinite(max_thickness_nm) || max_thickness_nm < step_nm)
    fail("ColourTable: largest thickness must be at least one step, got " + number(max_thickness_nm) + " nm");
  const double intervals = std::ceil(max_thickness_nm / step_nm - 1e-9);
  if (intervals > 1e8) fail("ColourTable: more than 1e8 entries requested; use a coarser step");
  step_nm_ = step_nm;
  inverse_step_ = 1.0 / step_nm;
  entry_count_ = static_cast<std::size_t>(intervals) + 1;
  last_index_ = static_cast<double>(entry_count_ - 1);
  linear_.resize(3 * entry_count_);
  for (std::size_t k = 0; k < entry_count_; ++k) {
    const std::array<double, 3> c =
        linear_srgb_from_xyz(film_reflectance_xyz(step_nm * static_cast<double>(k), settings));
    for (int i = 0; i < 3; ++i) linear_[3 * k + i] = settings.exposure * c[i];
  }
}

std::array<double, 3> ColourTable::lookup(double thickness_nm) const {
  const double x = thickness_nm * inverse_step_;
  std::array<double, 3> linear;
  if (std::isnan(x)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  } else if (x <= 0.0) {
    linear = {linear_[0], linear_[1], linear_[2]};
  } else if (x >= last_index_) {
    const double* a = &linear_[3 * (entry_count_ - 1)];
    linear = {a[0], a[1], a[2]};
  } else {
    const auto k = static_cast<std::size_t>(x);
    const double t = x - static_cast<double>(k);
    const double* a = &linear_[3 * k];
    linear = {a[0] + t * (a[3] - a[0]), a[1] + t * (a[4] - a[1]), a[2] + t * (a[5] - a[2])};
  }
  return display_srgb(linear, settings_.clip);
}

void ColourTable::lookup(std::span<const double> thickness_nm, std::span<double> rgb) const {
  if (rgb.size() != 3 * thickness_nm.size())
    fail("ColourTable::lookup: output holds " + std::to_string(rgb.size()) + " values for " +
         std::to_string(thickness_nm.size()) + " thicknesses (needs 3 per thickness)");
  for (std::size_t i = 0; i < thickness_nm.size(); ++i) {
    const std::array<double, 3> c = lookup(thickness_nm[i]);
    rgb[3 * i] = c[0];
    rgb[3 * i + 1] = c[1];
    rgb[3 * i + 2] = c[2];
  }
}

void ColourTable::lookup(std::span<const double> thickness_nm, std::span<float> rgb) const {
  if (rgb.size() != 3 * thickness_nm.size())
    fail("ColourTable::lookup: output holds " + std::to_string(rgb.size()) + " values for " +
         std::to_string(thickness_nm.size()) + " thicknesses (needs 3 per thickness)");
  for (std::size_t i = 0; i < thickness_nm.size(); ++i) {
    const std::array<double, 3> c = lookup(thickness_nm[i]);
    rgb[3 * i] = static_cast<float>(c[0]);
    rgb[3 * i + 1] = static_cast<float>(c[1]);
    rgb[3 * i + 2] = static_cast<float>(c[2]);
  }
}

}  // namespace tfsph
