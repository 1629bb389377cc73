#pragma once
#include "engine/core/box.hpp"

namespace vesph {

// Forces the two walls exert on what they touch (the fluid's pair terms, the spheres'
// repulsion and body pairs): the wall-force viscosity's input.
struct WallForces {
  Vec3 bottom = Vec3::Zero();
  Vec3 top = Vec3::Zero();
  WallForces& operator+=(const WallForces& o) {
    bottom += o.bottom;
    top += o.top;
    return *this;
  }
};

}  // namespace vesph
