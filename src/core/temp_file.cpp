#include "core/temp_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/errors.h"

namespace fs = std::filesystem;

namespace inkline {

TempFile::TempFile(std::string target) : target_(std::move(target)) {
  path_ = target_ + ".tmp-" + std::to_string(::getpid());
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
