# The unit, at /lib/systemd/system in the package (packaging/system_install.cmake).
handgrid_install_system_files(systemd handgridd.service)
