# Two-camera renderer of the simulated workbench: rig placement, scene primitives, ray casting.
add_library(handgrid_sim_render STATIC
  arm_model.cpp
  calibration_board.cpp
  calibration_views.cpp
  camera_rays.cpp
  camera_rig.cpp
  hand_model.cpp
  lighting.cpp
  limb_ik.cpp
  material.cpp
  motion_blur.cpp
  primitives.cpp
  render_options.cpp
  renderer.cpp
  scene.cpp
  sensor_model.cpp
  shading.cpp
  surface_texture.cpp
  tile_bins.cpp
)
handgrid_target_defaults(handgrid_sim_render)
# handgrid_calibration lays out the ChArUco boards it renders as OpenCV's aruco module does.
target_link_libraries(handgrid_sim_render PUBLIC handgrid_algorithms handgrid_calibration
                      opencv_core opencv_imgproc
                      Eigen3::Eigen)
