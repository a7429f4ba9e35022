#pragma once
// The strokes list carried from frame to frame (pen-and-ink paper §4): each stroke's centre
// point is anchored to the surface (a face and barycentric coordinates, read from the face IDs
// of the direction image), moved with it to the next frame, and drawn with a lifetime that
// fades it in when it is born and out before it dies. Pure functions of their inputs: the
// list itself lives in the pipeline's FrameState.
#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/mesh_geometry.h"
#include "hatch/place_strokes.h"
#include "options/hatch_options.h"
#include "raster/direction_image.h"

namespace inkline {

struct MovedStrokes {
  std::vector<HatchStroke> strokes;  // to offer place_strokes, in the order of the list
  CarryCounts dropped;               // off_surface, hidden and lifetime filled
};

/// §4 i: the last frame's strokes moved to this frame. Each centre is its surface point (face,
/// barycentric coordinates) on g as it is now (posed, or deformed: the same faces), projected
/// by cam (near/far set); its age grows by one, its lifetime shrinks by one and moved_px is
/// how far its centre went on screen. Dropped: a
/// stroke whose lifetime ran out, whose point leaves the image or the object or was never
/// anchored (off_surface), or lands on a pixel of a face that shares no vertex with its own
/// (hidden: another part of the surface is in front). `faces` must hold face IDs.
MovedStrokes move_strokes(const std::vector<HatchStroke>& previous, const MeshGeometry& g,
                          const Camera& cam, const DirectionImage& faces);

/// Anchors every stroke whose face is −1 to the face seen at its centre pixel: the point where
/// the pixel's ray through the centre meets the face's plane, as barycentric coordinates
/// (clamped into the face; its centroid when the face is seen edge-on). A stroke on the
/// background stays −1.
void anchor_strokes(std::vector<HatchStroke>& strokes, const MeshGeometry& g, const Camera& cam,
                    const DirectionImage& faces);

/// The lifetime of a stroke born now, in frames after this one: opt.min_lifetime plus a share
/// of opt.lifetime_spread drawn from its seed (so from its centre point, §4: "a value larger
/// than the minimum lifetime depending on the stroke's position").
int stroke_lifetime(uint64_t seed, const HatchOptions& opt);

/// The paper's tone value of a stroke: (k + 1) / (fade_frames + 1) in the k-th frame of its
/// life and in the k-th frame before its death (k from 0), 1 in between; 1 when fade_frames
/// is 0.
double stroke_fade(int age, int frames_left, int fade_frames);

}  // namespace inkline
