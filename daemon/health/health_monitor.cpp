// Priority of the rules: stopping > fault > degraded > booting > running. Within a state every
// cause is reported, in the bits and in the reason, so one look tells the whole story.
#include "daemon/health/health_monitor.hpp"

namespace handgrid::daemon {

using drivers::Health;

namespace {

void add_reason(std::string& reason, const std::string& part) {
  if (!reason.empty()) reason += "; ";
  reason += part;
}

// "camera cam1 (/dev/handgrid-cam1) lost: tracking on cam0 only".
std::string lost_cameras_text(const std::vector<CameraCondition>& cameras) {
  std::string lost, remaining;
  int remaining_count = 0;
  for (const CameraCondition& camera : cameras) {
    if (!camera.delivering) {
      lost += (lost.empty() ? "" : ", ") + camera.label;
      continue;
    }
    // The short name: the label up to its device in parentheses.
    remaining += (remaining.empty() ? "" : ", ") + camera.label.substr(0, camera.label.find(" ("));
    ++remaining_count;
  }
  return "camera " + lost + " lost: tracking on " + remaining +
         (remaining_count == 1 ? " only" : "");
}

}  // namespace

HealthMonitor::HealthMonitor(HealthTimeouts timeouts, std::int64_t start_us)
    : timeouts_(timeouts), start_us_(start_us) {}

HealthReport HealthMonitor::evaluate(const HealthInputs& in) {
  HealthReport r;
  std::string fault_reason;
  std::string degraded_reason;

  if (in.last_pair_us > 0) ever_tracked_ = true;
  const bool in_boot_grace = !ever_tracked_ && in.now_us - start_us_ < timeouts_.boot_grace_us;

  if (in.cameras_lost > 0) r.fault_bits |= drivers::fault_camera_lost;
  if (in.cameras_dropping) r.fault_bits |= drivers::fault_camera_degraded;
  if (in.cameras_streaming == 0 && !in_boot_grace) {
    add_reason(fault_reason, "no camera delivers frames");
  } else if (in.cameras_streaming < in.cameras_configured && !in_boot_grace) {
    add_reason(degraded_reason, in.cameras.empty()
                                    ? std::to_string(in.cameras_configured - in.cameras_streaming) +
                                          " of " + std::to_string(in.cameras_configured) +
                                          " cameras not delivering"
                                    : lost_cameras_text(in.cameras));
  }

  if (in.tracking_enabled && !in_boot_grace &&
      (in.last_pair_us == 0 || in.now_us - in.last_pair_us > timeouts_.stall_us)) {
    r.fault_bits |= drivers::fault_tracking_stalled;
    add_reason(fault_reason, in.last_pair_us == 0
                                 ? "no frame pair tracked since start"
                                 : "no frame pair tracked for " +
                                       std::to_string((in.now_us - in.last_pair_us) / 1000) +
                                       " ms");
  }
  if (!in.tracking_enabled) {
    r.fault_bits |= drivers::fault_tracking_disabled;
    add_reason(fault_reason, "tracking disabled by the controller");
  }

  if (in.output_fault_bits != 0) {
    r.fault_bits |= drivers::fault_output;
    add_reason(fault_reason, "an output failed (see `outputs`)");
  }
  if (in.heartbeat_required && !in_boot_grace &&
      (in.last_heartbeat_us == 0 || in.now_us - in.last_heartbeat_us > timeouts_.heartbeat_us)) {
    r.fault_bits |= drivers::fault_heartbeat_lost;
    add_reason(fault_reason, "controller heartbeat lost");
  }
  if (!in.recognition_ok) {
    r.fault_bits |= drivers::fault_recognition_off;
    add_reason(degraded_reason, "recognition unavailable");
  }
  if (in.config_rejected) {
    r.fault_bits |= drivers::fault_config;
    add_reason(degraded_reason, "last configuration reload rejected; running on the previous one");
  }

  if (in.stopping) {
    r.health = Health::stopping;
    r.reason = "stopping";
  } else if (!fault_reason.empty()) {
    r.health = Health::fault;
    r.reason = fault_reason;
    if (!degraded_reason.empty()) add_reason(r.reason, degraded_reason);
  } else if (!degraded_reason.empty()) {
    r.health = Health::degraded;
    r.reason = degraded_reason;
  } else if (!ever_tracked_) {
    r.health = Health::booting;
    r.reason = "waiting for the first frame pair";
  } else {
    r.health = Health::running;
  }
  if (r.health != last_) {
    ++transitions_;
    last_ = r.health;
  }
  return r;
}

std::string_view health_name(Health health) {
  switch (health) {
    case Health::booting:
      return "booting";
    case Health::running:
      return "running";
    case Health::degraded:
      return "degraded";
    case Health::fault:
      return "fault";
    case Health::stopping:
      return "stopping";
  }
  return "unknown";
}

}  // namespace handgrid::daemon
