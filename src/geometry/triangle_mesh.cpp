#include "geometry/triangle_mesh.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "core/error.hpp"
#include "geometry/vec3.hpp"

namespace tfsph {

namespace {

std::string where(const std::string& name, size_t line) { return name + ":" + std::to_string(line) + ": "; }

// Split on blanks (spaces, tabs, carriage returns from Windows files).
std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    size_t start = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

double parse_coordinate(std::string_view token, const std::string& at) {
  double value = 0.0;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    fail(at + "bad vertex coordinate '" + std::string(token) + "'");
  return value;
}

// The vertex index of one face corner "i", "i/t", "i//n" or "i/t/n", resolved to 0-based.
std::uint32_t parse_corner(std::string_view token, size_t n_vertices, const std::string& at) {
  const std::string_view index_text = token.substr(0, token.find('/'));
  long long index = 0;
  const char* end = index_text.data() + index_text.size();
  auto [ptr, ec] = std::from_chars(index_text.data(), end, index);
  if (index_text.empty() || ec != std::errc() || ptr != end)
    fail(at + "bad face vertex '" + std::string(token) + "'");
  // Negative indices count back from the latest vertex (-1 is the last one read so far).
  const long long resolved = index > 0 ? index - 1 : static_cast<long long>(n_vertices) + index;
  if (index == 0 || resolved < 0 || resolved >= static_cast<long long>(n_vertices))
    fail(at + "face vertex index " + std::to_string(index) + " is out of range (" + std::to_string(n_vertices) +
         " vertices defined so far)");
  return static_cast<std::uint32_t>(resolved);
}

double triangle_area(const TriangleMesh& mesh, size_t f) {
  const double* a = &mesh.vertices[3 * mesh.triangles[3 * f]];
  const double* b = &mesh.vertices[3 * mesh.triangles[3 * f + 1]];
  const double* c = &mesh.vertices[3 * mesh.triangles[3 * f + 2]];
  double ab[3], ac[3], normal[3];
  vec3::sub(b, a, ab);
  vec3::sub(c, a, ac);
  vec3::cross(ab, ac, normal);
  return 0.5 * vec3::norm(normal);
}

}  // namespace

TriangleMesh parse_obj(std::istream& in, const std::string& name) {
  TriangleMesh mesh;
  std::string line;
  size_t line_number = 0;
  std::vector<std::uint32_t> corners;
  while (std::getline(in, line)) {
    ++line_number;
    const auto t = tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    const std::string at = where(name, line_number);
    if (t[0] == "v") {
      // x y z, optionally a weight w (ignored); a trailing colour triple (x y z r g b) also occurs.
      if (t.size() != 4 && t.size() != 5 && t.size() != 7)
        fail(at + "a vertex needs 3 coordinates ('v x y z'), got " + std::to_string(t.size() - 1) + " values");
      for (size_t k = 1; k < t.size(); ++k) {
        const double value = parse_coordinate(t[k], at);
        if (k <= 3) mesh.vertices.push_back(value);
      }
    } else if (t[0] == "f") {
      if (t.size() < 4) fail(at + "a face needs at least 3 vertices, got " + std::to_string(t.size() - 1));
      corners.clear();
      for (size_t k = 1; k < t.size(); ++k) corners.push_back(parse_corner(t[k], mesh.n_vertices(), at));
      for (size_t k = 1; k + 1 < corners.size(); ++k) {
        mesh.triangles.push_back(corners[0]);
        mesh.triangles.push_back(corners[k]);
        mesh.triangles.push_back(corners[k + 1]);
      }
    }
    // Every other statement carries no geometry we use.
  }
  if (in.bad()) fail(name + ": read error after line " + std::to_string(line_number));
  if (mesh.triangles.empty()) fail(name + ": no faces found (an OBJ mesh needs 'f' lines)");
  return mesh;
}

TriangleMesh read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot open the mesh file (missing or unreadable)");
  return parse_obj(in, path);
}

void write_obj(const std::string& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  if (!out) fail(path + ": cannot create the mesh file");
  out << std::setprecision(17);
  out << "# " << mesh.n_vertices() << " vertices, " << mesh.n_triangles() << " triangles\n";
  for (size_t v = 0; v < mesh.n_vertices(); ++v)
    out << "v " << mesh.vertices[3 * v] << ' ' << mesh.vertices[3 * v + 1] << ' ' << mesh.vertices[3 * v + 2] << '\n';
  for (size_t f = 0; f < mesh.n_triangles(); ++f)
    out << "f " << mesh.triangles[3 * f] + 1 << ' ' << mesh.triangles[3 * f + 1] + 1 << ' '
        << mesh.triangles[3 * f + 2] + 1 << '\n';
  if (!out) fail(path + ": write error");
}

double mesh_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (size_t f = 0; f < mesh.n_triangles(); ++f) area += triangle_area(mesh, f);
  return area;
}

double mesh_signed_volume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (size_t f = 0; f < mesh.n_triangles(); ++f) {
    const double* a = &mesh.vertices[3 * mesh.triangles[3 * f]];
    const double* b = &mesh.vertices[3 * mesh.triangles[3 * f + 1]];
    const double* c = &mesh.vertices[3 * mesh.triangles[3 * f + 2]];
    double bc[3];
    vec3::cross(b, c, bc);
    volume += vec3::dot(a, bc) / 6.0;
  }
  return volume;
}

void check_closed_mesh(const TriangleMesh& mesh, const std::string& name) {
  if (mesh.n_triangles() == 0) fail(name + ": the mesh has no triangles");
  for (double x : mesh.vertices)
    if (!std::isfinite(x)) fail(name + ": the mesh has a non-finite vertex coordinate");
  // Directed edge (a, b) → how often it occurs; a closed, consistently oriented mesh uses every
  // directed edge once and its reverse once.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(3 * mesh.n_triangles());
  auto key = [](std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; };
  for (size_t f = 0; f < mesh.n_triangles(); ++f) {
    const std::uint32_t* v = &mesh.triangles[3 * f];
    for (int k = 0; k < 3; ++k)
      if (v[k] >= mesh.n_vertices()) fail(name + ": triangle " + std::to_string(f + 1) + " has a vertex index out of range");
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
      fail(name + ": triangle " + std::to_string(f + 1) + " repeats a vertex");
    for (int k = 0; k < 3; ++k) {
      if (++directed[key(v[k], v[(k + 1) % 3])] > 1)
        fail(name + ": edge " + std::to_string(v[k] + 1) + "-" + std::to_string(v[(k + 1) % 3] + 1) +
             " is used twice in the same direction (inconsistent orientation or a non-manifold edge)");
    }
  }
  for (const auto& [edge, count] : directed) {
    const std::uint32_t a = static_cast<std::uint32_t>(edge >> 32), b = static_cast<std::uint32_t>(edge);
    if (!directed.count(key(b, a)))
      fail(name + ": the mesh is not closed: edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1) +
           " borders only one triangle");
  }
  const double area = mesh_area(mesh);
  for (size_t f = 0; f < mesh.n_triangles(); ++f)
    if (!(triangle_area(mesh, f) > 1e-14 * area)) fail(name + ": triangle " + std::to_string(f + 1) + " has zero area");
}

}  // namespace tfsph
