# Sanitizer settings for the ASan/UBSan build (harmless elsewhere): leaks are
# errors except the library caches in lsan.supp, UBSan stops at the first report.
test_env = environment()
test_env.set('ASAN_OPTIONS', 'detect_leaks=1')
test_env.set('LSAN_OPTIONS', 'suppressions=' + meson.current_source_dir() / 'lsan.supp')
test_env.set('UBSAN_OPTIONS', 'halt_on_error=1:print_stacktrace=1')
sanitized = get_option('b_sanitize') != 'none'

test_numerics = executable('test-numerics', 'test-numerics.c', dependencies: [solve_dep, lapack_dep])
test('numerics', test_numerics, suite: 'unit', env: test_env)

test_case = executable('test-case', 'test-case.c', dependencies: core_dep)
test('case-parser', test_case, suite: 'unit', env: test_env, args: [meson.project_source_root()])

sh = find_program('sh')
# the layers' includes and no cycle between modules (the build refuses an
# upward include outright: each layer's include path is its own folder)
test('includes', find_program('python3'), suite: 'unit',
  args: [files('check-includes.py'), meson.project_source_root() / 'src'])
test('format', sh, suite: 'unit', args: [files('check-format.sh'), meson.project_source_root()])
# one test per bad case (suite 'bad'): its exact diagnostic and exit code,
# and no output folder left behind
bad_cases = run_command(find_program('sh'), '-c', 'cd "$1" && for f in *.yaml; do echo "${f%.yaml}"; done', 'sh',
  meson.current_source_dir() / 'bad', check: true).stdout().strip().split('\n')
foreach name : bad_cases
  test('bad/' + name, sh, suite: 'bad', env: test_env,
    args: [files('run-bad-cases.sh'), vibreport.full_path(), meson.current_source_dir() / 'bad', name],
    depends: vibreport)
endforeach
test('shipped-cases', sh, suite: 'cli', env: test_env, timeout: 120,
  args: [files('run-shipped-cases.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

test_plot = executable('test-plot', 'test-plot.c', dependencies: core_dep)
test('plot', test_plot, suite: 'unit', env: test_env, args: [meson.project_source_root()])
test('report', sh, suite: ['cli', 'slow'], env: test_env, timeout: 120,
  args: [files('run-report.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

test('layout', sh, suite: ['cli', 'slow'], env: test_env, timeout: 900,
  args: [files('run-layout.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

# every results.json field and CSV column against this script's own solves
# (closed forms and a Gaussian elimination), and every shipped and test
# case's results against tests/golden-results/ (VR_REGENERATE_RESULTS=1
# rewrites them)
python3 = find_program('python3')
test('results', python3, suite: 'cli', env: test_env, timeout: 120,
  args: [files('check-results.py'), vibreport.full_path(), meson.project_source_root()], depends: vibreport)
test('golden-results', python3, suite: 'cli', env: test_env, timeout: 300,
  args: [files('compare-results.py'), vibreport.full_path(), meson.project_source_root()], depends: vibreport)

test('docs', sh, suite: 'cli', args: [files('run-docs.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

test_golden = executable('test-golden', 'test-golden.c', dependencies: core_dep)
test('golden-images', test_golden, suite: 'unit', env: test_env, timeout: 300, args: [meson.project_source_root()])

test_reference = executable('test-reference', 'test-reference.c', dependencies: core_dep)
test('reference', test_reference, suite: 'unit', env: test_env, args: [meson.project_source_root()])

bash = find_program('bash')
test('hostile-sizes', bash, suite: 'cli', env: test_env,
  args: [files('run-hostile.sh'), vibreport.full_path(), sanitized ? 'sanitized' : 'plain'],
  depends: vibreport)
# a SIGTERM between the commit's renames (run-world.sh preloads it)
signal_rename = shared_module('signal-rename', 'signal-rename.c', dependencies: [dl_dep])
test('world', bash, suite: ['cli', 'slow'], env: test_env, timeout: 120,
  args: [files('run-world.sh'), vibreport.full_path(), meson.project_source_root(), sanitized ? 'sanitized' : 'plain',
    get_option('printf_fast') ? 'printf_fast' : 'libc_printf', signal_rename.full_path()],
  depends: [vibreport, signal_rename])
test('full-disk', sh, suite: 'cli', env: test_env,
  args: [files('run-full-disk.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

foreach t : ['analyses', 'elements', 'measures']
  test(t, executable('test-' + t, 'test-' + t + '.c', dependencies: core_dep), suite: 'unit', env: test_env)
endforeach

test_units = executable('test-units', 'test-units.c', dependencies: [pipeline_dep, lapack_dep])
test('units', test_units, suite: 'unit', env: test_env)

test_export = executable('test-export', 'test-export.c', dependencies: base_dep)
test('export-numbers', test_export, suite: 'unit', env: test_env, timeout: 120)
# the powers of 5 vr_format_shortest multiplies by, as their generator makes them
test('pow5-tables', find_program('python3'), suite: 'unit',
  args: [files('gen-pow5.py'), '--check', meson.project_source_root() / 'src' / 'base' / 'format_pow5.h'])

test_scale = executable('test-scale', 'test-scale.c', dependencies: core_dep)
test('scale', test_scale, suite: 'unit', env: test_env, timeout: 120)
test('scale-cli', sh, suite: 'cli', env: test_env, timeout: 120,
  args: [files('run-scale.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

# not a test: tests/bench/run.sh runs it
bench_solve = executable('bench-solve', '../tests/bench/bench-solve.c', dependencies: core_dep)
# the floor of the paper case's drawing, and the shim that counts what a run draws
executable('floor', '../tests/bench/floor.c', dependencies: [cairo_dep, pangocairo_dep, threads_dep])
shared_module('drawcount', '../tests/bench/drawcount.c', dependencies: [cairo_dep, pangocairo_dep, dl_dep, threads_dep])

# the installed program without the checkout: plain builds only (an
# installed sanitized binary is not what users get)
if not sanitized
  test('install', sh, suite: 'cli', env: test_env, timeout: 120,
    args: [files('run-install.sh'), find_program('meson').full_path(), meson.project_build_root(),
      meson.project_source_root()],
    depends: vibreport)
endif

# vibreport(1): well-formed, in step with --help
test('man-page', sh, suite: 'cli', env: test_env,
  args: [files('run-man.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

# the case files' JSON Schema: current, valid, every accepted case passes,
# every structural bad case fails (python3-jsonschema)
test('schema', sh, suite: ['cli', 'slow'], env: test_env, timeout: 120,
  args: [files('run-schema.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

# --junit: the common JUnit shape, counts against reference_summary
test('junit', sh, suite: 'cli', env: test_env,
  args: [files('run-junit.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

# --diagnostics=json: every bad case's error as JSON, the same text put back
test('diagnostics-json', sh, suite: ['cli', 'slow'], env: test_env, timeout: 120,
  args: [files('run-diagnostics.sh'), vibreport.full_path(), meson.current_source_dir() / 'bad'],
  depends: vibreport)
