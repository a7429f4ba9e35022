#include "core/errors.h"

#include <sstream>

#include "core/limits.h"

namespace inkline {

namespace {

// Escapes control characters (a whole message stays one line; file names keep their UTF-8)
// and cuts the text after max_bytes, at a character's start, marking the cut with "...".
std::string one_line(const std::string& text, size_t max_bytes) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (out.size() >= max_bytes && (c & 0xC0) != 0x80) return out + "...";
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else out += char(c);
  }
  return out;
}

std::string located(const std::string& file, const std::string& what, int line) {
  std::ostringstream s;  // (not string +: GCC 12 warns falsely there, bug 105329)
  s << file;
  if (line > 0) s << ':' << line;
  s << ": " << what;
  return s.str();
}

}  // namespace

InputError::InputError(const std::string& what)
    : std::runtime_error(one_line(what, limits::kMaxMessageBytes)) {}

InputError::InputError(const std::string& file, const std::string& what, int line)
    : std::runtime_error(one_line(located(file, what, line), limits::kMaxMessageBytes)) {}

std::string escaped(std::string_view text, size_t max_chars) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < text.size() && i < max_chars; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c == '\\') out += "\\\\";
    else if (c >= 0x20 && c < 0x7f) out += char(c);
    else out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
  }
  if (text.size() > max_chars) out += "...";
  return out;
}

std::string quote(std::string_view text, size_t max_chars) { return "'" + escaped(text, max_chars) + "'"; }

}  // namespace inkline
