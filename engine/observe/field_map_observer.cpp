#include "engine/observe/field_map_observer.hpp"

#include <cmath>
#include <cstring>

#include "engine/io/binary_stream.hpp"
#include "engine/parallel/slab_domain.hpp"

namespace vesph {

FieldMapObserver::FieldMapObserver(const System& s) {
  if (s.polymer) trace_c_pdf_ = Histogram(-1.0, 4.0, 250);
  std::vector<std::string> fields = {"flow_type", "viscous_dissipation", "extension_rate_squared"};
  if (s.polymer) fields.insert(fields.end(), {"trace_c", "elastic_dissipation"});
  maps_ = PlaneMap(s.box(), s.spec.dx, fields);
}

void FieldMapObserver::sample(const SampleState& state, std::vector<double>&) {
  if (!state.in_window) return;
  const System& s = state.system;
  const FlowFields& f = state.fields;
  const Particles& p = s.particles;
  std::vector<double> extension2(p.fluid_count);
  for (std::size_t i = 0; i < p.fluid_count; ++i) extension2[i] = f.extension_rate[i] * f.extension_rate[i];
  std::vector<const std::vector<double>*> values = {&f.flow_type, &f.viscous_dissipation, &extension2};
  std::vector<double> trace;
  if (s.polymer) {
    trace.resize(p.fluid_count);
    for (std::size_t i = 0; i < p.fluid_count; ++i) {
      trace[i] = p.conformation[i].trace();
      trace_c_pdf_.add(std::log10(trace[i]));
    }
    values.push_back(&trace);
    values.push_back(&f.elastic_dissipation);
  }
  maps_.add(p.position, values);
}

void FieldMapObserver::finish(const System& s, double) {
  if (s.domain) merge_over_ranks(*s.domain);
}

void FieldMapObserver::merge_over_ranks(SlabDomain& domain) {
  BinaryWriter mine;
  save(mine);
  RankTransport::Buffer bytes(mine.bytes().size());
  std::memcpy(bytes.data(), mine.bytes().data(), bytes.size());
  const std::vector<RankTransport::Buffer> all = domain.all_gather(bytes);
  FieldMapObserver total = *this, share = *this;
  for (std::size_t r = 0; r < all.size(); ++r) {
    BinaryReader in(std::vector<char>(reinterpret_cast<const char*>(all[r].data()),
                                      reinterpret_cast<const char*>(all[r].data()) + all[r].size()));
    (r == 0 ? total : share).load(in);
    if (r == 0) continue;
    total.trace_c_pdf_.merge(share.trace_c_pdf_);
    total.maps_.merge(share.maps_);
  }
  *this = std::move(total);
}

void FieldMapObserver::save(BinaryWriter& out) const {
  checkpoint_fields(out, trace_c_pdf_);
  checkpoint_fields(out, maps_);
}

void FieldMapObserver::load(BinaryReader& in) {
  checkpoint_fields(in, trace_c_pdf_);
  checkpoint_fields(in, maps_);
}

}  // namespace vesph
