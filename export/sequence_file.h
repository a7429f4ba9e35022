#pragma once
// One file for a whole sequence of frames: a PDF with a page per frame, or an SVG that plays
// the frames in turn. Each frame is drawn by draw_frame, as write_frame draws a single one.
//
// The SVG plays with SMIL (an <animate> of each frame group's visibility, discrete, looping):
// SMIL is the SVG's own timing model, which Chromium and Firefox both play, also when the
// file is shown through <img> (where no script runs), and `svg.pauseAnimations();
// svg.setCurrentTime(t)` makes any instant addressable (what the browser test uses). Viewers
// without SMIL show the first frame.
#include <memory>
#include <string>

#include "core/frame.h"

namespace inkline {

class TempFile;

/// One file holding a whole sequence of frames: a PDF with one page per frame, or an SVG
/// that plays the frames in turn, looping (inkline's --animate). Written to a temporary file
/// as the frames come, completed by finish() and renamed onto the target by commit(): it
/// appears whole or not at all (or, through finished_file(), together with the other files
/// of a run).
class SequenceFile {
 public:
  /// path's extension picks the format (case-insensitive): .pdf (a page per frame) or .svg
  /// (animated); any other is an InputError naming the path. frame_count: how many frames
  /// add() will be given (>= 1); fps: frames per second of the SVG's playback [1/s] (> 0,
  /// finite); either out of range is an InternalError (the caller checks its options).
  /// Creates missing parent folders and the temporary file beside the target: InputError
  /// naming the path when either cannot be made.
  SequenceFile(const std::string& path, int frame_count, double fps);
  ~SequenceFile();  // without commit(): the temporary file is removed, the target untouched
  SequenceFile(const SequenceFile&) = delete;
  SequenceFile& operator=(const SequenceFile&) = delete;

  /// Appends a frame. PDF: a page of the frame's size (1 output px = 1 pt, as write_frame).
  /// SVG: the frame's drawing as <g id="frame-NNNN"> (NNNN = frame.number zero-padded to at
  /// least 4 digits), the k-th frame added (from 0) shown during [k, k+1) / fps s of every
  /// cycle of frame_count / fps s. Every frame must have the first frame's width and height
  /// (InputError naming the path otherwise; nothing is added). More than frame_count frames,
  /// a frame number given twice (SVG) or add() after finish() is an InternalError; a failed
  /// write is an InputError naming the path.
  void add(const Frame& frame);

  /// Completes the file, still under its temporary name. InputError (naming the path) when
  /// fewer than frame_count frames were added or the file cannot be written; calling it
  /// twice is an InternalError.
  void finish();
  /// Renames the finished file onto the target (InputError naming it when it cannot);
  /// before finish() it is an InternalError.
  void commit();
  /// The finished file under its temporary name, for committing it together with other
  /// files (OutputFiles::add); before finish() it is an InternalError.
  TempFile& finished_file();

  const std::string& path() const { return path_; }  // the target

 private:
  struct Impl;  // the temporary file and the format's writer (sequence_file.cpp)
  std::string path_;
  int frame_count_ = 0;
  int added_ = 0;              // frames added so far
  int width_ = 0, height_ = 0;  // the first frame's size [output px]
  bool finished_ = false;
  bool committed_ = false;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkline
