# solve: M, K, C and everything computed from them.  It sees the case's
# data and LAPACK, never the parser, Cairo or libyaml: an #include of
# those here does not compile (checked below and by tests/check-includes.py).
solve_inc = include_directories('.')
lapack_headers = [lapacke_dep.partial_dependency(compile_args: true, includes: true),
  blas_dep.partial_dependency(compile_args: true, includes: true)]
solve_deps = [casedata_dep, lapack_headers, dl_dep]
assert(not cc.has_header('cairo.h', dependencies: lapack_headers), 'the solver layer must not see Cairo')
assert(not cc.has_header('caseload.h', include_directories: [solve_inc, casedata_inc, base_inc]),
  'the solver layer must not see the parser')
solve_lib = static_library('vrsolve', files('model.c', 'modal.c', 'participation.c', 'response.c', 'sweep.c', 'critical.c',
    'transient.c', 'measures.c', 'reference.c', 'elements.c', 'cmodes.c'),
  include_directories: solve_inc, dependencies: solve_deps)
solve_dep = declare_dependency(link_with: solve_lib, include_directories: solve_inc, dependencies: solve_deps)
