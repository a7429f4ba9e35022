#pragma once
// Plotter mode, step 4: the order the pen draws the paths of one pen in.
#include <vector>

#include "plot/polyline.h"

namespace inkline::plot {

struct OrderOptions {
  int passes = 50;      // looks at a path at most passes × paths times in all
  int neighbours = 10;  // nearest ends each end's improvement moves look at
};

struct Ordered {
  std::vector<Polyline> paths;  // in drawing order, each reversed where that is shorter
  double travel_before_px = 0.0;  // pen-up travel of the paths as given [output px]
  double travel_greedy_px = 0.0;  // ... after the greedy order
  double travel_px = 0.0;         // ... after the improvement passes: never more than either
  int passes = 0;                 // looks at a path ÷ paths, rounded up
};

/// Pen-up travel of paths drawn in this order and direction with the pen starting at `home`:
/// home to the first path's first point, then each path's last point to the next's first.
/// The way back home after the last path is not counted.
double pen_up_px(const std::vector<Polyline>& paths, glm::dvec2 home);

/// Orders the paths: greedy nearest neighbour from `home` (the next path is the one with an
/// end nearest the pen, entered at that end; ties to the lower end index, 2 × path + 0 for
/// the first point, 1 for the last), found with a grid of the ends; then 2-opt (a run of
/// paths reversed, each path in it turned round) and Or-opt (a run of one to three paths
/// moved elsewhere, either way round) moves that make one of the new edges from a path end to one of its
/// `neighbours` nearest ends. Paths are looked at from a queue (don't-look bits): first
/// every path in order, then those at the edges a move changed; at each the best move that
/// gains more than tol::kPlotMinGainPx is made. Deterministic; the result is never longer
/// than the order given or the greedy one.
Ordered order_paths(const std::vector<Polyline>& paths, glm::dvec2 home, const OrderOptions& opt = {});

}  // namespace inkline::plot
