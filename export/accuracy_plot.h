#pragma once
// The speed / accuracy plot of docs/accuracy.md (time against F1), drawn with Cairo into a
// PNG: plain data in, no pipeline types.
#include <string>
#include <vector>

namespace inkline {

struct PlotPoint {
  double x = 0.0;     // median frame time [ms]; drawn on a log scale
  double y = 0.0;     // F1 [0, 1]
  std::string label;  // e.g. "0.5", "exact"
};

struct PlotSeries {
  std::string name;  // legend, e.g. "fandisk 512"
  std::vector<PlotPoint> points;  // joined in order
  bool dashed = false;
  int color = 0;  // index into a fixed palette
};

/// Writes a width × height PNG: one polyline with labelled markers per series, x log-scaled,
/// y linear between y_min and 1. Throws InputError when the file cannot be written.
void write_accuracy_plot(const std::string& png_path, const std::vector<PlotSeries>& series,
                         const std::string& title, const std::string& x_label,
                         const std::string& y_label, double y_min, int width = 900,
                         int height = 600);

}  // namespace inkline
