# The simulated worker's motion and the labelled trajectory dataset generated from it.
add_library(handgrid_sim_motion STATIC
  hand_targets.cpp
  hand_timeline.cpp
  idle_motion.cpp
  minimum_jerk.cpp
  movement_time.cpp
  random_source.cpp
  subject_style.cpp
  take_motion.cpp
  task_plan.cpp
  tower_choreography.cpp
  tracker_noise.cpp
  trajectory_dataset_writer.cpp
  transport.cpp
  tremor.cpp
  worker_motion.cpp
)
handgrid_target_defaults(handgrid_sim_motion)
target_link_libraries(handgrid_sim_motion PUBLIC handgrid_algorithms handgrid_formats)
