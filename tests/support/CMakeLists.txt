# Helpers shared by several test suites.
add_library(handgrid_test_program_run STATIC program_run.cpp)
handgrid_target_defaults(handgrid_test_program_run)

# An object library, not an archive: the linker must take its operator new even though
# libstdc++ also defines one.
add_library(handgrid_test_counting_new OBJECT counting_new.cpp)
handgrid_target_defaults(handgrid_test_counting_new)
