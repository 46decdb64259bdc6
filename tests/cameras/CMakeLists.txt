# The camera back ends against their real libraries, without cameras.
if(HANDGRID_LIBCAMERA)
  handgrid_add_test(handgrid_libcamera_tests SOURCES libcamera_camera_test.cpp
                    LIBS handgrid_drivers)
endif()
