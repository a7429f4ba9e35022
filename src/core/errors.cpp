#include "core/errors.h"

#include <sstream>

namespace inkline {

static std::string located(const std::string& file, const std::string& what, int line) {
  std::ostringstream s;  // (not string +: GCC 12 warns falsely there, bug 105329)
  s << file;
  if (line > 0) s << ':' << line;
  s << ": " << what;
  return s.str();
}

InputError::InputError(const std::string& file, const std::string& what, int line)
    : std::runtime_error(located(file, what, line)) {}

}  // namespace inkline
