// OBJ reading and writing, mesh area, volume and closedness checks.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "geometry/triangle_mesh.hpp"

namespace {

using namespace tfsph;

// Unit cube [0,1]³ as 6 quads, counter-clockwise seen from outside.
const char* kCubeObj = R"(# a cube
o cube
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
vn 0 0 1
vt 0 0
s off
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2/1 3/1 7/1 6/1
f 3//1 4//1 8//1 7//1
f -5/1/1 -8/1/1 -4/1/1 -1/1/1
)";

TriangleMesh parse(const std::string& text) {
  std::istringstream in(text);
  return parse_obj(in, "test.obj");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TriangleMesh, ReadsCubeWithQuadsAndIndexForms) {
  const TriangleMesh cube = parse(kCubeObj);
  EXPECT_EQ(cube.n_vertices(), 8u);
  EXPECT_EQ(cube.n_triangles(), 12u);  // 6 quads, fan-split
  EXPECT_NEAR(mesh_area(cube), 6.0, 1e-15);
  EXPECT_NEAR(mesh_signed_volume(cube), 1.0, 1e-15);
  EXPECT_NO_THROW(check_closed_mesh(cube, "cube"));
  // Negative indices count back from the last vertex: the last face is 4 1 5 8 (1-based).
  EXPECT_EQ(cube.triangles[30], 3u);
  EXPECT_EQ(cube.triangles[31], 0u);
  EXPECT_EQ(cube.triangles[32], 4u);
}

TEST(TriangleMesh, FlippedOrientationGivesNegativeVolume) {
  TriangleMesh cube = parse(kCubeObj);
  for (size_t f = 0; f < cube.n_triangles(); ++f) std::swap(cube.triangles[3 * f + 1], cube.triangles[3 * f + 2]);
  EXPECT_NEAR(mesh_signed_volume(cube), -1.0, 1e-15);
  EXPECT_NO_THROW(check_closed_mesh(cube, "cube"));
}

TEST(TriangleMesh, ClosednessChecks) {
  TriangleMesh cube = parse(kCubeObj);
  TriangleMesh open = cube;
  open.triangles.resize(open.triangles.size() - 3);
  EXPECT_THROW(check_closed_mesh(open, "open"), Error);
  try {
    check_closed_mesh(open, "open");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
  TriangleMesh inconsistent = cube;
  std::swap(inconsistent.triangles[1], inconsistent.triangles[2]);
  try {
    check_closed_mesh(inconsistent, "bad");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("same direction"), std::string::npos) << e.what();
  }
  TriangleMesh repeated = cube;
  repeated.triangles[1] = repeated.triangles[0];
  EXPECT_THROW(check_closed_mesh(repeated, "bad"), Error);
}

TEST(TriangleMesh, ErrorsNameFileAndLine) {
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 x\n").find("test.obj:2:"), std::string::npos);
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 x\n").find("'x'"), std::string::npos);
  EXPECT_NE(error_of("v 0 0\n").find("test.obj:1:"), std::string::npos);
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").find("test.obj:4: face vertex index 4 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 0\nf 1 2\n").find("test.obj:3: a face needs at least 3 vertices"),
            std::string::npos);
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 0 2\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n").find("out of range"), std::string::npos);
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2a 3\n").find("bad face vertex '2a'"), std::string::npos);
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\n").find("no faces"), std::string::npos);
  EXPECT_NE(error_of("v 0 0 nan\n").find("bad vertex coordinate"), std::string::npos);
  try {
    read_obj("/nonexistent/dir/mesh.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/mesh.obj"), std::string::npos);
  }
}

TEST(TriangleMesh, WindowsLineEndingsAndWeights) {
  const TriangleMesh m = parse("v 0 0 0 1\r\nv 1 0 0 1\r\nv 0 1 0 1\r\nf 1 2 3\r\n");
  EXPECT_EQ(m.n_vertices(), 3u);
  EXPECT_EQ(m.n_triangles(), 1u);
  EXPECT_NEAR(mesh_area(m), 0.5, 1e-16);
}

TEST(TriangleMesh, WriteReadRoundTripIsExact) {
  TriangleMesh cube = parse(kCubeObj);
  for (double& x : cube.vertices) x = x * 0.1 + 1.0 / 3.0;  // digits that need 17 to round-trip
  const std::string path = ::testing::TempDir() + "/tfsph_cube_roundtrip.obj";
  write_obj(path, cube);
  const TriangleMesh back = read_obj(path);
  EXPECT_EQ(back.vertices, cube.vertices);
  EXPECT_EQ(back.triangles, cube.triangles);
  std::remove(path.c_str());
}

}  // namespace
