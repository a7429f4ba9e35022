#pragma once
// Every tolerance inkline uses, named once, with its unit. Stage options (search radii,
// angles the papers give) live in the stages' options structs; these are the numerical
// guards that are not a user's choice.

namespace inkline::tol {

/// Near plane of an automatic camera, as a fraction of the scene's bounding radius, used
/// when the eye is inside the bounding sphere (camera close to or inside the surface).
constexpr double kNearFractionOfRadius = 1e-3;  // [1]
/// Margin by which automatic near/far planes enclose the scene's bounding sphere.
constexpr double kDepthRangeMargin = 1.01;  // [1], multiplies the radius

/// Polygon offset pushing faces back in the ID image so that an edge drawn on its own
/// faces wins the depth test (glPolygonOffset factor and units).
constexpr float kFaceOffsetFactor = 2.0f;  // [depth slope]
constexpr float kFaceOffsetUnits = 1.0f;   // [smallest resolvable depth step]

/// Step between samples when scanning an edge through the ID image.
constexpr double kScanStepPx = 1.0;  // [ID-image px]

/// Line rasterization leaves out a line's last pixel (the diamond-exit rule) and draws no
/// pixel at all for some lines shorter than a pixel, so an edge's own ID is often missing
/// right at its ends. A visible run of samples that stops within this distance of the
/// edge's (unclipped) end is extended to the end.
constexpr double kLineEndSlackPx = 1.0;  // [ID-image px]

/// Linking: a segment whose visible run stops at most this short of its edge's end may be
/// linked from that end (the ID image's lines drop pixels at their ends, the scan misses a
/// few, a sub-pixel feature edge may show none). Measured on the sphere (6 views, id-scales
/// 1, 2, 4) with the probes walking every pixel: 1.0 leaves a view open, 1.5 closes all
/// (docs/pipeline.md, "Linking").
constexpr double kLinkVertexSlackPx = 1.5;  // [ID-image px]

/// Linking: ends that overlap (one projects inside the other segment) by at most this
/// are linked through their midpoint; Figure 5 rejects any overlap. Measured (foundation
/// camera): 0 left triceratops at 4.6x fewer paths than segments, 0.5 px 5.07x, 1 px 5.26x
/// but two torus arcs then run side by side for 1.7 px.
constexpr double kLinkOverlapPx = 0.5;  // [output px]

/// Linking: the straight piece joining two linked ends is held to θmax (like the segments'
/// angle) only when longer than this; a shorter one shows no turn at the pen widths drawn.
/// Without it triceratops keeps 8 zig-zags (naive: 43), armadillo 11 (56); with it, 2 and 4.
constexpr double kLinkBridgeFreePx = 1.0;  // [output px]

/// Clip-space w below which a point counts as at or behind the eye (perspective).
constexpr double kMinClipW = 1e-12;  // [clip units]

/// Exact visibility: a face occludes an edge point only when it lies in front of it by more
/// than this fraction of the eye-to-point distance (perspective) or of the far - near depth
/// range (orthographic); coincident surfaces do not hide each other.
constexpr double kExactDepthRel = 1e-9;  // [1]
/// Exact visibility: visible pieces shorter than this are dropped (edges seen end-on).
constexpr double kExactMinLengthPx = 1e-9;  // [output px]

/// Consecutive stroke points closer than this are one point (zero-length segments are
/// dropped before stylizing).
constexpr double kSamePointPx = 1e-9;  // [output px]
/// A mesh whose NDC depth range is below this has a flat depth cue (factor 1).
constexpr double kFlatDepthRangeNdc = 1e-12;  // [NDC depth]

/// Hatching shadow map: slope-scaled polygon offset of the shadow pass (glPolygonOffset
/// factor and units), and the depth bias of the lookup, a constant plus a slope term times
/// tan(angle between normal and light), both in shadow-map texels, so lit faces show no acne.
constexpr float kShadowOffsetFactor = 2.0f;     // [depth slope]
constexpr float kShadowOffsetUnits = 4.0f;      // [smallest resolvable depth step]
constexpr double kShadowBiasTexels = 1.0;       // [shadow-map texels of depth]
constexpr double kShadowBiasSlopeTexels = 1.5;  // [shadow-map texels of depth per unit tan]
/// Direction image: a projected cross(normal, view) shorter than this (normal pointing at
/// the eye) has no direction; such pixels get 0° (horizontal).
constexpr double kDirectionMinProjected = 1e-6;  // [output px per world unit of cross product]
/// Hatching: a point of the stroke path closer than this to the previous one is dropped.
constexpr double kHatchSamePointPx = 1e-6;  // [output px]
/// Hatching: the density parameter is clamped to at least this before it divides a width.
constexpr double kHatchMinDensity = 1e-6;  // [1]

}  // namespace inkline::tol
