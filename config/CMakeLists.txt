# The default configuration, installed where handgridd looks for it.
install(FILES handgrid.yaml DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/handgrid)
