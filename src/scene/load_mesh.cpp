#include "scene/load_mesh.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Utils/PropertyManager.hh>

#include "core/errors.h"

namespace inkline {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Name of the persistent face property marking zero-area faces (true = degenerate).
constexpr const char* kDegenerateProperty = "inkline:degenerate";

/// File extensions OpenMesh reads for us (lower case, without the dot).
const std::vector<std::string> kMeshExtensions = {"off", "obj", "ply", "stl"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The extension of path, lower case, without the dot ("" if none).
std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  return ext.empty() ? ext : lower(ext.substr(1));
}

// ---------------------------------------------------------------------------------------
// OFF header check. OpenMesh accepts a truncated ASCII OFF file without complaint, so we
// count the vertex and face lines ourselves and compare them with the header.

/// The counts an ASCII OFF file declares and the vertex / face lines it really holds.
struct OffCounts {
  long declared_vertices = 0;
  long declared_faces = 0;
  long vertex_lines = 0;
  long face_lines = 0;  // complete face lines only (an index list cut short is not counted)
};

/// Splits a line into whitespace-separated tokens, dropping a '#' comment.
std::vector<std::string> tokens_of(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

/// Whether a face line "k i0 i1 … i(k-1) [colour]" has all k indices.
bool is_complete_face_line(const std::vector<std::string>& t) {
  char* end = nullptr;
  const long k = std::strtol(t[0].c_str(), &end, 10);
  return *end == '\0' && k > 0 && static_cast<long>(t.size()) >= k + 1;
}

/// Reads the header and counts lines of an ASCII OFF file. Returns nothing for a binary
/// OFF file (which OpenMesh checks itself) or a header we cannot read (OpenMesh then fails
/// and reports it).
std::optional<OffCounts> count_off(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> t;
  // The first non-empty line starts with the keyword: OFF, COFF, NOFF, STOFF, 4OFF, …
  while (std::getline(in, line) && (t = tokens_of(line)).empty()) {}
  if (t.empty()) return std::nullopt;
  const std::string keyword = t[0];
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") return std::nullopt;
  if (keyword.find("n") != std::string::npos) return std::nullopt;  // nOFF: dimension line
  t.erase(t.begin());
  if (!t.empty() && t[0] == "BINARY") return std::nullopt;
  // The counts "nv nf ne" follow on the same line or on the next non-empty one.
  while (t.empty() && std::getline(in, line)) t = tokens_of(line);
  OffCounts c;
  if (t.size() < 2) return std::nullopt;
  try {
    c.declared_vertices = std::stol(t[0]);
    c.declared_faces = std::stol(t[1]);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  while (std::getline(in, line)) {
    t = tokens_of(line);
    if (t.empty()) continue;
    if (c.vertex_lines < c.declared_vertices) ++c.vertex_lines;
    else if (is_complete_face_line(t)) ++c.face_lines;
  }
  return c;
}

/// Throws if an ASCII OFF file holds fewer vertices or faces than its header says.
void check_off_not_truncated(const std::string& path) {
  const std::optional<OffCounts> c = count_off(path);
  if (!c) return;
  if (c->vertex_lines < c->declared_vertices)
    throw InputError(path, "truncated OFF: header says " + std::to_string(c->declared_vertices) +
                               " vertices, file has " + std::to_string(c->vertex_lines));
  if (c->face_lines < c->declared_faces)
    throw InputError(path, "truncated OFF: header says " + std::to_string(c->declared_faces) +
                               " faces, file has " + std::to_string(c->face_lines));
}

// ---------------------------------------------------------------------------------------
// Non-finite coordinates in text files. OpenMesh's text readers stop at (or misread) a
// "nan" or "inf" token instead of failing, so a NaN would surface as a confusing "no faces"
// or a silently wrong vertex. We scan the vertex lines of ASCII files ourselves first;
// binary files carry IEEE values that check_finite() catches after the read.

/// Whether a token is a number that is NaN, infinite, or overflows a double.
bool is_non_finite_number(const std::string& token) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return false;  // not a number at all: OpenMesh's business
  return !std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0);
}

/// Whether any of the tokens t[first], t[first+1], t[first+2] is non-finite.
bool has_non_finite_xyz(const std::vector<std::string>& t, size_t first) {
  for (size_t i = first; i < first + 3 && i < t.size(); ++i)
    if (is_non_finite_number(t[i])) return true;
  return false;
}

std::string non_finite_message(const std::string& element, long index) {
  return element + " " + std::to_string(index) + " has a non-finite coordinate";
}

/// OBJ: "v x y z" lines, numbered from 0 like the mesh's vertices.
std::optional<std::string> scan_obj(std::istream& in) {
  long vertex = 0;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> t = tokens_of(line);
    if (t.empty() || t[0] != "v") continue;
    if (has_non_finite_xyz(t, 1)) return non_finite_message("vertex", vertex);
    ++vertex;
  }
  return std::nullopt;
}

/// ASCII STL: "vertex x y z" lines; reported by facet, since STL corners are merged.
std::optional<std::string> scan_stl(std::istream& in) {
  long facet = -1;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> t = tokens_of(line);
    if (t.empty()) continue;
    if (t[0] == "facet") ++facet;
    if (t[0] == "vertex" && has_non_finite_xyz(t, 1)) return non_finite_message("facet", facet);
  }
  return std::nullopt;
}

/// ASCII PLY: the lines of the "vertex" element, columns of properties x, y and z.
std::optional<std::string> scan_ply(std::istream& in) {
  struct Element { std::string name; long count = 0; std::vector<size_t> xyz_columns; };
  std::vector<Element> elements;
  bool ascii = false;
  size_t column = 0;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> t = tokens_of(line);
    if (t.empty()) continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") ascii = t.size() > 1 && t[1] == "ascii";
    if (t[0] == "element" && t.size() >= 3) {
      elements.push_back({t[1], std::atol(t[2].c_str()), {}});
      column = 0;
    }
    if (t[0] == "property" && !elements.empty() && t.size() >= 3) {
      const std::string& name = t.back();
      if (t[1] != "list" && (name == "x" || name == "y" || name == "z"))
        elements.back().xyz_columns.push_back(column);
      ++column;
    }
  }
  if (!ascii) return std::nullopt;
  for (const Element& e : elements) {
    for (long i = 0; i < e.count; ++i) {
      std::string line;
      if (!std::getline(in, line)) return std::nullopt;  // truncated: OpenMesh reports it
      if (e.name != "vertex") continue;
      const std::vector<std::string> t = tokens_of(line);
      for (size_t c : e.xyz_columns)
        if (c < t.size() && is_non_finite_number(t[c])) return non_finite_message("vertex", i);
    }
  }
  return std::nullopt;
}

/// OFF: the nv vertex lines after the header (COFF / NOFF extras follow x y z).
std::optional<std::string> scan_off(std::istream& in) {
  std::string line;
  std::vector<std::string> t;
  while (std::getline(in, line) && (t = tokens_of(line)).empty()) {}
  if (t.empty() || t[0].find("OFF") == std::string::npos) return std::nullopt;
  if (t.size() > 1 && t[1] == "BINARY") return std::nullopt;
  t.erase(t.begin());
  while (t.empty() && std::getline(in, line)) t = tokens_of(line);
  const long nv = t.empty() ? 0 : std::atol(t[0].c_str());
  for (long vertex = 0; vertex < nv && std::getline(in, line);) {
    t = tokens_of(line);
    if (t.empty()) continue;
    if (has_non_finite_xyz(t, 0)) return non_finite_message("vertex", vertex);
    ++vertex;
  }
  return std::nullopt;
}

/// Throws if a text mesh file has a NaN, infinite or overflowing vertex coordinate.
void check_text_coordinates_finite(const std::string& path, const std::string& ext) {
  std::ifstream in(path);
  std::optional<std::string> problem;
  if (ext == "off") problem = scan_off(in);
  else if (ext == "obj") problem = scan_obj(in);
  else if (ext == "ply") problem = scan_ply(in);
  else if (ext == "stl") problem = scan_stl(in);
  if (problem) throw InputError(path, *problem);
}

// ---------------------------------------------------------------------------------------
// Reading and validation.

/// Checks that the file exists, is readable, not empty, and has a known extension.
void check_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "no such file (or not a regular file)");
  if (!std::ifstream(path)) throw InputError(path, "cannot open the file for reading");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(path, "file is empty");
  const std::string ext = extension_of(path);
  if (std::find(kMeshExtensions.begin(), kMeshExtensions.end(), ext) == kMeshExtensions.end())
    throw InputError(path, "unknown mesh format '." + ext + "' (expected .off, .obj, .ply or .stl)");
}

/// Reads the mesh with OpenMesh IO, keeping OpenMesh's per-face "complex edge" messages off
/// stderr: we count those faces instead.
void read_with_openmesh(const std::string& path, Mesh& mesh) {
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_face_status();
  OpenMesh::IO::Options opt;
  omerr().disable();
  const bool ok = OpenMesh::IO::read_mesh(mesh, path, opt);
  omerr().enable();
  if (!ok) throw InputError(path, "OpenMesh could not read the file (malformed or unsupported)");
}

/// Throws for the first vertex with a NaN or infinite coordinate.
void check_finite(const std::string& path, const Mesh& mesh) {
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(path, "vertex " + std::to_string(vh.idx()) + " has a non-finite coordinate");
  }
}

/// Whether the three corners of a triangle are collinear (or coincide), decided exactly.
bool is_degenerate(const Mesh& mesh, OpenMesh::FaceHandle fh) {
  std::vector<Kernel::Point_3> corners;
  for (const auto vh : mesh.fv_range(fh)) {
    const auto& p = mesh.point(vh);
    corners.emplace_back(p[0], p[1], p[2]);
  }
  return corners.size() == 3 && CGAL::collinear(corners[0], corners[1], corners[2]);
}

/// Marks zero-area faces in the persistent "inkline:degenerate" property; returns the count.
size_t mark_degenerate_faces(Mesh& mesh) {
  auto degenerate =
      OpenMesh::getOrMakeProperty<OpenMesh::FaceHandle, bool>(mesh, kDegenerateProperty);
  size_t count = 0;
  for (const auto fh : mesh.faces()) {
    degenerate[fh] = is_degenerate(mesh, fh);
    if (degenerate[fh]) ++count;
  }
  OpenMesh::FPropHandleT<bool> handle;
  if (mesh.get_property_handle(handle, kDegenerateProperty))
    mesh.property(handle).set_persistent(true);
  return count;
}

/// Faces OpenMesh had to detach from the rest ("complex edge": their vertices duplicated).
size_t count_non_manifold_faces(const Mesh& mesh) {
  return static_cast<size_t>(std::count_if(mesh.faces_begin(), mesh.faces_end(), [&](auto fh) {
    return mesh.status(fh).fixed_nonmanifold();
  }));
}

}  // namespace

LoadedMesh load_mesh(const std::string& path) {
  check_file(path);
  const std::string ext = extension_of(path);
  if (ext == "off") check_off_not_truncated(path);
  check_text_coordinates_finite(path, ext);

  LoadedMesh out;
  read_with_openmesh(path, out.mesh);
  if (out.mesh.n_faces() == 0) throw InputError(path, "mesh has no faces");
  check_finite(path, out.mesh);

  out.report.faces_in_file = out.mesh.n_faces();
  out.report.non_manifold_faces = count_non_manifold_faces(out.mesh);
  out.report.degenerate_faces = mark_degenerate_faces(out.mesh);
  return out;
}

}  // namespace inkline
