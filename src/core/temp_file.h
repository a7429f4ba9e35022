#pragma once
// Writing a file so that it appears whole or not at all: write to a temporary name in the
// target folder, then rename over the target. Nothing the user had is replaced by a
// half-written file.
#include <string>
#include <vector>

namespace inkline {

class TempFile {
 public:
  explicit TempFile(std::string target);
  ~TempFile();  // removes the temporary file unless committed
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return path_; }  // where to write
  /// Renames the temporary file onto the target; throws InputError when it cannot.
  void commit();

 private:
  std::string target_, path_;
  bool committed_ = false;
};

/// Creates the parent folders of path; throws InputError naming path when it cannot.
void make_parent_folders(const std::string& path);

/// Removes the temporary files TempFile left behind for these targets in other processes (a
/// run killed before it could commit or clean up): "TARGET.tmp-PID" for any PID but ours.
/// Each folder is listed once.
void remove_stale_temporaries(const std::vector<std::string>& targets);

/// Writes text (or any bytes) to path through a TempFile (parent folders created).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace inkline
