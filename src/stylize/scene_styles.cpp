#include "stylize/scene_styles.h"

#include <algorithm>

#include "core/errors.h"

namespace inkline {
namespace {

const KindStyles& named(const Scene& scene, const std::string& name) {
  if (const auto it = scene.styles.find(name); it != scene.styles.end()) return it->second;
  static std::map<std::string, KindStyles> presets;
  const auto& names = style_preset_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InputError(scene.source, "unknown style '" + name +
                                       "' (define it with <style name=…> or use a preset: "
                                       "ink, brush, sketchy, technical)");
  auto [it, fresh] = presets.try_emplace(name);
  if (fresh) it->second = style_preset(name);
  return it->second;
}

bool any_choice(const StyleChoice& c) {
  return !c.all.empty() || !c.silhouette.empty() || !c.border.empty() || !c.crease.empty();
}

// The styles of `choice` laid over `base`.
KindStyles apply(const Scene& scene, const StyleChoice& choice, KindStyles base) {
  if (!choice.all.empty()) base = named(scene, choice.all);
  if (!choice.silhouette.empty()) base.silhouette = named(scene, choice.silhouette).silhouette;
  if (!choice.border.empty()) base.border = named(scene, choice.border).border;
  if (!choice.crease.empty()) base.crease = named(scene, choice.crease).crease;
  return base;
}

}  // namespace

StyleOptions scene_style_options(const Scene& scene) {
  StyleOptions opt;
  opt.enabled = any_choice(scene.lines.style);
  opt.styles = apply(scene, scene.lines.style, opt.styles);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    if (!any_choice(scene.meshes[m].style)) continue;
    opt.enabled = true;
    opt.per_mesh[uint32_t(m)] = apply(scene, scene.meshes[m].style, opt.styles);
  }
  return opt;
}

}  // namespace inkline
