#pragma once
// The two kinds of failure the CLI tells apart: bad input (exit 2) and internal failures
// (exit 1). Messages name the file and what is wrong, in one line.
#include <stdexcept>
#include <string>

namespace inkline {

/// Bad input: unreadable or malformed file, NaN coordinates, empty mesh, bad option. The
/// message is one line: control characters (a newline in a quoted value) are escaped
/// ("\\n", "\\x01"), and it is cut at limits' kMaxMessageBytes.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what);
  /// "FILE: WHAT" (or "FILE:LINE: WHAT" when line > 0).
  InputError(const std::string& file, const std::string& what, int line = 0);
};

/// Input text as a message quotes it: 'text', its control characters escaped and cut after
/// 40 bytes ('a long valu…'), so that a message never spans lines or echoes a whole file.
std::string quote(const std::string& text);

/// Something inkline itself could not do (no OpenGL context, a failed write, …).
class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace inkline
