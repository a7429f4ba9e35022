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

// inkline diff, reading one SVG drawing (export/svg_diff.h). The reader keeps one stack entry
// per open level and never recurses, so these bound memory and time and name the refusal.

/// Deepest nesting of elements, levels entered through <use> included. Generated drawings
/// (Cairo, Inkscape, browsers' exports) nest a few dozen levels at most [levels].
constexpr int kMaxSvgNestingDepth = 256;
/// Longest chain of <use> references followed one inside another: deeper is a cycle or a
/// <use> bomb [references].
constexpr int kMaxSvgUseDepth = 32;
/// Most nodes (elements and text) visited while reading one drawing, a node reached again
/// through another <use> counted again: the element budget that stops a <use> bomb (two
/// <use> per level, 31 levels, would be 2^31 paths) before it fills memory. inkline's own
/// drawings have one element per path, tens of thousands at most [nodes].
constexpr long kMaxSvgElements = 1L << 20;
/// Most vertices of one drawing after curves are flattened, about 120 bytes each with the
/// comparison's index: two drawings at the limit take 1 GB and 8 to 13 s to compare [points].
constexpr long kMaxSvgPoints = 1L << 22;
/// Comparing two drawings: most tests (a segment or node of one drawing's tree visited from
/// a point or segment of the other, beyond the few hints per point), kDiffTestsBase plus this
/// many per segment of both drawings, 15 to 35 ns each. Exact precision and recall cost a test
/// per pair of segments within --tol of each other. Measured per segment against a shifted
/// copy: 1 for 10^6 random strokes (47 at --tol 0), 9 for 10^6 zigzags (127 at --tol 0), 0 for
/// 10^5 lines through one point; about 1000, near the limit, for 2·10^5 strokes inside one
/// pixel. The lines through one point at --tol 0 would need 10^5 each (10^10 in all): refused
/// after 8 s [tests per segment].
constexpr long kMaxDiffTestsPerSegment = 1024;
/// ... plus this many for any pair: 4000 segments all within --tol of each other [tests].
constexpr long kDiffTestsBase = 1L << 24;

}  // namespace inkline::limits
