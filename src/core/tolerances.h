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
constexpr float kFaceOffsetFactor = 1.0f;  // [depth slope]
constexpr float kFaceOffsetUnits = 1.0f;   // [smallest resolvable depth step]

/// Step between samples when scanning an edge through the ID image.
constexpr double kScanStepPx = 1.0;  // [ID-image px]

/// Clip-space w below which a point counts as at or behind the eye (perspective).
constexpr double kMinClipW = 1e-12;  // [clip units]

}  // namespace inkline::tol
