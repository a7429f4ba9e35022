#include "scene/parse_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <sstream>
#include <system_error>

#include "core/errors.h"

namespace inkline {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  if (text.find(',') != std::string::npos) {
    std::stringstream in(text);
    for (std::string piece; std::getline(in, piece, ',');) out.push_back(trim(piece));
    if (!text.empty() && text.back() == ',') out.push_back("");
  } else {
    std::istringstream in(text);
    for (std::string piece; in >> piece;) out.push_back(piece);
  }
  return out;
}

std::optional<double> parse_double(const std::string& text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || begin == end || !std::isfinite(v)) return std::nullopt;
  return v;
}

NumberList parse_numbers(const std::string& text, size_t n) {
  NumberList out;
  const std::vector<std::string> pieces = split_list(text);
  if (pieces.empty() || (n > 0 && pieces.size() != n)) {
    out.error = "expected " + (n > 0 ? std::to_string(n) : std::string("some")) + " numbers, got '" +
                text + "'";
    return out;
  }
  for (const std::string& p : pieces) {
    const std::optional<double> v = parse_double(trim(p));
    if (!v) {
      out.error = quote(p) + " in " + quote(text) + " is not a finite number";
      out.values.clear();
      return out;
    }
    out.values.push_back(*v);
  }
  return out;
}

std::optional<int> parse_int(const std::string& text) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool is_plain_text(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7f) return false;
      ++i;
      continue;
    }
    const size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    uint32_t cp = c & (n == 2 ? 0x1f : n == 3 ? 0x0f : 0x07);
    for (size_t k = 1; k < n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3f);
    }
    const uint32_t least = n == 2 ? 0x80 : n == 3 ? 0x800 : 0x10000;
    if (cp < least || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff) || (cp >= 0x80 && cp < 0xa0)) return false;
    i += n;
  }
  return true;
}

}  // namespace inkline
