// OFF, text and binary. Text: the keyword ([ST][C][N]OFF), the counts "vertices faces
// [edges]" on the keyword's line or the next, one vertex per line (x y z, then whatever
// normal, colour or texture coordinates the keyword announces, ignored), one face per line
// ("k i0 … i(k-1)", then an optional colour, ignored); '#' starts a comment anywhere and
// blank lines are skipped. Binary ("OFF BINARY" and a line break): the counts as three int32,
// then the vertices and faces as 32-bit floats and ints.
#include <algorithm>

#include "core/limits.h"
#include "core/errors.h"
#include "scene/mesh_readers.h"
#include "scene/mesh_values.h"

namespace inkline {
namespace {

/// What the keyword [ST][C][N]OFF says each vertex carries after x y z.
struct OffKind {
  bool texcoords = false, colours = false, normals = false;
};

/// Reads the keyword; false if the token is not one. Throws for 4OFF and nOFF, whose
/// vertices have other than 3 coordinates (OpenMesh read neither).
bool parse_keyword(const MeshInput& in, std::string_view t, OffKind& kind) {
  const std::string_view token = t;
  auto take = [&](std::string_view prefix) {
    if (t.substr(0, prefix.size()) != prefix) return false;
    t.remove_prefix(prefix.size());
    return true;
  };
  kind.texcoords = take("ST");
  kind.colours = take("C");
  kind.normals = take("N");
  const bool four = take("4"), n = take("n");
  if (t != "OFF") return false;
  if (four || n)
    in.fail_at_line(quote(token) + ": vertices of other than 3 coordinates are not supported");
  return true;
}

/// The next line that has tokens once a '#' comment is cut off; false at the end.
bool next_tokens(MeshInput& in, std::vector<std::string_view>& t) {
  std::string_view line;
  while (in.next_line(line)) {
    split_tokens(line, t, '#');
    if (!t.empty()) return true;
  }
  return false;
}

/// Text OFF, from its counts (the tokens t, on the keyword's line or the next) on.
MeshFile read_text_off(MeshInput& in, std::vector<std::string_view>& t) {
  if (t.size() < 2 || t.size() > 3)
    in.fail_at_line("expected the counts 'vertices faces edges', found " +
                    std::to_string(t.size()) + " values");
  const uint64_t nv = text_count(in, t[0], "vertex count");
  const uint64_t nf = text_count(in, t[1], "face count");
  if (t.size() == 3) text_count(in, t[2], "edge count");
  check_mesh_counts(in, nv, nf);
  // The last line may lack its line break: hence the + 1.
  const uint64_t need = nv * kMinTextVertexBytes + nf * kMinTextFaceBytes;
  if (need > in.bytes_left() + 1)
    in.fail_at_line("truncated OFF: header says " + std::to_string(nv) + " vertices and " +
                    std::to_string(nf) + " faces, at least " + std::to_string(need) +
                    " bytes, and only " + std::to_string(in.bytes_left()) + " follow");

  MeshFile f;
  f.positions.reserve(nv);
  f.ends.reserve(nf);
  // Triangles, most often: room for three corners a face, but not for more corners than
  // triangle lines ("3 0 1 2" and a line break: 8 bytes) in the bytes left would hold.
  f.corners.reserve(size_t(std::min<uint64_t>(3 * nf, 3 * (in.bytes_left() / 8))));
  for (uint64_t v = 0; v < nv; ++v) {
    if (!next_tokens(in, t))
      in.fail("truncated OFF: header says " + std::to_string(nv) + " vertices, file has " +
              std::to_string(v));
    if (t.size() < 3)
      in.fail_at_line("vertex " + std::to_string(v) + " has " + std::to_string(t.size()) +
                      " coordinates, expected 3");
    f.positions.emplace_back(text_coordinate(in, t[0], "vertex", v),
                             text_coordinate(in, t[1], "vertex", v),
                             text_coordinate(in, t[2], "vertex", v));
  }
  for (uint64_t face = 0; face < nf; ++face) {
    if (!next_tokens(in, t))
      in.fail("truncated OFF: header says " + std::to_string(nf) + " faces, file has " +
              std::to_string(face));
    int64_t k = 0;
    if (parse_integer(t[0], k) != IntegerToken::ok)
      in.fail_at_line("face " + std::to_string(face) + ": corner count " + quote(t[0]) +
                      " is not a whole number");
    if (k < 0)
      in.fail_at_line("face " + std::to_string(face) + " has a negative corner count " +
                      std::to_string(k));
    if (uint64_t(k) > t.size() - 1) {
      if (in.bytes_left() == 0)
        in.fail("truncated OFF: header says " + std::to_string(nf) + " faces, file has " +
                std::to_string(face));
      in.fail_at_line("face " + std::to_string(face) + " lists " + std::to_string(t.size() - 1) +
                      " of its " + std::to_string(k) + " corners");
    }
    for (int64_t j = 1; j <= k; ++j) f.corners.push_back(text_index(in, t[size_t(j)]));
    f.end_polygon();
  }
  return f;
}

/// How binary OFF lays out a vertex and a face in one byte order. Little-endian is OpenMesh's
/// layout (x y z, [normal: 3 floats], [colour: 3 int32], [texture: 2 floats]; a face is its
/// corner count and indices); big-endian is Geomview's specification (a colour is 4 floats,
/// and a face ends with its colour: a count of 0 to 4 and that many floats).
struct BinaryLayout {
  bool big_endian;
  uint64_t vertex_bytes;    // [bytes]
  uint64_t min_face_bytes;  // a face of no corners [bytes]
};

/// Bytes of one binary scalar (int32 or float) [bytes].
constexpr uint64_t kScalarBytes = 4;
/// Scalars of a vertex's position, normal and texture coordinates.
constexpr uint64_t kPositionScalars = 3, kNormalScalars = 3, kTexcoordScalars = 2;
/// Scalars of a vertex's colour: OpenMesh's 3 ints (little-endian), Geomview's RGBA floats.
constexpr uint64_t kColourScalarsLittle = 3, kColourScalarsBig = 4;
/// Most colour components a big-endian face may have.
constexpr int32_t kMaxFaceColourComponents = 4;

/// The layout of a binary vertex and face for the keyword's extras, in one byte order.
BinaryLayout layout(const OffKind& k, bool big_endian) {
  const uint64_t colour = big_endian ? kColourScalarsBig : kColourScalarsLittle;
  const uint64_t scalars = kPositionScalars + (k.normals ? kNormalScalars : 0) +
                           (k.colours ? colour : 0) + (k.texcoords ? kTexcoordScalars : 0);
  // A face of no corners: its count, and (big-endian) its colour's count.
  return {big_endian, kScalarBytes * scalars, kScalarBytes * (big_endian ? 2 : 1)};
}

/// The counts at p in one byte order, and whether they fit the limits and the bytes left.
struct BinaryCounts {
  int32_t vertices, faces, edges;
  bool fit;
};

/// The three counts at p, read in l's byte order, checked against the bytes left.
BinaryCounts counts_of(const unsigned char* p, const BinaryLayout& l, uint64_t bytes_left) {
  BinaryCounts c{load_scalar<int32_t>(p, l.big_endian),
                 load_scalar<int32_t>(p + kScalarBytes, l.big_endian),
                 load_scalar<int32_t>(p + 2 * kScalarBytes, l.big_endian), false};
  c.fit =
      c.vertices >= 0 && c.faces >= 0 && c.edges >= 0 &&
      uint64_t(c.vertices) <= limits::kMaxMeshVertices &&
      uint64_t(c.faces) <= limits::kMaxMeshFaces &&
      uint64_t(c.vertices) * l.vertex_bytes + uint64_t(c.faces) * l.min_face_bytes <= bytes_left;
  return c;
}

/// Throws the reason little-endian counts c do not fit (as OpenMesh read them: the message
/// adds that the big-endian reading does not fit either).
[[noreturn]] void fail_counts(const MeshInput& in, const BinaryCounts& c, const BinaryLayout& l) {
  const std::string both = " (read as little-endian; as big-endian the counts do not fit either)";
  if (c.vertices < 0)
    in.fail("binary OFF: negative vertex count " + std::to_string(c.vertices) + both);
  if (c.faces < 0) in.fail("binary OFF: negative face count " + std::to_string(c.faces) + both);
  if (c.edges < 0) in.fail("binary OFF: negative edge count " + std::to_string(c.edges) + both);
  check_mesh_counts(in, uint64_t(c.vertices), uint64_t(c.faces));
  const uint64_t need =
      uint64_t(c.vertices) * l.vertex_bytes + uint64_t(c.faces) * l.min_face_bytes;
  in.fail("truncated binary OFF: header says " + std::to_string(c.vertices) + " vertices and " +
          std::to_string(c.faces) + " faces, at least " + std::to_string(need) +
          " bytes, and only " + std::to_string(in.bytes_left()) + " follow" + both);
}

/// Binary OFF, from its counts on: little-endian if its counts fit so, else big-endian.
MeshFile read_binary_off(MeshInput& in, const OffKind& kind) {
  unsigned char head[3 * kScalarBytes];
  in.read_bytes(head, sizeof head, "the binary OFF counts");
  const BinaryLayout le = layout(kind, false), be = layout(kind, true);
  const BinaryCounts cle = counts_of(head, le, in.bytes_left());
  const BinaryCounts cbe = counts_of(head, be, in.bytes_left());
  if (!cle.fit && !cbe.fit) fail_counts(in, cle, le);
  // Little-endian first: what OpenMesh read (and writes); counts that fit in both byte
  // orders are rare, since swapping the bytes of a small count makes it huge or negative.
  const BinaryLayout& l = cle.fit ? le : be;
  const BinaryCounts& c = cle.fit ? cle : cbe;

  MeshFile f;
  f.positions.reserve(size_t(c.vertices));
  f.ends.reserve(size_t(c.faces));
  std::vector<unsigned char> vertex(l.vertex_bytes);
  for (int32_t v = 0; v < c.vertices; ++v) {
    in.read_bytes(vertex.data(), vertex.size(), "vertex", uint64_t(v));
    glm::dvec3 p;
    for (int i = 0; i < 3; ++i)
      p[i] =
          binary_coordinate(in, load_scalar<float>(vertex.data() + kScalarBytes * i, l.big_endian),
                            "vertex", uint64_t(v));
    f.positions.push_back(p);
  }
  unsigned char word[kScalarBytes];
  auto read_int = [&](int32_t face) {
    in.read_bytes(word, kScalarBytes, "face", uint64_t(face));
    return load_scalar<int32_t>(word, l.big_endian);
  };
  for (int32_t face = 0; face < c.faces; ++face) {
    const int32_t k = read_int(face);
    if (k < 0)
      in.fail("binary OFF: face " + std::to_string(face) + " has a negative corner count " +
              std::to_string(k));
    if (!fits(uint64_t(k), kScalarBytes, in.bytes_left()))
      in.fail("truncated binary OFF: face " + std::to_string(face) + " has " + std::to_string(k) +
              " corners and only " + std::to_string(in.bytes_left()) + " bytes follow");
    for (int32_t j = 0; j < k; ++j) f.corners.push_back(binary_index(read_int(face)));
    f.end_polygon();
    if (!l.big_endian) continue;
    const int32_t colours = read_int(face);
    if (colours < 0 || colours > kMaxFaceColourComponents)
      in.fail("binary OFF: face " + std::to_string(face) + " has a colour of " +
              std::to_string(colours) + " components (0 to 4 expected)");
    for (int32_t j = 0; j < colours; ++j) read_int(face);
  }
  return f;
}

}  // namespace

MeshFile read_off(MeshInput& in) {
  std::vector<std::string_view> t;
  if (!next_tokens(in, t)) in.fail("no OFF keyword: the file has only blank and comment lines");
  OffKind kind;
  if (!parse_keyword(in, t[0], kind))
    in.fail_at_line("expected the keyword OFF (or COFF, NOFF, STOFF, ...), found " + quote(t[0]));
  if (t.size() > 1 && t[1] == "BINARY") {
    if (t.size() > 2) in.fail_at_line("binary OFF: unexpected " + quote(t[2]) + " after BINARY");
    return read_binary_off(in, kind);
  }
  t.erase(t.begin());
  if (t.empty() && !next_tokens(in, t)) in.fail("truncated OFF: no counts after the keyword");
  return read_text_off(in, t);
}

}  // namespace inkline
