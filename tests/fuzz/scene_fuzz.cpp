// The scene reader on any bytes: an InputError is the answer to bad input; anything else
// (a crash, another exception, a sanitizer report, a hang, memory past the limit) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.h"
#include "scene/load_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    // Relative paths in the scene resolve inside a folder that does not exist.
    inkline::parse_scene("/nonexistent/inkline-fuzz/scene.xml", std::string(reinterpret_cast<const char*>(data), size));
  } catch (const inkline::InputError&) {
  }
  return 0;
}
