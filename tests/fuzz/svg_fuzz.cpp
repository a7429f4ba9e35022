// inkline diff's SVG reader on any bytes, and the comparison of what it read with itself
// shifted: an InputError is the answer to bad input; anything else (a crash, another
// exception, a sanitizer report, a hang, memory past the limit) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.h"
#include "export/svg_diff.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const inkline::SvgGeometry g =
        inkline::parse_svg_geometry(std::string(reinterpret_cast<const char*>(data), size), "fuzz.svg");
    inkline::diff_geometry(g, g);
  } catch (const inkline::InputError&) {
  }
  return 0;
}
