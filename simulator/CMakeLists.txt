# The simulated workbench: worker motion (motion/) and the two-camera renderer (render/).
add_subdirectory(motion)
add_subdirectory(render)
