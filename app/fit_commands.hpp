#pragma once
// The fitting verbs of the command line: calibrate, fit viscosity-law, fit dissipation-scaling.
#include <CLI/CLI.hpp>
#include <functional>

namespace vesph::cli {

// Registers the verbs on `app`; the returned function runs whichever was chosen
// (returns false when none of them was).
std::function<bool()> add_fit_commands(CLI::App& app);

}  // namespace vesph::cli
