project('vibreport', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>= 0.63',
  default_options: ['c_std=c11', 'warning_level=3', 'werror=true', 'buildtype=debugoptimized'])

cc = meson.get_compiler('c')
add_project_arguments('-D_DEFAULT_SOURCE', language: 'c')
add_project_arguments(cc.get_supported_arguments([
  '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wformat=2',
  '-Wnull-dereference', '-Wdouble-promotion', '-Wno-unused-parameter',
  '-Wno-format-truncation',  # bounded snprintf into display buffers truncates by design
]), language: 'c')

if get_option('fuzz')
  # coverage instrumentation everywhere; the fuzzer's main only in the target
  add_project_arguments('-fsanitize=fuzzer-no-link', language: 'c')
endif

m_dep = cc.find_library('m')
lapacke_dep = dependency('lapacke')
# BLAS: 'system' links Debian's alternatives (OpenBLAS when installed, which
# make installs, else the reference BLAS); 'openblas' links OpenBLAS directly.
if get_option('blas') == 'openblas'
  blas_dep = dependency('openblas')
else
  blas_dep = dependency('blas')     # cblas_dgemm for the residual checks, same BLAS as LAPACK
endif
dl_dep = cc.find_library('dl', required: false)
yaml_dep = dependency('yaml-0.1')
cairo_dep = dependency('cairo')
pangocairo_dep = dependency('pangocairo')
glib_dep = dependency('glib-2.0')   # SHA-256 of the case file; already required by Pango

conf = configuration_data()
conf.set_quoted('VR_VERSION', meson.project_version())
conf.set_quoted('VR_TEMPLATE_DIR', meson.project_source_root() / 'templates')
conf.set_quoted('VR_BLAS', blas_dep.name() + ' ' + blas_dep.version())
configure_file(output: 'config.h', configuration: conf)

core_src = files(
  'src/diag.c', 'src/case.c', 'src/model.c', 'src/modal.c', 'src/response.c',
  'src/output.c', 'src/export.c', 'src/plot.c', 'src/figures.c', 'src/report.c',
  'src/reference.c', 'src/sweep.c', 'src/measures.c',
)
core_deps = [m_dep, lapacke_dep, blas_dep, yaml_dep, cairo_dep, pangocairo_dep, glib_dep, dl_dep]
core = static_library('vrcore', core_src, dependencies: core_deps)
core_dep = declare_dependency(link_with: core, dependencies: core_deps,
  include_directories: include_directories('src', '.'))

vibreport = executable('vibreport', 'src/main.c', dependencies: core_dep, install: true)

subdir('tests')

if get_option('fuzz')
  executable('fuzz-case', 'tests/fuzz/fuzz-case.c', dependencies: core_dep,
    link_args: ['-fsanitize=fuzzer'])
endif

# meson test --setup valgrind: the whole suite under memcheck
add_test_setup('valgrind',
  exe_wrapper: ['valgrind', '--error-exitcode=1', '--leak-check=full', '--errors-for-leak-kinds=definite',
                '--suppressions=' + meson.project_source_root() / 'tests' / 'valgrind.supp'],
  timeout_multiplier: 20)
