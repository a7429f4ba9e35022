#include "core/errors.h"

#include <sstream>

#include "core/limits.h"

namespace inkline {

namespace {

// Appends byte c to out, escaped: \n \r \t by name, control bytes as \xNN; with
// ascii_only, also '\\' and every byte past ASCII (quoted input), else those stay as they
// are (a whole message keeps its file names' UTF-8).
void append_escaped(std::string& out, unsigned char c, bool ascii_only) {
  static const char* hex = "0123456789abcdef";
  if (c == '\n') out += "\\n";
  else if (c == '\r') out += "\\r";
  else if (c == '\t') out += "\\t";
  else if (c == '\\' && ascii_only) out += "\\\\";
  else if (c < 0x20 || c == 0x7f || (c > 0x7f && ascii_only)) out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
  else out += char(c);
}

// One line: control characters escaped, cut after max_bytes at a character's start, the cut
// marked with "...".
std::string one_line(const std::string& text, size_t max_bytes) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (out.size() >= max_bytes && (c & 0xC0) != 0x80) return out + "...";
    append_escaped(out, c, false);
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
  std::string out;
  for (size_t i = 0; i < text.size() && i < max_chars; ++i) append_escaped(out, static_cast<unsigned char>(text[i]), true);
  if (text.size() > max_chars) out += "...";
  return out;
}

std::string quote(std::string_view text, size_t max_chars) { return "'" + escaped(text, max_chars) + "'"; }

}  // namespace inkline
