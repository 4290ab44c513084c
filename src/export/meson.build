# export: the all-or-nothing output folder, results.json, the CSVs, JUnit,
# the batch's worker processes.
export_inc = include_directories('.')
export_lib = static_library('vrexport', files('output.c', 'batch.c', 'refnote.c', 'export.c', 'csv.c', 'junit.c'),
  include_directories: export_inc, dependencies: [solve_dep])
export_dep = declare_dependency(link_with: export_lib, include_directories: export_inc, dependencies: [solve_dep])
