file(GLOB HANDGRID_BOARD_FILES ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
install(FILES ${HANDGRID_BOARD_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/handgrid/board)
# The build tree has the installed layout, so handgridd and the tests find them in <build>/share.
file(COPY ${HANDGRID_BOARD_FILES} DESTINATION ${HANDGRID_BUILD_SHARE_DIR}/board)
