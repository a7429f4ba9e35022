#pragma once
// The OpenGL renderers a scene's frames are drawn with, made once per scene and each only
// when the scene needs it: the ID rasterizer for ID-image visibility (none in exact mode),
// the shaded mesh with the tone renderer (and its shadow map) and the direction renderer
// for hatching (none when nothing is hatched). A scene that needs none of them from OpenGL
// (exact visibility or the CPU ID rasterizer, no hatching) makes no OpenGL context at all.
#include <memory>

#include "core/mesh_geometry.h"
#include "options/frame_options.h"
#include "raster/direction_image.h"
#include "raster/id_rasterizer.h"
#include "raster/shaded_mesh.h"
#include "raster/tone_image.h"

namespace inkline {

/// What a scene's frames draw with OpenGL.
struct RendererNeeds {
  bool id_image = false;  // visibility from the ID reference image
  IdRaster id_raster = VisibilityOptions{}.id_raster;  // ... drawn on the CPU (no GL) or by OpenGL
  bool shading = false;   // tone and direction images (hatching)
  ToneOptions tone;       // the tone renderer's, when shading
};

/// The needs of frames drawn with opt: an ID image unless visibility is exact (by the
/// rasterizer opt asks for), shading when hatching is on.
RendererNeeds renderer_needs(const FrameOptions& opt);

/// Whether frames drawn for needs use OpenGL at all (a GL ID rasterizer, or shading).
bool needs_gl(const RendererNeeds& needs);

/// Largest ID-image side [px] the rasterizer r draws: OpenGL's (queried, which makes the GL
/// context), or the CPU rasterizer's limits::kMaxCpuIdImageSidePx.
int max_id_image_side(IdRaster r);

/// A new ID rasterizer of kind r for g.
std::unique_ptr<IdRasterizer> make_id_rasterizer(const MeshGeometry& g, IdRaster r);

class SceneRenderers {
 public:
  /// Uploads g for each renderer needs asks for (g must not change while they are used).
  SceneRenderers(const MeshGeometry& g, const RendererNeeds& needs);
  SceneRenderers(const MeshGeometry& g, const FrameOptions& opt)
      : SceneRenderers(g, renderer_needs(opt)) {}
  /// A scene drawn with another ID rasterizer (and shading as needs asks).
  SceneRenderers(const MeshGeometry& g, std::unique_ptr<IdRasterizer> ids, const RendererNeeds& needs);
  ~SceneRenderers();
  SceneRenderers(const SceneRenderers&) = delete;
  SceneRenderers& operator=(const SceneRenderers&) = delete;

  /// The geometry moved (the same meshes at a new pose): every renderer draws it from now on.
  void move_to(const MeshGeometry& g);

  bool has_ids() const { return ids_ != nullptr; }
  bool has_shading() const { return tone_ != nullptr; }
  /// The renderers; each throws InternalError when the scene was made without it.
  IdRasterizer& ids();
  ToneRenderer& tone();
  DirectionRenderer& direction();

 private:
  std::unique_ptr<IdRasterizer> ids_;
  std::unique_ptr<ShadedMesh> shaded_;  // before the renderers that draw it (destroyed after)
  std::unique_ptr<ToneRenderer> tone_;
  std::unique_ptr<DirectionRenderer> direction_;
  double smooth_angle_deg_ = 0.0;  // of the shaded mesh
};

}  // namespace inkline
