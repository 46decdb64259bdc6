install(FILES handgridd.service DESTINATION lib/systemd/system)
