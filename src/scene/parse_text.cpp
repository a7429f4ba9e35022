#include "scene/parse_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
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

}  // namespace inkline
