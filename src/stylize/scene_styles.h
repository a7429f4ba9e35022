#pragma once
// From a scene's <style> definitions and style choices (docs/styles.md) to the stylize
// stage's StyleOptions.
#include "scene/scene.h"
#include "stylize/style.h"

namespace inkline {

/// The styles of each mesh and kind: a mesh's own choice, else <lines>' choice, per kind
/// before `style` (all kinds); a name is a <style> of the scene or a preset. Enabled when
/// any style is chosen. Throws InputError (naming the scene file) for an unknown name.
StyleOptions scene_style_options(const Scene& scene);

}  // namespace inkline
