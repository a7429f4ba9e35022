#pragma once
// Every tolerance inkline uses, named once, with its unit and why. Stage options (search
// radii, angles the papers give) live in the options structs of src/options/; these are the
// numerical guards and approximation steps that are not a user's choice. Units: [output px]
// are pixels of the drawing, [ID-image px] pixels of the ID reference image (id-scale ×
// output px), [world units] those of the scene, [1] a pure number.

namespace inkline::tol {

// ---------------------------------------------------------------------------------------
// Camera and scene bounds.

/// Near plane of an automatic camera, as a fraction of the scene's bounding radius, used
/// when the eye is inside the bounding sphere (camera close to or inside the surface).
constexpr double kNearFractionOfRadius = 1e-3;  // [1]
/// Margin by which automatic near/far planes enclose the scene's bounding sphere.
constexpr double kDepthRangeMargin = 1.01;  // [1], multiplies the radius
/// A bounding sphere smaller than this (a scene that is one point) is taken as this big, so
/// that automatic framing and depth ranges never divide by zero.
constexpr double kMinBoundsRadius = 1e-300;  // [world units]

// ---------------------------------------------------------------------------------------
// ID reference image and visible segments.

/// Polygon offset pushing faces back in the ID image so that an edge drawn on its own
/// faces wins the depth test (glPolygonOffset factor and units).
constexpr float kFaceOffsetFactor = 2.0f;  // [depth slope]
constexpr float kFaceOffsetUnits = 1.0f;   // [smallest resolvable depth step]

/// The CPU ID rasterizer (raster/cpu_id_rasterizer.h) works as GL does (the OpenGL one is its
/// reference): window positions snapped to 1/2^kIdSubpixelBits px (llvmpipe's 8 bits), so
/// coverage is exact integer arithmetic and shared edges are watertight.
constexpr int kIdSubpixelBits = 8;  // [bits of an ID-image px]
/// ... triangles and lines clipped, besides near and far, to |x|, |y| <= this × w in clip
/// space (a guard band of half the viewport on each side), so that snapped positions and
/// their products fit 64-bit integers at any image size up to 16384 px.
constexpr double kIdGuardBandNdc = 2.0;  // [NDC units]
/// ... and the face offset's units step (glPolygonOffset's r) for its 32-bit float depth
/// buffer, as GL 4.6 §14.6.5 defines it for floating-point depth: r = 2^(e - 23), e the
/// exponent of the largest window depth |z| of the triangle's vertices (z in [0, 1]).
constexpr int kFloatDepthMantissaBits = 23;  // [bits]

/// Step between samples when scanning an edge through the ID image.
constexpr double kScanStepPx = 1.0;  // [ID-image px]

/// Line rasterization leaves out a line's last pixel (the diamond-exit rule) and draws no
/// pixel at all for some lines shorter than a pixel, so an edge's own ID is often missing
/// right at its ends. A visible run of samples that stops within this distance of the
/// edge's (unclipped) end is extended to the end.
constexpr double kLineEndSlackPx = 1.0;  // [ID-image px]

// ---------------------------------------------------------------------------------------
// Overlap correction and linking.

/// Dashes: a stroke whose phase runs with its arc length to within this everywhere (a
/// non-stretching stroke, or one that seeds its own phase) is written as one path with a
/// dash array; otherwise each dash is its own path.
constexpr double kSamePhasePx = 1e-6;  // [output px]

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
/// ... and by at most this in the ID image, so that at id-scale 2 and up the midpoint moves
/// no line farther than the image's own noise. Measured (bench-accuracy, drawn paths against
/// the exact mode's at 0.25 px, with kCorrectionReachIdPx): triceratops 512² ×4 F1 0.967 ->
/// 0.989, armadillo 0.982 -> 0.990, for 6 and 23 more paths (docs/accuracy.md, "Drawn paths").
constexpr double kLinkOverlapIdPx = 0.5;  // [ID-image px]

/// Overlap correction and parasite absorption reach at most this far (LinkOptions::absorb_px
/// is capped by it): a line is moved or dropped only for a neighbour within one pixel of the
/// image it was found in. At id-scale 1 and below absorb_px (1 px) is the smaller; above,
/// this keeps the corrections from merging or dropping lines that are both within a pixel of
/// the truth. Measured (drawn paths against the exact mode's at 0.5 px): triceratops 512² ×2
/// F1 0.980 -> 0.993, armadillo ×4 0.984 -> 0.997, for 18 and 82 more paths.
constexpr double kCorrectionReachIdPx = 1.0;  // [ID-image px]

/// Linking: the straight piece joining two linked ends is held to θmax (like the segments'
/// angle) only when longer than this; a shorter one shows no turn at the pen widths drawn.
/// Without it triceratops keeps 8 zig-zags (naive: 43), armadillo 11 (56); with it, 2 and 4.
constexpr double kLinkBridgeFreePx = 1.0;  // [output px]

/// Linking: a candidate is dropped before its angle is computed when cross > dot · tan θmax
/// by more than this share (far above atan2's error of an ulp or two), so that every pair
/// atan2 puts below θmax is still measured by it: the shortcut changes no decision.
constexpr double kLinkTurnMarginRel = 1e-9;  // [1]

/// Sine of the angle between a camera's up and view directions below which they count as
/// parallel: glm::lookAt would build a degenerate basis.
constexpr double kMinUpViewSine = 1e-6;  // [1]

// ---------------------------------------------------------------------------------------
// Accuracy on request (--accuracy PX, src/pipeline/choose_setting.cpp).

/// Below this only the exact mode is asked for: no ID image is fine enough to be trusted there.
constexpr double kAccuracyExactBelowPx = 0.1;  // [output px]
/// The comparison looks at square tiles of this side, one in kAccuracyTileStride of a lattice
/// whose rows shift by kAccuracyTileShift (every tile then has a sampled one within two steps).
constexpr double kAccuracyTilePx = 32.0;  // [output px]
constexpr int kAccuracyTileStride = 5;    // [1]
constexpr int kAccuracyTileShift = 2;     // [1]
/// The exact lines are found for the feature edges reaching the tiles grown by this: drawn
/// lines are matched against every exact line within this of a tile.
constexpr double kAccuracyTileMarginPx = 4.0;  // [output px]
/// Lines inside the tiles are sampled this far apart for the shares within PX.
constexpr double kAccuracySampleStepPx = 0.05;  // [output px]
/// A setting is taken when at least this share of its drawn length inside the tiles is within
/// PX of exact, and of the exact length of it: a margin over the 0.99 the tests ask of the whole
/// drawing, for what the tiles do not see.
constexpr double kAccuracySampleShare = 0.995;  // [1]
/// The frame cost model the choice is made with (deterministic: counts, never timings),
/// fitted to bench-accuracy's frame times on the 2-core machine (2026-12-17, triceratops,
/// fandisk, armadillo, elephant at 512² and 2048²; within about 20 % of each): the ID mode's
/// frame (ID image, visible segments, linking) per ID-image pixel and per face plus a fixed
/// part; the exact mode's per (edge, face) candidate test (exact.candidate_tests in --stats)
/// and per face. What both modes share (detection, styling, export) is left out.
constexpr double kCostIdMs = 2.0;             // [ms]
constexpr double kCostIdNsPerPixel = 7.0;     // [ns]
constexpr double kCostIdNsPerFace = 400.0;    // [ns]
constexpr double kCostExactNsPerTest = 600.0;  // [ns]
constexpr double kCostExactNsPerFace = 150.0;  // [ns]

// ---------------------------------------------------------------------------------------
// Clipping and exact visibility.

/// Clip-space w below which a point counts as at or behind the eye (perspective).
constexpr double kMinClipW = 1e-12;  // [clip units]

/// Exact visibility: a face occludes an edge point only when it lies in front of it by more
/// than this fraction of the eye-to-point distance (perspective) or of the far - near depth
/// range (orthographic); coincident surfaces do not hide each other.
constexpr double kExactDepthRel = 1e-9;  // [1]
/// Exact visibility: visible pieces shorter than this are dropped (edges seen end-on).
constexpr double kExactMinLengthPx = 1e-9;  // [output px]

/// Overlap correction: passes over the candidate pairs at most. Every merge shortens two
/// segments and every elimination removes one, so passes stop changing anything; this only
/// bounds the loop.
constexpr int kOverlapMaxPasses = 16;  // [passes]
/// Parasite absorption: smallest side of the grid cells indexing the kept pieces, a few
/// times the reach, so that a piece is listed in few cells and a cell holds few pieces
/// (cells grow when the image is large for its count of pieces).
constexpr double kAbsorbCellPx = 4.0;  // [output px]

/// Bézier fitting (Schneider): Newton reparameterisation rounds before a piece is split
/// (Schneider uses 4).
constexpr int kFitReparamRounds = 4;  // [rounds]
/// Bézier fitting: the curve is checked against the polyline at one sample per this much
/// chord, and at least kFitMinSamples per piece, so that no bulge between samples escapes.
constexpr double kFitSampleStepPx = 0.25;  // [output px]
constexpr int kFitMinSamples = 16;         // [samples per piece]
/// Bézier fitting: least-squares handle lengths below this fraction of the chord are
/// degenerate; Schneider's fallback puts both handles at a third of the chord.
constexpr double kFitMinHandleFraction = 1e-6;  // [1]

// ---------------------------------------------------------------------------------------
// Strokes and styles.

/// Consecutive stroke points closer than this are one point (zero-length segments are
/// dropped before stylizing).
constexpr double kSamePointPx = 1e-9;  // [output px]
/// A mesh whose NDC depth range is below this has a flat depth cue (factor 1).
constexpr double kFlatDepthRangeNdc = 1e-12;  // [NDC depth]
/// Distance cue: D (screen px per world unit at a mesh's centre) is measured over a step
/// across the view of this fraction of the mesh's bounding-box diagonal (at least 1 world
/// unit): short enough to be local, long enough to stay clear of rounding.
constexpr double kCueStepFraction = 1e-2;  // [1]
/// Style lengths that divide a stroke's length (max-spacing, the shortest band) are held at
/// least this long, so that a zero never makes infinitely many vertices.
constexpr double kMinStyleLengthPx = 1e-3;  // [output px]
/// Stroke seeds hash the first point quantized to this: points this close seed alike, so a
/// path moved by rounding noise keeps its wiggle.
constexpr double kSeedQuantumPx = 1.0 / 64.0;  // [output px]
/// Deepest recursion of --clean-outlines' split-in-halves step (2^depth pieces at most).
constexpr int kCleanMaxSplitDepth = 12;  // [levels]
/// Cubic Béziers are flattened into this many chords where strokes are rasterized (the
/// silhouette image, tone_error, hatching's clearance test): well within 0.1 px for strokes
/// tens of px long.
constexpr int kFlattenCubicChords = 16;  // [chords per cubic]

// ---------------------------------------------------------------------------------------
// Tone, direction and silhouette images; hatching.

/// Hatching shadow map: a scene smaller than this is lit through a box of this radius (the
/// map's float depth range would vanish).
constexpr double kMinShadowBoxRadius = 1e-12;  // [world units]
/// Hatching shadow map: the slope term of the lookup bias uses tan(angle between normal and
/// light), its n·l held at least kShadowMinCosLight and the tan at most kShadowMaxTanLight
/// (grazing light would make the bias unbounded).
constexpr double kShadowMinCosLight = 1e-3;  // [1]
constexpr double kShadowMaxTanLight = 10.0;  // [1]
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
/// Hatching: the render image draws each stroke as its quadratic Bézier in this many chords
/// (strokes are at most 2 × steps px long: chords of a few px follow the gentle curve).
constexpr int kHatchQuadraticChords = 8;  // [chords]
/// The silhouette image's supercover widens each pixel square by this, so that a line
/// through a pixel corner marks every pixel it touches despite rounding.
constexpr double kSupercoverSlackPx = 1e-9;  // [output px]
/// tone_error: standard deviation of the fixed Gaussian that both images are blurred with
/// before they are compared, the scale at which hatching is read as tone. 2 px keeps the
/// ripple of parallel 1 px lines spaced ≤ 5 px below 1 tone level, while shading features a
/// few px wide survive.
constexpr double kToneErrorBlurSigmaPx = 2.0;  // [output px]
/// The carried share of hatching across frames (docs/accuracy.md, "Hatching across frames"):
/// a stroke counts as drawn again when a stroke of the frame before has both end points
/// within this of its own. The measure reads the SVG files (tests/tools/hatch_carry.cpp);
/// --stats compares it with how far the surface carried the strokes' centres
/// (`hatch.moved_px`, `hatch.carried_share_bound`).
constexpr double kHatchCarriedMeasurePx = 1.5;  // [output px]

// ---------------------------------------------------------------------------------------
// Hidden lines (--hidden; docs/pipeline.md, "Hidden lines").

/// A hidden piece of an edge shorter than this gives no segment: an edge seen end-on, or a
/// sliver between two visible runs that rounding of their edge parameters leaves.
constexpr double kHiddenMinLengthPx = 1e-9;  // [output px]
/// A hidden line is left out where it lies within this of a visible line on paper (ISO 128:
/// a visible line wins where both fall): half a px, so that the back edges of a cube seen
/// from the front (exactly under its front edges) and the ID image's end positions (half a
/// sample beyond a run) are dropped, while a hidden line passing 1 px beside a visible one
/// is kept.
constexpr double kHiddenOnVisiblePx = 0.5;  // [output px]
/// After that, hidden pieces shorter than this are left out too: what is left of a hidden
/// line between a crossing and a corner, and the ID image's stubs (a visible run that stops
/// short of its vertex leaves the last px or so hidden, beside the visible end).
constexpr double kHiddenMinPiecePx = 1.0;  // [output px]
/// Dashes of a hidden line are fitted per piece between corners: a turn of more than this
/// between consecutive pieces of the polyline is a corner, where a dash turns the corner.
constexpr double kHiddenDashCornerDeg = 30.0;  // [degrees]
/// Pieces between corners are dashed when at least one gap fits with the dashes and gaps
/// stretched or shrunk by at most this factor; shorter pieces are drawn solid.
constexpr double kHiddenDashMaxStretch = 1.5;  // [1]

// ---------------------------------------------------------------------------------------
// Animation.

/// Two unit vectors (rotation axes, directions) whose cross product is shorter than this
/// count as parallel: keys about one axis interpolate by their angle, and the rotation
/// between two opposite directions picks an axis of its own.
constexpr double kParallelSine = 1e-9;  // [1]
/// A mesh motion whose linear part has columns orthogonal and of equal length within this
/// fraction of their squared length is a rotation times a uniform scale: it keeps the angles
/// between face normals, so the edges' normal cosines are kept as they were at rest.
constexpr double kSimilarityRel = 1e-12;  // [1]

// ---------------------------------------------------------------------------------------
// Plotter mode (src/plot/).

/// Cubic strokes (hatching, smoothed and wiggled lines) are flattened to polylines until each
/// chord is within this of its piece of curve: a quarter of a typical plotter's 0.025 mm step
/// at 96 px per inch, so the flattening never shows, and far inside `inkline diff --tol 0.5`.
constexpr double kPlotFlattenPx = 0.02;  // [output px]
/// A Bézier piece is halved at most this many times when flattened (each halving cuts the
/// chord error about fourfold: 20 levels reach kPlotFlattenPx from 10^10 px); it bounds the loop.
constexpr int kPlotMaxFlattenDepth = 20;  // [levels]
/// An improvement move of the path order (2-opt, Or-opt) is made only when it shortens the
/// pen-up travel by more than this, so that rounding never makes moves cycle.
constexpr double kPlotMinGainPx = 1e-9;  // [output px]

// ---------------------------------------------------------------------------------------
// inkline diff.

/// `inkline diff --tol 0` asks for the same geometry: points match when within this of the
/// other drawing, the rounding of the distance computation (the same segment split in two and
/// measured back is this close, not exactly 0). Segments present in both drawings are
/// recognised exactly, whatever their coordinates.
constexpr double kDiffSamePx = 1e-9;  // [px]
/// ... or within this fraction of the drawing's largest |coordinate| when that is more: doubles
/// near X are 2^-52 X apart and a distance computed from them is off by a few such steps, so a
/// smaller match distance cannot be told from rounding (at 1e300 px, 1 px is not representable).
/// 2^-44 leaves 256 steps. A --tol below max(kDiffSamePx, this × largest |coordinate|), the
/// diff's floor, is raised to it and the output says so.
constexpr double kDiffSameRel = 0x1p-44;  // [1]
/// The floor step of the Hausdorff distance: it is found within one step below the truth (never
/// above), and the distance to the other drawing is measured at most 2 length / step + 2 times
/// per segment, whatever --tol (precision and recall are exact, not sampled). The step is the
/// larger of kDiffFloorStepPx and kDiffFloorStepRel × the largest |coordinate|, so that a 10^8
/// px segment costs at most 2^21 measurements, and steps stay far above the coordinates' rounding.
constexpr double kDiffFloorStepPx = 1.0 / 64.0;  // [px]
constexpr double kDiffFloorStepRel = 0x1p-20;    // [1]
/// The search for the segment nearest to a point stops at one within this fraction of the
/// largest distance found so far, or within half of kDiffFloorStepPx (or the floor of
/// kDiffSameRel) when more, but never more than half the floor step: the guarantee above holds,
/// the Hausdorff distance comes out within max(0.1 %, 1/128 px) in practice (a 0.5 px shift of
/// a 10^8 px line reads 0.5, not 0), and most searches end at the first segment tried.
constexpr double kDiffHausdorffRel = 0x1p-10;  // [1]
/// SVG curves are flattened until each chord is within flatten_tol_px of its piece of curve, or
/// within this fraction of the curve's extent (its control points' bounding box) when that is
/// more, or within kDiffSameRel × its largest |coordinate| (its rounding): a curve 10^7 px wide
/// is still flattened to 0.01 px, a wilder one to 1e-9 of its size in at most ~2^16 chords.
constexpr double kDiffFlattenRel = 0x1p-30;  // [1]
/// Curves are halved at most this many times when flattened. Each halving cuts the control
/// points' distance to the chord about fourfold, so kDiffFlattenRel is met after about 16
/// levels (measured over 24 000 random, cusped, closed and chord-line cubics from 10^-3 to
/// 10^300 px: 16 at most, 50 000 chords): this depth is never reached, it bounds the loop.
constexpr int kDiffMaxFlattenDepth = 20;  // [levels]

// ---------------------------------------------------------------------------------------
// Paper (--page, --scale: resolve_page, prepare_scene).

/// A true-scale drawing counts as on its page while its projected vertices lie within this
/// of the image's edges: a vertex exactly on the edge rounds either way.
constexpr double kPageFitSlackPx = 1e-6;  // [output px]

}  // namespace inkline::tol
