#include "raster/scene_renderers.h"

#include "core/errors.h"
#include "core/limits.h"
#include "raster/cpu_id_rasterizer.h"
#include "raster/gl_context.h"
#include "raster/gl_id_rasterizer.h"

namespace inkline {

RendererNeeds renderer_needs(const FrameOptions& opt) {
  RendererNeeds needs;
  needs.id_image = opt.visibility_mode == VisibilityMode::IdImage;
  needs.id_raster = opt.visibility.id_raster;
  needs.shading = opt.hatch.enabled;
  needs.tone = opt.hatch.tone;
  return needs;
}

bool needs_gl(const RendererNeeds& needs) {
  return needs.shading || (needs.id_image && needs.id_raster == IdRaster::Gl);
}

int max_id_image_side(IdRaster r) {
  return r == IdRaster::Cpu ? limits::kMaxCpuIdImageSidePx : shared_gl_context().max_size();
}

std::unique_ptr<IdRasterizer> make_id_rasterizer(const MeshGeometry& g, IdRaster r) {
  if (r == IdRaster::Cpu) return std::make_unique<CpuIdRasterizer>(g);
  return std::make_unique<GlIdRasterizer>(g);
}

SceneRenderers::SceneRenderers(const MeshGeometry& g, const RendererNeeds& needs)
    : SceneRenderers(g, needs.id_image ? make_id_rasterizer(g, needs.id_raster) : nullptr, needs) {}

SceneRenderers::SceneRenderers(const MeshGeometry& g, std::unique_ptr<IdRasterizer> ids,
                               const RendererNeeds& needs)
    : ids_(std::move(ids)) {
  if (!needs.shading) return;
  smooth_angle_deg_ = needs.tone.smooth_angle_deg;
  shaded_ = std::make_unique<ShadedMesh>(g, needs.tone.smooth_angle_deg);
  tone_ = std::make_unique<ToneRenderer>(*shaded_, needs.tone);
  direction_ = std::make_unique<DirectionRenderer>(*shaded_);
}

SceneRenderers::~SceneRenderers() = default;

void SceneRenderers::move_to(const MeshGeometry& g) {
  if (ids_) ids_->move_to(g);
  if (shaded_) shaded_->move_to(g, smooth_angle_deg_);
}

IdRasterizer& SceneRenderers::ids() {
  if (!ids_) throw InternalError("inkline: no ID rasterizer: the scene's renderers were made for exact visibility");
  return *ids_;
}

ToneRenderer& SceneRenderers::tone() {
  if (!tone_) throw InternalError("inkline: no tone renderer: the scene's renderers were made without hatching");
  return *tone_;
}

DirectionRenderer& SceneRenderers::direction() {
  if (!direction_) throw InternalError("inkline: no direction renderer: the scene's renderers were made without hatching");
  return *direction_;
}

}  // namespace inkline
