#pragma once
// The sound speed c_s a scene may leave to the engine, and the measured law it is chosen by.
//
// A weakly compressible matrix biases a sphere's η_r through K = ρ0c_s²/(η_tγ̇), the ratio of
// the fluid's bulk stiffness to its viscous stress: a soft matrix compresses round the sphere
// instead of flowing round it, and η_r falls. Measured in the paper's single-sphere box
// (results/sound_speed/compressibility_law.json, studies/sound_speed/: free and held spheres,
// a/dx 2.5 and 3.33, Newtonian and Oldroyd-B De 1, K 5–320), one law fits every series:
//   η_r(K) = η_r,∞ (1 − b K^−p).
// At fixed K the Mach number V_w/c_s did not matter up to 0.24 (γ̇/4 at c_s/2: η_r within
// 0.03 %), so K is what the bias follows. A stiffer matrix costs time steps (Δt ∝ 1/c_s) and,
// above K ≈ 1 000, biases η_r the other way (a disordered SPH fluid's viscosity grows with K),
// so the chosen c_s is the smallest that meets every clause below.
#include <string>

#include "engine/scene/scene_spec.hpp"

namespace vesph {

struct CompressibilityLaw {
  double coefficient;  // b
  double exponent;     // p
  // The relative bias on η_r at stiffness K (negative: η_r too low).
  [[nodiscard]] double bias(double stiffness) const;
  // The K at which |bias| equals the tolerance.
  [[nodiscard]] double stiffness_for(double tolerance) const;
};

// The joint fit of results/sound_speed/compressibility_law.json (scripts/sound_speed.sh): p ≈ 1/2,
// so the bias is first order in c_s⁻¹ (in the Mach number at a given flow), not the O(K⁻¹) of a
// weakly compressible continuum.
inline constexpr CompressibilityLaw kMeasuredCompressibility{0.0920, 0.525};
// The stiffness range the law was measured over.
inline constexpr double kLawLowestStiffness = 5.0, kLawHighestStiffness = 320.0;
// Whether K lies in that range (outside it the law's bias is an extrapolation).
[[nodiscard]] bool law_measured_at(double stiffness);

// The bias on η_r a chosen c_s allows by default, and the range a scene may ask for. The least
// is the law's bias at the top of its range (0.445 % at K 320, rounded up): a tighter tolerance
// would need a stiffer matrix than was measured, where a disordered SPH fluid's viscosity
// biases η_r the other way by 1–2 % (K 1 280). The most keeps K above 10 (it gives K 12): a
// held sphere's matrix at K 5 went unstable (density 0.70 ρ0).
inline constexpr double kDefaultSoundSpeedTolerance = 0.005;
inline constexpr double kMinSoundSpeedTolerance = 0.0045, kMaxSoundSpeedTolerance = 0.025;
inline constexpr double kSoftestStableStiffness = 10.0;

// ρ0c_s² at least this many times the steady N1: the polymer's normal stress then compresses the
// matrix by less than 10 % of it (runs at ρ0c_s²/N1 = 3.9 left ρ0(1 ± 0.3) and stopped).
inline constexpr double kStiffnessOverNormalStress = 10.0;
// The largest Mach number V_w/c_s at which the bias was shown to follow K alone.
inline constexpr double kMaxChosenMach = 0.24;

// K = ρ0c_s²/(η_tγ̇) of a sheared scene at sound speed c_s.
[[nodiscard]] double compressibility_stiffness(const SceneSpec& spec, double sound_speed);

struct ChosenSoundSpeed {
  double sound_speed = 0.0;
  SoundSpeedChoice how;
};

// The smallest c_s that keeps the law's bias within the tolerance, ρ0c_s² ≥ 10 N1 and
// V_w/c_s ≤ 0.24. The scene must be sheared (γ̇ > 0): without a flow there is no stress to
// choose c_s from. Reads the fluid, the polymer's λ, the shear rate and the box.
[[nodiscard]] ChosenSoundSpeed choose_sound_speed(const SceneSpec& spec, double tolerance);

// One line for validate: c_s, whether it was chosen and by which clause, K and the law's bias.
[[nodiscard]] std::string sound_speed_account(const SceneSpec& spec);

}  // namespace vesph
