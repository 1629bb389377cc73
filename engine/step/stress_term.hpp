#pragma once
// The stress term of the SPH momentum equation (2.1), MODEL.md §3: a symmetric tensor S
// (Π/d², stored as xx, yy, zz, xy, xz, yz) contracted with the pair direction e, S·e, for
// the lanes of a cluster. The force pass's fluid and boundary pairs and the energy budget
// call it, so the three agree to the bit. S is indexable: one partner's six doubles
// (broadcast over the lanes) or a cluster's own six Lanes.
#include "engine/core/lanes.hpp"

namespace vesph {

template <class Symmetric>
[[nodiscard]] inline Lanes3 symmetric_times(const Symmetric& s, const Lanes& ex, const Lanes& ey, const Lanes& ez) {
  return {s[0] * ex + s[3] * ey + s[4] * ez, s[3] * ex + s[1] * ey + s[5] * ez, s[4] * ex + s[5] * ey + s[2] * ez};
}

}  // namespace vesph
