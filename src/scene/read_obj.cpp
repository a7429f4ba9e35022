// OBJ: "v x y z [w | r g b]" and "f c0 c1 c2 …" lines, where a corner is v, v/vt, v/vt/vn or
// v//vn, counted from 1, or from the end of the vertices so far when negative (-1 is the last
// one). '#' starts a comment; every other statement (vt, vn, g, o, s, usemtl, mtllib, l, …)
// is ignored, so no material or other file is ever opened.
#include "core/errors.h"
#include "scene/mesh_readers.h"
#include "scene/mesh_values.h"

namespace inkline {
namespace {

/// The vertex of a face corner token ("12", "12/3", "12/3/4", "-1//4"), 0-based, given how
/// many vertices come before the face; kNoVertex for one that names none.
uint32_t corner_vertex(const MeshInput& in, std::string_view token, uint64_t vertices_so_far) {
  const std::string_view v = token.substr(0, token.find('/'));
  int64_t i = 0;
  const IntegerToken status = parse_integer(v, i);
  if (status == IntegerToken::not_an_integer)
    in.fail_at_line("face corner " + quote(token) + " does not start with a vertex index");
  if (status == IntegerToken::out_of_range || i == 0) return kNoVertex;
  if (i > 0) return binary_index(i - 1);
  const int64_t from_end = int64_t(vertices_so_far) + i;  // i = -1: the last vertex so far
  return binary_index(from_end);
}

}  // namespace

MeshFile read_obj(MeshInput& in) {
  MeshFile f;
  f.remove_repeated_corners = true;
  std::vector<std::string_view> t;
  std::string_view line;
  while (in.next_line(line)) {
    split_tokens(line, t, '#');
    if (t.empty()) continue;
    if (t[0] == "v") {
      const uint64_t v = f.positions.size();
      if (t.size() < 4)
        in.fail_at_line("vertex " + std::to_string(v) + " has " + std::to_string(t.size() - 1) +
                        " coordinates, expected 3");
      check_mesh_counts(in, v + 1, 0);
      f.positions.emplace_back(text_coordinate(in, t[1], "vertex", v),
                               text_coordinate(in, t[2], "vertex", v),
                               text_coordinate(in, t[3], "vertex", v));
    } else if (t[0] == "f") {
      check_mesh_counts(in, 0, f.n_polygons() + 1);
      for (size_t i = 1; i < t.size(); ++i)
        f.corners.push_back(corner_vertex(in, t[i], f.positions.size()));
      f.end_polygon();
    }
  }
  return f;
}

}  // namespace inkline
