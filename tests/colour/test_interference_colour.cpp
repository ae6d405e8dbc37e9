// Tests of the interference colour pipeline (src/io/interference_colour.hpp, docs/colour.md).
#include "io/interference_colour.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "core/error.hpp"

namespace tfsph {
namespace {

std::array<int, 3> srgb8(double thickness_nm, const ColourSettings& s = {}) {
  const auto c = to_8bit(film_colour_rgb(thickness_nm, s));
  return {c[0], c[1], c[2]};
}

double max_channel_gap(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  double gap = 0;
  for (int i = 0; i < 3; ++i) gap = std::max(gap, std::abs(static_cast<double>(a[i] - b[i])));
  return gap;
}

// HSV hue in degrees of a display colour.
double hue_deg(const std::array<double, 3>& c) {
  const double hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  if (hi - lo <= 0) return 0;
  double h;
  if (hi == c[0]) h = std::fmod((c[1] - c[2]) / (hi - lo), 6.0);
  else if (hi == c[1]) h = (c[2] - c[0]) / (hi - lo) + 2.0;
  else h = (c[0] - c[1]) / (hi - lo) + 4.0;
  h *= 60.0;
  return h < 0 ? h + 360.0 : h;
}

double saturation(const std::array<double, 3>& c) {
  const double hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  return hi > 0 ? (hi - lo) / hi : 0;
}

struct Reference {
  double thickness_nm;
  std::array<int, 3> srgb;
  Xyz xyz;
};

// docs/colour.md reference table (n_film 1.33, n_out 1, normal incidence, D65 × 9.5, ColorPy clipping),
// computed independently with numpy from the colord-data tables.
const Reference kReferences[] = {
    {0, {0, 0, 0}, {0, 0, 0}},
    {100, {216, 223, 214}, {0.070426, 0.075937, 0.077908}},
    {200, {119, 0, 135}, {0.012120, 0.005198, 0.024501}},
    {400, {193, 22, 203}, {0.034839, 0.017113, 0.060692}},
    {500, {79, 218, 83}, {0.031454, 0.055238, 0.017580}},
};

TEST(InterferenceColour, ReferenceValues) {
  for (const Reference& ref : kReferences) {
    SCOPED_TRACE(ref.thickness_nm);
    const Xyz xyz = film_reflectance_xyz(ref.thickness_nm, {});
    // 1e-5: the table's six decimals (rounding error 5e-7) plus the spread between CIE data sources.
    EXPECT_NEAR(xyz.X, ref.xyz.X, 1e-5);
    EXPECT_NEAR(xyz.Y, ref.xyz.Y, 1e-5);
    EXPECT_NEAR(xyz.Z, ref.xyz.Z, 1e-5);
    // ±1 count: a value near a rounding boundary may round either way between implementations.
    const auto c = srgb8(ref.thickness_nm);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], ref.srgb[i], 1) << "channel " << i;
  }
}

TEST(InterferenceColour, PerfectReflectorIsTheD65WhitePoint) {
  std::array<double, cie::kSampleCount> one;
  one.fill(1.0);
  const Xyz white = xyz_from_reflectance(one);
  EXPECT_NEAR(white.Y, 1.0, 1e-15);  // normalisation by Σ D65·ȳ: exact up to round-off
  // D65 white point (x, y) = (0.31272, 0.32903) for the 2° observer; 5 nm sums over 380-780 nm
  // land within 1e-4 of it (ASTM E308 tables give X = 0.9504, Z = 1.0888).
  EXPECT_NEAR(white.X, 0.95047, 2e-4);
  EXPECT_NEAR(white.Z, 1.08883, 2e-4);
  // The IEC matrix maps D65 white to (1, 1, 1); its 4-digit entries leave errors below 1e-3.
  for (double v : linear_srgb_from_xyz(white)) EXPECT_NEAR(v, 1.0, 1e-3);
}

TEST(InterferenceColour, XyzIsTheSumOverTheReflectanceSpectrum) {
  const ColourSettings oblique{.incidence_deg = 35.0};
  for (const ColourSettings& s : {ColourSettings{}, oblique}) {
    std::array<double, cie::kSampleCount> spectrum;
    for (int k = 0; k < cie::kSampleCount; ++k) spectrum[k] = film_reflectance(cie::wavelength_nm(k), 437.0, s);
    const Xyz a = xyz_from_reflectance(spectrum);
    const Xyz b = film_reflectance_xyz(437.0, s);
    EXPECT_EQ(a.X, b.X);  // same operations in the same order
    EXPECT_EQ(a.Y, b.Y);
    EXPECT_EQ(a.Z, b.Z);
  }
}

TEST(InterferenceColour, AiryFormulaMatchesTheComplexAmplitudeSum) {
  // colour.md step 4 with r₂₃ = −r₁₂: R = |(r − r e^{iδ}) / (1 − r² e^{iδ})|².
  for (double r : {-0.5, -0.1416, 0.05, 0.3}) {
    for (double delta : {1e-6, 0.3, 2.0, 3.14159, 5.5, 40.0}) {
      const std::complex<double> e = std::polar(1.0, delta);
      const double expected = std::norm((r - r * e) / (1.0 - r * r * e));
      // Relative 1e-12: both are a few dozen flops; the complex form loses ~1e-16/δ² near δ → 0.
      EXPECT_NEAR(airy_reflectance(r, delta), expected, 1e-12 * expected + 1e-300) << r << " " << delta;
    }
  }
  // Normal incidence: r = (1 − 1.33)/(1 + 1.33); constructive interference (δ = π) gives
  // 4r²/(1 + r²)², the peak of the Airy function.
  const double r = (1.0 - 1.33) / (1.0 + 1.33);
  EXPECT_NEAR(airy_reflectance(r, std::numbers::pi), 4 * r * r / ((1 + r * r) * (1 + r * r)), 1e-15);
}

TEST(InterferenceColour, FresnelAtNormalIncidence) {
  const FresnelCoefficients f = fresnel_outer_face({});
  EXPECT_DOUBLE_EQ(f.r_s, (1.0 - 1.33) / (1.0 + 1.33));
  // At normal incidence s and p reflect equally (|r_s| = |r_p|).
  EXPECT_DOUBLE_EQ(std::abs(f.r_p), std::abs(f.r_s));
  EXPECT_EQ(f.cos_film, 1.0);
  // Brewster's angle tan θ_B = n_film/n_out: p is not reflected.
  const double brewster = std::atan(1.33) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(fresnel_outer_face({.incidence_deg = brewster}).r_p, 0.0, 1e-15);
}

TEST(InterferenceColour, ZeroThicknessIsBlack) {
  for (ClipMode clip : {ClipMode::kColorPy, ClipMode::kClamp}) {
    for (double angle : {0.0, 50.0}) {
      const ColourSettings s{.clip = clip, .incidence_deg = angle};
      const Xyz xyz = film_reflectance_xyz(0.0, s);
      EXPECT_EQ(xyz.X, 0.0);
      EXPECT_EQ(xyz.Y, 0.0);
      EXPECT_EQ(xyz.Z, 0.0);
      const auto c = film_colour_rgb(0.0, s);
      for (double v : c) EXPECT_EQ(v, 0.0);
    }
  }
}

// Newton's black film: for δ ≪ 1, R ≈ r²δ² ∝ d², so luminance rises from 0 to the first-order white
// (its maximum, near 104 nm) and stays below a quarter of it under 30 nm (exactly 0.208 at 30 nm
// with the 100 nm film as reference; (30/100)² = 0.09 in the small-phase limit). With exposure 9.5
// the sRGB curve still shows 20 nm as dark grey (64, 76, 92), not black.
TEST(InterferenceColour, ThinFilmsAreDark) {
  double previous = -1;
  for (double d = 0; d <= 100; d += 1) {
    const double y = film_reflectance_xyz(d, {}).Y;
    EXPECT_GT(y, previous) << d;
    previous = y;
  }
  const double white_y = film_reflectance_xyz(100, {}).Y;
  EXPECT_LT(film_reflectance_xyz(30, {}).Y, 0.25 * white_y);
  EXPECT_LT(film_reflectance_xyz(10, {}).Y, 0.25 * 0.25 * white_y);
}

TEST(InterferenceColour, ClippingModes) {
  const double cutoff = 1.0 + 0.5 / 255.0;
  // ColorPy: add white 0.1 to (0.5, −0.1, 0.2) → (0.6, 0, 0.3), rescale by 0.5/0.6 → (0.5, 0, 0.25).
  auto c = display_srgb({0.5, -0.1, 0.2}, ClipMode::kColorPy);
  EXPECT_NEAR(c[0], srgb_encode(0.5), 1e-15);
  EXPECT_NEAR(c[1], 0.0, 1e-15);
  EXPECT_NEAR(c[2], srgb_encode(0.25), 1e-15);
  // Too bright: scaled so the largest component is 255.5/255, then encoded and clamped to 1.
  c = display_srgb({2.0, 1.0, 0.0}, ClipMode::kColorPy);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_NEAR(c[1], srgb_encode(0.5 * cutoff), 1e-15);
  EXPECT_EQ(c[2], 0.0);
  // Clamp: each channel separately, hue not preserved.
  c = display_srgb({0.5, -0.1, 2.0}, ClipMode::kClamp);
  EXPECT_NEAR(c[0], srgb_encode(0.5), 1e-15);
  EXPECT_EQ(c[1], 0.0);
  EXPECT_NEAR(c[2], 1.0, 1e-15);  // 1.055·1 − 0.055 in floating point
  // At 200 nm green is negative in linear sRGB, so the modes differ; clamp keeps red and blue.
  const ColourSettings clamp{.clip = ClipMode::kClamp};
  std::array<double, 3> linear = linear_srgb_from_xyz(film_reflectance_xyz(200.0, clamp));
  ASSERT_LT(linear[1], 0.0);
  const auto clamped = film_colour_rgb(200.0, clamp);
  EXPECT_NEAR(clamped[0], srgb_encode(9.5 * linear[0]), 1e-15);
  EXPECT_EQ(clamped[1], 0.0);
  EXPECT_GT(max_channel_gap(srgb8(200.0, clamp), srgb8(200.0)), 0.0);
}

TEST(InterferenceColour, SrgbTransferFunction) {
  EXPECT_EQ(srgb_encode(0.0), 0.0);
  EXPECT_NEAR(srgb_encode(1.0), 1.0, 1e-15);
  // The two pieces meet at 0.0031308 (IEC 61966-2-1): the jump there is below 1e-7.
  EXPECT_NEAR(srgb_encode(0.0031308), srgb_encode(std::nextafter(0.0031308, 1.0)), 1e-7);
  EXPECT_NEAR(srgb_encode(0.18), 0.46135612950044164, 1e-15);  // 1.055·0.18^(1/2.4) − 0.055
}

// Air at ColorPy's n_out = 1.003 instead of 1: colour.md says values shift by at most 2 counts,
// which holds at its reference thicknesses. Elsewhere the bound is 3: r² drops by the factor
// ((1.33 − 1.003)/(2.333) / (0.33/2.33))² = 0.9794, ColorPy clipping is homogeneous of degree 1
// (so display linear values scale alike), and 1.055·v^(1/2.4)·(1 − 0.9794^(1/2.4)) ≤ 0.0092 at
// v ≤ 1, i.e. 2.3 counts, plus one count of rounding. Bright saturated colours reach 3.
TEST(InterferenceColour, AirIndexShiftsColoursSlightly) {
  const ColourSettings air{.n_out = 1.003};
  for (const Reference& ref : kReferences)
    EXPECT_LE(max_channel_gap(srgb8(ref.thickness_nm, air), srgb8(ref.thickness_nm)), 2.0) << ref.thickness_nm;
  double worst = 0;
  for (double d = 0; d <= 3000; d += 1.0) worst = std::max(worst, max_channel_gap(srgb8(d, air), srgb8(d)));
  EXPECT_LE(worst, 3.0);
  EXPECT_GT(worst, 0.0);  // and the key does change something
}

// Oblique incidence. Each polarisation of an oblique film is exactly a normal-incidence film with
// "tilted" indices: s-waves see η = n cos θ and the phase 4π n₂ d cos θ₂/λ = 4π η₂ d/λ; p-waves see
// η = n / cos θ, so the same phase needs thickness d cos²θ₂. The Fresnel r and δ then coincide.
TEST(InterferenceColour, ObliqueIncidenceEqualsTiltedIndexFilms) {
  const ColourSettings oblique{.incidence_deg = 40.0};
  const double theta1 = 40.0 * std::numbers::pi / 180.0;
  const double cos1 = std::cos(theta1);
  const double cos2 = fresnel_outer_face(oblique).cos_film;
  const ColourSettings s_equivalent{.n_film = 1.33 * cos2, .n_out = 1.0 * cos1};
  const ColourSettings p_equivalent{.n_film = 1.33 / cos2, .n_out = 1.0 / cos1};
  for (double d : {80.0, 250.0, 530.0, 1200.0}) {
    const Xyz s = film_reflectance_xyz(d, oblique, Polarisation::kS);
    const Xyz s_normal = film_reflectance_xyz(d, s_equivalent);
    const Xyz p = film_reflectance_xyz(d, oblique, Polarisation::kP);
    const Xyz p_normal = film_reflectance_xyz(d * cos2 * cos2, p_equivalent);
    // Equal up to round-off in r and δ (a few ulps, amplified by the phase 4π n d/λ ≲ 60 rad).
    EXPECT_NEAR(s.X, s_normal.X, 1e-12);
    EXPECT_NEAR(s.Y, s_normal.Y, 1e-12);
    EXPECT_NEAR(s.Z, s_normal.Z, 1e-12);
    EXPECT_NEAR(p.X, p_normal.X, 1e-12);
    EXPECT_NEAR(p.Y, p_normal.Y, 1e-12);
    EXPECT_NEAR(p.Z, p_normal.Z, 1e-12);
    const Xyz unpolarised = film_reflectance_xyz(d, oblique);
    EXPECT_NEAR(unpolarised.Y, 0.5 * (s.Y + p.Y), 1e-15);
  }
}

// What survives of "colour(d, θ) = colour(d cos θ₂, 0)": the phase is exactly that of the thinner
// film, only the Fresnel strengths differ. Per wavelength
//   R(δ; r) = 4r² s² / ((1 − r²)² + 4r² s²),  s = sin(δ/2),
// so R / (4r² s²) lies in [1/(1 + r²)², 1/(1 − r²)²]. Hence, with the same δ,
//   R_oblique / (k R_normal) ∈ [(1 − r₀²)² / (1 + r_max²)², (1 + r₀²)² / (1 − r_max²)²],
//   k = (r_s² + r_p²) / (2 r₀²),
// at every wavelength, and (XYZ weights being non-negative) in each of X, Y, Z.
TEST(InterferenceColour, ObliqueIncidenceShiftsColoursToThinnerFilms) {
  const ColourSettings oblique{.incidence_deg = 30.0};
  const FresnelCoefficients f = fresnel_outer_face(oblique);
  const double r0 = fresnel_outer_face({}).r_s;
  const double r0_2 = r0 * r0;
  const double rmax_2 = std::max(f.r_s * f.r_s, f.r_p * f.r_p);
  const double k = (f.r_s * f.r_s + f.r_p * f.r_p) / (2 * r0_2);
  const double low = (1 - r0_2) * (1 - r0_2) / ((1 + rmax_2) * (1 + rmax_2));
  const double high = (1 + r0_2) * (1 + r0_2) / ((1 - rmax_2) * (1 - rmax_2));
  int closer_to_thinner = 0, samples = 0;
  for (double d = 50; d <= 1500; d += 10) {
    const Xyz tilted = film_reflectance_xyz(d, oblique);
    const Xyz thinner = film_reflectance_xyz(d * f.cos_film, {});
    for (auto [a, b] : {std::pair{tilted.X, thinner.X}, {tilted.Y, thinner.Y}, {tilted.Z, thinner.Z}}) {
      EXPECT_GE(a, k * b * low * (1 - 1e-12)) << d;
      EXPECT_LE(a, k * b * high * (1 + 1e-12)) << d;
    }
    // And the displayed colour is nearer the thinner film's than the same film's at normal incidence.
    const auto c = srgb8(d, oblique);
    if (max_channel_gap(c, srgb8(d * f.cos_film)) < max_channel_gap(c, srgb8(d))) ++closer_to_thinner;
    ++samples;
  }
  EXPECT_EQ(closer_to_thinner, samples);
}

// Newton's sequence (colour.md): hue bands by name, HSV hue in degrees.
TEST(InterferenceColour, NewtonSequence) {
  const auto white = film_colour_rgb(100, {});
  EXPECT_LT(saturation(white), 0.1);  // near-white: channels within 10 %
  EXPECT_GT(white[1], 0.8);
  const auto purple = film_colour_rgb(200, {});
  EXPECT_GT(hue_deg(purple), 270);
  EXPECT_LT(hue_deg(purple), 330);
  const auto blue = film_colour_rgb(240, {});
  EXPECT_GT(hue_deg(blue), 200);
  EXPECT_LT(hue_deg(blue), 260);
  const auto yellow_green = film_colour_rgb(300, {});
  EXPECT_GT(hue_deg(yellow_green), 60);
  EXPECT_LT(hue_deg(yellow_green), 120);
  const auto magenta = film_colour_rgb(400, {});
  EXPECT_GT(hue_deg(magenta), 280);
  EXPECT_LT(hue_deg(magenta), 330);
  const auto green = film_colour_rgb(500, {});
  EXPECT_GT(hue_deg(green), 100);
  EXPECT_LT(hue_deg(green), 140);
  EXPECT_GT(saturation(green), 0.5);
  // The second-order green is bluer than the first (0, 193, 134): green to sea green, 90-170°.
  const auto green2 = film_colour_rgb(680, {});
  EXPECT_GT(hue_deg(green2), 90);
  EXPECT_LT(hue_deg(green2), 170);
  // Higher orders wash out: above 1000 nm every colour is much less saturated than at 500 nm.
  for (double d = 1200; d <= 3000; d += 50) EXPECT_LT(saturation(film_colour_rgb(d, {})), 0.5) << d;
}

// ColourTable interpolates the exposed linear sRGB L(d) = exposure·M·XYZ(d), which is smooth, so
// linear interpolation on nodes h apart errs by at most h²/8·max|L''| (then clip and encode).
//  * XYZ_j(d) = Σ_k w_jk R(a_k d), a_k = 4π n_film cos θ₂ / λ_k ≤ a_max (λ ≥ 380 nm), w ≥ 0.
//  * Airy R = F u/(1 + F u), u = (1 − cos δ)/2, F = 4r²/(1 − r²)²: R'' = g''(u) sin²δ/4 + g'(u) cos δ/2
//    with |g'| ≤ F, |g''| ≤ 2F², so |R''(δ)| ≤ F(1 + F)/2 (take the larger of |r_s|, |r_p|).
//  * Hence |L_c''| ≤ exposure · a_max² · F(1 + F)/2 · Σ_j |M_cj| W_j, with W = XYZ of white (Σ_k w_jk).
// Clipping is Lipschitz with constant ≤ 6 in the max norm (ColorPy's add-white rescale has partial
// derivatives ≤ 1 in c_i, min and max: ≤ 3; the intensity scale c·K/P likewise ≤ 2), ≤ 1 for clamp,
// and the sRGB curve's slope is at most 12.92. A node off by one would err by ~L'·h ≈ 0.02, far above.
double table_error_bound(const ColourSettings& s, double h) {
  const FresnelCoefficients f = fresnel_outer_face(s);
  const double r2 = std::max(f.r_s * f.r_s, f.r_p * f.r_p);
  const double finesse = 4 * r2 / ((1 - r2) * (1 - r2));
  const double a_max = 4 * std::numbers::pi * s.n_film * f.cos_film / 380.0;
  std::array<double, cie::kSampleCount> one;
  one.fill(1.0);
  const Xyz white = xyz_from_reflectance(one);
  const double matrix[3][3] = {{3.2406, 1.5372, 0.4986}, {0.9689, 1.8758, 0.0415}, {0.0557, 0.2040, 1.0570}};
  double row = 0;
  for (const auto& m : matrix) row = std::max(row, m[0] * white.X + m[1] * white.Y + m[2] * white.Z);
  const double second_derivative = s.exposure * a_max * a_max * finesse * (1 + finesse) / 2 * row;
  const double lipschitz = (s.clip == ClipMode::kColorPy ? 6.0 : 1.0) * 12.92;
  return lipschitz * h * h / 8 * second_derivative;
}

TEST(ColourTable, AgreesWithTheDirectPipelineWithinInterpolationError) {
  const ColourSettings oblique_clamp{.clip = ClipMode::kClamp, .incidence_deg = 45};
  for (const ColourSettings& s : {ColourSettings{}, oblique_clamp}) {
    const ColourTable table(s);
    const double bound = table_error_bound(s, table.step_nm());
    ASSERT_LT(bound, 1.0 / 255);  // the default step is fine enough to be invisible in 8 bits
    double worst = 0;
    int same_8bit = 0, samples = 0;
    // Nodes at multiples of 0.25 nm; 0.0625 nm steps visit nodes, quarter points and midpoints.
    for (double d = 0; d <= 3000; d += 0.0625) {
      const auto direct = film_colour_rgb(d, s);
      const auto looked_up = table.lookup(d);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(looked_up[c] - direct[c]));
      same_8bit += to_8bit(direct) == to_8bit(looked_up);
      ++samples;
    }
    EXPECT_LE(worst, bound);
    // 8-bit values differ only where the direct value sits within the error of a rounding boundary.
    EXPECT_GE(same_8bit, samples - samples / 1000);
  }
}

TEST(ColourTable, ClampsOutsideItsRange) {
  const ColourTable table({}, 1000.0, 0.5);
  EXPECT_EQ(table.entry_count(), 2001u);
  EXPECT_EQ(table.max_thickness_nm(), 1000.0);
  const auto last = film_colour_rgb(1000.0, {});
  EXPECT_EQ(table.lookup(1000.0), last);
  EXPECT_EQ(table.lookup(5000.0), last);
  EXPECT_EQ(table.lookup(std::numeric_limits<double>::infinity()), last);
  EXPECT_EQ(table.lookup(-3.0), (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(table.lookup(0.5), film_colour_rgb(0.5, {}));  // nodes are exact
  for (double v : table.lookup(std::numeric_limits<double>::quiet_NaN())) EXPECT_TRUE(std::isnan(v));
}

TEST(ColourTable, BulkLookupMatchesSingleLookup) {
  const ColourTable table({}, 600.0, 0.25);
  const std::vector<double> thickness{0.0, 12.3, 199.9, 450.125, 599.99, 800.0};
  std::vector<double> rgb(3 * thickness.size());
  std::vector<float> rgb_float(3 * thickness.size());
  table.lookup(thickness, rgb);
  table.lookup(thickness, rgb_float);
  for (std::size_t i = 0; i < thickness.size(); ++i) {
    const auto c = table.lookup(thickness[i]);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(rgb[3 * i + j], c[j]);
      EXPECT_EQ(rgb_float[3 * i + j], static_cast<float>(c[j]));
    }
  }
  std::vector<double> too_small(2);
  EXPECT_THROW(table.lookup(thickness, too_small), Error);
}

TEST(InterferenceColour, BadInputGivesClearErrors) {
  auto message = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message([] { film_colour_rgb(-1.0, {}); }).find("non-negative"), std::string::npos);
  EXPECT_NE(message([] { film_colour_rgb(std::nan(""), {}); }).find("finite"), std::string::npos);
  EXPECT_NE(message([] { validate_colour_settings({.exposure = 0}); }).find("output.colour.exposure"), std::string::npos);
  EXPECT_NE(message([] { validate_colour_settings({.n_film = -1.33}); }).find("output.colour.n_film"), std::string::npos);
  EXPECT_NE(message([] { validate_colour_settings({.n_out = std::nan("")}); }).find("output.colour.n_out"), std::string::npos);
  EXPECT_NE(message([] { validate_colour_settings({.incidence_deg = 90}); }).find("output.colour.incidence_angle"), std::string::npos);
  // Film less dense than its surroundings: beyond asin(1/1.5) ≈ 41.8° light is totally reflected.
  EXPECT_NE(message([] { validate_colour_settings({.n_film = 1.0, .n_out = 1.5, .incidence_deg = 45}); }).find("critical angle"),
            std::string::npos);
  EXPECT_NO_THROW(validate_colour_settings({.n_film = 1.0, .n_out = 1.5, .incidence_deg = 40}));
  EXPECT_NE(message([] { parse_clip_mode("ColorPy!"); }).find("'colorpy' or 'clamp'"), std::string::npos);
  EXPECT_EQ(parse_clip_mode("colorpy"), ClipMode::kColorPy);
  EXPECT_EQ(parse_clip_mode(clip_mode_name(ClipMode::kClamp)), ClipMode::kClamp);
  EXPECT_THROW(ColourTable({}, 100.0, 0.0), Error);
  EXPECT_THROW(ColourTable({}, -5.0, 1.0), Error);
  EXPECT_THROW(ColourTable({.exposure = -1.0}), Error);
}

}  // namespace
}  // namespace tfsph
