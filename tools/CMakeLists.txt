# Developer tools that measure the product; not installed.
add_subdirectory(instruction-count)
