#include "scene/mesh_input.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <unistd.h>

#include "core/errors.h"
#include "core/limits.h"

namespace inkline {
namespace {

/// Bytes asked of the file at a time, and the buffer's size to start with [bytes].
constexpr size_t kReadChunkBytes = size_t(1) << 16;
/// The buffer's largest size [bytes]: the longest line, its "\r\n", and a chunk.
constexpr size_t kMaxBufferBytes = limits::kMaxMeshLineBytes + 2 + kReadChunkBytes;
/// Most bytes peek copies.
constexpr size_t kMaxPeekBytes = 4096;

std::string system_error_text() { return std::strerror(errno); }

}  // namespace

MeshInput::MeshInput(std::string path) : path_(std::move(path)), file_(path_, "mesh file"), size_(file_.size()) {
  if (size_ == 0) fail("file is empty");
  if (size_ > limits::kMaxMeshFileBytes)
    fail("file has " + std::to_string(size_) + " bytes, more than the " +
         std::to_string(limits::kMaxMeshFileBytes) + " a mesh file may have");
  buffer_.resize(size_t(std::min<uint64_t>(size_, kReadChunkBytes)));
}

void MeshInput::fail_at_line(const std::string& what) const {
  throw InputError(path_ + ":" + std::to_string(line_), what);
}

void MeshInput::fail(const std::string& what) const { throw InputError(path_, what); }

size_t MeshInput::fill(size_t need) {
  need = std::min(need, kMaxBufferBytes);
  if (end_ - begin_ >= need || read_ == size_) return end_ - begin_;
  if (buffer_.size() - begin_ < need) {  // move the unread bytes to the front
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (buffer_.size() < need)
    buffer_.resize(std::min(std::max(need, 2 * buffer_.size()), kMaxBufferBytes));
  while (end_ - begin_ < need && read_ < size_) {
    const size_t room = size_t(std::min<uint64_t>(buffer_.size() - end_, size_ - read_));
    const ssize_t got = ::read(file_.fd(), buffer_.data() + end_, room);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail("cannot read the file (" + system_error_text() + ")");
    if (got == 0) {  // the file shrank while we read it: its end is here
      size_ = read_;
      break;
    }
    end_ += size_t(got);
    read_ += uint64_t(got);
  }
  return end_ - begin_;
}

bool MeshInput::next_line(std::string_view& line) {
  if (consumed_ >= size_) return false;
  ++line_;
  size_t scanned = 0;  // bytes of this line already looked at (no line break among them)
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const size_t available = end_ - begin_;
    const char* nl =
        static_cast<const char*>(std::memchr(start + scanned, '\n', available - scanned));
    const size_t length = nl ? size_t(nl - start) : available;
    if (std::memchr(start + scanned, '\0', length - scanned))
      fail_at_line("a NUL byte in a text mesh file (a binary file, or not a mesh?)");
    // The limit, plus one for a "\r" before the "\n".
    if (length > limits::kMaxMeshLineBytes + 1)
      fail_at_line("line longer than " + std::to_string(limits::kMaxMeshLineBytes) +
                   " bytes, the limit for a mesh file");
    if (nl || read_ == size_) {
      size_t kept = length;
      if (kept > 0 && start[kept - 1] == '\r') --kept;
      if (kept > limits::kMaxMeshLineBytes)
        fail_at_line("line longer than " + std::to_string(limits::kMaxMeshLineBytes) +
                     " bytes, the limit for a mesh file");
      line = std::string_view(start, kept);
      const size_t taken = nl ? length + 1 : length;
      begin_ += taken;
      consumed_ += taken;
      return true;
    }
    scanned = length;
    fill(available + 1);
  }
}

void MeshInput::read_bytes(void* out, size_t n, const char* what, uint64_t index) {
  char* to = static_cast<char*>(out);
  while (n > 0) {
    const size_t available = fill(n);
    if (available == 0)
      fail("truncated: the file ends inside " + std::string(what) +
           (index == kNoIndex ? "" : " " + std::to_string(index)) + " (it has " +
           std::to_string(size_) + " bytes)");
    const size_t take = std::min(available, n);
    if (to) std::memcpy(to, buffer_.data() + begin_, take);
    begin_ += take;
    consumed_ += take;
    if (to) to += take;
    n -= take;
  }
}

void MeshInput::skip_bytes(uint64_t n, const char* what, uint64_t index) {
  while (n > 0) {
    const size_t step = size_t(std::min<uint64_t>(n, kReadChunkBytes));
    read_bytes(nullptr, step, what, index);
    n -= step;
  }
}

size_t MeshInput::peek(void* out, size_t n) {
  n = std::min(n, kMaxPeekBytes);
  const size_t take = std::min(fill(n), n);
  std::memcpy(out, buffer_.data() + begin_, take);
  return take;
}

}  // namespace inkline
