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

void render_plot(const std::vector<PlotPanel>& panels, const std::string& png_path) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : panels) {
    nlohmann::json panel = {{"title", p.title}, {"x_label", p.x_label}, {"y_label", p.y_label},
                            {"log_x", p.log_x}, {"log_y", p.log_y}, {"series", nlohmann::json::array()}};
    for (const auto& s : p.series)
      panel["series"].push_back({{"label", s.label}, {"x", s.x}, {"y", s.y}, {"y_error", s.y_error},
                                 {"markers", s.markers}});
    j.push_back(panel);
  }
  const std::string spec = png_path + ".json";
  std::ofstream(spec) << j.dump(1) << "\n";
  // The script lives in the source tree; VESPH_SCRIPTS_DIR overrides where.
  const char* env = std::getenv("VESPH_SCRIPTS_DIR");
  const std::string scripts = env ? env : VESPH_DEFAULT_SCRIPTS_DIR;
  const std::string command = "/usr/bin/python3 '" + scripts + "/figures/plot_fit.py' '" + spec + "' '" + png_path + "'";
  if (std::system(command.c_str()) != 0)
    throw DataError("drawing " + png_path + " failed (command: " + command + "); the data are in " + spec);
}

}  // namespace vesph::fitting
