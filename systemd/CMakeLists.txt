# The unit, the udev rules (camera names, GPIO access) and the CAN interface's networkd set-up,
# at /lib/systemd/system, /lib/udev/rules.d and /lib/systemd/network in the package
# (packaging/system_install.cmake).
handgrid_install_system_files(systemd handgridd.service)
handgrid_install_system_files(udev 60-handgrid.rules)
handgrid_install_system_files(networkd 80-handgrid-can.network)
