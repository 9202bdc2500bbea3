# Writers of a solve's result files (one file each, one row in writers.c), and the paper reproduction report.
report_sources = files('writers.c', 'csv_schedule.c', 'summary.c', 'reference.c', 'rod_usage.c', 'plot_schedule.c',
  'plot_rods.c', 'plot_motion.c', 'export_plan.c', 'export_files.c', 'verification.c', 'sim_files.c', 'paper.c', 'paper_figures.c')
report_lib = static_library('tldr_report', report_sources, include_directories : inc,
  dependencies : [pipeline_dep, schedule_dep, plot_dep, export_dep, sim_dep])
report_dep = declare_dependency(link_with : report_lib, include_directories : inc,
  dependencies : [pipeline_dep, schedule_dep, plot_dep, export_dep, sim_dep])
