# Firmware export: fixed-rate integer setpoint tables (C header, CSV, JSON) and their quantisation budget.
export_sources = files('settings.c', 'build.c', 'budget.c', 'write_header.c', 'write_csv.c', 'write_json.c',
  'write_files.c', 'adapt.c')
export_lib = static_library('tldr_export', export_sources, include_directories : inc,
  dependencies : [core_dep, firmware_dep])
export_dep = declare_dependency(link_with : export_lib, include_directories : inc,
  dependencies : [core_dep, firmware_dep])
