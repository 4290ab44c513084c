# casedata: struct vr_case and its operations, with no YAML in it: input
# builds it, the solver and the pipeline read it.
casedata_inc = include_directories('.')
casedata_lib = static_library('vrcasedata', files('case.c', 'quantity.c'),
  include_directories: casedata_inc, dependencies: [base_dep])
casedata_dep = declare_dependency(link_with: casedata_lib, include_directories: casedata_inc,
  dependencies: [base_dep])
