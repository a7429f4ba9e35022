#pragma once
// inkline bench-accuracy: the speed / accuracy table of docs/accuracy.md.

namespace inkline {

/// inkline bench-accuracy [--meshes a,b] [--sizes 512,2048] [--scales K,..] [--reps N]
/// [--out FILE.md] [--plot FILE.png]. Takes argv from the subcommand's name on and returns
/// the exit code; bad options throw InputError (exit 2 in main).
int bench_accuracy_command(int argc, char** argv);

extern const char* const kBenchAccuracyHelp;

}  // namespace inkline
