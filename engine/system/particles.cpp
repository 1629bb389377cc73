#include "engine/system/particles.hpp"

namespace vesph {

std::size_t Particles::bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  return b(position) + b(velocity) + b(acceleration) + b(number_density) + b(inverse_density) +
         b(pressure_over_density2) + b(conformation) + b(conformation_basis) +
         b(velocity_gradient) + b(stress_over_density2) + b(boundary_drag);
}

}  // namespace vesph
