#pragma once
// Figures of fits: the data and model curves go to a JSON file beside the PNG, which the
// command line draws with scripts/figures/plot_fit.py (matplotlib), so the figure can be
// redrawn or restyled. The fitting itself starts no process.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace vesph::fitting {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y, y_error;  // y_error empty or per point
  bool markers = false;               // data points rather than a line
};

struct PlotPanel {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<PlotSeries> series;
};

// The panels as the plot script reads them.
nlohmann::json plot_data(const std::vector<PlotPanel>& panels);

// n points spaced logarithmically (log = true) or evenly from lo to hi.
std::vector<double> spaced(double lo, double hi, std::size_t n, bool log);

}  // namespace vesph::fitting
