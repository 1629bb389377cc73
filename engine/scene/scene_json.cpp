#include "engine/scene/scene_json.hpp"

#include <nlohmann/json.hpp>

namespace vesph {

std::string resolved_scene_json(const SceneSpec& spec) {
  nlohmann::json j;
  j["box"] = {spec.box.length.x(), spec.box.length.y(), spec.box.length.z()};
  j["dx"] = spec.dx;
  j["cutoff"] = spec.cutoff;
  j["boundaries"] = spec.boundaries == Boundaries::walls ? "walls" : "periodic";
  auto& f = j["fluid"];
  f["density"] = spec.fluid.density;
  f["solvent_viscosity"] = spec.fluid.solvent_viscosity;
  f["sound_speed"] = spec.fluid.sound_speed;
  // With a shift rate the transport form has no P0 (the parse refuses one), so none is echoed.
  if (!spec.numerics.shift_rate) f["reference_density"] = spec.fluid.reference_density;
  if (spec.fluid.polymer) {
    const PolymerSpec& p = *spec.fluid.polymer;
    f["polymer"] = {{"viscosity", p.viscosity}, {"relaxation_time", p.relaxation_time}};
    // Oldroyd-B's echo is as it always was; another law names itself and its parameter.
    if (p.model != PolymerModel::oldroyd_b) f["polymer"]["model"] = polymer_model_name(p.model);
    if (p.model == PolymerModel::giesekus) f["polymer"]["mobility"] = p.mobility;
    if (p.extensibility) f["polymer"]["extensibility"] = *p.extensibility;
  }
  j["shear_rate"] = spec.shear_rate;
  j["initial_velocity"] = spec.initial_velocity == InitialVelocity::couette ? "couette" : "rest";
  if (spec.initial_disorder > 0.0) {
    j["initial_disorder"] = spec.initial_disorder;
    j["initial_disorder_seed"] = spec.initial_disorder_seed;
  }
  j["run"] = {{"time", spec.run.duration},
              {"average_from_time", spec.run.average_from},
              {"sample_every_time", spec.run.sample_interval},
              {"checkpoint_every_time", spec.run.checkpoint_interval}};
  if (spec.run.snapshot_interval > 0.0) j["run"]["snapshot_every_time"] = spec.run.snapshot_interval;
  auto& n = j["numerics"];
  n["integrator"] = "velocity-verlet";
  n["conformation"] = spec.numerics.conformation == ConformationScheme::log ? "log" : "direct";
  n["time_step_safety"] = spec.numerics.time_step_safety;
  if (spec.numerics.time_step) n["time_step"] = *spec.numerics.time_step;
  n["neighbour_skin"] = spec.numerics.neighbour_skin;
  n["no_slip"] = no_slip_name(spec.numerics.no_slip);
  if (spec.numerics.no_slip == NoSlipForm::floored) n["no_slip_floor"] = spec.numerics.no_slip_floor;
  n["boundary_pressure"] = boundary_pressure_name(spec.numerics.boundary_pressure);
  if (spec.numerics.particle_shifting > 0.0) n["particle_shifting"] = spec.numerics.particle_shifting;
  n["viscous_calibration"] = viscous_calibration_name(spec.numerics.viscous_calibration);
  n["background_pressure_form"] = background_pressure_form_name(spec.numerics.background_pressure_form);
  if (spec.numerics.shift_rate) n["shift_rate"] = *spec.numerics.shift_rate;
  if (const auto& s = spec.spheres) {
    auto& o = j["spheres"];
    o["radius"] = s->radius;
    o["placement"] = "explicit";  // the resolved centres replay the original placement exactly
    nlohmann::json centres = nlohmann::json::array();
    for (const Vec3& c : s->positions) centres.push_back({c.x(), c.y(), c.z()});
    o["positions"] = centres;
    o["seed"] = s->seed;
    o["placement_gap"] = s->placement_gap;
    o["wall_clearance"] = s->wall_clearance;
    o["motion"] = motion_name(s->motion);
    if (s->motion == SphereMotion::spinning) o["spin"] = {s->spin.x(), s->spin.y(), s->spin.z()};
    o["body_pairs"] = s->body_pairs;
    if (s->motion == SphereMotion::translating) {
      nlohmann::json velocities = nlohmann::json::array();
      for (const Vec3& v : s->velocities) velocities.push_back({v.x(), v.y(), v.z()});
      o["velocities"] = velocities;
    }
    o["lubrication"] = {{"enabled", s->lubrication.enabled},
                        {"normal_cutoff", s->lubrication.normal_cutoff},
                        {"tangential_cutoff", s->lubrication.tangential_cutoff},
                        {"min_gap", s->lubrication.min_gap},
                        {"viscosity", s->lubrication.viscosity == LubricationViscosity::solvent ? "solvent" : "total"},
                        {"sweep_tolerance", s->lubrication.sweep_tolerance}};
    o["repulsion"] = {{"enabled", s->repulsion.enabled},
                      {"magnitude", s->repulsion.magnitude},
                      {"range", s->repulsion.range}};
  }
  return j.dump(2);
}

}  // namespace vesph
