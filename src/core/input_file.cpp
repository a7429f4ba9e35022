#include "core/input_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/errors.h"

namespace inkline {
namespace {

std::string mib(size_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

InputFile::InputFile(const std::string& path, const char* what) {
  // O_NONBLOCK: opening a FIFO does not wait for a writer (it is refused below).
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) throw InputError(path, "no such file");
    throw InputError(path, std::string("cannot open the ") + what + " for reading: " + std::strerror(e));
  }
  struct stat st {};
  const bool stat_ok = ::fstat(fd_, &st) == 0;
  if (!stat_ok || !S_ISREG(st.st_mode)) {
    const int e = errno;
    ::close(fd_);  // the destructor does not run for a constructor that throws
    if (!stat_ok) throw InputError(path, std::string("cannot read the ") + what + ": " + std::strerror(e));
    throw InputError(path, std::string("the ") + what + " is not a regular file (a folder, FIFO or device)");
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  size_ = uint64_t(st.st_size);
}

InputFile::~InputFile() { ::close(fd_); }

std::string read_input_file(const std::string& path, size_t max_bytes, const char* what) {
  const InputFile file(path, what);
  if (file.size() > max_bytes)
    throw InputError(path, std::string("the ") + what + " holds " + std::to_string(file.size()) +
                               " bytes, more than the limit of " + mib(max_bytes));
  std::string bytes(size_t(file.size()), '\0');
  size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(file.fd(), bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, std::string("cannot read the ") + what + ": " + std::strerror(errno));
    if (n == 0) break;  // the file shrank since it was opened: what there is
    got += size_t(n);
  }
  bytes.resize(got);
  return bytes;
}

}  // namespace inkline
