# Header-only setpoint player for rod-controller firmware; depends on nothing (C99, <stdint.h> only).
# Installed as <prefix>/include/tldropt/tldr_player.h, the file every generated schedule header includes.
firmware_dep = declare_dependency(include_directories : inc)
install_headers('tldr_player.h', subdir : 'tldropt')
