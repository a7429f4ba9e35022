#pragma once
// A sequence's frames rendered in order, on one thread or overlapped on two (docs/pipeline.md,
// "Sequences on two cores").
#include <cstddef>
#include <functional>
#include <vector>

#include "pipeline/render_frame.h"
#include "pipeline/sequence.h"
#include "raster/scene_renderers.h"

namespace inkline {

/// Called for frame frames[i] once it is rendered, in order, on the calling thread: r, and the
/// time spent on it [ms] (drawing and finishing; with draw_ahead, not the wall time between
/// frames).
using FrameDone = std::function<void(size_t i, const FrameResult& r, double ms)>;

/// Renders frames (in this order) of sequence with renderers, calling done for each. An
/// InputError of a frame is rethrown naming it ("frame K: …") unless it does already.
/// draw_ahead (needs draws_ahead(opt)): frame k is finished (Sequence::finish) on a helper
/// thread while this one hands frame k − 1 to done and draws frame k + 1 (Sequence::draw;
/// the renderers are used on this thread only). The frames and the order of the calls are
/// those of one thread; a frame whose drawing fails is reported after the frame before it
/// is done, as on one thread. Returns whether the frames were drawn ahead (draw_ahead and at
/// least two frames).
bool run_frames(Sequence& sequence, SceneRenderers& renderers, const std::vector<int>& frames, bool draw_ahead,
                const FrameDone& done);

}  // namespace inkline
