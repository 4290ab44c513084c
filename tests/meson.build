test_numerics = executable('test-numerics', 'test-numerics.c', dependencies: core_dep)
test('numerics', test_numerics, suite: 'unit')

test_case = executable('test-case', 'test-case.c', dependencies: core_dep)
test('case-parser', test_case, suite: 'unit', args: [meson.project_source_root()])

sh = find_program('sh')
test('bad-cases', sh, suite: 'cli',
  args: [files('run-bad-cases.sh'), vibreport.full_path(), meson.current_source_dir() / 'bad'],
  depends: vibreport)
test('shipped-cases', sh, suite: 'cli',
  args: [files('run-shipped-cases.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

test_plot = executable('test-plot', 'test-plot.c', dependencies: core_dep)
test('plot', test_plot, suite: 'unit', args: [meson.project_source_root()])
test('report', sh, suite: 'cli', timeout: 120,
  args: [files('run-report.sh'), vibreport.full_path(), meson.project_source_root()],
  depends: vibreport)

test_golden = executable('test-golden', 'test-golden.c', dependencies: core_dep)
test('golden-images', test_golden, suite: 'unit', args: [meson.project_source_root()])

test_reference = executable('test-reference', 'test-reference.c', dependencies: core_dep)
test('reference', test_reference, suite: 'unit', args: [meson.project_source_root()])
