#pragma once
// Triangle meshes read from Wavefront OBJ files (initial shapes of scenes such as the irregular
// bubble of Fig. 4), and their area and enclosed volume.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace tfsph {

struct TriangleMesh {
  std::vector<double> vertices;          // 3 per vertex [m]
  std::vector<std::uint32_t> triangles;  // 3 vertex indices per triangle (0-based)
  size_t n_vertices() const { return vertices.size() / 3; }
  size_t n_triangles() const { return triangles.size() / 3; }
};

// Read an OBJ file: "v x y z [w]" vertices and "f" faces with 1-based or negative (relative)
// indices in any of the forms i, i/t, i//n, i/t/n. Faces with more than three vertices are split
// into a fan of triangles about their first vertex (exact for convex planar polygons). Other
// statements (vn, vt, o, g, s, usemtl, mtllib, l, p, comments) are ignored. A missing or
// unreadable file, a malformed number, an index out of range, a face with fewer than three
// vertices, or a file without triangles throws tfsph::Error naming the file and line.
TriangleMesh read_obj(const std::string& path);
// The same from a stream; `name` is used in error messages.
TriangleMesh parse_obj(std::istream& in, const std::string& name);

// Write an OBJ file (vertices with 17 significant digits, so reading it back is exact).
void write_obj(const std::string& path, const TriangleMesh& mesh);

double mesh_area(const TriangleMesh& mesh);
// Enclosed volume by the divergence theorem, Σ x_a·(x_b × x_c)/6: positive when the triangles are
// counter-clockwise seen from outside (outward normals). Meaningful for closed meshes.
double mesh_signed_volume(const TriangleMesh& mesh);

// Throws tfsph::Error (prefixed by `name`) unless every edge is shared by exactly two triangles
// traversing it in opposite directions (closed, consistently oriented, manifold edges), and no
// triangle is degenerate (repeated vertex or zero area).
void check_closed_mesh(const TriangleMesh& mesh, const std::string& name);

}  // namespace tfsph
