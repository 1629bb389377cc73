#include "engine/io/run_file.hpp"

#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.hpp"
#include "engine/io/hdf5_writer.hpp"
#include "engine/scene/scene_json.hpp"

namespace vesph {
namespace {

std::vector<double> flatten(const std::vector<Vec3>& v, std::size_t begin, std::size_t end) {
  std::vector<double> out;
  out.reserve(3 * (end - begin));
  for (std::size_t i = begin; i < end; ++i) out.insert(out.end(), {v[i].x(), v[i].y(), v[i].z()});
  return out;
}

}  // namespace

void write_run_file(const std::string& path, const System& system, const RunResult& result) {
  write_atomically(path, [&](const std::string& temporary) {
    Hdf5Writer h5(temporary);
    h5.attribute("/", "format", "vesph-run-1");
    h5.group("/input");
    h5.string_dataset("/input/scene", resolved_scene_json(system.spec));

    h5.group("/time_series");
    const std::size_t rows = result.series.rows();
    for (const auto& name : result.series.names())
      h5.dataset("/time_series/" + name, result.series.column(name), {rows});

    h5.group("/steady");
    h5.attribute("/steady", "window_begin_time", result.window_begin);
    h5.attribute("/steady", "window_end_time", result.window_end);
    for (const auto& [name, v] : result.steady)
      h5.dataset("/steady/" + name, {v.mean, v.stderr_, static_cast<double>(v.samples)}, {3});

    const Particles& p = system.particles;
    h5.group("/particles");
    std::vector<Vec3> wrapped(p.position.size());
    for (std::size_t i = 0; i < wrapped.size(); ++i) wrapped[i] = system.box().wrap(p.position[i]);
    h5.dataset("/particles/position", flatten(wrapped, 0, p.size()), {p.size(), 3});
    std::vector<std::uint8_t> kind(p.size(), 0);
    for (std::size_t j = p.first_bottom_wall(); j < p.first_top_wall(); ++j) kind[j] = 1;
    for (std::size_t j = p.first_top_wall(); j < p.size(); ++j) kind[j] = 2;
    h5.dataset("/particles/kind", kind);
    h5.dataset("/particles/velocity", flatten(p.velocity, 0, p.fluid_count), {p.fluid_count, 3});
    h5.dataset("/particles/number_density", p.number_density, {p.fluid_count});
    if (p.has_polymer()) {
      std::vector<double> c;
      c.reserve(9 * p.fluid_count);
      for (const Mat3& m : p.conformation)
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) c.push_back(m(a, b));
      h5.dataset("/particles/conformation", c, {p.fluid_count, 3, 3});
    }
    h5.group("/run");
    h5.attribute("/run", "steps", static_cast<double>(result.steps));
    h5.attribute("/run", "time_step", result.time_step);
    h5.attribute("/run", "time", system.time);
    h5.attribute("/run", "wall_seconds", result.wall_seconds);
  });
}

std::string summary_json(const System& system, const RunResult& result) {
  nlohmann::json j;
  for (const auto& [name, v] : result.steady)
    j[name] = {{"mean", v.mean}, {"stderr", v.stderr_}, {"samples", v.samples}};
  j["steps"] = result.steps;
  j["time_step"] = result.time_step;
  j["time_step_limits"] = {{"acoustic", result.limits.acoustic},
                           {"viscous", result.limits.viscous},
                           {"limited_by", result.limits.limited_by}};
  j["particles"] = result.particles;
  j["fluid_particles"] = result.fluid_particles;
  j["particle_bytes_per_fluid_particle"] = result.bytes_per_fluid_particle;
  j["neighbour_list_builds"] = result.neighbour_builds;
  j["wall_seconds"] = result.wall_seconds;
  j["shear_rate"] = system.spec.shear_rate;
  j["deborah"] = system.spec.deborah();
  j["total_viscosity"] = system.spec.fluid.total_viscosity();
  j["averaging_window"] = {{"from_time", result.window_begin}, {"to_time", result.window_end},
                           {"from_strain", result.window_begin * system.spec.shear_rate},
                           {"to_strain", result.window_end * system.spec.shear_rate}};
  return j.dump(2);
}

void write_summary_file(const std::string& path, const System& system, const RunResult& result) {
  write_text_atomically(path, summary_json(system, result) + "\n");
}

}  // namespace vesph
