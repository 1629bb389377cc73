#include "studies/convergence/richardson.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace vesph::studies {
namespace {

constexpr double kLowestOrder = 0.5, kHighestOrder = 4.0;

// (h₂ᵖ − h₁ᵖ)/(h₃ᵖ − h₂ᵖ), decreasing in p for h₁ < h₂ < h₃.
double level_ratio(double h1, double h2, double h3, double p) {
  return (std::pow(h2, p) - std::pow(h1, p)) / (std::pow(h3, p) - std::pow(h2, p));
}

}  // namespace

Extrapolation richardson_extrapolate(const std::vector<double>& h, const std::vector<double>& f,
                                     std::optional<double> fixed_order, double fallback_order) {
  if (h.size() != f.size()) throw std::invalid_argument("richardson: h and f differ in length");
  std::vector<std::size_t> order(h.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return h[a] < h[b]; });
  std::vector<double> hs, fs;
  for (std::size_t k : order)
    if (hs.empty() || h[k] > hs.back() * (1 + 1e-12)) {
      hs.push_back(h[k]);
      fs.push_back(f[k]);
    }
  if (hs.size() < 2) throw std::invalid_argument("richardson: needs at least two distinct levels");
  Extrapolation e;
  if (fixed_order) {
    e.order = *fixed_order;
  } else if (hs.size() < 3) {
    throw std::invalid_argument("richardson: two levels need a given order");
  } else {
    const double h1 = hs[0], h2 = hs[1], h3 = hs[2];
    const double d12 = fs[1] - fs[0], d23 = fs[2] - fs[1];
    const double target = d23 != 0.0 ? d12 / d23 : 0.0;
    if (d12 == 0.0 || d23 == 0.0 || target <= 0.0) {
      e.order = std::nan("");
      e.limit = fs[0];
      e.uncertainty = std::max({fs[0], fs[1], fs[2]}) - std::min({fs[0], fs[1], fs[2]});
      e.note = "not monotone over the three finest levels: the finest value is the reference, uncertain by the "
               "spread of the three";
      return e;
    } else if (target > level_ratio(h1, h2, h3, kLowestOrder) || target < level_ratio(h1, h2, h3, kHighestOrder)) {
      e.order = fallback_order;
      char b[160];
      std::snprintf(b, sizeof b, "the observed order lies outside [0.5, 4]; order %g assumed", fallback_order);
      e.note = b;
    } else {
      double lo = kLowestOrder, hi = kHighestOrder;
      for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        (level_ratio(h1, h2, h3, mid) > target ? lo : hi) = mid;
      }
      e.order = 0.5 * (lo + hi);
      e.order_observed = true;
    }
  }
  const double p = e.order;
  e.limit = fs[0] - (fs[1] - fs[0]) * std::pow(hs[0], p) / (std::pow(hs[1], p) - std::pow(hs[0], p));
  e.uncertainty = std::abs(e.limit - fs[0]);
  return e;
}

}  // namespace vesph::studies
