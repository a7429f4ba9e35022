#pragma once
// inkline plan: an animation split into chunks of frames, each an `inkline render` command of
// its own, for GNU parallel or a Slurm array job (docs/distributed.md). The commands are the
// same input and options, plus each chunk's --frames, its --warmup (the frames before it that
// are rendered unwritten, for the state they hand on) and --resume (a re-run writes only the
// frames missing), so that a scheduler's retries lose nothing and write nothing twice.
#include <string>
#include <vector>

namespace inkline {

/// The frames of one chunk, and the frames before them it renders unwritten.
struct Chunk {
  int first = 0, last = 0;  // the frames it writes
  int warmup = 0;           // frames before `first` rendered unwritten (within the timeline)
};

/// frames first..last in `count` chunks in order, as even as whole frames allow (lengths
/// differ by at most one), each with up to `warmup` frames before it that lie within the
/// timeline starting at timeline_first.
std::vector<Chunk> split_frames(int first, int last, int count, int warmup, int timeline_first);

/// A word as a POSIX shell reads it back unchanged: as it is when it is only letters, digits
/// and -_./:=,+@%, else in single quotes.
std::string shell_quote(const std::string& word);

/// `inkline plan …` (args[0] == "plan"); returns the exit code, throws InputError.
int plan_command(int argc, char** argv);

extern const char* const kPlanHelp;

}  // namespace inkline
