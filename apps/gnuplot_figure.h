#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rled::apps {

/// One panel of a figure: columns of a CSV (by header name) against its first column.
struct PlotPanel {
  std::string title;
  std::string y_label;
  std::vector<std::string> columns;
  /// A logarithmic y axis (the steady errors, 1e-5..1e-4, vanish on a linear one);
  /// non-positive values are left out of the plot.
  bool log_y = false;
  /// Plot |column| rather than the column (with log_y: signed errors).
  bool absolute = false;
  /// Only samples with t >= from_t (e.g. the steady part after the reaching phase).
  std::optional<double> from_t = std::nullopt;
  /// Horizontal reference lines (e.g. the bounds Φ and Φ/λ²), with their titles.
  std::vector<std::pair<double, std::string>> reference_lines = {};
};

/// Renders `panels`, stacked, from `csv_path` into the PNG `png_path` with gnuplot
/// (pngcairo). Returns false with a message in `*why` when gnuplot is missing or
/// fails; figures are a convenience, so callers warn rather than fail the run.
bool RenderCsvFigure(const std::string& csv_path, const std::string& png_path, const std::string& title,
                     const std::vector<PlotPanel>& panels, std::string* why);

}  // namespace rled::apps
