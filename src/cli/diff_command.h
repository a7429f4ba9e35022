#pragma once
// Subcommands beside `render`: `inkline diff` (export/svg_diff.h) and `inkline
// bench-accuracy` (docs/accuracy.md). Each takes argv from the subcommand's name on and
// returns the exit code; bad input throws InputError (exit 2 in main).

namespace inkline {

/// inkline diff A.svg B.svg [--tol PX] [--min R] [--json]: 0 same, 1 different.
int diff_command(int argc, char** argv);

/// inkline bench-accuracy [--meshes a,b] [--sizes 512,2048] [--reps N] [--out FILE.md]
/// [--plot FILE.png]: the speed / accuracy table of docs/accuracy.md.
int bench_accuracy_command(int argc, char** argv);

extern const char* const kDiffHelp;
extern const char* const kBenchAccuracyHelp;

}  // namespace inkline
