// Transport shape and timing.
#include "simulator/motion/transport.hpp"

#include "simulator/motion/hand_targets.hpp"
#include "simulator/motion/minimum_jerk.hpp"
#include "simulator/motion/movement_time.hpp"

#include <algorithm>
#include <cmath>

namespace handgrid::sim {

cv::Vec3d transport_detour_m(const MotionContext& context, Hand hand, const cv::Vec3d& from_m,
                             const cv::Vec3d& to_m, Load load) {
  const cv::Vec3d d = to_m - from_m;
  const double planar_m = std::hypot(d[0], d[1]);
  // Short hops barely lift; a full transport across the desk lifts the subject's full height.
  const double reach_scale = std::min(1.0, planar_m / 0.25);
  double lift_m = context.style.reach_lift_m * reach_scale;
  if (load == Load::carrying) lift_m += context.style.carry_extra_lift_m * reach_scale;
  lift_m = std::clamp(lift_m, 0.0,
                      std::max(0.0, palm_ceiling_z(context.layout) - std::max(from_m[2], to_m[2])));
  cv::Vec3d detour(0.0, 0.0, lift_m);
  if (planar_m > 1e-6) {
    // Mirror the bow between hands so both curve outward the same way.
    const double side = hand == Hand::left ? -1.0 : 1.0;
    const cv::Vec3d perpendicular(d[1] / planar_m, -d[0] / planar_m, 0.0);
    detour += perpendicular * (side * context.style.path_bow * planar_m);
  }
  return detour;
}

double transport_duration_s(const MotionContext& context, const cv::Vec3d& from_m,
                            const cv::Vec3d& to_m, const cv::Vec3d& detour_m, double target_width_m,
                            double variation_factor) {
  const double distance_m = cv::norm(to_m - from_m);
  const double peak_rate_m = path_peak_rate_m({from_m, to_m, detour_m});
  return variation_factor * movement_duration_s(distance_m, target_width_m,
                                                context.style.speed_factor,
                                                peak_rate_m / variation_factor);
}

}  // namespace handgrid::sim
