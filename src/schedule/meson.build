# The schedule type: a solution's named, unit-carrying columns per phase.
schedule_lib = static_library('tldr_schedule', files('schedule.c', 'solution_csv.c'), include_directories : inc, dependencies : [ocp_dep])
schedule_dep = declare_dependency(link_with : schedule_lib, include_directories : inc, dependencies : [ocp_dep])
