#include "engine/neighbour/neighbour_list.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace vesph {
namespace {

struct CellGrid {
  std::array<int, 3> count{};
  std::array<bool, 3> periodic{};
  Vec3 origin, size;
  std::vector<std::size_t> cell_start;  // CSR over cells
  std::vector<std::uint32_t> members;

  [[nodiscard]] int coordinate(double x, int d) const {
    const int c = static_cast<int>(std::floor((x - origin[d]) / size[d]));
    return std::clamp(c, 0, count[d] - 1);
  }
  [[nodiscard]] std::size_t flat(int cx, int cy, int cz) const {
    return (static_cast<std::size_t>(cz) * count[1] + cy) * count[0] + cx;
  }
};

CellGrid make_grid(const std::vector<Vec3>& x, const Box& box, double reach) {
  CellGrid g;
  Vec3 lo = Vec3::Zero(), hi = box.length;
  if (!box.periodic_z) {
    lo.z() = hi.z() = x.empty() ? 0.0 : x[0].z();
    for (const auto& p : x) { lo.z() = std::min(lo.z(), p.z()); hi.z() = std::max(hi.z(), p.z()); }
    hi.z() += 1e-9 * (1.0 + std::abs(hi.z()));
  }
  g.origin = lo;
  for (int d = 0; d < 3; ++d) {
    g.periodic[d] = d < 2 || box.periodic_z;
    const double extent = hi[d] - lo[d];
    g.count[d] = std::max(1, static_cast<int>(std::floor(extent / reach)));
    g.size[d] = std::max(extent, reach) / g.count[d];
  }
  const std::size_t cells = static_cast<std::size_t>(g.count[0]) * g.count[1] * g.count[2];
  std::vector<std::size_t> cell_of(x.size());
  g.cell_start.assign(cells + 1, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    cell_of[i] = g.flat(g.coordinate(x[i].x(), 0), g.coordinate(x[i].y(), 1), g.coordinate(x[i].z(), 2));
    ++g.cell_start[cell_of[i] + 1];
  }
  std::partial_sum(g.cell_start.begin(), g.cell_start.end(), g.cell_start.begin());
  g.members.resize(x.size());
  std::vector<std::size_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) g.members[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}

}  // namespace

void NeighbourList::build(const std::vector<Vec3>& x, std::size_t fluid_count, const Box& box,
                          double cutoff, double skin) {
  if (x.size() > index_mask) throw std::length_error("too many particles for the neighbour list");
  skin_ = skin;
  reach_ = cutoff + skin;
  const double reach = cutoff + skin;
  const double reach2 = reach * reach;
  // Cells of at least half the reach, searched two cells either way: the 5³ stencil
  // covers 15.6 reach³ against the 27 reach³ of 3³ cells of the full reach, so fewer
  // candidates are tested for the (4π/3) reach³ that are kept.
  constexpr int span = 2;
  const CellGrid grid = make_grid(x, box, reach / span);

  period_ = box.length;
  for (std::uint32_t code = 0; code < 64; ++code) {
    const std::uint32_t e = code << index_bits;
    shift_of_image_[code] = Vec3(image_along(e, 0) * period_.x(), image_along(e, 1) * period_.y(),
                                 image_along(e, 2) * period_.z());
  }

  // Visits every partner of i once: neighbour cells are deduplicated so that a
  // periodic direction with fewer than three cells does not count a cell twice.
  auto visit = [&](std::size_t i, auto&& emit) {
    const Vec3& xi = x[i];
    const int c[3] = {grid.coordinate(xi.x(), 0), grid.coordinate(xi.y(), 1), grid.coordinate(xi.z(), 2)};
    std::array<std::pair<int, int>, 2 * span + 1> offsets_seen[3];  // (cell, image) per axis
    int n_axis[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      for (int o = -span; o <= span; ++o) {
        int cell = c[d] + o, image = 0;
        if (cell < 0 || cell >= grid.count[d]) {
          if (!grid.periodic[d]) continue;
          image = cell < 0 ? -1 : 1;
          cell = (cell + grid.count[d]) % grid.count[d];
        }
        bool duplicate = false;
        for (int k = 0; k < n_axis[d]; ++k)
          duplicate |= offsets_seen[d][k].first == cell && offsets_seen[d][k].second == image;
        if (!duplicate) offsets_seen[d][n_axis[d]++] = {cell, image};
      }
    }
    for (int a = 0; a < n_axis[2]; ++a)
      for (int b = 0; b < n_axis[1]; ++b)
        for (int e = 0; e < n_axis[0]; ++e) {
          const auto [cx, ix] = offsets_seen[0][e];
          const auto [cy, iy] = offsets_seen[1][b];
          const auto [cz, iz] = offsets_seen[2][a];
          const std::size_t cell = grid.flat(cx, cy, cz);
          const std::uint32_t image = static_cast<std::uint32_t>((ix + 1) | (iy + 1) << 2 | (iz + 1) << 4);
          const Vec3 shift(ix * period_.x(), iy * period_.y(), iz * period_.z());
          for (std::size_t m = grid.cell_start[cell]; m < grid.cell_start[cell + 1]; ++m) {
            const std::uint32_t j = grid.members[m];
            if (j == i) continue;
            // Images are checked one by one: in a box of 2–3 cutoffs a partner can
            // sit in the next cell through the boundary and also directly.
            if ((xi - x[j] - shift).squaredNorm() < reach2) emit(j, image);
          }
        }
  };

  // One visit per particle: each chunk of particles lists into its own buffer (fluid
  // partners, then boundary ones), and the buffers are copied into place once the
  // offsets are known. A particle's entries do not depend on the chunking.
  constexpr std::size_t chunk = 512;
  const std::size_t chunks = (fluid_count + chunk - 1) / chunk;
  std::vector<std::vector<std::uint32_t>> listed(chunks);
  std::vector<std::size_t> counts(fluid_count + 1, 0), fluid_counts(fluid_count, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks), [&](const auto& r) {
    std::vector<std::uint32_t> boundary;
    for (std::size_t c = r.begin(); c < r.end(); ++c) {
      std::vector<std::uint32_t>& out = listed[c];
      for (std::size_t i = c * chunk; i < std::min(fluid_count, (c + 1) * chunk); ++i) {
        const std::size_t start = out.size();
        boundary.clear();
        visit(i, [&](std::uint32_t j, std::uint32_t image) {
          (j < fluid_count ? out : boundary).push_back(j | (image << index_bits));
        });
        fluid_counts[i] = out.size() - start;
        out.insert(out.end(), boundary.begin(), boundary.end());
        counts[i + 1] = out.size() - start;
      }
    }
  });
  offsets_.resize(fluid_count + 1);
  std::partial_sum(counts.begin(), counts.end(), offsets_.begin());
  entries_.resize(offsets_.back());
  boundary_begin_.resize(fluid_count);
  for (std::size_t i = 0; i < fluid_count; ++i) boundary_begin_[i] = offsets_[i] + fluid_counts[i];
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks), [&](const auto& r) {
    for (std::size_t c = r.begin(); c < r.end(); ++c)
      std::copy(listed[c].begin(), listed[c].end(), entries_.begin() + static_cast<std::ptrdiff_t>(offsets_[c * chunk]));
  });
  reference_positions_ = x;
  ++builds_;
}

bool NeighbourList::needs_rebuild(const std::vector<Vec3>& x, double elapsed) const {
  if (reference_positions_.size() != x.size()) return true;
  // A pair stays covered while 2·max|non-affine displacement| + γ̇ reach t < skin.
  const double budget = 0.5 * (skin_ - std::abs(shear_rate_) * reach_ * elapsed);
  if (budget <= 0.0) return true;
  const double limit2 = budget * budget;
  const double gamma_t = shear_rate_ * elapsed;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, x.size()), false,
      [&](const auto& r, bool found) {
        for (std::size_t i = r.begin(); i < r.end() && !found; ++i) {
          Vec3 moved = x[i] - reference_positions_[i];
          moved.x() -= gamma_t * (reference_positions_[i].z() - z_mid_);
          found = moved.squaredNorm() > limit2;
        }
        return found;
      },
      [](bool a, bool b) { return a || b; });
}

std::size_t NeighbourList::bytes() const {
  return (offsets_.capacity() + boundary_begin_.capacity()) * sizeof(std::size_t) +
         entries_.capacity() * sizeof(std::uint32_t) +
         reference_positions_.capacity() * sizeof(Vec3);
}

}  // namespace vesph
