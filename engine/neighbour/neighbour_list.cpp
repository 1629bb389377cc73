#include "engine/neighbour/neighbour_list.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vesph {
namespace {

// Cells over one subset of the particles (the fluid, or the boundary particles).
struct CellGrid {
  std::array<int, 3> count{};
  std::array<bool, 3> periodic{};
  Vec3 origin = Vec3::Zero(), size = Vec3::Ones();
  std::vector<std::size_t> cell_start;  // CSR over cells
  std::vector<std::uint32_t> members;

  // Cell coordinate of x along d, unclamped (a query reaching past the box).
  [[nodiscard]] int raw_coordinate(double x, int d) const {
    return static_cast<int>(std::floor((x - origin[d]) / size[d]));
  }
  [[nodiscard]] int coordinate(double x, int d) const { return std::clamp(raw_coordinate(x, d), 0, count[d] - 1); }
  [[nodiscard]] std::size_t flat(int cx, int cy, int cz) const {
    return (static_cast<std::size_t>(cz) * count[1] + cy) * count[0] + cx;
  }
};

CellGrid make_grid(const std::vector<Vec3>& x, std::size_t first, std::size_t last, const Box& box,
                   double cell_size) {
  CellGrid g;
  Vec3 lo = Vec3::Zero(), hi = box.length;
  if (!box.periodic_z) {
    lo.z() = hi.z() = first < last ? x[first].z() : 0.0;
    for (std::size_t i = first; i < last; ++i) {
      lo.z() = std::min(lo.z(), x[i].z());
      hi.z() = std::max(hi.z(), x[i].z());
    }
    hi.z() += 1e-9 * (1.0 + std::abs(hi.z()));
  }
  g.origin = lo;
  for (int d = 0; d < 3; ++d) {
    g.periodic[d] = d < 2 || box.periodic_z;
    const double extent = hi[d] - lo[d];
    g.count[d] = std::max(1, static_cast<int>(std::floor(extent / cell_size)));
    g.size[d] = std::max(extent, cell_size) / g.count[d];
  }
  const std::size_t cells = static_cast<std::size_t>(g.count[0]) * g.count[1] * g.count[2];
  std::vector<std::size_t> cell_of(last - first);
  g.cell_start.assign(cells + 1, 0);
  for (std::size_t i = first; i < last; ++i) {
    cell_of[i - first] = g.flat(g.coordinate(x[i].x(), 0), g.coordinate(x[i].y(), 1), g.coordinate(x[i].z(), 2));
    ++g.cell_start[cell_of[i - first] + 1];
  }
  std::partial_sum(g.cell_start.begin(), g.cell_start.end(), g.cell_start.begin());
  g.members.resize(last - first);
  std::vector<std::size_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t i = first; i < last; ++i) g.members[fill[cell_of[i - first]]++] = static_cast<std::uint32_t>(i);
  return g;
}

// Calls emit(j, image) for every member j of `grid` and periodic image whose
// position lies within `reach` of the axis-aligned box [lo, hi] (a point when
// lo = hi), in cell order. Distinct cells of the unclamped range are distinct
// (cell, image) pairs, so in a box of 2–3 reaches a partner found directly and
// through an image is listed once for each.
template <class Emit>
void search_region(const CellGrid& grid, const std::vector<Vec3>& x, const Vec3& lo, const Vec3& hi,
                   double reach, const Vec3& period, Emit&& emit) {
  std::array<int, 3> from{}, to{};
  for (int d = 0; d < 3; ++d) {
    from[d] = grid.raw_coordinate(lo[d] - reach, d);
    to[d] = grid.raw_coordinate(hi[d] + reach, d);
    // A periodic axis spans [−1, +1] periods (the reach is at most one period).
    const int low = grid.periodic[d] ? -grid.count[d] : 0;
    const int high = grid.periodic[d] ? 2 * grid.count[d] - 1 : grid.count[d] - 1;
    from[d] = std::max(from[d], low);
    to[d] = std::min(to[d], high);
  }
  const double reach2 = reach * reach;
  auto split = [&](int raw, int d) {  // (cell, image along d)
    const int image = raw < 0 ? -1 : (raw >= grid.count[d] ? 1 : 0);
    return std::pair<int, int>{raw - image * grid.count[d], image};
  };
  for (int rz = from[2]; rz <= to[2]; ++rz)
    for (int ry = from[1]; ry <= to[1]; ++ry)
      for (int rx = from[0]; rx <= to[0]; ++rx) {
        const auto [cx, ix] = split(rx, 0);
        const auto [cy, iy] = split(ry, 1);
        const auto [cz, iz] = split(rz, 2);
        const std::size_t cell = grid.flat(cx, cy, cz);
        const std::uint32_t image = static_cast<std::uint32_t>((ix + 1) | (iy + 1) << 2 | (iz + 1) << 4);
        const Vec3 shift(ix * period.x(), iy * period.y(), iz * period.z());
        for (std::size_t m = grid.cell_start[cell]; m < grid.cell_start[cell + 1]; ++m) {
          const std::uint32_t j = grid.members[m];
          const Vec3 xj = x[j] + shift;
          // Squared distance from the box: the gaps outside it along each axis.
          const Vec3 gap = (lo - xj).cwiseMax(xj - hi).cwiseMax(0.0);
          if (gap.squaredNorm() < reach2) emit(j, image);
        }
      }
}

// Lists for items [0, count): list(item, out) appends item's entries to out. Each
// chunk of items lists into its own buffer, copied into place once the offsets are
// known; an item's entries do not depend on the chunking.
template <class List>
void list_in_chunks(std::size_t count, std::size_t chunk, std::vector<std::size_t>& offsets,
                    std::vector<std::uint32_t>& entries, List&& list) {
  const std::size_t chunks = (count + chunk - 1) / chunk;
  std::vector<std::vector<std::uint32_t>> listed(chunks);
  std::vector<std::size_t> counts(count + 1, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks), [&](const auto& r) {
    for (std::size_t c = r.begin(); c < r.end(); ++c)
      for (std::size_t item = c * chunk; item < std::min(count, (c + 1) * chunk); ++item) {
        const std::size_t start = listed[c].size();
        list(item, listed[c]);
        counts[item + 1] = listed[c].size() - start;
      }
  });
  offsets.resize(count + 1);
  std::partial_sum(counts.begin(), counts.end(), offsets.begin());
  entries.resize(offsets.back());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks), [&](const auto& r) {
    for (std::size_t c = r.begin(); c < r.end(); ++c)
      std::copy(listed[c].begin(), listed[c].end(), entries.begin() + static_cast<std::ptrdiff_t>(offsets[c * chunk]));
  });
}

// Bits of v spread to every third position (v < 2²¹), for a 3-D Morton key.
std::uint64_t spread_bits3(std::uint64_t v) {
  v &= 0x1f'ffffULL;
  v = (v | v << 32) & 0x1f'0000'0000'ffffULL;
  v = (v | v << 16) & 0x1f'0000'ff00'00ffULL;
  v = (v | v << 8) & 0x100f'00f0'0f00'f00fULL;
  v = (v | v << 4) & 0x10c3'0c30'c30c'30c3ULL;
  v = (v | v << 2) & 0x1249'2492'4924'9249ULL;
  return v;
}

}  // namespace

// Columns in x–y about two particle spacings wide, each sorted by z and cut into runs
// of cluster_width: with 8 members a cluster is a block of about 2×2×2 spacings, whose
// bounding box adds the least reach³ to the list for its width. The clusters are then
// numbered along a Morton curve over (column x, column y, height in cluster heights), so
// that clusters close in space are close in number: once the particles are stored in
// this order (spatial_order), a cluster's partners lie in a few compact stretches of
// memory instead of planes apart.
NeighbourList::ClusterLayout NeighbourList::layout_clusters(const std::vector<Vec3>& x, std::size_t fluid_count,
                                                            const Box& box, double slab_width) {
  double z_lo = box.periodic_z ? 0.0 : std::numeric_limits<double>::max(), z_hi = box.periodic_z ? box.length.z() : -z_lo;
  if (!box.periodic_z)
    for (std::size_t i = 0; i < fluid_count; ++i) {
      z_lo = std::min(z_lo, x[i].z());
      z_hi = std::max(z_hi, x[i].z());
    }
  const double width = slab_width > 0.0 ? slab_width : box.length.y();
  const double volume = box.length.x() * width * std::max(z_hi - z_lo, 0.0);
  const double spacing = fluid_count > 0 ? std::cbrt(volume / static_cast<double>(fluid_count)) : 1.0;
  std::array<int, 2> columns{};
  for (int d = 0; d < 2; ++d)
    columns[d] = spacing > 0.0 ? std::max(1, static_cast<int>(std::lround(box.length[d] / (2.0 * spacing)))) : 1;
  auto column_of = [&](const Vec3& p) {
    const int cx = std::clamp(static_cast<int>(p.x() / box.length.x() * columns[0]), 0, columns[0] - 1);
    const int cy = std::clamp(static_cast<int>(p.y() / box.length.y() * columns[1]), 0, columns[1] - 1);
    return static_cast<std::size_t>(cy) * columns[0] + cx;
  };
  const std::size_t column_count = static_cast<std::size_t>(columns[0]) * columns[1];
  std::vector<std::size_t> start(column_count + 1, 0);
  for (std::size_t i = 0; i < fluid_count; ++i) ++start[column_of(x[i]) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> order(fluid_count);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < fluid_count; ++i) order[fill[column_of(x[i])]++] = static_cast<std::uint32_t>(i);
  }
  // Clusters in column order first (column by column, bottom to top).
  std::vector<std::size_t> first_cluster(column_count + 1, 0);
  for (std::size_t c = 0; c < column_count; ++c)
    first_cluster[c + 1] = first_cluster[c] + (start[c + 1] - start[c] + cluster_width - 1) / cluster_width;
  const std::size_t clusters = first_cluster.back();
  std::vector<std::uint64_t> key(clusters);
  const double cluster_height = 2.0 * spacing;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, column_count), [&](const auto& r) {
    for (std::size_t c = r.begin(); c < r.end(); ++c) {
      const auto b = order.begin() + static_cast<std::ptrdiff_t>(start[c]);
      const auto e = order.begin() + static_cast<std::ptrdiff_t>(start[c + 1]);
      std::sort(b, e, [&](std::uint32_t i, std::uint32_t j) { return x[i].z() < x[j].z() || (x[i].z() == x[j].z() && i < j); });
      const std::uint64_t cx = c % static_cast<std::size_t>(columns[0]), cy = c / static_cast<std::size_t>(columns[0]);
      for (std::size_t k = first_cluster[c]; k < first_cluster[c + 1]; ++k) {
        const double z = x[order[start[c] + (k - first_cluster[c]) * cluster_width]].z();
        const auto height = static_cast<std::uint64_t>(std::max(0.0, std::floor((z - z_lo) / cluster_height)));
        key[k] = spread_bits3(cx) | spread_bits3(cy) << 1 | spread_bits3(height) << 2;
      }
    }
  });
  // Equal keys keep the column order, so the numbering is a function of the positions alone.
  std::vector<std::uint32_t> by_key(clusters);
  std::iota(by_key.begin(), by_key.end(), 0u);
  std::sort(by_key.begin(), by_key.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
  std::vector<std::size_t> column_of_cluster(clusters);
  for (std::size_t c = 0; c < column_count; ++c)
    for (std::size_t k = first_cluster[c]; k < first_cluster[c + 1]; ++k) column_of_cluster[k] = c;

  ClusterLayout layout;
  layout.members.assign(clusters * cluster_width, 0);
  layout.size.assign(clusters, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, clusters), [&](const auto& r) {
    for (std::size_t n = r.begin(); n < r.end(); ++n) {
      const std::size_t k = by_key[n], c = column_of_cluster[k];
      const std::size_t from = start[c] + (k - first_cluster[c]) * cluster_width;
      const std::size_t size = std::min(cluster_width, start[c + 1] - from);
      std::uint32_t* m = &layout.members[n * cluster_width];
      for (std::size_t lane = 0; lane < cluster_width; ++lane) m[lane] = order[from + std::min(lane, size - 1)];
      layout.size[n] = static_cast<std::uint8_t>(size);
    }
  });
  return layout;
}

std::vector<std::uint32_t> NeighbourList::spatial_order(const std::vector<Vec3>& x, std::size_t fluid_count,
                                                        const Box& box, double slab_width) {
  const ClusterLayout layout = layout_clusters(x, fluid_count, box, slab_width);
  std::vector<std::uint32_t> order;
  order.reserve(fluid_count);
  for (std::size_t c = 0; c < layout.size.size(); ++c)
    order.insert(order.end(), &layout.members[c * cluster_width], &layout.members[c * cluster_width] + layout.size[c]);
  return order;
}

void NeighbourList::form_clusters(const std::vector<Vec3>& x, std::size_t fluid_count, const Box& box,
                                  double slab_width) {
  ClusterLayout layout = layout_clusters(x, fluid_count, box, slab_width);
  members_ = std::move(layout.members);
  cluster_size_ = std::move(layout.size);
  cluster_of_.resize(fluid_count);
  lane_slot_.resize(fluid_count);
  for (std::size_t c = 0; c < cluster_size_.size(); ++c)
    for (std::size_t lane = 0; lane < cluster_size_[c]; ++lane) {
      cluster_of_[members_[c * cluster_width + lane]] = static_cast<std::uint32_t>(c);
      lane_slot_[members_[c * cluster_width + lane]] = static_cast<std::uint32_t>(c * cluster_width + lane);
    }
}

void NeighbourList::build(const std::vector<Vec3>& x, const FluidSlots& fluid, const Box& box, double cutoff,
                          double skin) {
  const std::size_t fluid_count = fluid.owned, fluid_end = fluid.owned + fluid.ghosts;
  if (fluid_end > x.size()) throw std::logic_error("neighbour list: more fluid slots than positions");
  if (x.size() > index_mask) throw std::length_error("too many particles for the neighbour list");
  const double reach = cutoff + skin;
  for (int d = 0; d < 3; ++d)
    if ((d < 2 || box.periodic_z) && reach > box.length[d])
      throw std::invalid_argument("neighbour list: cutoff + skin (" + std::to_string(reach) +
                                  ") exceeds the box period along axis " + std::to_string(d));
  skin_ = skin;
  reach_ = reach;
  period_ = box.length;
  for (std::uint32_t code = 0; code < 64; ++code) {
    const std::uint32_t e = code << index_bits;
    shift_of_image_[code] = Vec3(image_along(e, 0) * period_.x(), image_along(e, 1) * period_.y(),
                                 image_along(e, 2) * period_.z());
  }

  form_clusters(x, fluid_count, box, fluid.slab_width);
  const std::size_t clusters = cluster_count();
  // Cells of half the reach: a query covers (extent + 2 reach) in steps of reach/2,
  // fewer candidates for the (4π/3) reach³ kept than cells of the full reach give.
  const CellGrid fluid_grid = make_grid(x, 0, fluid_end, box, 0.5 * reach);
  const bool boundaries = x.size() > fluid_end;
  const CellGrid boundary_grid = boundaries ? make_grid(x, fluid_end, x.size(), box, 0.5 * reach) : CellGrid{};
  std::vector<std::size_t> fluid_entries(clusters), one_sided_entries(clusters), mutual_entries(clusters);
  // Which group of cluster c's fluid entries partner j belongs to (see mutual_pairs).
  block_clusters_ = block_clusters_for(clusters, largest_block_);
  enum Group : int { one_sided, mutual, mirrored };
  auto group_of = [&](std::size_t c, std::uint32_t j) {
    if (!mutual_ || j >= fluid_count) return one_sided;
    const std::size_t cj = cluster_of_[j];
    if (cj == c || cj / block_clusters_ != c / block_clusters_) return one_sided;
    return cj > c ? mutual : mirrored;
  };
  list_in_chunks(clusters, 64, cluster_offsets_, entries_, [&](std::size_t c, std::vector<std::uint32_t>& out) {
    const std::uint32_t* m = cluster_members(c);
    Vec3 lo = x[m[0]], hi = x[m[0]];
    for (std::size_t lane = 1; lane < cluster_size_[c]; ++lane) {
      lo = lo.cwiseMin(x[m[lane]]);
      hi = hi.cwiseMax(x[m[lane]]);
    }
    const std::size_t start = out.size();
    auto emit = [&](std::uint32_t j, std::uint32_t image) { out.push_back(j | (image << index_bits)); };
    search_region(fluid_grid, x, lo, hi, reach, period_, emit);
    fluid_entries[c] = out.size() - start;
    one_sided_entries[c] = fluid_entries[c];
    mutual_entries[c] = 0;
    if (mutual_) {
      const auto first = out.begin() + static_cast<std::ptrdiff_t>(start);
      const auto mutual_first = std::stable_partition(first, out.end(), [&](std::uint32_t e) {
        return group_of(c, index_of(e)) == one_sided;
      });
      const auto mirrored_first = std::stable_partition(mutual_first, out.end(), [&](std::uint32_t e) {
        return group_of(c, index_of(e)) == mutual;
      });
      one_sided_entries[c] = static_cast<std::size_t>(mutual_first - first);
      mutual_entries[c] = static_cast<std::size_t>(mirrored_first - mutual_first);
    }
    if (boundaries) {
      const std::size_t boundary_start = out.size();
      search_region(boundary_grid, x, lo, hi, reach, period_, emit);
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(boundary_start), out.end(),
                [](std::uint32_t a, std::uint32_t b) { return index_of(a) < index_of(b) || (index_of(a) == index_of(b) && a < b); });
    }
  });
  boundary_begin_.resize(clusters);
  mutual_begin_.resize(clusters);
  mirrored_begin_.resize(clusters);
  for (std::size_t c = 0; c < clusters; ++c) {
    boundary_begin_[c] = cluster_offsets_[c] + fluid_entries[c];
    mutual_begin_[c] = cluster_offsets_[c] + one_sided_entries[c];
    mirrored_begin_[c] = mutual_begin_[c] + mutual_entries[c];
  }
  built_mutual_ = mutual_;
  reference_positions_ = x;
  ++builds_;
}

void NeighbourList::set_mutual_pairs(bool on, std::size_t largest_block) {
  if (largest_block == 0) throw std::invalid_argument("neighbour list: mutual pairs need blocks of at least 1 cluster");
  mutual_ = on;
  largest_block_ = largest_block;
}

bool NeighbourList::needs_rebuild(const std::vector<Vec3>& x, double elapsed) const {
  return moved_beyond(x, reference_positions_, skin_, elapsed);
}

bool NeighbourList::moved_beyond(const std::vector<Vec3>& x, const std::vector<Vec3>& reference, double margin,
                                 double elapsed) const {
  if (reference.size() != x.size()) return true;
  // A pair stays covered while 2·max|non-affine displacement| + γ̇ reach t < margin.
  const double budget = 0.5 * (margin - std::abs(shear_rate_) * reach_ * elapsed);
  if (budget <= 0.0) return true;
  const double limit2 = budget * budget;
  const double gamma_t = shear_rate_ * elapsed;
  // The largest squared displacement, without a branch in the loop: it reads every particle
  // anyway unless one has moved too far, which is the rare step.
  const double largest2 = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, x.size(), 4096), 0.0,
      [&](const auto& r, double largest) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const double mx = x[i].x() - reference[i].x() - gamma_t * (reference[i].z() - z_mid_);
          const double my = x[i].y() - reference[i].y(), mz = x[i].z() - reference[i].z();
          largest = std::max(largest, mx * mx + my * my + mz * mz);
        }
        return largest;
      },
      [](double a, double b) { return std::max(a, b); });
  return largest2 > limit2;
}

std::size_t NeighbourList::bytes() const {
  return (cluster_offsets_.capacity() + boundary_begin_.capacity() + mutual_begin_.capacity() +
          mirrored_begin_.capacity()) * sizeof(std::size_t) +
         (entries_.capacity() + members_.capacity() + cluster_of_.capacity() + lane_slot_.capacity()) *
             sizeof(std::uint32_t) +
         cluster_size_.capacity() + reference_positions_.capacity() * sizeof(Vec3);
}

}  // namespace vesph
