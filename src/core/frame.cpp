#include "core/frame.h"

#include <algorithm>

namespace inkline {

void Frame::add_layer(Layer layer) {
  const auto at = std::find_if(layers.begin(), layers.end(),
                               [&](const Layer& l) { return l.kind > layer.kind; });
  layers.insert(at, std::move(layer));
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
