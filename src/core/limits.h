#pragma once
// Limits on what inkline accepts, named once. Input beyond them is refused with a message
// (bad input, exit 2) rather than allowed to exhaust memory or time.

#include <cstddef>

namespace inkline::limits {

/// Largest output image side [px]. The images drawn with OpenGL (the ID image, id-scale ×
/// the output size, and hatching's tone images) must also fit the GL's largest image side,
/// queried when inkline runs (16384 px with Debian 12's OSMesa).
constexpr int kMaxImageSidePx = 65536;
/// Smallest field of view [degrees]: narrower, the perspective's 1 / tan(fov / 2) no longer
/// keeps the scene's depths apart (use an orthographic camera).
constexpr double kMinFovDeg = 1e-3;
/// Largest id-scale (ID-image resolution ÷ output resolution) [1].
constexpr double kMaxIdScale = 64.0;
/// Largest frame number of an animation, and most frames one run renders.
constexpr int kMaxFrameNumber = 9999999;
/// Largest --fps [frames per second].
constexpr double kMaxFps = 1000.0;
/// Largest scene file [bytes], and most elements it may hold.
constexpr size_t kMaxSceneFileBytes = size_t(16) << 20;
constexpr size_t kMaxSceneElements = 1000000;
/// Largest style file: a wiggle pattern or a texture profile [bytes].
constexpr size_t kMaxStyleFileBytes = size_t(64) << 20;
/// Longest error message [bytes]: the rest is cut (the file and the problem come first).
constexpr size_t kMaxMessageBytes = 1000;
/// Largest side of a PGM texture profile [px] (docs/styles.md).
constexpr long kMaxTextureSidePx = 65536;

}  // namespace inkline::limits
