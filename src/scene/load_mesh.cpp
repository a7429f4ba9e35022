#include "scene/load_mesh.h"

#include <algorithm>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <OpenMesh/Core/Utils/PropertyManager.hh>

#include "core/errors.h"
#include "scene/pair_edges.h"
#include "scene/read_mesh_file.h"

namespace inkline {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Name of the persistent face property marking zero-area faces (true = degenerate).
constexpr const char* kDegenerateProperty = "inkline:degenerate";

/// Adds a polygon as OpenMesh's ImporterT::add_face does (what read_mesh used): fanned into
/// triangles by TriMesh::add_face; when that fails (a complex edge or vertex), added again
/// on copies of its vertices, the copies, the face returned and its edges marked
/// non-manifold. (ImporterT's own checks, valid and distinct corners, read_mesh_file made.)
/// Returns how many of its triangles OpenMesh refused and did not add again.
size_t add_polygon(Mesh& mesh, const std::vector<Mesh::VertexHandle>& corners,
                   std::vector<Mesh::VertexHandle>& copies) {
  const size_t before = mesh.n_faces();
  Mesh::FaceHandle fh = mesh.add_face(corners);
  if (fh.is_valid()) return corners.size() - 2 - (mesh.n_faces() - before);
  copies.resize(corners.size());
  for (size_t j = 0; j < corners.size(); ++j) {
    const Mesh::Point p = mesh.point(corners[j]);  // a copy: add_vertex may move the points
    copies[j] = mesh.add_vertex(p);
    mesh.status(copies[j]).set_fixed_nonmanifold(true);
  }
  fh = mesh.add_face(copies);
  mesh.status(fh).set_fixed_nonmanifold(true);
  for (const auto eh : mesh.fe_range(fh)) mesh.status(eh).set_fixed_nonmanifold(true);
  return 0;
}

/// Builds the mesh from what the file holds, keeping OpenMesh's "complex edge" messages off
/// stderr (we count those faces instead). Returns the triangles lost (see add_polygon).
size_t build_mesh(const MeshFile& f, Mesh& mesh) {
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_face_status();
  mesh.reserve(f.positions.size(), 3 * f.positions.size(), f.n_polygons());
  // The mesh's handle of each vertex of the file: they differ once copies of the vertices of
  // a non-manifold face come between the file's vertices (STL).
  std::vector<Mesh::VertexHandle> handle_of;
  handle_of.reserve(f.positions.size());
  auto add_vertices = [&](size_t up_to) {
    while (handle_of.size() < up_to) {
      const glm::dvec3& p = f.positions[handle_of.size()];
      handle_of.push_back(mesh.add_vertex(Mesh::Point(p.x, p.y, p.z)));
    }
  };
  const bool staged = !f.vertices_before.empty();
  if (!staged) add_vertices(f.positions.size());
  std::vector<Mesh::VertexHandle> corners, copies;
  size_t lost = 0, begin = 0;
  struct Quiet {  // OpenMesh's error stream off while faces are added
    Quiet() { omerr().disable(); }
    ~Quiet() { omerr().enable(); }
  } quiet;
  for (size_t p = 0; p < f.n_polygons(); ++p) {
    if (staged) add_vertices(f.vertices_before[p]);
    corners.clear();
    for (size_t i = begin; i < f.ends[p]; ++i) corners.push_back(handle_of[f.corners[i]]);
    lost += add_polygon(mesh, corners, copies);
    begin = f.ends[p];
  }
  add_vertices(f.positions.size());
  return lost;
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

/// "N naming no vertex, …" for the faces the file's reader dropped ("" if none).
std::string dropped_summary(const FacesDropped& d) {
  std::string s;
  auto add = [&](size_t n, const char* why) {
    if (n == 0) return;
    s += (s.empty() ? " (dropped: " : ", ") + std::to_string(n) + " " + why;
  };
  add(d.bad_index, "naming a vertex the file does not have");
  add(d.too_few_corners, "of fewer than 3 corners");
  add(d.repeated_vertex, "naming a vertex twice");
  return s.empty() ? s : s + ")";
}

/// The OpenMesh mesh of what a file holds, as load_mesh builds it.
LoadedMesh mesh_of(const std::string& path, const MeshFile& file) {
  LoadedMesh out;
  const size_t lost = build_mesh(file, out.mesh);
  if (out.mesh.n_faces() == 0)
    throw InputError(path,
                     "nothing to draw: the mesh has no faces" + dropped_summary(file.dropped));

  out.report.faces_in_file = out.mesh.n_faces();
  out.report.non_manifold_faces = count_non_manifold_faces(out.mesh) + lost;
  out.report.degenerate_faces = mark_degenerate_faces(out.mesh);
  out.report.bad_index_faces = file.dropped.bad_index;
  out.report.too_few_corners_faces = file.dropped.too_few_corners;
  out.report.repeated_vertex_faces = file.dropped.repeated_vertex;
  return out;
}

/// Whether the triangle's corners are collinear (or coincide), decided exactly, as
/// is_degenerate decides it for a face of the mesh.
bool is_collinear(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return CGAL::collinear(Kernel::Point_3(a.x, a.y, a.z), Kernel::Point_3(b.x, b.y, b.z),
                         Kernel::Point_3(c.x, c.y, c.z));
}

}  // namespace

LoadedMesh load_mesh(const std::string& path) { return mesh_of(path, read_mesh_file(path)); }

LoadedSoup load_mesh_soup(const std::string& path) {
  MeshFile file = read_mesh_file(path);
  LoadedSoup out;
  std::vector<glm::uvec3> triangles = fan_triangles(file);
  if (triangles.empty() || !pair_edges(file.positions.size(), triangles, out.soup.edges)) {
    triangles = {};
    LoadedMesh m = mesh_of(path, file);
    file = {};
    out.soup = soup_of(m.mesh);
    out.report = m.report;
    return out;
  }
  MeshSoup& s = out.soup;
  s.positions = std::move(file.positions);
  s.faces = std::move(triangles);
  s.face_flags.assign(s.faces.size(), 0);
  size_t degenerate = 0;
  for (size_t f = 0; f < s.faces.size(); ++f) {
    const glm::uvec3& t = s.faces[f];
    if (!is_collinear(s.positions[t[0]], s.positions[t[1]], s.positions[t[2]])) continue;
    s.face_flags[f] = kFaceDegenerate;
    ++degenerate;
  }
  out.report.faces_in_file = s.faces.size();
  out.report.degenerate_faces = degenerate;
  out.report.bad_index_faces = file.dropped.bad_index;
  out.report.too_few_corners_faces = file.dropped.too_few_corners;
  out.report.repeated_vertex_faces = file.dropped.repeated_vertex;
  return out;
}

MeshSoup soup_of(const Mesh& mesh) {
  MeshSoup s;
  s.positions.reserve(mesh.n_vertices());
  for (const auto vh : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(vh);
    s.positions.emplace_back(p[0], p[1], p[2]);
  }
  OpenMesh::FPropHandleT<bool> degenerate;
  const bool has_degenerate = mesh.get_property_handle(degenerate, kDegenerateProperty);
  s.faces.reserve(mesh.n_faces());
  s.face_flags.reserve(mesh.n_faces());
  for (const auto fh : mesh.faces()) {
    glm::uvec3 c(0);
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) c[k++] = uint32_t(vh.idx());
    s.faces.push_back(c);
    uint8_t flags = 0;
    if (has_degenerate && mesh.property(degenerate, fh)) flags |= kFaceDegenerate;
    if (mesh.has_face_status() && mesh.status(fh).fixed_nonmanifold()) flags |= kFaceNonManifold;
    s.face_flags.push_back(flags);
  }
  s.edges.reserve(mesh.n_edges());
  auto face_of = [&](Mesh::HalfedgeHandle h) {
    const auto fh = mesh.face_handle(h);
    return fh.is_valid() ? uint32_t(fh.idx()) : SoupEdge::kNoFace;
  };
  for (const auto eh : mesh.edges()) {
    const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
    s.edges.push_back({uint32_t(mesh.from_vertex_handle(h0).idx()),
                       uint32_t(mesh.to_vertex_handle(h0).idx()), face_of(h0), face_of(h1)});
  }
  return s;
}

}  // namespace inkline
