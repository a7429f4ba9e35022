#pragma once
// From a scene's <style> definitions and style choices (docs/styles.md) to the stylize
// stage's StyleOptions, and the frame options a scene draws with.
#include "options/frame_options.h"
#include "scene/scene.h"

namespace inkline {

/// The styles of each mesh and kind: a mesh's own choice, else <lines>' choice, per kind
/// before `style` (all kinds); a name is a <style> of the scene or a preset. Enabled when
/// any style is chosen. Scene::style_preset (--style), when set, replaces every choice.
/// clean_outlines is the scene's. Throws InputError (naming the scene file) for an unknown
/// name.
StyleOptions resolve_styles(const Scene& scene);

/// scene.frame with its styles resolved (resolve_styles): what render_frame draws with.
FrameOptions frame_options(const Scene& scene);

}  // namespace inkline
