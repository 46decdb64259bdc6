# The default configuration, installed where handgridd looks for it (/etc/handgrid for /usr).
handgrid_install_system_files(config handgrid.yaml)

# The CAN contract, for the controller integrator and for tools that decode our frames.
install(FILES handgrid.dbc DESTINATION ${CMAKE_INSTALL_DATADIR}/handgrid)
