#include "engine/scene/scene_keys.hpp"

#include "engine/fluid/polymer_model.hpp"
#include "engine/scene/scene_spec.hpp"

namespace vesph {
namespace {

template <typename Names>
std::vector<std::string> names_of(const Names& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.name);
  return out;
}

const KeyTable& polymer_keys() {
  static const KeyTable t{
      "The polymer (docs/model.md §3, §3.8); leave it out for a Newtonian matrix.",
      {{"model", KeyKind::choice, "the constitutive law (default \"oldroyd-b\")", names_of(kPolymerModelNames)},
       {"viscosity", KeyKind::positive, "η_p, the polymer viscosity"},
       {"relaxation_time", KeyKind::positive, "λ, the relaxation time"},
       {"deborah", KeyKind::non_negative, "De = λγ̇, giving λ through the shear rate (De 0 is refused: leave out the polymer)"},
       {.name = "mobility",
        .kind = KeyKind::non_negative,
        .description = "giesekus only: α in g = (c − I) + α(c − I)² (default 0: Oldroyd-B's relaxation)",
        .maximum = 0.5,
        .why_maximum = "above ½ the Giesekus relaxation can lose positive definiteness"},
       {"extensibility", KeyKind::positive,
        "fene-p and fene-cr, required: L², the bound of tr c, above 3 (f = (L² − 3)/(L² − tr c))"}},
      {"viscosity"},
      {{"relaxation_time", "deborah"}}};
  return t;
}

const KeyTable& fluid_keys() {
  static const KeyTable t{
      "The matrix fluid.",
      {{"density", KeyKind::positive, "ρ0, the rest density"},
       {"solvent_viscosity", KeyKind::positive, "η_s, the solvent (Newtonian) viscosity"},
       {"sound_speed", KeyKind::positive,
        "c_s, the artificial sound speed of P = c_s²(ρ − ρ_ref); left out, the engine chooses it (sheared scenes): the "
        "smallest c_s with ρ0c_s² ≥ 2 P0 (P0 = 30 max(η_tγ̇, N1)) and V_w/c_s ≤ 0.24"},
       {"reference_density", KeyKind::positive,
        "ρ_ref ≤ ρ0, instead of background_pressure; default: ρ0 − P0/c_s² with background_pressure's default"},
       {"background_pressure", KeyKind::non_negative,
        "P0 = c_s²(ρ0 − ρ_ref), held at this value whatever c_s; default: 30 max(η_tγ̇, N1) in a sheared scene with "
        "walls (at most 0.5ρ0c_s²), 0.1ρ0c_s² otherwise (η_r depends on P0/(η_tγ̇) at a given resolution and falls "
        "where the density noise exceeds P0: results/sound_speed/README.md §8–9; 0.1ρ0c_s², the paper's ρ_ref = "
        "0.9ρ0, is reference_density 0.9ρ0)"},
       {"polymer", KeyKind::object, "the Oldroyd-B polymer; absent: a Newtonian matrix", {}, &polymer_keys()}},
      {"density", "solvent_viscosity"}};
  return t;
}

const KeyTable& run_keys() {
  static const KeyTable t{
      "How long to run, and when to sample, average, checkpoint and snapshot; each by strain or by time.",
      {{"strain", KeyKind::positive, "run length as strain γ̇t"},
       {"time", KeyKind::positive, "run length as time"},
       {"average_from_strain", KeyKind::non_negative, "start of the steady-state averaging window (default: half the run)"},
       {"average_from_time", KeyKind::non_negative, "start of the averaging window as time"},
       {"sample_every_strain", KeyKind::positive, "sampling interval (default: the run / 200)"},
       {"sample_every_time", KeyKind::positive, "sampling interval as time"},
       {"checkpoint_every_strain", KeyKind::non_negative, "checkpoint interval (default: the run / 10; 0: none)"},
       {"checkpoint_every_time", KeyKind::non_negative, "checkpoint interval as time (0: none)"},
       {"snapshot_every_strain", KeyKind::non_negative, "particle snapshot interval (default 0: none)"},
       {"snapshot_every_time", KeyKind::non_negative, "particle snapshot interval as time (0: none)"}},
      {},
      {{"strain", "time"}},
      {{"average_from_strain", "average_from_time"},
       {"sample_every_strain", "sample_every_time"},
       {"checkpoint_every_strain", "checkpoint_every_time"},
       {"snapshot_every_strain", "snapshot_every_time"}}};
  return t;
}

const KeyTable& numerics_keys() {
  static const KeyTable t{
      "Numerical choices; every one has a default.",
      {{"integrator", KeyKind::choice, "the time integrator (docs/model.md §6)", {"velocity-verlet"}},
       {"conformation", KeyKind::choice, "the conformation update: \"direct\" (default) or \"log\" (log-conformation)",
        {"direct", "log"}},
       {.name = "time_step_safety",
        .kind = KeyKind::positive,
        .description = "multiplies every automatic Δt limit (default 1)",
        .maximum = 1.0,
        .why_maximum = "it scales the stability limits"},
       {"time_step", KeyKind::positive, "a fixed Δt overriding the automatic choice"},
       // cutoff + skin ≤ 2 cutoff ≤ every period, so one image either way covers the reach.
       {.name = "neighbour_skin",
        .kind = KeyKind::non_negative,
        .description = "Verlet-list skin as a fraction of the cutoff (default 0.1)",
        .maximum = 1.0,
        .why_maximum = "a fraction of the cutoff"},
       {"no_slip", KeyKind::choice, "how boundary particles extrapolate the fluid velocity (default \"floored\")",
        names_of(kNoSlipFormNames)},
       {"no_slip_floor", KeyKind::positive, "floored: the smallest fluid distance extrapolated from, / dx (default 0.25)"},
       {"boundary_pressure", KeyKind::choice,
        "the pressure wall and sphere particles carry: \"background\" (default; the resting lattice's, "
        "conservative) or \"mirrored\" "
        "(the fluid partner's, Morris 1997, the paper's)",
        names_of(kBoundaryPressureNames)},
       {"particle_shifting", KeyKind::non_negative,
        "p_b/(ρ0c_s²) of a background pressure that shifts the positions without correcting v or c "
        "(experimental; default 0: none)"},
       {"background_pressure_form", KeyKind::choice,
        "\"transport\" (default: no P0 in the equation of state; the particles move along the transport "
        "velocity, v and c advected with it) or \"momentum\" (P0 in the equation of state, the paper's)",
        names_of(kBackgroundPressureFormNames)},
       {"shift_rate", KeyKind::positive,
        "transport form: the shift relaxes the packing at this multiple of the shear rate, the same at every "
        "time step, instead of by the background pressure (whose shift per unit time scales with the step); "
        "default 40 in a sheared scene with walls that gives no background pressure, else by the background pressure"},
       {"viscous_calibration", KeyKind::choice,
        "\"sliding_lattice\" (default: the viscous operator divided by its sheared-lattice value, 0.9827 at "
        "r_cut 4dx, so that a pure fluid has the set viscosity) or \"none\" (the paper's operator)",
        names_of(kViscousCalibrationNames)}}};
  return t;
}

const KeyTable& lubrication_keys() {
  static const KeyTable t{
      "Lubrication corrections between close spheres (docs/model.md §5); lengths / a.",
      {{"enabled", KeyKind::boolean, "default true"},
       {"normal_cutoff", KeyKind::positive, "s_c^n / a (default dx/a)"},
       {"tangential_cutoff", KeyKind::positive, "s_c^t / a (default 0.1)"},
       {"min_gap", KeyKind::positive, "s_min / a, the floor of the gap (default 1e-5)"},
       {"viscosity", KeyKind::choice, "η in the resistance functions (default \"total\")", {"total", "solvent"}},
       {.name = "sweep_tolerance",
        .kind = KeyKind::positive,
        .description = "relative change that ends the splitting sweeps (default 0.01)",
        .maximum = 1.0,
        .maximum_exclusive = true,
        .why_maximum = "a relative change"}}};
  return t;
}

const KeyTable& repulsion_keys() {
  static const KeyTable t{
      "The short-range repulsion F_rep e^{-τs} (docs/model.md §5).",
      {{"enabled", KeyKind::boolean, "default true"},
       {"magnitude", KeyKind::non_negative, "F_rep (default 2.115)"},
       {"shear_rate_star", KeyKind::positive, "γ̇* = 6η_t a γ̇ / F_rep, giving F_rep (the paper's 1.27)"},
       {"range", KeyKind::positive, "τ⁻¹ / a (default 1e-3)"}},
      {},
      {},
      {{"magnitude", "shear_rate_star"}}};
  return t;
}

const KeyTable& sphere_keys() {
  static const KeyTable t{
      "Suspended rigid spheres of boundary particles; lengths other than the radius and positions are / a.",
      {{"radius", KeyKind::positive, "a, at least 2 dx"},
       {"placement", KeyKind::choice, "how the centres are chosen (default \"random\")",
        {"random", "lattice", "center", "explicit"}},
       {.name = "volume_fraction",
        .kind = KeyKind::positive,
        .description = "φ, giving the count; at most 0.64",
        .maximum = kRandomClosePacking,
        .why_maximum = "random close packing"},
       {"count", KeyKind::count, "the number of spheres"},
       {"positions", KeyKind::rows3, "placement \"explicit\": the centres"},
       {"seed", KeyKind::count, "random placement's seed (default 1)"},
       {"placement_gap", KeyKind::non_negative, "smallest sphere–sphere gap a placement leaves, / a (default 0.05)"},
       {"wall_clearance", KeyKind::non_negative, "smallest sphere–wall gap a placement leaves, / a (default 0.05)"},
       {"motion", KeyKind::choice, "free (default) or prescribed", names_of(kSphereMotionNames)},
       {"spin", KeyKind::vector3, "motion \"spinning\": Ω of every sphere"},
       {"velocities", KeyKind::rows3, "motion \"translating\": V of each sphere"},
       {"body_pairs", KeyKind::boolean, "SPH pairs between different bodies' boundary particles (default true)"},
       {"lubrication", KeyKind::object, "lubrication corrections", {}, &lubrication_keys()},
       {"repulsion", KeyKind::object, "short-range repulsion", {}, &repulsion_keys()}},
      {"radius"},
      {},
      {{"volume_fraction", "count"}}};
  return t;
}

}  // namespace

const KeyTable& scene_keys() {
  static const KeyTable t{
      "A vesph scene: one simulation of a sheared (or periodic) box, with an optional polymer and spheres.",
      {{"$schema", KeyKind::string, "the JSON Schema this file follows, for editors (vesph schema scene); not used"},
       {"box", KeyKind::vector3, "[L_x, L_y, L_z]; x the flow, y the vorticity, z the gradient direction"},
       {"dx", KeyKind::positive, "the lattice spacing; it must divide every box length"},
       {"cutoff", KeyKind::positive, "the kernel's reach r_cut = 3h (default 4 dx)"},
       {"boundaries", KeyKind::choice, "walls at z = 0 and L_z (default), or periodic in z", {"walls", "periodic"}},
       {"fluid", KeyKind::object, "the matrix fluid", {}, &fluid_keys()},
       {"shear_rate", KeyKind::non_negative, "γ̇ = 2V_w/L_z (default 0)"},
       {"initial_velocity", KeyKind::choice, "rest (default) or the Couette profile", {"rest", "couette"}},
       {.name = "initial_disorder",
        .kind = KeyKind::non_negative,
        .description = "each fluid particle displaced from its lattice site by up to this many dx per component, "
                       "uniformly at random (default 0: the lattice)",
        .maximum = 0.4,
        .why_maximum = "the first layer is dx/2 from the wall"},
       {"initial_disorder_seed", KeyKind::count,
        "the seed of initial_disorder's displacements (default 1; a study's members share it unless it is swept)"},
       {"run", KeyKind::object, "run length and output intervals", {}, &run_keys()},
       {"numerics", KeyKind::object, "numerical choices", {}, &numerics_keys()},
       {"spheres", KeyKind::object, "suspended rigid spheres; absent: the pure fluid", {}, &sphere_keys()}},
      {"box", "dx", "fluid", "run"}};
  return t;
}

}  // namespace vesph
