#include "engine/parallel/slab_domain.hpp"
#include "engine/core/number_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "engine/parallel/agreed_error.hpp"
#include "engine/solids/rigid_spheres.hpp"
#include "engine/core/instability_error.hpp"

namespace vesph {
namespace {

using Buffer = RankTransport::Buffer;

template <class T>
void put(Buffer& out, const T& value) {
  const auto* bytes = static_cast<const std::byte*>(static_cast<const void*>(&value));
  out.insert(out.end(), bytes, bytes + sizeof(T));
}
// The per-particle types are plain arrays of numbers (Eigen's fixed sizes among them), so
// their bytes are their values.
template <class T>
const std::byte* take(const std::byte* in, T& value) {
  std::memcpy(static_cast<void*>(&value), in, sizeof(T));
  return in + sizeof(T);
}

template <class T>
T zero_value() {
  if constexpr (requires { T::Zero(); }) return T::Zero();
  else return T{};
}

// Calls f(v) for each per-particle fluid array the scene carries.
template <class Self, class F>
void for_each_carried(Self& p, const std::vector<bool>& carried, F&& f) {
  std::size_t k = 0;
  for_each_fluid_array(p, [&](auto& v) {
    if (carried[k++]) f(v);
  });
}

// Runs change() on the fluid arrays with the boundary positions detached (so that every
// carried array, position too, holds the fluid slots alone), then re-attaches them.
template <class Change>
void with_boundary_detached(Particles& p, Change&& change) {
  const auto first = static_cast<std::ptrdiff_t>(p.first_bottom_wall());
  const std::vector<Vec3> boundary(p.position.begin() + first, p.position.end());
  p.position.resize(p.first_bottom_wall());
  change();
  p.position.insert(p.position.end(), boundary.begin(), boundary.end());
}

// Every carried array to n slots, new slots zero.
void resize_carried(Particles& p, const std::vector<bool>& carried, std::size_t n) {
  for_each_carried(p, carried, [&](auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    v.resize(n, zero_value<T>());
  });
}

std::size_t particle_bytes(const Particles& p, const std::vector<bool>& carried) {
  std::size_t n = 0;
  for_each_carried(p, carried, [&](const auto& v) { n += sizeof(typename std::decay_t<decltype(v)>::value_type); });
  return n;
}

void pack_particle(const Particles& p, const std::vector<bool>& carried, std::size_t i, Buffer& out) {
  for_each_carried(p, carried, [&](const auto& v) { put(out, v[i]); });
}

const std::byte* unpack_particle(Particles& p, const std::vector<bool>& carried, std::size_t i, const std::byte* in) {
  for_each_carried(p, carried, [&](auto& v) { in = take(in, v[i]); });
  return in;
}

// Positions, velocities and stable ids: what a ghost is made with.
constexpr std::size_t kGhostBytes = 2 * sizeof(Vec3) + sizeof(std::uint32_t);

}  // namespace

SlabDomain::SlabDomain(std::shared_ptr<RankTransport> transport, const Box& box, double reach)
    : transport_(std::move(transport)), reach_(reach) {
  if (!transport_) throw std::invalid_argument("slab domain: no ranks to run on");
  rank_ = transport_->rank();
  ranks_ = transport_->size();
  length_ = box.length.y();
  width_ = length_ / ranks_;
  check_ranks(box, reach, ranks_);
  if (ranks_ == 2) peers_ = {1 - rank_};
  if (ranks_ > 2) {
    peers_ = {(rank_ + ranks_ - 1) % ranks_, (rank_ + 1) % ranks_};
    std::sort(peers_.begin(), peers_.end());
  }
  send_.resize(peers_.size());
  ghost_begin_.assign(peers_.size(), 0);
  ghost_count_.assign(peers_.size(), 0);
}

int SlabDomain::most_ranks(const Box& box, double reach) {
  // Slabs must be thicker than the reach: L_y / R > reach.
  int most = std::max(1, static_cast<int>(std::ceil(box.length.y() / reach)) - 1);
  while (most > 1 && !(box.length.y() / most > reach)) --most;
  return most;
}

void SlabDomain::check_ranks(const Box& box, double reach, int ranks) {
  const double width = box.length.y() / ranks;
  if (ranks > 1 && !(width > reach))
    throw AgreedError("the box cannot be cut into " + std::to_string(ranks) + " slabs along y: each would be " +
                                significant(width) + " thick (L_y = " + significant(box.length.y()) +
                                "), not more than the neighbour reach cutoff + skin = " + significant(reach) +
                                "; use at most " + std::to_string(most_ranks(box, reach)) + " ranks");
}

int SlabDomain::owner_of(double y) const {
  return std::clamp(static_cast<int>(std::floor(y / width_)), 0, ranks_ - 1);
}

double SlabDomain::gap_to_slab(double y, int q) const {
  const double lo = q * width_, hi = (q + 1) * width_;
  double gap = std::numeric_limits<double>::infinity();
  for (const double shift : {-length_, 0.0, length_}) gap = std::min(gap, std::max({lo - (y + shift), y + shift - hi, 0.0}));
  return gap;
}

std::vector<Buffer> SlabDomain::exchange(const std::vector<Buffer>& out) {
  for (const Buffer& b : out) bytes_sent_ += b.size();
  const auto start = std::chrono::steady_clock::now();
  std::vector<Buffer> in = transport_->exchange(peers_, out);
  communication_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return in;
}

std::vector<Buffer> SlabDomain::gather(const Buffer& mine, GatherTo to) {
  if (to == GatherTo::every_rank) return all_gather(mine);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Buffer> all = transport_->gather_to_first(mine);
  communication_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return all;
}

std::vector<Buffer> SlabDomain::all_gather(const Buffer& mine) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Buffer> all = transport_->all_gather(mine);
  communication_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return all;
}

void SlabDomain::throw_if_any(const std::string& error) { throw_if_any(RankFailure{error}); }

void SlabDomain::throw_if_any(const RankFailure& failure) {
  const auto start = std::chrono::steady_clock::now();
  throw_if_any_rank_failed(*transport_, failure);
  communication_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void SlabDomain::on_rank_zero(const std::function<void()>& work) { throw_if_any(failure_on_rank_zero(rank_, work)); }

void SlabDomain::keep_own_fluid(Particles& p) {
  carried_.clear();
  for_each_fluid_array(p, [&](const auto& v) { carried_.push_back(!v.empty()); });
  polymer_ = p.has_polymer();
  if (p.ghost_fluid_count != 0) throw std::logic_error("keep_own_fluid: the particles already have ghosts");
  std::vector<std::size_t> own;
  for (std::size_t i = 0; i < p.fluid_count; ++i)
    if (owner_of(p.position[i].y()) == rank_) own.push_back(i);
  with_boundary_detached(p, [&] {
    for_each_carried(p, carried_, [&](auto& v) {
      for (std::size_t k = 0; k < own.size(); ++k) v[k] = v[own[k]];
    });
    resize_carried(p, carried_, own.size());
    p.fluid_count = own.size();
  });
}

void SlabDomain::migrate(Particles& p) {
  if (carried_.empty()) throw std::logic_error("slab domain: keep_own_fluid must see the whole scene first");
  const std::size_t record = particle_bytes(p, carried_);
  std::vector<Buffer> out(peers_.size());
  std::vector<std::size_t> stay;
  std::string error;
  with_boundary_detached(p, [&] {
    resize_carried(p, carried_, p.fluid_count);  // the ghosts go
    p.ghost_fluid_count = 0;
    for (std::size_t i = 0; i < p.fluid_count; ++i) {
      if (!std::isfinite(p.position[i].y())) {
        if (error.empty()) error = "fluid particle " + std::to_string(p.fluid_id[i]) + " has a non-finite position";
        continue;
      }
      const int owner = owner_of(p.position[i].y());
      if (owner == rank_) {
        stay.push_back(i);
        continue;
      }
      const auto peer = std::find(peers_.begin(), peers_.end(), owner);
      if (peer == peers_.end()) {
        if (error.empty())
          error = "fluid particle " + std::to_string(p.fluid_id[i]) + " moved to y = " + significant(p.position[i].y()) +
                  ", beyond the neighbouring slabs, between two list rebuilds";
        continue;
      }
      pack_particle(p, carried_, i, out[static_cast<std::size_t>(peer - peers_.begin())]);
    }
  });
  throw_if_any(error);
  const std::vector<Buffer> in = exchange(out);
  with_boundary_detached(p, [&] {
    for_each_carried(p, carried_, [&](auto& v) {
      for (std::size_t k = 0; k < stay.size(); ++k) v[k] = v[stay[k]];
    });
    std::size_t arrived = 0;
    for (const Buffer& b : in) {
      if (b.size() % record != 0) throw std::runtime_error("slab domain: a migration message is damaged");
      arrived += b.size() / record;
    }
    resize_carried(p, carried_, stay.size() + arrived);
    std::size_t slot = stay.size();
    for (const Buffer& b : in)
      for (const std::byte* at = b.data(); at != b.data() + b.size();) at = unpack_particle(p, carried_, slot++, at);
    p.fluid_count = slot;
  });
}

void SlabDomain::make_ghosts(Particles& p) {
  if (p.ghost_fluid_count != 0) throw std::logic_error("make_ghosts: the ghosts were not dropped (migrate)");
  // A relative margin so that a particle at a slab face by rounding is still sent.
  const double reach = reach_ + 1e-9 * length_;
  std::vector<Buffer> out(peers_.size());
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    send_[k].clear();
    for (std::size_t i = 0; i < p.fluid_count; ++i)
      if (gap_to_slab(p.position[i].y(), peers_[k]) < reach) {
        send_[k].push_back(static_cast<std::uint32_t>(i));
        put(out[k], p.position[i]);
        put(out[k], p.velocity[i]);
        put(out[k], p.fluid_id[i]);
      }
  }
  const std::vector<Buffer> in = exchange(out);
  with_boundary_detached(p, [&] {
    std::size_t ghosts = 0;
    for (std::size_t k = 0; k < in.size(); ++k) {
      if (in[k].size() % kGhostBytes != 0) throw std::runtime_error("slab domain: a ghost message is damaged");
      ghost_begin_[k] = p.fluid_count + ghosts;
      ghost_count_[k] = in[k].size() / kGhostBytes;
      ghosts += ghost_count_[k];
    }
    resize_carried(p, carried_, p.fluid_count + ghosts);
    for (std::size_t k = 0; k < in.size(); ++k) {
      const std::byte* at = in[k].data();
      for (std::size_t g = ghost_begin_[k]; g < ghost_begin_[k] + ghost_count_[k]; ++g) {
        at = take(at, p.position[g]);
        at = take(at, p.velocity[g]);
        at = take(at, p.fluid_id[g]);
      }
    }
    p.ghost_fluid_count = ghosts;
  });
}

template <class Pack, class Unpack>
void SlabDomain::refresh_ghosts(std::size_t bytes_each, Pack&& pack, Unpack&& unpack) {
  std::vector<Buffer> out(peers_.size());
  for (std::size_t k = 0; k < peers_.size(); ++k) {
    out[k].reserve(send_[k].size() * bytes_each);
    for (const std::uint32_t i : send_[k]) pack(i, out[k]);
  }
  const std::vector<Buffer> in = exchange(out);
  for (std::size_t k = 0; k < in.size(); ++k) {
    if (in[k].size() != ghost_count_[k] * bytes_each)
      throw std::runtime_error("slab domain: rank " + std::to_string(peers_[k]) + " sent " +
                               std::to_string(in[k].size()) + " bytes for " + std::to_string(ghost_count_[k]) + " ghosts");
    const std::byte* at = in[k].data();
    for (std::size_t g = ghost_begin_[k]; g < ghost_begin_[k] + ghost_count_[k]; ++g) at = unpack(g, at);
  }
}

void SlabDomain::exchange_kinematics(Particles& p) {
  refresh_ghosts(
      2 * sizeof(Vec3),
      [&](std::size_t i, Buffer& out) {
        put(out, p.position[i]);
        put(out, p.velocity[i]);
      },
      [&](std::size_t g, const std::byte* at) { return take(take(at, p.position[g]), p.velocity[g]); });
}

void SlabDomain::exchange_pair_fields(Particles& p) {
  // 1/d and the stress over d² the force pass reads of a partner: P/d² or Π/d².
  auto send = [&](auto& stress) {
    refresh_ghosts(
        sizeof(double) + sizeof(stress[0]),
        [&](std::size_t i, Buffer& out) {
          put(out, p.inverse_density[i]);
          put(out, stress[i]);
        },
        [&](std::size_t g, const std::byte* at) { return take(take(at, p.inverse_density[g]), stress[g]); });
  };
  if (polymer_) send(p.stress_over_density2);
  else send(p.pressure_over_density2);
}

void SlabDomain::exchange_sample_fields(Particles& p) {
  const std::size_t bytes = sizeof(Vec3) + sizeof(double) + (polymer_ ? sizeof(Mat3) : 0);
  refresh_ghosts(
      bytes,
      [&](std::size_t i, Buffer& out) {
        put(out, p.velocity[i]);
        put(out, p.number_density[i]);
        if (polymer_) put(out, p.conformation[i]);
      },
      [&](std::size_t g, const std::byte* at) {
        at = take(take(at, p.velocity[g]), p.number_density[g]);
        return polymer_ ? take(at, p.conformation[g]) : at;
      });
}

void SlabDomain::exchange_ghost_values(std::vector<Vec3>& values) {
  refresh_ghosts(
      sizeof(Vec3), [&](std::size_t i, Buffer& out) { put(out, values.at(i)); },
      [&](std::size_t g, const std::byte* at) { return take(at, values.at(g)); });
}

void SlabDomain::sum(std::span<double> values) {
  Buffer mine(values.size_bytes());
  std::memcpy(mine.data(), values.data(), values.size_bytes());
  const std::vector<Buffer> all = all_gather(mine);
  for (const Buffer& b : all)
    if (b.size() != mine.size()) throw std::logic_error("slab domain: the ranks summed arrays of different lengths");
  // Rank 0's share first, then each next one added: one rank returns its own values bit for bit.
  std::memcpy(values.data(), all[0].data(), mine.size());
  for (std::size_t r = 1; r < all.size(); ++r)
    for (std::size_t k = 0; k < values.size(); ++k) {
      double v;
      std::memcpy(&v, all[r].data() + k * sizeof(double), sizeof(double));
      values[k] += v;
    }
}

bool SlabDomain::any(bool flag) {
  const std::vector<Buffer> all = all_gather(Buffer{flag ? std::byte{1} : std::byte{0}});
  return std::any_of(all.begin(), all.end(), [](const Buffer& b) { return b.at(0) != std::byte{0}; });
}

std::vector<Vec3> SlabDomain::gather_own(const std::vector<Vec3>& own, GatherTo to) {
  Buffer mine(own.size() * sizeof(Vec3));
  std::memcpy(static_cast<void*>(mine.data()), static_cast<const void*>(own.data()), mine.size());
  std::vector<Vec3> out;
  for (const Buffer& b : gather(mine, to))
    for (const std::byte* at = b.data(); at != b.data() + b.size();) at = take(at, out.emplace_back());
  return out;
}

std::vector<Vec3> SlabDomain::adopt_own_fluid(Particles& p, const Particles& whole, const std::vector<Vec3>& reference) {
  if (reference.size() != whole.size()) throw std::logic_error("adopt_own_fluid: a reference position per particle");
  std::vector<std::size_t> own;
  for (std::size_t i = 0; i < whole.fluid_count; ++i)
    if (owner_of(reference[i].y()) == rank_) own.push_back(i);
  p = whole;
  with_boundary_detached(p, [&] {
    for_each_carried(p, carried_, [&](auto& v) {
      for (std::size_t k = 0; k < own.size(); ++k) v[k] = v[own[k]];
    });
    resize_carried(p, carried_, own.size());
    p.fluid_count = own.size();
  });
  std::vector<Vec3> built_from;
  for (const std::size_t i : own) built_from.push_back(reference[i]);
  built_from.insert(built_from.end(), reference.begin() + static_cast<std::ptrdiff_t>(whole.fluid_count), reference.end());
  return built_from;
}

Particles SlabDomain::gather_fluid(const Particles& p, GatherOrder order, GatherTo to) {
  const std::size_t record = particle_bytes(p, carried_);
  Buffer mine;
  mine.reserve(p.fluid_count * record);
  for (std::size_t i = 0; i < p.fluid_count; ++i) pack_particle(p, carried_, i, mine);
  const std::vector<Buffer> all = gather(mine, to);
  if (all.empty()) return Particles{};  // not rank 0
  std::size_t total = 0;
  for (const Buffer& b : all) total += b.size() / record;
  Particles whole;
  whole.bottom_wall_count = p.bottom_wall_count;
  whole.top_wall_count = p.top_wall_count;
  whole.sphere_boundary_count = p.sphere_boundary_count;
  resize_carried(whole, carried_, total);
  // fluid_id is the last array of a record: by id, each record goes to the slot of its id.
  std::vector<bool> seen(total, false);
  std::size_t next = 0;
  for (const Buffer& b : all)
    for (const std::byte* at = b.data(); at != b.data() + b.size(); at += record) {
      std::uint32_t id;
      std::memcpy(&id, at + record - sizeof id, sizeof id);
      if (id >= total || seen[id]) throw std::runtime_error("slab domain: the ranks' fluid ids do not cover the fluid once");
      const std::size_t slot = order == GatherOrder::stable_id ? id : next++;
      seen[id] = true;
      (void)unpack_particle(whole, carried_, slot, at);
    }
  whole.fluid_count = total;
  whole.position.insert(whole.position.end(), p.position.begin() + static_cast<std::ptrdiff_t>(p.first_bottom_wall()),
                        p.position.end());
  return whole;
}

void sum_fluid_reactions(SlabDomain& domain, WallForces& walls, RigidSpheres* spheres) {
  std::vector<Vec3> vectors{walls.bottom, walls.top};
  if (spheres) {
    vectors.insert(vectors.end(), spheres->force.begin(), spheres->force.end());
    vectors.insert(vectors.end(), spheres->torque.begin(), spheres->torque.end());
  }
  domain.sum(std::span<double>(vectors.front().data(), 3 * vectors.size()));
  walls.bottom = vectors[0];
  walls.top = vectors[1];
  if (spheres) {
    const std::size_t n = spheres->count();
    std::copy(vectors.begin() + 2, vectors.begin() + 2 + static_cast<std::ptrdiff_t>(n), spheres->force.begin());
    std::copy(vectors.begin() + 2 + static_cast<std::ptrdiff_t>(n), vectors.end(), spheres->torque.begin());
  }
}

int agree_after_step(SlabDomain& domain, const InstabilityError* local, int signal) {
  // On the wire: the signal, then for an instability its particle, step, the quantity's
  // length, the quantity and the message.
  Buffer mine;
  put(mine, static_cast<std::int32_t>(signal));
  if (local) {
    const std::string what = local->what();
    put(mine, static_cast<std::uint64_t>(local->particle()));
    put(mine, local->step());
    put(mine, static_cast<std::uint64_t>(local->quantity().size()));
    for (const char c : local->quantity() + what) mine.push_back(static_cast<std::byte>(c));
  }
  int largest = signal;
  const std::vector<Buffer> all = domain.all_gather(mine);
  for (const Buffer& b : all) {
    std::int32_t seen = 0;
    const std::byte* at = take(b.data(), seen);
    largest = std::max<int>(largest, seen);
    if (at == b.data() + b.size()) continue;
    std::uint64_t particle = 0, quantity_size = 0;
    std::int64_t step = 0;
    at = take(take(take(at, particle), step), quantity_size);
    const std::string text(reinterpret_cast<const char*>(at), b.size() - static_cast<std::size_t>(at - b.data()));
    throw InstabilityError::relayed(text.substr(quantity_size), text.substr(0, quantity_size), particle, step);
  }
  return largest;
}

}  // namespace vesph
