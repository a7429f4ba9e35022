#pragma once
// The values mesh files hold, read one way for every format: the tokens and numbers of the
// text formats, the scalars of the binary ones, and the check every coordinate passes.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "scene/mesh_input.h"

namespace inkline {

/// The corner index a reader stores for an index that names no vertex (negative, or too
/// large for any mesh); the faces that hold one are dropped and counted.
constexpr uint32_t kNoVertex = 0xffffffffu;

/// Splits a line into its tokens, separated by spaces, tabs, "\v" and "\f", and stops at the
/// first token that begins with `comment` (if it is not '\0'). Clears out first.
void split_tokens(std::string_view line, std::vector<std::string_view>& out, char comment);

/// One coordinate token of a text file: a decimal number (a leading '+' allowed), rounded
/// straight from the text to single precision, as OpenMesh's readers read a float. Throws
/// InputError at in's current line, naming `element` and its `index` ("vertex 12"), for a
/// token that is not a number, a NaN or an infinity, and a magnitude beyond
/// limits::kMaxMeshCoordinate.
double text_coordinate(const MeshInput& in, std::string_view token, const char* element,
                       uint64_t index);

/// A coordinate of a binary file, as double: the same checks as text_coordinate (at the
/// file, not a line); returns it rounded to single precision.
double binary_coordinate(const MeshInput& in, double value, const char* element, uint64_t index);

/// What parse_integer found.
enum class IntegerToken { ok, not_an_integer, out_of_range };
/// A whole token as a decimal integer (a leading '+' allowed); out_of_range when it does not
/// fit in 64 bits.
IntegerToken parse_integer(std::string_view token, int64_t& value);

/// A count from a header (of vertices, faces, corners, list entries): a whole non-negative
/// decimal integer. Throws InputError at in's current line, naming `what` ("vertex count"),
/// for anything else.
uint64_t text_count(const MeshInput& in, std::string_view token, const char* what);

/// A vertex index of a text file, counted from 0 (OFF, PLY): kNoVertex when it is negative or
/// too large for any mesh. Throws InputError at in's current line for a token that is not an
/// integer.
uint32_t text_index(const MeshInput& in, std::string_view token);

/// A vertex index of a binary file (any integer type, as int64): kNoVertex when it names
/// no vertex any mesh may have.
inline uint32_t binary_index(int64_t value) {
  return value < 0 || value >= int64_t(kNoVertex) ? kNoVertex : uint32_t(value);
}

/// The value of type T stored at p in little- or big-endian byte order.
template <typename T>
T load_scalar(const unsigned char* p, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

/// Whether `count` items of at least `per_item` bytes each fit in `available` bytes (without
/// overflowing the product): how a header's counts are checked against the file's size
/// before anything is allocated for them.
inline bool fits(uint64_t count, uint64_t per_item, uint64_t available) {
  return per_item == 0 || count <= available / per_item;
}

}  // namespace inkline
