#pragma once
// One rendered frame: named, typed layers of strokes, in image space. What the pipeline
// hands to export/.
#include <cstdint>
#include <string>
#include <vector>

#include "core/edge_kind.h"
#include "core/stroke.h"
#include "core/units.h"

namespace inkline {

/// What a layer holds. The order of the values is the drawing order: hatching under the
/// lines (docs/design.md, "Layers").
enum class LayerKind : uint8_t {
  Hatching,  // pen-and-ink hatching strokes
  Hidden,    // occluded feature lines (--hidden): dashed, thinner, under the visible ones
  Lines,     // visible feature lines
};


struct Layer {
  static constexpr uint32_t kAllMeshes = 0xffffffffu;
  LayerKind kind = LayerKind::Lines;
  EdgeKind edges = EdgeKind::All;  // Lines: the kinds of feature line it may hold
  uint32_t mesh = kAllMeshes;      // the scene mesh it holds, or every mesh
  std::string name;                // "lines", "hatching": the label a layer-aware writer shows
  std::vector<Stroke> strokes;
};

/// A layer of a kind holding every mesh and kind of line.
inline Layer make_layer(LayerKind kind, std::string name, std::vector<Stroke> strokes = {}) {
  Layer l;
  l.kind = kind;
  l.name = std::move(name);
  l.strokes = std::move(strokes);
  return l;
}

struct Frame {
  int number = 1;            // frame number, substituted for #### in output patterns
  int width = 512;           // [output px]
  int height = 512;
  /// How big an output px is on paper [mm / output px]: what the writers give the file's
  /// physical size from, and what plotter travel is measured in.
  double mm_per_px = kDefaultMmPerPx;
  std::vector<Layer> layers;  // in drawing order

  /// Adds a layer where its kind draws: after every layer of the same or a lower kind.
  void add_layer(Layer layer);
  /// The first layer of a kind, or null.
  const Layer* find(LayerKind kind) const;
  Layer* find(LayerKind kind);
};

}  // namespace inkline
