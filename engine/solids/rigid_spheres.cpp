#include "engine/solids/rigid_spheres.hpp"

namespace vesph {

std::size_t RigidSpheres::bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  return b(centre) + b(velocity) + b(spin) + b(orientation) + b(force) + b(torque) + b(contact_force) + b(body_offset) + b(offset) +
         b(image);
}

}  // namespace vesph
