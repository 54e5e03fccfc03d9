#pragma once

#include <string>
#include <vector>

namespace rled::apps {

/// One panel of a figure: columns of a CSV (by header name) against its first column.
struct PlotPanel {
  std::string title;
  std::string y_label;
  std::vector<std::string> columns;
};

/// Renders `panels`, stacked, from `csv_path` into the PNG `png_path` with gnuplot
/// (pngcairo). Returns false with a message in `*why` when gnuplot is missing or
/// fails; figures are a convenience, so callers warn rather than fail the run.
bool RenderCsvFigure(const std::string& csv_path, const std::string& png_path, const std::string& title,
                     const std::vector<PlotPanel>& panels, std::string* why);

}  // namespace rled::apps
