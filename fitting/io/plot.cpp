#include "fitting/io/plot.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "fitting/data/csv_table.hpp"

namespace vesph::fitting {

std::vector<double> spaced(double lo, double hi, std::size_t n, bool log) {
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
    x[k] = log ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t;
  }
  return x;
}

nlohmann::json plot_data(const std::vector<PlotPanel>& panels) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : panels) {
    nlohmann::json panel = {{"title", p.title}, {"x_label", p.x_label}, {"y_label", p.y_label},
                            {"log_x", p.log_x}, {"log_y", p.log_y}, {"series", nlohmann::json::array()}};
    for (const auto& s : p.series)
      panel["series"].push_back({{"label", s.label}, {"x", s.x}, {"y", s.y}, {"y_error", s.y_error},
                                 {"markers", s.markers}});
    j.push_back(panel);
  }
  return j;
}

}  // namespace vesph::fitting
