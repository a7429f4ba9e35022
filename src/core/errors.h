#pragma once
// The two kinds of failure the CLI tells apart: bad input (exit 2) and internal failures
// (exit 1). Messages name the file and what is wrong, in one line.
#include <stdexcept>
#include <string>

namespace inkline {

/// Bad input: unreadable or malformed file, NaN coordinates, empty mesh, bad option.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  /// "FILE: WHAT" (or "FILE:LINE: WHAT" when line > 0).
  InputError(const std::string& file, const std::string& what, int line = 0);
};

/// Something inkline itself could not do (no OpenGL context, a failed write, …).
class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace inkline
