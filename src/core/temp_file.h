#pragma once
// Writing files so that they appear whole or not at all: each is written to a temporary
// file beside its target and renamed over the target when complete; a set of files is
// renamed together once every one of them is written (OutputFiles). Nothing the user had is
// replaced by a half-written file, a failed run leaves no temporary behind (also when
// interrupted by SIGINT or SIGTERM), and a temporary a killed run left is removed by the next
// run that writes the same target.
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace inkline {

/// A temporary file beside target, created new and empty (never an existing file or a
/// symbolic link planted at its name), named "TARGET.tmp-PID-RANDOM" so that its name says
/// whose it is. An existing target that is not a regular file (a folder, FIFO or device) is
/// an InputError: it is never replaced.
class TempFile {
 public:
  explicit TempFile(std::string target);
  ~TempFile();  // removes the temporary file unless committed
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return path_; }  // where to write
  const std::string& target() const { return target_; }
  /// Renames the temporary file onto the target; throws InputError when it cannot.
  void commit();

 private:
  std::string target_, path_;
  int slot_ = -1;  // in the registry the signal handler cleans up
  bool committed_ = false;
};

/// Files written together: add() writes each to its temporary file (creating the missing
/// parent folders), commit() renames them all onto their targets once every one is written.
/// Destroyed without commit(), or when an add() fails, nothing is renamed, every temporary
/// is removed, and the folders add() created are removed again when they are left empty.
class OutputFiles {
 public:
  OutputFiles() = default;
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// Writes bytes to a temporary file for path. Throws InputError naming path when the
  /// folder cannot be made or the file cannot be written.
  void add(const std::string& path, const std::string& bytes);
  /// Adds a temporary file written elsewhere (a whole sequence's file), to be committed with
  /// the others; it must live until commit() or this object's end.
  void add(TempFile& written);
  /// Renames every file onto its target, in the order added; returns the targets. With more
  /// than one file, a journal beside the first target lists the renames first (see
  /// remove_stale_temporaries), so that a run killed among them is completed by the next.
  /// SIGINT, SIGTERM and SIGHUP wait until the renames are done, and until `committed` (when
  /// given) has been told the targets: a run stopped there still reports every file it wrote.
  std::vector<std::string> commit(const std::function<void(const std::vector<std::string>&)>& committed = {});

 private:
  std::vector<std::unique_ptr<TempFile>> owned_;
  std::vector<TempFile*> files_;              // in the order added
  std::vector<std::string> created_folders_;  // by add(), deepest last
};

/// Creates the parent folders of path; throws InputError naming path when it cannot. Returns
/// the folders it created, outermost first.
std::vector<std::string> make_parent_folders(const std::string& path);

/// Cleans up after runs that were killed (SIGKILL, power loss) before they could, for these
/// targets, in processes that are no longer running (a zombie counts as ended): first a
/// commit cut short among its renames, named by its journal "TARGET.commit-PID-RANDOM"
/// beside one of the targets, is completed (every temporary it lists that is still there is
/// renamed onto its target; a journal without its last line was never acted on and is just
/// removed); then the temporaries "TARGET.tmp-PID-…" are removed. A live run's files are
/// never touched, and a journal can only rename a temporary of its own run onto the target
/// beside it that the temporary's name gives. Each folder is listed once.
void remove_stale_temporaries(const std::vector<std::string>& targets);

/// Writes text (or any bytes) to path through a TempFile (parent folders created).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace inkline
