#pragma once
// `--plots`: PNG figures of a run in the style of the thesis' Figs 4.10-4.15, drawn by gnuplot
// from DIR/timeseries.csv (columns looked up by name, so new columns never break them).
#include <string>
#include <vector>

#include "render/gnuplot.h"  // haveGnuplot

namespace gs::render {

struct PlotResult {
  std::vector<std::string> files;     // the PNGs written
  std::vector<std::string> warnings;  // one line per panel or figure left out (nothing to show)
};

// Writes DIR/plots/*.png from `csvPath`. A panel whose curves have no finite value (the torque
// ratio when the rear torque is about zero all run) is left out with a warning, and a figure
// with no panel left is not drawn. Every figure is drawn under a temporary name and renamed only
// when gnuplot succeeded: on failure nothing is left and std::runtime_error says why (a missing
// column, gnuplot not installed, gnuplot's own message).
// The file format of the figures (`--plots-format`): png (default), svg or pdf.
struct PlotFormat {
  std::string ext = "png";
  std::string term = "pngcairo noenhanced size %W,%H font 'sans,11'";  // %W, %H: the size in pixels
  std::string terminal(int width_px, int height_px) const;            // gnuplot's terminal line
};
PlotFormat plotFormat(const std::string& name);  // std::invalid_argument for another name

PlotResult writePlots(const std::string& csvPath, const std::string& outDir, const std::string& title,
                      const PlotFormat& format = PlotFormat{});

// `grader-sim compare --plots DIR`: one PNG per column, DIR/<column>.png, the runs' curves of
// that column overlaid on shared axes (labels[i] names csvPaths[i] in the legend). Every column
// must be in every CSV (std::runtime_error otherwise); a column with no finite value in any run
// is left out with a warning.
PlotResult writeComparePlots(const std::vector<std::string>& csvPaths, const std::vector<std::string>& labels,
                             const std::vector<std::string>& columns, const std::string& dir);


}  // namespace gs::render
