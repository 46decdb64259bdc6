find_package(yaml-cpp REQUIRED)
handgrid_add_test(handgrid_repository_tests SOURCES repository_test.cpp LIBS yaml-cpp)
add_test(NAME Repository.ClangFormatClean COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
