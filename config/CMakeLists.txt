# The default configuration, installed where handgridd looks for it (/etc/handgrid for /usr).
handgrid_install_system_files(config handgrid.yaml)
