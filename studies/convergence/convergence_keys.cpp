#include "studies/convergence/convergence_keys.hpp"

namespace vesph::studies {

const KeyTable& convergence_keys() {
  static const KeyTable t{
      "Numerical parameters varied one at a time around the base scene, the reference the errors are measured "
      "against, and the quantities of interest.",
      {{.name = "vary",
        .kind = KeyKind::path_lists,
        .description = "dotted scene paths to at least two values each, cheapest first, holding the base scene's value",
        .min_items = 2},
       {"reference", KeyKind::choice,
        "exact: steady simple shear of the pure fluid; startup_couette: the 1-D start-up solution; richardson: the "
        "refine → 0 limit of the runs",
        {"exact", "startup_couette", "richardson"}},
       {"refine", KeyKind::string, "richardson: the varied path extrapolated to zero, e.g. \"dx\""},
       {"order", KeyKind::positive, "richardson: a fixed order of convergence (default: estimated from three levels)"},
       {"quantities", KeyKind::string_list, "summary quantities whose errors are reported"},
       {"thresholds", KeyKind::positive_list, "relative errors to name the cheapest run for (default [0.01, 0.02, 0.05])"}},
      {"vary", "reference", "quantities"}};
  return t;
}

}  // namespace vesph::studies
