handgrid_add_test(handgrid_sim_motion_tests
  SOURCES
    minimum_jerk_test.cpp
    motion_test_support.cpp
    task_grammar_checker.cpp
    task_grammar_checker_test.cpp
    tracker_noise_test.cpp
    trajectory_dataset_writer_test.cpp
    worker_motion_grammar_test.cpp
    worker_motion_kinematics_test.cpp
    worker_motion_variation_test.cpp
  LIBS handgrid_sim_motion
)
