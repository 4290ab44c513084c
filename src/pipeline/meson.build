# pipeline: load -> model -> modes -> steady state -> analyses -> results
pipeline_inc = include_directories('.')
pipeline_deps = [input_dep, solve_dep, export_dep, threads_dep]
pipeline_lib = static_library('vrpipeline', files('stage.c', 'cost.c', 'analyse.c'),
  include_directories: pipeline_inc, dependencies: pipeline_deps)
pipeline_dep = declare_dependency(link_with: pipeline_lib, include_directories: pipeline_inc,
  dependencies: pipeline_deps)
