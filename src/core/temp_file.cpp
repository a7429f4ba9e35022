#include "core/temp_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <unistd.h>

#include "core/errors.h"

namespace fs = std::filesystem;

namespace inkline {

namespace {

const char* const kTempSuffix = ".tmp-";

}  // namespace

TempFile::TempFile(std::string target) : target_(std::move(target)) {
  path_ = target_ + kTempSuffix + std::to_string(::getpid());
}

void remove_stale_temporaries(const std::vector<std::string>& targets) {
  std::map<fs::path, std::set<std::string>> by_folder;  // folder -> target file names
  for (const std::string& target : targets) {
    const fs::path t(target);
    by_folder[t.parent_path().empty() ? fs::path(".") : t.parent_path()].insert(t.filename().string());
  }
  const std::string ours = std::to_string(::getpid());
  for (const auto& [dir, names] : by_folder) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const size_t at = name.rfind(kTempSuffix);
      if (at == std::string::npos || !names.count(name.substr(0, at))) continue;
      const std::string pid = name.substr(at + std::strlen(kTempSuffix));
      if (pid.empty() || pid == ours || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      fs::remove(e.path(), ec);
    }
  }
}

TempFile::~TempFile() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(path_, ec);
}

void TempFile::commit() {
  std::error_code ec;
  fs::rename(path_, target_, ec);
  if (ec) throw InputError(target_, "cannot write: " + ec.message());
  committed_ = true;
}

void make_parent_folders(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(path, "cannot create output folder '" + parent.string() + "'" +
                               (ec ? ": " + ec.message() : std::string()));
}

void write_text_file(const std::string& path, const std::string& text) {
  make_parent_folders(path);
  TempFile tmp(path);
  {
    std::ofstream out(tmp.path(), std::ios::binary);
    if (!out) throw InputError(path, std::string("cannot write: ") + std::strerror(errno));
    out << text;
    out.close();
    if (!out) throw InputError(path, "cannot write: write failed");
  }
  tmp.commit();
}

}  // namespace inkline
