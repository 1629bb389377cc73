#pragma once
// Initial sphere centres, part of resolving a scene: the parser places the spheres, so
// that the resolved scene a run echoes and checks its checkpoints against holds them.
// Each strategy either returns `count` centres that keep every gap ≥ placement_gap·a
// and every wall clearance ≥ wall_clearance·a, or throws SceneError naming the key that
// made it impossible.
#include <vector>

#include "engine/core/box.hpp"
#include "engine/scene/sphere_spec.hpp"

namespace vesph {

// walls: whether z = 0 and z = L_z bound the box (otherwise z is periodic).
std::vector<Vec3> place_spheres(const SphereSpec& spheres, const Box& box, bool walls);

// Smallest surface gap between any two spheres (nearest image) divided by nothing:
// a length. +∞ for fewer than two spheres.
double smallest_gap(const std::vector<Vec3>& centres, double radius, const Box& box);

}  // namespace vesph
