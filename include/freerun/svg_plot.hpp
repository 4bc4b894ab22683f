#pragma once
// A small SVG line-plot writer for the reports: axes with "nice" ticks, several series,
// a legend, optional equal axis scaling for x-y trajectories and an optional band
// (min/max envelope) per series. Self-contained output (no scripts, no fonts to fetch), so
// a report renders the same anywhere. gnuplot (Debian) would also serve; this avoids a
// runtime dependency and keeps the report byte-for-byte reproducible.
#include <string>
#include <vector>

namespace freerun {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> y_low, y_high;  ///< optional band, same length as x
  bool dashed = false;
  bool markers = false;               ///< points instead of a line (experimental data)
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  bool equal_axes = false;   ///< same scale on x and y (trajectories)
  bool flip_y = false;       ///< y grows downwards (earth y east plotted as "up" is unusual)
  int width = 640, height = 400;
};

/// The plot as an <svg> element (UTF-8 text).
std::string render_svg(const Plot& p);

/// Ticks for [lo, hi]: about n "nice" values (1, 2, 5 x 10^k steps).
std::vector<double> nice_ticks(double lo, double hi, int n = 6);

}  // namespace freerun
