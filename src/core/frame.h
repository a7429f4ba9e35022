#pragma once
// One rendered frame: named layers of strokes, in image space. What the pipeline hands to
// export/.
#include <string>
#include <vector>

#include "core/stroke.h"

namespace inkline {

struct Layer {
  std::string name;  // e.g. "silhouettes", "hatching"
  std::vector<Stroke> strokes;
};

struct Frame {
  int number = 1;            // frame number, substituted for #### in output patterns
  int width = 512;           // [output px]
  int height = 512;
  std::vector<Layer> layers;
};

}  // namespace inkline
