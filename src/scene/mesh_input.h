#pragma once
// A mesh file opened for reading: the one way every mesh reader gets at its bytes. Only a
// regular file of at most limits::kMaxMeshFileBytes is opened, and it is read forward once
// through a buffer of fixed size, as lines (the text formats) or as bytes (the binary ones),
// so that no file can make a reader wait, loop past its end or grow its memory.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_file.h"

namespace inkline {

class MeshInput {
 public:
  /// Opens path. Throws InputError naming it for a missing or unreadable file, for anything
  /// but a regular file (a folder, a FIFO, a device: opened without waiting for a writer),
  /// and for an empty file or one larger than limits::kMaxMeshFileBytes.
  explicit MeshInput(std::string path);
  MeshInput(const MeshInput&) = delete;
  MeshInput& operator=(const MeshInput&) = delete;

  const std::string& path() const { return path_; }
  /// The file's size when it was opened [bytes]; nothing beyond it is ever read.
  uint64_t size() const { return size_; }
  /// Bytes not yet handed out by next_line or read_bytes.
  uint64_t bytes_left() const { return size_ - consumed_; }

  /// The next line, without its line break ("\n" or "\r\n"); false at the end of the file.
  /// The view lasts until the next call. Throws InputError at that line for a line longer
  /// than limits::kMaxMeshLineBytes or one that holds a NUL byte (not a text file).
  bool next_line(std::string_view& line);
  /// The number of the line next_line returned last (1 for the first line of the file).
  uint64_t line_number() const { return line_; }

  /// Copies the next n bytes to out. Throws InputError "truncated: the file ends inside
  /// WHAT INDEX" ("vertex 12"; no index if it is kNoIndex) when the file has fewer left.
  /// With out null, the bytes are skipped.
  void read_bytes(void* out, size_t n, const char* what, uint64_t index = kNoIndex);
  /// Skips the next n bytes, as read_bytes would read them.
  void skip_bytes(uint64_t n, const char* what, uint64_t index = kNoIndex);
  /// No element index, for read_bytes.
  static constexpr uint64_t kNoIndex = UINT64_MAX;
  /// Copies up to n of the next bytes to out without consuming them (n at most 4096);
  /// returns how many it copied (fewer only at the end of the file).
  size_t peek(void* out, size_t n);

  /// Throws InputError "PATH:LINE: what" for the line next_line returned last.
  [[noreturn]] void fail_at_line(const std::string& what) const;
  /// Throws InputError "PATH: what".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  /// Makes at least `need` unread bytes available in the buffer, or all the file has left;
  /// returns how many are available.
  size_t fill(size_t need);

  std::string path_;
  InputFile file_;
  uint64_t size_ = 0;      // [bytes] as opened (lowered if the file shrinks while read)
  uint64_t consumed_ = 0;  // [bytes] handed out
  uint64_t read_ = 0;      // [bytes] read from the file into the buffer
  std::vector<char> buffer_;
  size_t begin_ = 0, end_ = 0;  // the unread bytes are buffer_[begin_, end_)
  uint64_t line_ = 0;
};

}  // namespace inkline
