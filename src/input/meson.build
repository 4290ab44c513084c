# input: case files (YAML, Matrix Market, --set) into struct vr_case; the
# key tables, the JSON Schema and the starting case made from them.
input_inc = include_directories('.')
input_lib = static_library('vrinput', files('schema.c', 'prescan.c', 'mtx.c', 'casewalk.c', 'casebody.c',
    'caseunits.c', 'caseexcite.c', 'caseanalysis.c', 'caseset.c', 'caseload.c', 'starter.c', 'caseschema.c'),
  include_directories: input_inc, dependencies: [casedata_dep, yaml_dep])
input_dep = declare_dependency(link_with: input_lib, include_directories: input_inc,
  dependencies: [casedata_dep, yaml_dep])
