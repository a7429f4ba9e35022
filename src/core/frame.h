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
  /// The paper the frame is drawn on (--page, --scale), its strokes in page px from its
  /// top-left corner; 0 = none: the image is the page (SVG in px, PDF a point per px).
  double paper_width_mm = 0.0, paper_height_mm = 0.0;
  bool paper_in_inches = false;  // the SVG gives the paper's size in inches (letter, WxHin)
  std::string title, description;  // document metadata (SVG <title>, <desc>, <metadata>; PDF)
  std::vector<Layer> layers;  // in drawing order

  /// Adds a layer where its kind draws: after every layer of the same or a lower kind.
  void add_layer(Layer layer);
  /// The first layer of a kind, or null.
  const Layer* find(LayerKind kind) const;
  Layer* find(LayerKind kind);
  /// Every stroke of the layers of a kind, in drawing order.
  std::vector<Stroke> strokes(LayerKind kind) const;
  /// Moves every stroke's points by offset [output px].
  void translate(glm::dvec2 offset);
};

/// The lines of a frame as its layers hold them (docs/design.md, "Layers"): one layer per
/// scene mesh and kind of line, creases first, then borders, then silhouettes (the outline
/// drawn last, on top), and within a kind by mesh. Each stroke goes to the layer of its
/// mesh and primary_kind; strokes keep their order; empty layers are left out. Names: the
/// kind ("silhouette") in a scene of one mesh, else "mesh N silhouette" (N from 1).
std::vector<Layer> split_lines(const Layer& lines, uint32_t meshes);

/// A layer of several meshes' strokes as one layer per mesh (by Stroke::mesh, in mesh order,
/// empty ones left out) named layer_name(what, mesh, meshes); with one mesh, the layer itself.
std::vector<Layer> split_meshes(const Layer& layer, const char* what, uint32_t meshes);

/// A layer's name for a kind of line (or none) and a mesh, as split_lines names them.
std::string layer_name(const char* what, uint32_t mesh, uint32_t meshes);

}  // namespace inkline
