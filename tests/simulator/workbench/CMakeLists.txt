handgrid_add_test(handgrid_sim_workbench_tests SOURCES workbench_truth_test.cpp
                  LIBS handgrid_sim_motion handgrid_sim_render)
