#pragma once
// Synthetic sequences for the SequenceFile tests: a ring of short black strokes that moves
// right from frame to frame and gains a stroke each time, under a few translucent blue
// hatching strokes, so that frames differ in place and in path count.
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/frame.h"

namespace inkline::test {

inline constexpr int kRingStrokes = 8;          // the first frame's [strokes]
inline constexpr double kRingRadius = 30.0;     // [output px]
inline constexpr double kRingStepPx = 30.0;     // how far the ring moves per frame [output px]
inline constexpr double kRingPenPx = 4.0;       // [output px]

/// The index-th frame (from 0) of the moving ring, numbered index + 1, width × height px.
inline Frame ring_frame(int index, int width = 240, int height = 160) {
  Frame f;
  f.number = index + 1;
  f.width = width;
  f.height = height;
  const glm::dvec2 centre(50.0 + kRingStepPx * index, height / 2.0);
  const int n = kRingStrokes + index;
  std::vector<Stroke> ring;
  for (int k = 0; k < n; ++k) {  // each stroke covers half of its 1/n of the circle
    const double a0 = 2 * std::numbers::pi * k / n, a1 = a0 + std::numbers::pi / n;
    Stroke s;
    s.width = kRingPenPx;
    for (const double a : {a0, (a0 + a1) / 2, a1})
      s.points.push_back(centre + kRingRadius * glm::dvec2(std::cos(a), std::sin(a)));
    ring.push_back(s);
  }
  std::vector<Stroke> hatching;
  for (int k = 0; k < 3; ++k) {
    Stroke s;
    s.width = 2.0;
    s.color = {0.1, 0.2, 0.9, 0.6};
    s.points = {{20.0 + 15 * k + 5 * index, height - 20.0}, {60.0 + 15 * k + 5 * index, height - 50.0}};
    hatching.push_back(s);
  }
  f.add_layer(make_layer(LayerKind::Lines, "lines", ring));
  f.add_layer(make_layer(LayerKind::Hatching, "hatching", hatching));
  return f;
}


}  // namespace inkline::test
