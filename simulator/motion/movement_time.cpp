// Fitts-like movement time with a peak-speed ceiling.
#include "simulator/motion/movement_time.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

double movement_duration_s(double distance_m, double target_width_m, double speed_factor,
                           double peak_path_rate_m, const MovementTimeLaw& law) {
  const double bits = std::log2(distance_m / target_width_m + 1.0);
  const double fitts_s = (law.intercept_s + law.slope_s_per_bit * bits) / speed_factor;
  // Speed is |dx/dτ|/T, so T ≥ max|dx/dτ| / v_max.
  const double speed_limited_s = peak_path_rate_m / law.max_peak_speed_m_s;
  return std::max(fitts_s, speed_limited_s);
}

}  // namespace handgrid::sim
