handgrid_add_test(handgrid_sim_render_tests
  SOURCES
    camera_rig_test.cpp
    hand_model_test.cpp
    renderer_test.cpp
  LIBS handgrid_sim_render)
