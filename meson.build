project('vibreport', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>= 0.63',
  default_options: ['c_std=c11', 'warning_level=3', 'werror=true', 'buildtype=debugoptimized'])

cc = meson.get_compiler('c')
fs = import('fs')
add_project_arguments('-D_DEFAULT_SOURCE', language: 'c')
add_project_arguments(cc.get_supported_arguments([
  '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wformat=2',
  '-Wnull-dereference', '-Wdouble-promotion', '-Wno-unused-parameter',
  # GCC 12's -O2 vectorizes only loops that need no remainder; the per-sample
  # passes over every DOF (a transient's peaks and settling) do
  '-fvect-cost-model=cheap',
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
  # cblas_dgemm for the residual checks, the same BLAS as LAPACK: the
  # libblas.so.3 Debian's alternatives select at run time, found by name.
  # Not pkg-config's blas, whose -L names one OpenBLAS variant's folder
  # (meson makes it a RUNPATH): with the serial variant installed beside
  # the pthreads one, that mixed the serial libopenblas with the pthreads
  # liblapack and nothing linked shared could start.
  blas_dep = cc.find_library('blas')
endif
lapack_dep = declare_dependency(dependencies: [lapacke_dep, blas_dep])
# 'static' (the default): the program itself carries LAPACKE and the LAPACK
# that pkg-config's lapack names (the same alternatives' choice, as an
# archive).  Shared, OpenBLAS's 14 000 symbol relocations are looked up on
# every start: 7 ms, a third of a --check run.  The tests link the shared
# libraries (a 28 MB link each would double the suite's build).  What the
# program asks OpenBLAS by name (modal.c: its configuration, its threads)
# stays in the program's dynamic symbols, where dlsym finds it.
# An archived LAPACK is Fortran: without the Fortran runtime to link
# (libgfortran-12-dev, which make installs) the shared libraries it is.
static_lapack = get_option('blas') == 'static'
if static_lapack and not cc.find_library('gfortran', required: false).found()
  warning('-Dblas=static needs libgfortran to link (libgfortran-12-dev): the shared LAPACK is linked')
  static_lapack = false
endif
if static_lapack
  # OpenBLAS's public calls, which modal.c looks up at run time
  openblas_syms = ['openblas_get_config', 'openblas_get_num_threads', 'openblas_set_num_threads',
    'openblas_get_num_procs']
  # libgfortran-12-dev gives libgfortran as an archive, which then needs
  # libquadmath's
  link_syms = ['-Wl,-u,' + ',-u,'.join(openblas_syms),
    '-Wl,--export-dynamic-symbol=' + ',--export-dynamic-symbol='.join(openblas_syms)]
  quadmath_dep = cc.find_library('quadmath', static: true, required: false)
  # OpenBLAS's serial build when it is installed (make installs it): the
  # program's BLAS threads would pay only on models of thousands of DOF
  # (docs/performance.md), and the pthreads build starts its pool with the
  # library and spins it on sched_yield for about 2^28 cycles, the whole of
  # a short run, on the second core the figures are drawn on (the paper
  # case: 204 ms of CPU for 111 ms of wall, against 120 for 88), with
  # nothing in its public API to stop it; its OpenMP build reserves each
  # thread's buffers in its constructor, before main can check the address
  # space, and hangs there under a small ulimit -v.  The tests link the
  # shared LAPACK Debian selects.
  multiarch = run_command(cc.cmd_array() + ['-print-multiarch'], check: false).stdout().strip()
  serial_lapack = '/usr/lib' / multiarch / 'openblas-serial' / 'liblapack.a'
  if multiarch != '' and fs.exists(serial_lapack)
    lapack_prog_dep = declare_dependency(dependencies: [cc.find_library('lapacke', static: true),
        cc.find_library('gfortran', static: true), quadmath_dep, m_dep],
      link_args: link_syms + [serial_lapack])
  else
    lapack_prog_dep = declare_dependency(dependencies: [dependency('lapacke', static: true), quadmath_dep],
      link_args: link_syms)
  endif
else
  lapack_prog_dep = lapack_dep
endif
dl_dep = cc.find_library('dl', required: false)
yaml_dep = dependency('yaml-0.1')
cairo_dep = dependency('cairo')
pangocairo_dep = dependency('pangocairo')
udunits_dep = dependency('udunits')  # udunits2: values with units in case files, display units
threads_dep = dependency('threads')   # a study's points on two cores; the lock around udunits2's parser
glib_dep = dependency('glib-2.0')   # SHA-256 of the case file; already required by Pango

conf = configuration_data()
conf.set_quoted('VR_VERSION', meson.project_version())
# Templates: the checkout's for a binary in this build tree, else the
# installed ones, found next to the binary (bindir/../datadir, so a moved
# prefix or a DESTDIR still works) or at the configured datadir
conf.set_quoted('VR_TEMPLATE_DIR', meson.project_source_root() / 'templates')
conf.set_quoted('VR_BUILD_DIR', meson.project_build_root())
conf.set_quoted('VR_REL_TEMPLATE_DIR', '..' / get_option('datadir') / 'vibreport' / 'templates')
conf.set_quoted('VR_DATA_TEMPLATE_DIR', get_option('prefix') / get_option('datadir') / 'vibreport' / 'templates')
# what the BLAS was built against, for --version: pkg-config's word on it
blas_pc = dependency('blas', required: false)
conf.set_quoted('VR_BLAS', blas_pc.found() ? 'blas ' + blas_pc.version() : 'blas')
configure_file(output: 'config.h', configuration: conf)

# Layers, lowest first, each a folder of src/ with its own meson.build: a
# static library whose include path is its own folder, the layers below
# coming only through their dependencies, so a module cannot include (or
# call) up: an #include of a higher layer's header does not compile.  The
# solver has no Cairo, Pango or libyaml include path at all.
subdir('src/base')
subdir('src/casedata')
subdir('src/input')
subdir('src/solve')
subdir('src/export')
subdir('src/pipeline')
subdir('src/render')

# cli: the program (options, running cases, printing) and the build's
# writer of vibreport-case(5), at the build's top (build/vibreport);
# config.h is the build root's.
cli_inc = include_directories('src/cli', '.')
# fontconfig (already under Cairo and Pango): main asks it for a font before drawing
fontconfig_dep = dependency('fontconfig')
# -Dprintf_fast=true: printfext.c interposes glibc's printf for the whole
# process (docs/performance.md says what it gains); off by default
vibreport_src = ['src/cli/main.c', 'src/cli/cliopts.c', 'src/cli/fontprobe.c', 'src/cli/places.c', 'src/cli/rlimits.c', 'src/cli/timings.c'] + (get_option('printf_fast') ? ['src/cli/printfext.c'] : [])
vibreport = executable('vibreport', vibreport_src, include_directories: cli_inc,
  dependencies: [pipeline_dep, render_dep, lapack_prog_dep, fontconfig_dep], install: true)
# vibreport-case(5): the hand-written page with the key lists the parsers'
# tables give (src/cli/mancase.c), so it cannot fall behind them
mancase = executable('mancase', 'src/cli/mancase.c', include_directories: cli_inc, dependencies: core_dep)
case_page = custom_target('vibreport-case.5', input: 'docs/vibreport-case.5.in', output: 'vibreport-case.5',
  command: [mancase, '@INPUT@', '@OUTPUT@'], build_by_default: true, install: true,
  install_dir: get_option('mandir') / 'man5')
install_subdir('templates', install_dir: get_option('datadir') / 'vibreport', strip_directory: false)
# vibreport(1) and the shell completions, made from the options table
# (src/cli/cliopts.c) by genopts, as --help is
genopts = executable('genopts', 'src/cli/genopts.c', 'src/cli/cliopts.c', include_directories: cli_inc,
  dependencies: [render_dep, lapack_dep])
custom_target('vibreport.1', input: 'docs/vibreport.1.in', output: 'vibreport.1',
  command: [genopts, 'man', '@INPUT@', '@OUTPUT@'], build_by_default: true, install: true,
  install_dir: get_option('mandir') / 'man1')
subdir('docs/completions')
# the case files' JSON Schema (vibreport --schema; tests/run-schema.sh keeps
# the copy in docs/ equal to it), also beside the examples for their modelines
install_data('docs/case.schema.json', 'docs/results.schema.json', install_dir: get_option('datadir') / 'vibreport')
install_data('docs/case.schema.json', install_dir: get_option('datadir') / 'doc' / 'vibreport' / 'docs')
# the shipped cases as examples (tests/run-install.sh checks that none is missing)
install_data(files(
  'cases/building-kip-inch.yaml',
  'cases/frame-free.yaml',
  'cases/half-car-body.yaml',
  'cases/half-car.yaml',
  'cases/lathe-floor.yaml',
  'cases/lathe-paper.yaml',
  'cases/lathe.yaml',
  'cases/quarter-car.yaml',
  'cases/torsional-shaft.yaml'),
  install_dir: get_option('datadir') / 'doc' / 'vibreport' / 'examples')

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
