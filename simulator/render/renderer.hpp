// Ray-casting renderer of the simulated workbench as the rig's cameras see it.
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "simulator/render/camera_rays.hpp"
#include "simulator/render/lighting.hpp"
#include "simulator/render/render_options.hpp"
#include "simulator/render/scene.hpp"
#include "simulator/workbench_layout.hpp"
#include "simulator/worker_frame.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace handgrid::sim {

struct RenderedView {
  cv::Mat bgr;    // CV_8UC3, what the camera delivers
  cv::Mat label;  // CV_8UC1, PixelLabel of the nearest surface at the frame time
};

// Linear RGB radiance (CV_32FC3) of one scene instant through `rays`, before the sensor model;
// for renders that compose their own scene (the calibration board views).
cv::Mat render_radiance(const CameraRays& rays, const SceneGeometry& scene, const Lighting& light,
                        bool contact_shadows);

class WorkbenchRenderer {
 public:
  WorkbenchRenderer(const RigCalibration& rig, const WorkbenchLayout& layout,
                    const RenderOptions& options);

  // One view per rig camera, in calibration order. previous_for_blur (the frame before, or null)
  // enables motion blur; frame_index keys the sensor noise, so equal inputs give equal images.
  std::vector<RenderedView> render(const WorkerFrame& frame, const WorkerFrame* previous_for_blur,
                                   std::int64_t frame_index) const;

  const RigCalibration& rig() const { return rig_; }
  const RenderOptions& options() const { return options_; }

 private:
  RigCalibration rig_;
  RenderOptions options_;
  WorkbenchScene scene_;
  std::vector<CameraRays> cameras_;
};

}  // namespace handgrid::sim
