// A mesh loader on any bytes: the file's extension (INKLINE_FUZZ_EXTENSION: ".off", ".obj",
// ".ply", ".stl") picks the reader; load_mesh reads the file and builds the topology. An
// InputError is the answer to bad input; anything else (a crash, another exception, a
// sanitizer report, a hang, memory past the limit) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "scene/load_mesh.h"

namespace {

// The readers read files (regular ones only), so each input goes through one, removed
// when the fuzzer exits.
struct InputFile {
  std::string path = "/tmp/inkline-fuzz-" + std::to_string(::getpid()) + INKLINE_FUZZ_EXTENSION;
  ~InputFile() { std::remove(path.c_str()); }
};

const std::string& input_path() {
  static const InputFile file;
  return file.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(input_path().c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    inkline::load_mesh(input_path());
  } catch (const inkline::InputError&) {
  }
  return 0;
}
