// How long a simulated hand takes for a transport: a Fitts-like law scaled by the subject's speed.
#pragma once

namespace handgrid::sim {

struct MovementTimeLaw {
  double intercept_s = 0.22;
  double slope_s_per_bit = 0.12;
  // Humans rarely exceed this palm speed in a pick-and-place task; it also keeps 60 fps samples
  // well below 3 cm apart.
  double max_peak_speed_m_s = 1.45;
};

// Shannon form T = a + b·log2(D/W + 1), divided by speed_factor, stretched when needed so that the
// peak speed (peak_path_rate_m = max |dx/dτ| of the path, see path_peak_rate_m) stays below the
// law's maximum.
double movement_duration_s(double distance_m, double target_width_m, double speed_factor,
                           double peak_path_rate_m, const MovementTimeLaw& law = {});

}  // namespace handgrid::sim
