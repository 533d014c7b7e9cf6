#pragma once
// `--plots`: PNG figures of a run in the style of the thesis' Figs 4.10-4.15, drawn by gnuplot
// from DIR/timeseries.csv (columns looked up by name, so new columns never break them).
#include <string>
#include <vector>

namespace gs::render {

// Writes DIR/plots/*.png from `csvPath` and returns their paths. Every figure is drawn under a
// temporary name and renamed only when gnuplot succeeded: on failure nothing is left and
// std::runtime_error says why (a missing column, gnuplot not installed, gnuplot's own message).
std::vector<std::string> writePlots(const std::string& csvPath, const std::string& outDir,
                                    const std::string& title);

}  // namespace gs::render
