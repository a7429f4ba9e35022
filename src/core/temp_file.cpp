#include "core/temp_file.h"

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

#include "core/errors.h"

namespace fs = std::filesystem;

namespace inkline {
namespace {

const char* const kTempSuffix = ".tmp-";
/// Tries at a fresh random name before giving up (each clash means the name was taken).
constexpr int kNameTries = 16;

// The temporaries alive now, for the signal handler to remove: fixed slots, so that the
// handler only reads memory and calls unlink (async-signal-safe). A temporary that finds no
// free slot is still removed as usual; only an interruption could leave it.
constexpr int kSlots = 64;
char g_paths[kSlots][PATH_MAX];
volatile sig_atomic_t g_used[kSlots];

extern "C" void remove_temporaries_and_die(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i]) ::unlink(g_paths[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

int register_temporary(const std::string& path) {
  static const bool installed = [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temporaries_and_die);
    return true;
  }();
  (void)installed;
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i]) continue;
    std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
    g_used[i] = 1;
    return i;
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot >= 0) g_used[slot] = 0;
}

std::string random_hex() {
  static std::random_device device;  // /dev/urandom: the name must not be predictable
  char buf[17];
  std::snprintf(buf, sizeof buf, "%08x%08x", device(), device());
  return buf;
}

// The PID in a temporary's name "TARGET.tmp-PID-RANDOM" (or the older "TARGET.tmp-PID"), or
// -1 when the name is not of that form.
long pid_of_temporary(const std::string& name, const std::string& target_name) {
  const std::string prefix = target_name + kTempSuffix;
  if (name.rfind(prefix, 0) != 0) return -1;
  const std::string rest = name.substr(prefix.size());
  const size_t dash = rest.find('-');
  const std::string pid = rest.substr(0, dash);
  if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) return -1;
  if (dash != std::string::npos && rest.find_first_not_of("0123456789abcdef", dash + 1) != std::string::npos) return -1;
  return std::stol(pid);
}

bool process_is_running(long pid) { return ::kill(pid_t(pid), 0) == 0 || errno == EPERM; }

}  // namespace

TempFile::TempFile(std::string target) : target_(std::move(target)) {
  struct stat st;
  if (::lstat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
    throw InputError(target_, "exists and is not a regular file (a folder, FIFO or device): not replaced");
  const std::string base = target_ + kTempSuffix + std::to_string(::getpid()) + "-";
  for (int attempt = 0; attempt < kNameTries; ++attempt) {
    const std::string name = base + random_hex();
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0 && errno == EEXIST) continue;
    if (fd < 0) throw InputError(target_, std::string("cannot write: ") + std::strerror(errno));
    ::close(fd);
    path_ = name;
    slot_ = register_temporary(path_);
    return;
  }
  throw InputError(target_, "cannot write: no free temporary name beside it");
}

TempFile::~TempFile() {
  unregister_temporary(slot_);
  if (committed_) return;
  std::error_code ec;
  fs::remove(path_, ec);
}

void TempFile::commit() {
  std::error_code ec;
  fs::rename(path_, target_, ec);
  if (ec) throw InputError(target_, "cannot write: " + ec.message());
  committed_ = true;
  unregister_temporary(slot_);
  slot_ = -1;
}

OutputFiles::~OutputFiles() {
  files_.clear();  // removes every temporary not committed
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) {
    std::error_code ec;
    if (fs::is_empty(*it, ec)) fs::remove(*it, ec);
  }
}

void OutputFiles::add(const std::string& path, const std::string& bytes) {
  for (std::string& f : make_parent_folders(path)) created_folders_.push_back(std::move(f));
  files_.push_back(std::make_unique<TempFile>(path));
  // Plain write(2), so that the error is the system's own ("No space left on device").
  const int fd = ::open(files_.back()->path().c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw InputError(path, std::string("cannot write: ") + std::strerror(errno));
  int error = 0;
  for (size_t done = 0; done < bytes.size() && error == 0;) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) done += size_t(n);
    else if (n < 0 && errno != EINTR) error = errno;
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw InputError(path, std::string("cannot write: ") + std::strerror(error));
}

std::vector<std::string> OutputFiles::commit() {
  std::vector<std::string> targets;
  for (const auto& f : files_) {
    f->commit();
    targets.push_back(f->target());
  }
  files_.clear();
  created_folders_.clear();  // they hold the files now
  return targets;
}

std::vector<std::string> make_parent_folders(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::vector<std::string> created;
  if (parent.empty()) return created;
  std::vector<fs::path> missing;  // innermost first
  for (fs::path p = parent; !p.empty() && !fs::exists(p); p = p.parent_path()) missing.push_back(p);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(path, "cannot create output folder '" + parent.string() + "'" +
                               (ec ? ": " + ec.message() : std::string()));
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) created.push_back(it->string());
  return created;
}

void remove_stale_temporaries(const std::vector<std::string>& targets) {
  std::map<fs::path, std::set<std::string>> by_folder;  // folder -> target file names
  for (const std::string& target : targets) {
    const fs::path t(target);
    by_folder[t.parent_path().empty() ? fs::path(".") : t.parent_path()].insert(t.filename().string());
  }
  const long ours = long(::getpid());
  for (const auto& [dir, names] : by_folder) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const size_t at = name.rfind(kTempSuffix);
      if (at == std::string::npos || !names.count(name.substr(0, at))) continue;
      const long pid = pid_of_temporary(name, name.substr(0, at));
      if (pid <= 0 || pid == ours || process_is_running(pid)) continue;
      fs::remove(e.path(), ec);
    }
  }
}

void write_text_file(const std::string& path, const std::string& text) {
  OutputFiles files;
  files.add(path, text);
  files.commit();
}

}  // namespace inkline
