#include "core/errors.h"
#include "scene/mesh_values.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/limits.h"
#include "scene/parse_text.h"

namespace inkline {
namespace {

/// The characters that separate tokens: ' ', '\t', '\v', '\f' and '\r' (a table: the text
/// readers ask about every byte of a file).
constexpr auto kSpace = [] {
  std::array<bool, 256> t{};
  for (const unsigned char c : {' ', '\t', '\v', '\f', '\r'}) t[c] = true;
  return t;
}();
bool is_space(char c) { return kSpace[static_cast<unsigned char>(c)]; }

/// Most decimal digits parse_integer reads itself; longer tokens go to std::from_chars.
constexpr size_t kMaxQuickDigits = 18;

/// The token without a leading '+' (which from_chars does not take) before a digit or '.'.
std::string_view without_plus(std::string_view t) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '+' && t[1] != '-') t.remove_prefix(1);
  return t;
}

/// Whether a decimal number that does not fit in a double is tiny (it rounds to zero) rather
/// than huge: its exponent is negative, or, without one, it has no non-zero digit before the
/// point. (Wrong only for mantissas of hundreds of digits with an exponent of the other sign.)
bool is_tiny(std::string_view t) {
  const size_t e = t.find_first_of("eE");
  if (e != std::string_view::npos) return e + 1 < t.size() && t[e + 1] == '-';
  for (char c : t) {
    if (c == '.') return true;
    if (c >= '1' && c <= '9') return false;
  }
  return true;
}

/// "vertex 12": the element a message is about.
std::string where(const char* element, uint64_t index) {
  return std::string(element) + " " + std::to_string(index);
}

/// The end of the message for a coordinate beyond limits::kMaxMeshCoordinate.
std::string beyond_limit() {
  return "beyond ±" + format_number(limits::kMaxMeshCoordinate) +
         ", the largest magnitude a mesh coordinate may have";
}

}  // namespace

void split_tokens(std::string_view line, std::vector<std::string_view>& out, char comment) {
  out.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size() || (comment != '\0' && line[i] == comment)) return;
    const size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    out.push_back(line.substr(start, i - start));
  }
}

double text_coordinate(const MeshInput& in, std::string_view token, const char* element,
                       uint64_t index) {
  const std::string_view t = without_plus(token);
  const char* const end = t.data() + t.size();
  float f = 0.0f;
  const auto [fend, fec] = std::from_chars(t.data(), end, f);
  if (fend == end && fec == std::errc() && std::isfinite(f) &&
      std::abs(f) <= limits::kMaxMeshCoordinate)
    return f;  // the common case; the rest says why not
  double d = 0.0;
  const auto [dend, dec] = std::from_chars(t.data(), end, d);
  if (dend != end || (dec != std::errc() && dec != std::errc::result_out_of_range))
    in.fail_at_line(where(element, index) + ": coordinate " + quote(token) + " is not a number");
  if (!std::isfinite(d))
    in.fail_at_line(where(element, index) + " has a non-finite coordinate " + quote(token));
  if (dec == std::errc::result_out_of_range ? !is_tiny(t)
                                            : std::abs(d) > limits::kMaxMeshCoordinate)
    in.fail_at_line(where(element, index) + ": coordinate " + quote(token) + " is " +
                    beyond_limit());
  return std::copysign(0.0, d == 0.0 && t[0] == '-' ? -1.0 : d);  // too small for a float
}

double binary_coordinate(const MeshInput& in, double value, const char* element, uint64_t index) {
  if (!std::isfinite(value)) in.fail(where(element, index) + " has a non-finite coordinate");
  if (std::abs(value) > limits::kMaxMeshCoordinate)
    in.fail(where(element, index) + ": coordinate " + format_number(value) + " is " +
            beyond_limit());
  return double(float(value));
}

IntegerToken parse_integer(std::string_view token, int64_t& value) {
  {  // the common case, an optional '-' and up to 18 digits (what from_chars reads alike)
    const bool negative = !token.empty() && token[0] == '-';
    const size_t digits = token.size() - (negative ? 1 : 0);
    if (digits > 0 && digits <= kMaxQuickDigits) {
      int64_t v = 0;
      size_t i = negative ? 1 : 0;
      for (; i < token.size() && token[i] >= '0' && token[i] <= '9'; ++i) v = 10 * v + (token[i] - '0');
      if (i == token.size()) {
        value = negative ? -v : v;
        return IntegerToken::ok;
      }
    }
  }
  const std::string_view t = without_plus(token);
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (end != t.data() + t.size() || t.empty()) return IntegerToken::not_an_integer;
  if (ec == std::errc::result_out_of_range) return IntegerToken::out_of_range;
  if (ec != std::errc()) return IntegerToken::not_an_integer;
  return IntegerToken::ok;
}

uint64_t text_count(const MeshInput& in, std::string_view token, const char* what) {
  int64_t v = 0;
  switch (parse_integer(token, v)) {
    case IntegerToken::not_an_integer:
      in.fail_at_line(std::string(what) + " " + quote(token) + " is not a whole number");
    case IntegerToken::out_of_range:
      in.fail_at_line(std::string(what) + " " + quote(token) + " is out of range");
    case IntegerToken::ok:
      break;
  }
  if (v < 0) in.fail_at_line("negative " + std::string(what) + " " + std::to_string(v));
  return uint64_t(v);
}

uint32_t text_index(const MeshInput& in, std::string_view token) {
  int64_t v = 0;
  switch (parse_integer(token, v)) {
    case IntegerToken::not_an_integer:
      in.fail_at_line("vertex index " + quote(token) + " is not a whole number");
    case IntegerToken::out_of_range:
      return kNoVertex;
    case IntegerToken::ok:
      break;
  }
  return binary_index(v);
}

}  // namespace inkline
