#pragma once
// The two kinds of failure the CLI tells apart: bad input (exit 2) and internal failures
// (exit 1). Messages name the file and what is wrong, in one line.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace inkline {

/// Most characters of input text a message shows (quote(), escaped()).
constexpr size_t kQuotedChars = 24;

/// Bad input: unreadable or malformed file, NaN coordinates, empty mesh, bad option. The
/// message is one line: control characters (a newline in a quoted value) are escaped
/// ("\\n", "\\x01"), and it is cut at limits' kMaxMessageBytes.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what);
  /// "FILE: WHAT" (or "FILE:LINE: WHAT" when line > 0).
  InputError(const std::string& file, const std::string& what, int line = 0);
};

/// Input text as a message shows it: printable ASCII as it is; "\\n", "\\r", "\\t" and "\\\\"
/// for a line break, tab or backslash; every other byte (control characters, the bytes of
/// non-ASCII text or of a binary file) as "\\xNN"; at most max_chars of the text, then "...".
/// So a message never spans lines, prints raw bytes, or echoes more than a bit of a file.
std::string escaped(std::string_view text, size_t max_chars = kQuotedChars);
/// escaped(text) in single quotes: 'a long valu...'.
std::string quote(std::string_view text, size_t max_chars = kQuotedChars);

/// Something inkline itself could not do (no OpenGL context, a failed write, …).
class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace inkline
