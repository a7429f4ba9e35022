#pragma once
// Limits on what inkline accepts, named once. Input beyond them is refused with a message
// (bad input, exit 2) rather than allowed to exhaust memory or time.

namespace inkline::limits {

/// Largest output image side, and largest ID-image side (id-scale × output size) [px].
constexpr int kMaxImageSidePx = 65536;
/// Largest id-scale (ID-image resolution ÷ output resolution) [1].
constexpr double kMaxIdScale = 64.0;
/// Largest frame number of an animation, and most frames one run renders.
constexpr int kMaxFrameNumber = 9999999;
/// Largest --fps [frames per second].
constexpr double kMaxFps = 1000.0;
/// Largest side of a PGM texture profile [px] (docs/styles.md).
constexpr long kMaxTextureSidePx = 65536;

}  // namespace inkline::limits
