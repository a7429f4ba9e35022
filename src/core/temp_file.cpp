#include "core/temp_file.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdint>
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
const char* const kJournalSuffix = ".commit-";
/// The first and last lines of a commit journal; the lines between are "TEMPORARY\tTARGET".
const char* const kJournalHeader = "inkline commit journal 1";
const char* const kJournalEnd = "end";
/// A journal larger than this is no journal of inkline's (a line per output of one frame).
constexpr std::uintmax_t kMaxJournalBytes = 1 << 20;
/// Tries at a fresh random name before giving up (each clash means the name was taken).
constexpr int kNameTries = 16;

// The temporaries alive now, for the signal handler to remove: fixed slots, so that the
// handler only reads memory and calls unlink (async-signal-safe). A temporary that finds no
// free slot is still removed as usual; only an interruption could leave it.
constexpr int kSlots = 64;
char g_paths[kSlots][PATH_MAX];
volatile sig_atomic_t g_used[kSlots];
// While a commit renames, a signal only is noted, and raised again when the renames are done
// (any thread may take it, so it is not blocked but deferred).
volatile sig_atomic_t g_committing = 0;
volatile sig_atomic_t g_deferred_signal = 0;

extern "C" void remove_temporaries_and_die(int sig) {
  if (g_committing) {
    g_deferred_signal = sig;
    return;
  }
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

// The PID in a name "TARGET" + suffix + "PID-RANDOM" (for temporaries also the older
// "TARGET.tmp-PID"), or -1 when the name is not of that form.
long pid_in_name(const std::string& name, const std::string& target_name, const char* suffix) {
  const std::string prefix = target_name + suffix;
  if (name.rfind(prefix, 0) != 0) return -1;
  const std::string rest = name.substr(prefix.size());
  const size_t dash = rest.find('-');
  if (dash == std::string::npos && suffix != kTempSuffix) return -1;
  const std::string pid = rest.substr(0, dash);
  if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) return -1;
  if (dash != std::string::npos && rest.find_first_not_of("0123456789abcdef", dash + 1) != std::string::npos) return -1;
  return std::stol(pid);
}

// Whether the process pid may still write: it exists (also when it is another user's) and is
// not a zombie, which has ended for good but waits for its parent to collect it (a run killed
// under a parent that has not yet looked, as `timeout -s KILL` leaves it).
bool process_is_running(long pid) {
  if (::kill(pid_t(pid), 0) != 0 && errno != EPERM) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;  // no /proc: trust kill()
  const size_t close = line.rfind(')');    // "PID (COMMAND) STATE ...": COMMAND may hold ')'
  if (close == std::string::npos || close + 2 >= line.size()) return true;
  const char state = line[close + 2];
  return state != 'Z' && state != 'X';
}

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
  owned_.clear();  // removes every temporary not committed
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) {
    std::error_code ec;
    if (fs::is_empty(*it, ec)) fs::remove(*it, ec);
  }
}

void OutputFiles::add(const std::string& path, const std::string& bytes) {
  for (std::string& f : make_parent_folders(path)) created_folders_.push_back(std::move(f));
  owned_.push_back(std::make_unique<TempFile>(path));
  files_.push_back(owned_.back().get());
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

void OutputFiles::add(TempFile& written) { files_.push_back(&written); }

namespace {

// The journal of one commit, written before its first rename and removed after its last.
class CommitJournal {
 public:
  explicit CommitJournal(const std::vector<TempFile*>& files) {
    if (files.size() < 2) return;  // one rename is atomic by itself
    std::string text = std::string(kJournalHeader) + "\n";
    for (const TempFile* f : files) {
      const std::string temp = fs::absolute(f->path()).string(), target = fs::absolute(f->target()).string();
      if ((temp + target).find_first_of("\t\n") != std::string::npos) return;  // not a line: no journal
      text += temp + "\t" + target + "\n";
    }
    text += std::string(kJournalEnd) + "\n";
    const std::string& first = files.front()->target();
    const std::string name = first + kJournalSuffix + std::to_string(::getpid()) + "-" + random_hex();
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) throw InputError(first, std::string("cannot write: ") + std::strerror(errno));
    const ssize_t n = ::write(fd, text.data(), text.size());
    int error = n == ssize_t(text.size()) ? 0 : n < 0 ? errno : ENOSPC;
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error != 0) {  // the destructor will not run: remove it here
      ::unlink(name.c_str());
      throw InputError(first, std::string("cannot write: ") + std::strerror(error));
    }
    path_ = name;
  }
  ~CommitJournal() {
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  CommitJournal(const CommitJournal&) = delete;
  CommitJournal& operator=(const CommitJournal&) = delete;

 private:
  std::string path_;
};

// Defers SIGINT, SIGTERM and SIGHUP while it lives, then raises the one that came.
class SignalsDeferred {
 public:
  SignalsDeferred() { g_committing = 1; }
  ~SignalsDeferred() {
    g_committing = 0;
    if (const int sig = g_deferred_signal) std::raise(sig);
  }
};

}  // namespace

std::vector<std::string> OutputFiles::commit(const std::function<void(const std::vector<std::string>&)>& committed) {
  std::vector<std::string> targets;
  {
    SignalsDeferred deferred;
    {
      CommitJournal journal(files_);
      for (TempFile* f : files_) {
        f->commit();
        targets.push_back(f->target());
      }
    }
    if (committed) committed(targets);
  }
  files_.clear();
  owned_.clear();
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

namespace {

// Completes the commit whose journal is at path, by the ended process pid: renames every
// temporary it lists that is still there (and is that process's temporary of the target
// beside it) onto its target, then removes the journal.
void complete_commit(const fs::path& path, long pid) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  std::vector<std::string> lines;
  if (!ec && size <= kMaxJournalBytes) {
    std::ifstream in(path, std::ios::binary);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  const bool whole = lines.size() >= 3 && lines.front() == kJournalHeader && lines.back() == kJournalEnd;
  for (size_t i = 1; whole && i + 1 < lines.size(); ++i) {
    const size_t tab = lines[i].find('\t');
    if (tab == std::string::npos) continue;
    const fs::path temp(lines[i].substr(0, tab)), target(lines[i].substr(tab + 1));
    if (!temp.is_absolute() || temp.parent_path() != target.parent_path()) continue;
    const std::string target_name = target.filename().string();
    if (pid_in_name(temp.filename().string(), target_name, kTempSuffix) != pid) continue;
    struct stat st;
    if (::lstat(temp.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (::lstat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) continue;
    fs::rename(temp, target, ec);
  }
  fs::remove(path, ec);
}

}  // namespace

void remove_stale_temporaries(const std::vector<std::string>& targets) {
  std::map<fs::path, std::set<std::string>> by_folder;  // folder -> target file names
  for (const std::string& target : targets) {
    const fs::path t(target);
    by_folder[t.parent_path().empty() ? fs::path(".") : t.parent_path()].insert(t.filename().string());
  }
  const long ours = long(::getpid());
  auto ended = [&](long pid) { return pid > 0 && pid != ours && !process_is_running(pid); };
  for (const auto& [dir, names] : by_folder) {
    std::error_code ec;
    std::vector<fs::path> journals, temporaries;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      for (const char* suffix : {kJournalSuffix, kTempSuffix}) {
        const size_t at = name.rfind(suffix);
        if (at == std::string::npos || !names.count(name.substr(0, at))) continue;
        const long pid = pid_in_name(name, name.substr(0, at), suffix);
        if (!ended(pid)) continue;
        if (suffix == kJournalSuffix) journals.push_back(e.path());
        else temporaries.push_back(e.path());
      }
    }
    // Journals first (their temporaries are what they complete), in name order.
    std::sort(journals.begin(), journals.end());
    for (const fs::path& j : journals) {
      const std::string name = j.filename().string();
      const size_t at = name.rfind(kJournalSuffix);
      complete_commit(fs::absolute(j), pid_in_name(name, name.substr(0, at), kJournalSuffix));
    }
    for (const fs::path& t : temporaries) fs::remove(t, ec);
  }
}

void write_text_file(const std::string& path, const std::string& text) {
  OutputFiles files;
  files.add(path, text);
  files.commit();
}

}  // namespace inkline
