// A small figure module on cairo: a grid of axes with ticks, unit labels, legends, line series
// and shaded labelled phases, written as PNG, SVG or PDF. Output is deterministic: the font is
// DejaVu Sans with hinting off, and PDFs carry a fixed creation date. No simulator, no GL.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace inhand::plot {

struct Color {
  double r = 0.0, g = 0.0, b = 0.0;
};

// a line; NaN in x or y breaks it into separate pieces
struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  Color color;
  double line_width = 1.5;  // [pt]
  bool dashed = false;
};

// a shaded background band [t0, t1] with a label at its top
struct Phase {
  double x0 = 0.0, x1 = 0.0;
  std::string label;
  Color color;
};

struct Axes {
  std::string title;
  std::string xlabel;  // with the unit, e.g. "time [s]"
  std::string ylabel;
  std::vector<Series> series;
  std::vector<Phase> phases;
  bool legend = true;                // drawn to the right of the plot area, outside the data
  std::vector<double> extra_yticks;  // labelled levels beside the regular ticks (e.g. 0.1 N)
  std::optional<std::pair<double, double>> xlim, ylim;  // default: data range, padded
};

// axes laid out row-major on a rows x cols grid
struct Figure {
  std::string title;
  int rows = 1, cols = 1;
  double width = 640.0, height = 420.0;  // [pt]; a PNG pixel is one pt times png_scale
  std::vector<Axes> axes;
};

enum class Format { kPng, kSvg, kPdf };

// tick positions for [lo, hi]: about `target` steps of 1, 2 or 5 times a power of ten
std::vector<double> NiceTicks(double lo, double hi, int target = 5);

// writes one figure; throws std::runtime_error naming the path on failure
void WriteFigure(const Figure& figure, const std::string& path, Format format,
                 double png_scale = 2.0);

// the standard palette: series colours that stay distinct in print
Color PaletteColor(int index);

}  // namespace inhand::plot
