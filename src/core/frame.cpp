#include "core/frame.h"

#include <algorithm>

namespace inkline {

void Frame::add_layer(Layer layer) {
  const auto at = std::find_if(layers.begin(), layers.end(),
                               [&](const Layer& l) { return l.kind > layer.kind; });
  layers.insert(at, std::move(layer));
}

std::vector<Stroke> Frame::strokes(LayerKind kind) const {
  std::vector<Stroke> out;
  for (const Layer& l : layers)
    if (l.kind == kind) out.insert(out.end(), l.strokes.begin(), l.strokes.end());
  return out;
}

void Frame::translate(glm::dvec2 offset) {
  for (Layer& l : layers)
    for (Stroke& s : l.strokes)
      for (glm::dvec2& p : s.points) p += offset;
}

std::string layer_name(const char* what, uint32_t mesh, uint32_t meshes) {
  return meshes <= 1 ? std::string(what) : "mesh " + std::to_string(mesh + 1) + " " + what;
}

std::vector<Layer> split_lines(const Layer& lines, uint32_t meshes) {
  static constexpr EdgeKind kOrder[] = {EdgeKind::Crease, EdgeKind::Border, EdgeKind::Silhouette};
  meshes = std::max(meshes, 1u);
  std::vector<Layer> out(3 * size_t(meshes));  // kOrder major, mesh minor
  for (size_t k = 0; k < 3; ++k)
    for (uint32_t m = 0; m < meshes; ++m) {
      Layer& l = out[k * meshes + m];
      l.kind = lines.kind;
      l.edges = kOrder[k];
      l.mesh = m;
      l.name = layer_name(to_string(kOrder[k]).c_str(), m, meshes);
    }
  for (const Stroke& s : lines.strokes) {
    const EdgeKind k = primary_kind(s.kind);
    const size_t ki = k == EdgeKind::Crease ? 0 : k == EdgeKind::Border ? 1 : 2;  // None: with the outline
    out[ki * meshes + std::min(s.mesh, meshes - 1)].strokes.push_back(s);
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const Layer& l) { return l.strokes.empty(); }), out.end());
  return out;
}

std::vector<Layer> split_meshes(const Layer& layer, const char* what, uint32_t meshes) {
  if (meshes <= 1) return {layer};
  std::vector<Layer> out(meshes);
  for (uint32_t m = 0; m < meshes; ++m) {
    out[m].kind = layer.kind, out[m].edges = layer.edges, out[m].mesh = m;
    out[m].name = layer_name(what, m, meshes);
  }
  for (const Stroke& s : layer.strokes) out[std::min(s.mesh, meshes - 1)].strokes.push_back(s);
  out.erase(std::remove_if(out.begin(), out.end(), [](const Layer& l) { return l.strokes.empty(); }), out.end());
  return out;
}

const Layer* Frame::find(LayerKind kind) const {
  for (const Layer& l : layers)
    if (l.kind == kind) return &l;
  return nullptr;
}

Layer* Frame::find(LayerKind kind) {
  return const_cast<Layer*>(static_cast<const Frame*>(this)->find(kind));
}

}  // namespace inkline
