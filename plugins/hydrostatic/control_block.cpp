#include "hydrostatic/control_block.h"

#include <algorithm>
#include <cmath>

namespace gs::hyd {

double ControlBlock::supplyPa(int direction, double p_a, double p_b) {
  if (direction > 0) return std::max(p_a, 0.0);
  if (direction < 0) return std::max(p_b, 0.0);
  return std::max({p_a, p_b, 0.0});
}

double ControlBlock::advanceClutch(double pc, bool valve, double supply, double dt) const {
  const double target = valve ? supply : 0.0;
  return pc + (target - pc) * (1.0 - std::exp(-dt / tau_));
}

}  // namespace gs::hyd
