// Turns a validated configuration into running parts: which file, which cameras, which tracker.
#pragma once

#include "daemon/config/daemon_config.hpp"
#include "daemon/pipeline/tracking_pipeline.hpp"

#include <memory>
#include <string>

namespace handgrid::daemon {

// explicit_file empty: <config_dir>/handgrid.yaml when present, else the embedded default (which
// also serves Modbus TCP on 127.0.0.1:1502, writable from this machine only).
DaemonConfig resolve_config(const std::string& explicit_file);

struct RunningPipeline {
  std::unique_ptr<TrackingPipeline> pipeline;
  std::string description;   // one line for the log: source, cameras, grid
  bool recognising = false;  // a recognition model was loaded
};

RunningPipeline make_pipeline(const DaemonConfig& config, const PipelineOptions& options);

tracker::TrackerConfig tracker_config_from(const DaemonConfig& config);
// tracker.skin_model read from its file (a FormatError names it), or the built-in model.
tracker::SkinModel skin_model_from(const DaemonConfig& config);

}  // namespace handgrid::daemon
