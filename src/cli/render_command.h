#pragma once
// inkline render: a still, or a sequence of frames, from a scene file or a bare mesh, with
// the command line's settings over it.
#include "cli/options.h"

namespace inkline {

/// Renders what args ask for and writes its files; returns the exit code. Bad input throws
/// InputError (exit 2 in main). A sequence writes each frame's files as it renders them: a
/// frame that fails stops the run with an error naming it, and every file written before it
/// stays complete.
int render_command(const RenderArgs& args);

/// The scene args name (a scene file, or a bare mesh fitted and framed automatically) with
/// args' settings laid over it; output patterns checked.
Scene make_scene(const RenderArgs& args);

}  // namespace inkline
