#pragma once
// The sound speed c_s a scene may leave to the engine.
//
// Around a sphere in the paper's single-sphere box, with the background pressure held at a
// multiple of the flow stress (engine/scene/background_pressure_choice.hpp), η_r did not depend
// on K = ρ0c_s²/(η_tγ̇) within 0.1 % from K 40 to 1 280 (results/sound_speed/README.md §9): the
// weak compressibility of the matrix costs nothing measurable there. What a stiffer matrix
// does cost is time steps (Δt ∝ 1/c_s where the acoustic limit binds) and, from K ≈ 1 000, the
// density noise (its pressure reaches P0 near K 2 000, and a disordered SPH fluid's viscosity
// grows with K). So the chosen c_s is the smallest that meets every clause below.
#include <optional>
#include <string>

#include "engine/scene/scene_spec.hpp"

namespace vesph {

// The largest Mach number V_w/c_s at which η_r was shown to follow K alone (γ̇/4 at c_s/2:
// η_r within 0.03 %).
inline constexpr double kMaxChosenMach = 0.24;
// Above this K the density noise and the disordered fluid's viscosity bias η_r by 0.3–1 %
// (results/sound_speed/README.md §8): a given c_s beyond it is warned about.
inline constexpr double kHighestAdvisedStiffness = 1000.0;
// With the shift at a rate (the default), a sphere's η_r rises by this fraction per factor 2 in K
// at every K measured, 20 to 5 120 (0.12–0.18 %, the largest taken; results/sound_speed/README.md
// §11): a given c_s is warned about with the rise it carries against the engine's choice.
inline constexpr double kShiftRateRisePerStiffnessDoubling = 0.0018;

// K = ρ0c_s²/(η_tγ̇) of a sheared scene at sound speed c_s.
[[nodiscard]] double compressibility_stiffness(const SceneSpec& spec, double sound_speed);

// The smallest c_s with room for the background pressure the scene will hold (ρ0c_s² ≥ P0/0.5;
// with the default P0 = 30 max(η_tγ̇, N1) this also keeps ρ0c_s² ≥ 60 N1) and V_w/c_s ≤ 0.24.
// `given_background_pressure` is fluid.background_pressure where the scene sets it. The scene
// must be sheared (γ̇ > 0): without a flow there is no stress to choose c_s from. Reads the
// fluid, the polymer's λ, the shear rate and the box.
struct ChosenSoundSpeed {
  double sound_speed = 0.0;
  SoundSpeedChoice how;
};
[[nodiscard]] ChosenSoundSpeed choose_sound_speed(const SceneSpec& spec,
                                                std::optional<double> given_background_pressure = std::nullopt);

// Two lines for validate: c_s, whether it was chosen and by which clause and K; then P0.
[[nodiscard]] std::string sound_speed_account(const SceneSpec& spec);

}  // namespace vesph
