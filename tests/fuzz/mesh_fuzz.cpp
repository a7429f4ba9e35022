// A mesh loader on any bytes: the file's extension (INKLINE_FUZZ_EXTENSION: ".off", ".obj",
// ".ply", ".stl") picks the reader; load_mesh reads the file and builds the topology, and
// load_mesh_soup (the edges paired directly when it can) must give the same as plain data.
// An InputError is the answer to bad input; anything else (a crash, another exception, a
// sanitizer report, a hang, memory past the limit, the two loaders disagreeing) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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
    const inkline::MeshSoup want = inkline::soup_of(inkline::load_mesh(input_path()).mesh);
    const inkline::MeshSoup got = inkline::load_mesh_soup(input_path()).soup;
    bool same = got.positions == want.positions && got.faces == want.faces &&
                got.face_flags == want.face_flags && got.edges.size() == want.edges.size();
    for (size_t e = 0; same && e < want.edges.size(); ++e)
      same = got.edges[e].v0 == want.edges[e].v0 && got.edges[e].v1 == want.edges[e].v1 &&
             got.edges[e].f0 == want.edges[e].f0 && got.edges[e].f1 == want.edges[e].f1;
    if (!same) std::abort();  // load_mesh_soup is not load_mesh as plain data
  } catch (const inkline::InputError&) {
  }
  return 0;
}
