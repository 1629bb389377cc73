#pragma once
// Figures of fits: the data and model curves go to a JSON file beside the PNG,
// and Debian's /usr/bin/python3 draws it with matplotlib
// (scripts/figures/plot_fit.py), so the figure can be redrawn or restyled.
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

// Writes PNG_PATH.json and runs the plot script; DataError (naming what is missing) on failure.
void render_plot(const std::vector<PlotPanel>& panels, const std::string& png_path);

// n points spaced logarithmically (log = true) or evenly from lo to hi.
std::vector<double> spaced(double lo, double hi, std::size_t n, bool log);

}  // namespace vesph::fitting
