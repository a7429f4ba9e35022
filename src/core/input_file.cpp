#include "core/input_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/errors.h"

namespace inkline {
namespace {

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string mib(size_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

std::string read_input_file(const std::string& path, size_t max_bytes, const char* what) {
  // O_NONBLOCK: opening a FIFO does not wait for a writer (it is refused below).
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) {
    const int e = errno;
    if (e == ENOENT) throw InputError(path, "no such file");
    throw InputError(path, std::string("cannot open the ") + what + " for reading: " + std::strerror(e));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw InputError(path, std::string("cannot read the ") + what);
  if (!S_ISREG(st.st_mode))
    throw InputError(path, std::string("the ") + what + " is not a regular file (a folder, FIFO or device)");
  if (uint64_t(st.st_size) > max_bytes)
    throw InputError(path, std::string("the ") + what + " holds " + std::to_string(st.st_size) +
                               " bytes, more than the limit of " + mib(max_bytes));
  std::string bytes(size_t(st.st_size), '\0');
  size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd.get(), bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, std::string("cannot read the ") + what + ": " + std::strerror(errno));
    if (n == 0) break;  // the file shrank since fstat: what there is
    got += size_t(n);
  }
  bytes.resize(got);
  return bytes;
}

}  // namespace inkline
