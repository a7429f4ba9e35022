#pragma once
// inkline diff (export/svg_diff.h): takes argv from the subcommand's name on and returns the
// exit code; bad input throws InputError (exit 2 in main).

namespace inkline {

/// inkline diff A.svg B.svg [--tol PX] [--min R] [--scale-b F] [--layer NAME] [--json]: 0 same, 1 different.
int diff_command(int argc, char** argv);

extern const char* const kDiffHelp;

}  // namespace inkline
