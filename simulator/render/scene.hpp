// The simulated workbench as primitives: room, desk, tower, cube slide, bolt box, clutter and the
// worker (torso, arms, hands) for one WorkerFrame.
#pragma once

#include "simulator/render/render_options.hpp"
#include "simulator/render/scene_geometry.hpp"
#include "simulator/workbench_layout.hpp"
#include "simulator/worker_frame.hpp"

#include <opencv2/core.hpp>

namespace handgrid::sim {

// Colour of the k-th cube of a tower (0 is the bottom one), R, G, B. One natural-wood cube is kept
// on purpose: it is the realistic skin-coloured distractor.
cv::Vec3d cube_srgb(int cube_index);

class WorkbenchScene {
 public:
  WorkbenchScene(const WorkbenchLayout& layout, const RenderOptions& options);

  // Everything visible at this instant: the fixed scene followed by what the frame moves.
  SceneGeometry build(const WorkerFrame& frame) const;

 private:
  void add_room_and_desk(SceneGeometry& scene) const;
  void add_tower_board(SceneGeometry& scene) const;
  void add_cube_slide(SceneGeometry& scene) const;
  void add_bolt_box(SceneGeometry& scene) const;
  void add_clutter(SceneGeometry& scene) const;
  void add_torso(SceneGeometry& scene) const;
  void add_cubes(const WorkerFrame& frame, SceneGeometry& scene) const;
  void add_worker_arms(const WorkerFrame& frame, SceneGeometry& scene) const;

  WorkbenchLayout layout_;
  RenderOptions options_;
  SceneGeometry fixed_;
  int skin_material_ = 0;
  int sleeve_material_ = 0;
};

}  // namespace handgrid::sim
