add_subdirectory(motion)
add_subdirectory(render)
