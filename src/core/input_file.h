#pragma once
// Reading a whole input file (a scene, a style's wiggle or texture file, an SVG for diff)
// with its size bounded: only a regular file of at most max_bytes is read, so that no path
// (/dev/zero, a FIFO, a sparse 4 GB file) can make a reader wait or grow its memory.
#include <cstddef>
#include <cstdint>
#include <string>

namespace inkline {

/// A regular file open for reading (closed with this object). Throws InputError naming path
/// (what = "scene file", "mesh file", … in the message) when it does not exist, cannot be
/// opened, or is not a regular file (a folder, FIFO or device: opened without waiting for a
/// writer, then refused).
class InputFile {
 public:
  InputFile(const std::string& path, const char* what);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  int fd() const { return fd_; }
  uint64_t size() const { return size_; }  // [bytes] at open time

 private:
  int fd_ = -1;
  uint64_t size_ = 0;
};

/// The bytes of the file at path. Throws InputError naming path (what = "scene file",
/// "texture file", … in the message) when it cannot be opened, is not a regular file (a
/// folder, FIFO or device: opened without waiting for a writer), or holds more than
/// max_bytes (the limit is in the message). Reads the file as it was at open time.
std::string read_input_file(const std::string& path, size_t max_bytes, const char* what);

}  // namespace inkline
