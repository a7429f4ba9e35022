// PLY: the header ("ply", "format …", "element NAME COUNT", "property TYPE NAME", "property
// list COUNT_TYPE ITEM_TYPE NAME", "comment …", "obj_info …", "end_header"), then each element's
// items in the header's order, as text tokens (ascii) or packed scalars (binary, either byte
// order). The vertex element's x, y, z (any scalar type) and the face element's vertex_indices
// (or vertex_index) list are read; everything else is skipped by its declared size.
#include <algorithm>
#include <array>

#include "core/errors.h"
#include "scene/mesh_readers.h"
#include "scene/mesh_values.h"

namespace inkline {
namespace {

/// The scalar types of PLY.
enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

/// One of PLY's names for a type.
struct TypeName {
  std::string_view name;
  Type type;
};
/// PLY's type names, both spellings of each.
constexpr std::array<TypeName, 16> kTypeNames = {{
    {"char", Type::int8},     {"int8", Type::int8},       {"uchar", Type::uint8},
    {"uint8", Type::uint8},   {"short", Type::int16},     {"int16", Type::int16},
    {"ushort", Type::uint16}, {"uint16", Type::uint16},   {"int", Type::int32},
    {"int32", Type::int32},   {"uint", Type::uint32},     {"uint32", Type::uint32},
    {"float", Type::float32}, {"float32", Type::float32}, {"double", Type::float64},
    {"float64", Type::float64}}};

/// Bytes of one binary scalar of type t.
uint64_t size_of(Type t) {
  switch (t) {
    case Type::int8:
    case Type::uint8:
      return 1;
    case Type::int16:
    case Type::uint16:
      return 2;
    case Type::int32:
    case Type::uint32:
    case Type::float32:
      return 4;
    case Type::float64:
      return 8;
  }
  return 8;
}

bool is_integer(Type t) { return t != Type::float32 && t != Type::float64; }

/// A property of an element as the header declares it, and what the reader takes from it.
struct Property {
  std::string name;
  Type type = Type::float32;  // of the value, or of a list's items
  bool list = false;
  Type count_type = Type::uint8;  // of a list's count
  int axis = -1;                  // the vertex coordinate it is (0, 1, 2 for x, y, z), if any
  bool corners = false;           // whether it is the face element's list of vertex indices
};

/// An element as the header declares it: a name, a count of items, their properties.
struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

/// How the body is stored.
enum class Format { ascii, little_endian, big_endian };

/// What the header declares.
struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
};

/// The type a PLY type name names; throws at the line for an unknown one.
Type type_of(const MeshInput& in, std::string_view name) {
  for (const TypeName& t : kTypeNames)
    if (t.name == name) return t.type;
  in.fail_at_line("unknown PLY type " + quote(name));
}

/// Reads the header up to and with its end_header line; throws for anything else in it.
Header read_header(MeshInput& in) {
  std::string_view line;
  std::vector<std::string_view> t;
  in.next_line(line);
  split_tokens(line, t, '\0');
  if (t.size() != 1 || (t[0] != "ply" && t[0] != "PLY"))
    in.fail_at_line("not a PLY file: the first line is " + quote(line) + ", not 'ply'");
  Header h;
  bool has_format = false;
  for (;;) {
    if (!in.next_line(line)) in.fail("PLY header has no end_header line");
    split_tokens(line, t, '\0');
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      if (t.size() != 3 || has_format) in.fail_at_line("expected one line 'format TYPE 1.0'");
      if (t[1] == "ascii")
        h.format = Format::ascii;
      else if (t[1] == "binary_little_endian")
        h.format = Format::little_endian;
      else if (t[1] == "binary_big_endian")
        h.format = Format::big_endian;
      else
        in.fail_at_line("unknown PLY format " + quote(t[1]));
      has_format = true;
    } else if (t[0] == "element") {
      if (t.size() != 3) in.fail_at_line("expected 'element NAME COUNT'");
      h.elements.push_back({std::string(t[1]), text_count(in, t[2], "element count"), {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) in.fail_at_line("a property before any element");
      Property p;
      if (t.size() == 5 && t[1] == "list") {
        p.list = true;
        p.count_type = type_of(in, t[2]);
        p.type = type_of(in, t[3]);
        if (!is_integer(p.count_type)) in.fail_at_line("a list whose count is not an integer type");
      } else if (t.size() == 3) {
        p.type = type_of(in, t[1]);
      } else {
        in.fail_at_line("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      p.name = std::string(t.back());
      h.elements.back().properties.push_back(std::move(p));
    } else {
      in.fail_at_line("unknown PLY header line " + quote(line) +
                      " (the header ends with end_header)");
    }
  }
  if (!has_format) in.fail("PLY header has no format line");
  return h;
}

/// Gives the vertex element's x, y, z and the face element's index list their roles, and
/// returns the vertex and face counts. Throws for a missing or doubled element or property.
std::pair<uint64_t, uint64_t> assign_roles(const MeshInput& in, Header& h) {
  Element *vertex = nullptr, *face = nullptr;
  for (Element& e : h.elements) {
    if (e.name != "vertex" && e.name != "face") continue;
    Element*& slot = e.name == "vertex" ? vertex : face;
    if (slot) in.fail("PLY header has two '" + e.name + "' elements");
    slot = &e;
  }
  if (!vertex) in.fail("PLY header has no vertex element");
  const std::array<std::string, 3> axes = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    Property* found = nullptr;
    for (Property& p : vertex->properties) {
      if (p.name != axes[axis]) continue;
      if (found || p.list)
        in.fail("PLY vertex element: property " + axes[axis] + " twice or as a list");
      found = &p;
    }
    if (!found) in.fail("PLY vertex element has no property " + axes[axis]);
    found->axis = axis;
  }
  if (!face) return {vertex->count, 0};
  for (Property& p : face->properties)
    if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
      if (!is_integer(p.type))
        in.fail("PLY face element: " + p.name + " is not a list of integers");
      p.corners = true;
      return {vertex->count, face->count};
    }
  in.fail("PLY face element has no vertex_indices list");
}

/// The smallest size of one item of e [bytes]: in text a value per property (a list: its
/// count), in binary each scalar and each list's count.
uint64_t min_item_bytes(const Element& e, Format f) {
  uint64_t n = 0;
  for (const Property& p : e.properties)
    n += f == Format::ascii ? kMinTextValueBytes : size_of(p.list ? p.count_type : p.type);
  return n;
}

/// Throws unless every element's items fit the bytes after the header (the last text line
/// may lack its line break), before anything is allocated for them.
void check_sizes(const MeshInput& in, const Header& h) {
  const uint64_t available = in.bytes_left() + (h.format == Format::ascii ? 1 : 0);
  uint64_t need = 0;
  for (const Element& e : h.elements) {
    const uint64_t per = min_item_bytes(e, h.format);
    if (!fits(e.count, per, available - need))
      in.fail("truncated PLY: header says " + std::to_string(e.count) + " '" + e.name +
              "' items of at least " + std::to_string(per) + " bytes, more than the " +
              std::to_string(available - need) + " bytes left for them");
    need += e.count * per;
  }
}

/// The value of type t stored at b in the byte order be says, as a double.
double decode_real(const unsigned char* b, Type t, bool be) {
  switch (t) {
    case Type::int8:
      return load_scalar<int8_t>(b, be);
    case Type::uint8:
      return load_scalar<uint8_t>(b, be);
    case Type::int16:
      return load_scalar<int16_t>(b, be);
    case Type::uint16:
      return load_scalar<uint16_t>(b, be);
    case Type::int32:
      return load_scalar<int32_t>(b, be);
    case Type::uint32:
      return load_scalar<uint32_t>(b, be);
    case Type::float32:
      return load_scalar<float>(b, be);
    case Type::float64:
      return load_scalar<double>(b, be);
  }
  return 0.0;
}

/// An integer type's value (read_header and assign_roles let only those through).
int64_t decode_integer(const unsigned char* b, Type t, bool be) {
  return int64_t(decode_real(b, t, be));  // every 32-bit integer is exact in a double
}

/// The text tokens of the body, across lines.
class Tokens {
 public:
  explicit Tokens(MeshInput& in) : in_(in) {}
  /// The next token, of item `item` of e (for the message when the file ends first).
  std::string_view next(const Element& e, uint64_t item) {
    while (at_ == tokens_.size()) {
      std::string_view line;
      if (!in_.next_line(line))
        in_.fail("truncated PLY: the file ends inside '" + e.name + "' " + std::to_string(item) +
                 " of the " + std::to_string(e.count) + " the header declares");
      split_tokens(line, tokens_, '\0');
      at_ = 0;
    }
    return tokens_[at_++];
  }

 private:
  MeshInput& in_;
  std::vector<std::string_view> tokens_;
  size_t at_ = 0;
};

/// Reads the items of e from text tokens into f (positions of the vertex element, polygons
/// of the face element's index list; the rest is skipped).
void read_ascii_element(MeshInput& in, Tokens& tokens, const Element& e, MeshFile& f) {
  const bool is_vertex = e.name == "vertex";
  for (uint64_t item = 0; item < e.count; ++item) {
    glm::dvec3 p(0.0);
    for (const Property& prop : e.properties) {
      if (!prop.list) {
        const std::string_view t = tokens.next(e, item);
        if (prop.axis >= 0) p[prop.axis] = text_coordinate(in, t, "vertex", item);
        continue;
      }
      const uint64_t n = text_count(in, tokens.next(e, item), "list count");
      for (uint64_t i = 0; i < n; ++i) {
        const std::string_view t = tokens.next(e, item);
        if (prop.corners) f.corners.push_back(text_index(in, t));
      }
      if (prop.corners) f.end_polygon();
    }
    if (is_vertex) f.positions.push_back(p);
  }
}

/// Reads the items of e from packed scalars into f, as read_ascii_element does; an element
/// of scalars only that is neither vertex nor face is skipped whole.
void read_binary_element(MeshInput& in, const Element& e, bool be, MeshFile& f) {
  const bool is_vertex = e.name == "vertex";
  const char* what = e.name.c_str();
  bool scalars_only = true;
  for (const Property& prop : e.properties) scalars_only = scalars_only && !prop.list;
  if (scalars_only && !is_vertex) {  // skipped whole: check_sizes made sure it fits
    in.skip_bytes(e.count * min_item_bytes(e, Format::little_endian), what);
    return;
  }
  unsigned char b[sizeof(double)];  // the largest scalar
  for (uint64_t item = 0; item < e.count; ++item) {
    glm::dvec3 p(0.0);
    for (const Property& prop : e.properties) {
      if (!prop.list) {
        in.read_bytes(b, size_of(prop.type), what, item);
        if (prop.axis >= 0)
          p[prop.axis] = binary_coordinate(in, decode_real(b, prop.type, be), "vertex", item);
        continue;
      }
      in.read_bytes(b, size_of(prop.count_type), what, item);
      const int64_t n = decode_integer(b, prop.count_type, be);
      const uint64_t bytes = size_of(prop.type);
      if (n < 0 || !fits(uint64_t(n), bytes, in.bytes_left()))
        in.fail("PLY '" + e.name + "' " + std::to_string(item) + ": list count " +
                std::to_string(n) + (n < 0 ? " is negative" : " is more than the file holds"));
      if (!prop.corners) {
        in.skip_bytes(uint64_t(n) * bytes, what, item);
        continue;
      }
      for (int64_t i = 0; i < n; ++i) {
        in.read_bytes(b, bytes, what, item);
        f.corners.push_back(binary_index(decode_integer(b, prop.type, be)));
      }
      f.end_polygon();
    }
    if (is_vertex) f.positions.push_back(p);
  }
}

}  // namespace

MeshFile read_ply(MeshInput& in) {
  Header h = read_header(in);
  const auto [vertices, faces] = assign_roles(in, h);
  check_mesh_counts(in, vertices, faces);
  check_sizes(in, h);
  MeshFile f;
  f.positions.reserve(vertices);
  f.ends.reserve(faces);
  // Triangles, most often; at most a corner for every 4 bytes left (an int32 index).
  f.corners.reserve(size_t(std::min<uint64_t>(3 * faces, in.bytes_left() / 4)));
  size_t wanted = 0;  // the vertex and face elements not read yet
  for (const Element& e : h.elements) wanted += e.name == "vertex" || e.name == "face";
  Tokens tokens(in);
  for (const Element& e : h.elements) {
    if (wanted == 0) break;  // the elements after the vertices and faces need not be read
    if (e.properties.empty()) continue;  // items of nothing: nothing to read, however many
    if (h.format == Format::ascii)
      read_ascii_element(in, tokens, e, f);
    else
      read_binary_element(in, e, h.format == Format::big_endian, f);
    wanted -= e.name == "vertex" || e.name == "face";
  }
  return f;
}

}  // namespace inkline
