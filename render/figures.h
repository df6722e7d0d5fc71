// The paper's figures (Fig. 8a, 8b, 9, 10) and two overview plots, drawn from a trace's ground
// truth columns (core/trace/COLUMNS.md). A figure whose columns are absent, or whose data say
// "not applicable" (no motion ever active, no finger ever exploring, no regrasp), is skipped.
#pragma once

#include <string>
#include <vector>

#include "core/trace/trace_table.h"
#include "render/plot.h"

namespace inhand {

struct FigureOptions {
  bool png = true, svg = true, pdf = true;
  double png_scale = 2.0;    // PNG pixels per pt
  std::string title_suffix;  // appended to every figure title after " — ", e.g. the scenario
  bool degrees = false;      // rotations (Fig. 8a, object_pose) in degrees, not the paper's rad
};

struct NamedFigure {
  std::string name;  // file stem, e.g. "fig8a_rotation"
  plot::Figure figure;
};

struct SkippedFigure {
  std::string name;
  std::string reason;
};

// what a trace supports: the figures it can draw and why the others were left out
struct FigureSet {
  std::vector<NamedFigure> figures;
  std::vector<SkippedFigure> skipped;
};

FigureSet BuildPaperFigures(const TraceTable& trace, const FigureOptions& options = {});

// the level an exploring finger is asked to hold [N]; force axes carry a tick there
inline constexpr double kExploreForceTick = 0.1;

// writes every supported figure as out_dir/<name>.{png,svg,pdf} (creating out_dir) and returns
// the written paths; throws std::runtime_error on a write failure
std::vector<std::string> WritePaperFigures(const TraceTable& trace, const std::string& out_dir,
                                           const FigureOptions& options = {});

// as above, for a set already built
std::vector<std::string> WriteFigureSet(const FigureSet& set, const std::string& out_dir,
                                        const FigureOptions& options = {});

}  // namespace inhand
