# base: diagnostics, numbers and their formatting, the JSON writer, units.
# Its include path is this folder alone: nothing above is visible here.
base_inc = include_directories('.')
base_lib = static_library('vrbase', files('diag.c', 'format.c', 'jsonw.c', 'threads.c', 'units.c'),
  include_directories: base_inc, dependencies: [m_dep, udunits_dep, threads_dep])
base_dep = declare_dependency(link_with: base_lib, include_directories: base_inc,
  dependencies: [m_dep, udunits_dep, threads_dep])
