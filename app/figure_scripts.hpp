#pragma once
// The figures are drawn by matplotlib scripts run with Debian's /usr/bin/python3 (its
// python3-h5py and python3-matplotlib); only the command line starts them.
#include <string>
#include <vector>

namespace vesph::cli {

// Where the scripts are (the folder holding figures/): $VESPH_SCRIPTS_DIR if set; else an
// installation's <prefix>/share/vesph/scripts when this binary is <prefix>/bin/vesph; else
// the source tree the binary was built from.
std::string figure_scripts_dir();

// Runs /usr/bin/python3 <scripts>/figures/SCRIPT ARGS… and returns its exit status; says on
// stderr what is missing when the interpreter or the script is.
int run_figure_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace vesph::cli
