# The workload scripts/count-arm64-instructions.sh counts: the tracker over frames in memory.
add_executable(handgrid_pipeline_probe pipeline_probe.cpp)
handgrid_target_defaults(handgrid_pipeline_probe)
target_link_libraries(handgrid_pipeline_probe PRIVATE handgrid_tracker handgrid_formats)
