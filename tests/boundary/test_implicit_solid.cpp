// Distances and normals of the implicit solids against hand values, rigid motion, and the deck
// table `boundaries` with its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "boundary/implicit_solid.hpp"
#include "boundary/solids_from_deck.hpp"
#include "config/deck.hpp"
#include "core/error.hpp"

namespace tfsph {
namespace {

// Round-off of a few operations on O(1) numbers.
constexpr double kTol = 1e-12;

void expect_normal(const SolidDistance& d, double nx, double ny, double nz) {
  EXPECT_NEAR(d.normal[0], nx, kTol);
  EXPECT_NEAR(d.normal[1], ny, kTol);
  EXPECT_NEAR(d.normal[2], nz, kTol);
}

TEST(ImplicitSolid, PlaneDistanceAndNormal) {
  ImplicitSolid s;
  s.type = SolidType::kPlane;
  s.center = {0.0, 1.0, 0.0};
  s.axis = {0.0, 1.0, 0.0};
  const double x[3] = {5.0, 3.5, -2.0};
  const SolidDistance d = solid_distance(s, x, 0.0);
  EXPECT_NEAR(d.phi, 2.5, kTol);
  expect_normal(d, 0.0, 1.0, 0.0);
  const double below[3] = {0.0, 0.0, 0.0};
  EXPECT_NEAR(solid_distance(s, below, 0.0).phi, -1.0, kTol);
}

TEST(ImplicitSolid, CircularRimIsATorus) {
  ImplicitSolid s;
  s.type = SolidType::kCircularRim;
  s.center = {1.0, 0.0, 0.0};
  s.axis = {0.0, 0.0, 1.0};
  s.radius = 2.0;
  s.wire_radius = 0.1;
  // In the ring's plane, inside: distance to the centre line is 2 − 0.5.
  const double inside[3] = {1.5, 0.0, 0.0};
  SolidDistance d = solid_distance(s, inside, 0.0);
  EXPECT_NEAR(d.phi, 1.5 - 0.1, kTol);
  expect_normal(d, -1.0, 0.0, 0.0);
  // Above the centre line by 0.3 and out by 0.4: distance 0.5.
  const double off[3] = {1.0, 2.4, 0.3};
  d = solid_distance(s, off, 0.0);
  EXPECT_NEAR(d.phi, 0.5 - 0.1, kTol);
  expect_normal(d, 0.0, 0.8, 0.6);
  // On the axis: every point of the ring is nearest, at √(R² + z²).
  const double axis_point[3] = {1.0, 0.0, 1.5};
  EXPECT_NEAR(solid_distance(s, axis_point, 0.0).phi, 2.5 - 0.1, kTol);
}

TEST(ImplicitSolid, SquareFrameIsFourCapsules) {
  ImplicitSolid s;
  s.type = SolidType::kSquareFrame;
  s.axis = {0.0, 0.0, 1.0};
  s.edge_direction = {1.0, 0.0, 0.0};
  s.radius = 1.0;  // half side: edges at y = ±1 (along x) and x = ±1 (along y)
  s.wire_radius = 0.05;
  const double centre[3] = {0.0, 0.0, 0.0};
  SolidDistance d = solid_distance(s, centre, 0.0);
  EXPECT_NEAR(d.phi, 1.0 - 0.05, kTol);
  const double near_edge[3] = {0.2, 0.7, 0.0};
  d = solid_distance(s, near_edge, 0.0);
  EXPECT_NEAR(d.phi, 0.3 - 0.05, kTol);
  expect_normal(d, 0.0, -1.0, 0.0);
  // Outside a corner: distance to the corner point (1, 1).
  const double corner[3] = {1.3, 1.4, 0.0};
  d = solid_distance(s, corner, 0.0);
  EXPECT_NEAR(d.phi, 0.5 - 0.05, kTol);
  expect_normal(d, 0.6, 0.8, 0.0);
  // Out of plane above an edge midpoint.
  const double above[3] = {0.0, -1.0, 0.2};
  d = solid_distance(s, above, 0.0);
  EXPECT_NEAR(d.phi, 0.2 - 0.05, kTol);
  expect_normal(d, 0.0, 0.0, 1.0);
}

TEST(ImplicitSolid, TubeInsideAndOutside) {
  ImplicitSolid s;
  s.type = SolidType::kTube;
  s.axis = {1.0, 0.0, 0.0};
  s.radius = 2.0;
  const double x[3] = {7.0, 0.0, 0.5};
  SolidDistance d = solid_distance(s, x, 0.0);
  EXPECT_NEAR(d.phi, 1.5, kTol);
  expect_normal(d, 0.0, 0.0, -1.0);
  s.inside = false;
  d = solid_distance(s, x, 0.0);
  EXPECT_NEAR(d.phi, -1.5, kTol);
  expect_normal(d, 0.0, 0.0, 1.0);
}

TEST(ImplicitSolid, RigidTranslation) {
  ImplicitSolid s;
  s.type = SolidType::kCircularRim;
  s.radius = 1.0;
  s.velocity = {0.0, 0.0, 2.0};
  const double x[3] = {1.0, 0.0, 3.0};
  // At t = 1.5 the ring is at z = 3, through x.
  EXPECT_NEAR(solid_distance(s, x, 1.5).phi, 0.0, kTol);
  EXPECT_NEAR(solid_distance(s, x, 0.0).phi, 3.0, kTol);
}

TEST(ImplicitSolid, NearestOfSeveral) {
  ImplicitSolid a, b;
  a.type = b.type = SolidType::kPlane;
  a.axis = {1.0, 0.0, 0.0};
  b.center = {3.0, 0.0, 0.0};
  b.axis = {-1.0, 0.0, 0.0};
  const double x[3] = {2.0, 0.0, 0.0};
  int index = -7;
  const SolidDistance d = nearest_solid({a, b}, x, 0.0, &index);
  EXPECT_EQ(index, 1);
  EXPECT_NEAR(d.phi, 1.0, kTol);
  EXPECT_TRUE(std::isinf(nearest_solid({}, x, 0.0, &index).phi));
  EXPECT_EQ(index, -1);
}

TEST(ImplicitSolid, ValidationNamesTheSolid) {
  ImplicitSolid s;
  s.name = "boundaries[3] (circular_rim)";
  s.type = SolidType::kCircularRim;
  s.radius = 1.0;
  s.wire_radius = 1.5;
  try {
    validate_solid(s);
    FAIL() << "a wire thicker than the ring was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("boundaries[3]"), std::string::npos) << e.what();
  }
  s.wire_radius = 0.1;
  s.axis = {0.0, 0.0, 2.0};
  EXPECT_THROW(validate_solid(s), Error);
}

const char* kDeckHead =
    "schema_version: 1\n"
    "run: {end_time: 1}\n"
    "scene: {type: disk_film}\n";

TEST(SolidsFromDeck, ReadsAndNormalises) {
  const std::string text = std::string(kDeckHead) +
                           "boundaries:\n"
                           "  - {type: circular_rim, center: [0, 0, 1], axis: [0, 0, 2], radius: 0.5, wire_radius: 0.01,"
                           " velocity: [0, 0, 0.1]}\n"
                           "  - {type: square_frame, axis: [0, 3, 0], edge_direction: [2, 0, 0], radius: 1}\n"
                           "  - {type: tube, axis: [1, 0, 0], radius: 0.2, inside: false}\n"
                           "  - {type: plane, center: [0, -1, 0], axis: [0, 1, 0]}\n";
  const Deck deck = Deck::from_text(text, "test.yaml");
  const std::vector<ImplicitSolid> solids = solids_from_deck(deck);
  ASSERT_EQ(solids.size(), 4u);
  EXPECT_EQ(solids[0].type, SolidType::kCircularRim);
  EXPECT_DOUBLE_EQ(solids[0].axis[2], 1.0);
  EXPECT_DOUBLE_EQ(solids[0].velocity[2], 0.1);
  EXPECT_DOUBLE_EQ(solids[0].wire_radius, 0.01);
  EXPECT_EQ(solids[1].type, SolidType::kSquareFrame);
  EXPECT_DOUBLE_EQ(solids[1].axis[1], 1.0);
  EXPECT_DOUBLE_EQ(solids[1].edge_direction[0], 1.0);
  EXPECT_EQ(solids[2].type, SolidType::kTube);
  EXPECT_FALSE(solids[2].inside);
  EXPECT_EQ(solids[3].type, SolidType::kPlane);
  EXPECT_EQ(solids[3].name, "boundaries[3] (plane)");
  EXPECT_TRUE(solids_from_deck(Deck::from_text(kDeckHead, "empty.yaml")).empty());
}

// The message must carry the deck origin (file:line) and say what is wrong.
void expect_deck_error(const std::string& entry, const std::string& words) {
  const std::string text = std::string(kDeckHead) + "boundaries:\n  - " + entry + "\n";
  try {
    const Deck deck = Deck::from_text(text, "bad.yaml");
    solids_from_deck(deck);
    FAIL() << "accepted: " << entry;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:5"), std::string::npos) << m;
    EXPECT_NE(m.find(words), std::string::npos) << m;
  }
}

TEST(SolidsFromDeck, BadInput) {
  expect_deck_error("{type: square_frame, axis: [0, 0, 1], edge_direction: [1, 0, 1]}", "perpendicular");
  expect_deck_error("{type: circular_rim, axis: [0, 0, 0]}", "boundaries[0].axis");
  expect_deck_error("{type: circular_rim, radius: 0.1, wire_radius: 0.2}", "boundaries[0].wire_radius");
  expect_deck_error("{type: cone}", "type");
  expect_deck_error("{center: [0, 0, 0]}", "type");
}

}  // namespace
}  // namespace tfsph
