#include "engine/parallel/decomposed_output.hpp"

#include <cstring>
#include <stdexcept>

#include "engine/parallel/slab_domain.hpp"

namespace vesph {
namespace {

// Each own particle's fields as (id, values…), placed by id.
std::vector<std::vector<double>> gather_by_id(SlabDomain& domain, const Particles& p,
                                              const std::vector<const std::vector<double>*>& fields, std::size_t total) {
  const std::size_t width = fields.size();
  std::vector<double> mine;
  mine.reserve(p.fluid_count * (width + 1));
  for (std::size_t i = 0; i < p.fluid_count; ++i) {
    mine.push_back(static_cast<double>(p.fluid_id[i]));  // exact: ids are below 2^26
    for (const auto* f : fields) mine.push_back((*f)[i]);
  }
  RankTransport::Buffer bytes(mine.size() * sizeof(double));
  std::memcpy(bytes.data(), mine.data(), bytes.size());
  std::vector<std::vector<double>> out(width, std::vector<double>(total, 0.0));
  for (const RankTransport::Buffer& b : domain.all_gather(bytes)) {
    std::vector<double> values(b.size() / sizeof(double));
    std::memcpy(values.data(), b.data(), b.size());
    for (std::size_t k = 0; k + width < values.size(); k += width + 1) {
      const auto id = static_cast<std::size_t>(values[k]);
      if (id >= total) throw std::runtime_error("gather_whole: a fluid id beyond the fluid");
      for (std::size_t f = 0; f < width; ++f) out[f][id] = values[k + 1 + f];
    }
  }
  return out;
}

}  // namespace

WholeState gather_whole(const System& s, const FlowFields& fields) {
  SlabDomain& domain = *s.domain;
  WholeState whole{make_system(s.spec), {}};
  System& w = whole.system;
  w.particles = domain.gather_fluid(s.particles);
  w.spheres = s.spheres;
  w.time = s.time;
  w.step = s.step;
  w.neighbours_built_at = s.neighbours_built_at;
  const std::size_t total = w.particles.fluid_count;
  FlowFields& f = whole.fields;
  f.mean_viscous_dissipation = fields.mean_viscous_dissipation;
  f.mean_elastic_dissipation = fields.mean_elastic_dissipation;
  // Decided alike on every rank (a rank may hold no fluid): whether a sample was taken.
  if (!domain.any(!fields.viscous_dissipation.empty() && fields.viscous_dissipation.size() == s.particles.fluid_count))
    return whole;
  std::vector<const std::vector<double>*> in = {&fields.viscous_dissipation, &fields.flow_type, &fields.extension_rate};
  if (s.polymer) in.push_back(&fields.elastic_dissipation);
  std::vector<std::vector<double>> out = gather_by_id(domain, s.particles, in, total);
  f.viscous_dissipation = std::move(out[0]);
  f.flow_type = std::move(out[1]);
  f.extension_rate = std::move(out[2]);
  if (out.size() > 3) f.elastic_dissipation = std::move(out[3]);
  return whole;
}

namespace {

// Runs write() on rank 0; its error (if any) thrown on every rank.
void on_rank_zero(SlabDomain& domain, const std::function<void()>& write) {
  std::string error;
  if (domain.rank() == 0) {
    try {
      write();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  domain.throw_if_any(error);
}

}  // namespace

void write_whole_run(const System& s, RunResult& result, const std::function<void(const System&, const RunResult&)>& write) {
  if (!s.domain) return write(s, result);
  WholeState whole = gather_whole(s, result.microstructure ? result.microstructure->last_fields() : FlowFields{});
  if (result.microstructure) result.microstructure->set_last_fields(std::move(whole.fields));
  on_rank_zero(*s.domain, [&] { write(whole.system, result); });
}

void write_whole_snapshot(const System& s, const FlowFields& fields,
                          const std::function<void(const System&, const FlowFields&)>& write) {
  if (!s.domain) return write(s, fields);
  const WholeState whole = gather_whole(s, fields);
  on_rank_zero(*s.domain, [&] { write(whole.system, whole.fields); });
}

}  // namespace vesph
