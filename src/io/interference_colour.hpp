#pragma once
// Thin-film interference colour (paper §8; pipeline and reference values in docs/colour.md).
//
// A free-standing film of index n_film and full thickness d (= 2h, decisions.md item 9) in a medium
// of index n_out, lit by D65 at incidence angle θ₁, reflects the Airy spectrum R(λ). Its CIE 1931
// XYZ (a perfect reflector has Y = 1) becomes linear sRGB, is multiplied by an exposure (ColorPy's
// D65 × 9.5), clipped, and encoded with the sRGB transfer function. The full pipeline costs 81
// wavelengths per call; output uses ColourTable, which interpolates a precomputed thickness table.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "io/cie_tables.hpp"

namespace tfsph {

// How out-of-gamut linear sRGB is brought into [0, 1].
enum class ClipMode {
  kColorPy,  // ColorPy: add white until no component is negative (keeping the largest component),
             // then scale down the whole colour if its largest component exceeds 1 + 0.5/255
  kClamp,    // clamp each component to [0, 1] separately
};

enum class Polarisation { kUnpolarised, kS, kP };

// Deck keys output.colour.{exposure, clipping, n_film, n_out, incidence_angle}.
struct ColourSettings {
  double exposure = 9.5;                 // multiplies XYZ; physical reflectance is dark (Y ≤ 0.076)
  ClipMode clip = ClipMode::kColorPy;
  double n_film = 1.33;                  // refractive index of the film (soapy water)
  double n_out = 1.0;                    // refractive index on both sides (ColorPy used 1.003 for air)
  double incidence_deg = 0.0;            // angle of incidence θ₁ in the outer medium, degrees
};

struct Xyz {
  double X = 0.0, Y = 0.0, Z = 0.0;
};

// Throws tfsph::Error naming the deck key when a setting is out of range (non-finite, index ≤ 0,
// exposure ≤ 0, angle outside [0°, 90°), or an angle beyond the critical angle).
void validate_colour_settings(const ColourSettings& settings);

// "colorpy" or "clamp" (the deck spelling); anything else throws tfsph::Error listing both.
ClipMode parse_clip_mode(std::string_view name);
std::string_view clip_mode_name(ClipMode mode);

// Fresnel amplitude reflection coefficients at the outer face, outer medium → film, and the cosine
// of the refraction angle in the film. The inner face has r₂₃ = −r₁₂ (symmetric free film).
struct FresnelCoefficients {
  double r_s = 0.0;
  double r_p = 0.0;
  double cos_film = 1.0;  // cos θ₂ = √(1 − (n_out sin θ₁ / n_film)²)
};
FresnelCoefficients fresnel_outer_face(const ColourSettings& settings);

// Multiple-beam (Airy) reflectance of a symmetric film with face coefficient r and round-trip
// phase δ: |(r − r e^{iδ}) / (1 − r² e^{iδ})|².
double airy_reflectance(double r, double round_trip_phase);

// Reflectance of the film at one wavelength (unpolarised: the mean of s and p).
double film_reflectance(double wavelength_nm, double thickness_nm, const ColourSettings& settings,
                        Polarisation polarisation = Polarisation::kUnpolarised);

// XYZ = Σ_λ R(λ) D65(λ) (x̄, ȳ, z̄)(λ) / Σ_λ D65(λ) ȳ(λ) for a reflectance sampled at
// cie::wavelength_nm(k): a perfect reflector (R ≡ 1) has Y = 1.
Xyz xyz_from_reflectance(std::span<const double, cie::kSampleCount> reflectance);

// CIE XYZ of the reflected D65 light at exposure 1, normalised so a perfect reflector has Y = 1.
// Throws tfsph::Error for a negative or non-finite thickness.
Xyz film_reflectance_xyz(double thickness_nm, const ColourSettings& settings,
                         Polarisation polarisation = Polarisation::kUnpolarised);

// Linear sRGB from XYZ by the IEC 61966-2-1 matrix (no exposure, no clipping).
std::array<double, 3> linear_srgb_from_xyz(const Xyz& xyz);

// The sRGB transfer function (IEC 61966-2-1) of one linear component in [0, 1].
double srgb_encode(double linear);

// Clip a linear sRGB colour (after exposure) and encode it: display sRGB in [0, 1].
std::array<double, 3> display_srgb(const std::array<double, 3>& linear, ClipMode clip);

// Display sRGB in [0, 1] of a film of this full thickness.
std::array<double, 3> film_colour_rgb(double thickness_nm, const ColourSettings& settings);

// round(255 v) per channel, v clamped to [0, 1].
std::array<std::uint8_t, 3> to_8bit(const std::array<double, 3>& rgb);

// Display sRGB of films from 0 to max_thickness_nm, for per-particle output. The table holds the
// exposed linear sRGB (before clipping) every step_nm; a lookup interpolates it linearly and then
// clips and encodes. Interpolating the smooth linear colour rather than the display colour keeps
// the error far below one 8-bit count (the clip and the sRGB curve have kinks where a channel
// reaches 0, and interpolating across those errs by up to ~2 counts at 0.25 nm).
// Thickness above the table takes the last entry, negative thickness is black, NaN gives NaN.
// The default table costs 12k pipeline calls to build (~30 ms) and ~0.1 µs per lookup.
class ColourTable {
 public:
  explicit ColourTable(const ColourSettings& settings = ColourSettings{}, double max_thickness_nm = 3000.0,
                       double step_nm = 0.25);

  std::array<double, 3> lookup(double thickness_nm) const;

  // rgb[3i..3i+2] = lookup(thickness_nm[i]); rgb must hold 3 × thickness_nm.size() values.
  void lookup(std::span<const double> thickness_nm, std::span<double> rgb) const;
  void lookup(std::span<const double> thickness_nm, std::span<float> rgb) const;

  const ColourSettings& settings() const { return settings_; }
  double step_nm() const { return step_nm_; }
  double max_thickness_nm() const { return step_nm_ * static_cast<double>(entry_count_ - 1); }
  std::size_t entry_count() const { return entry_count_; }

 private:
  ColourSettings settings_;
  double step_nm_;
  double inverse_step_;
  std::size_t entry_count_;
  double last_index_;
  std::vector<double> linear_;  // exposure × linear sRGB, interleaved r, g, b per entry
};

}  // namespace tfsph
