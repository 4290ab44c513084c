# render: the report's figures, tables and words, pages and files, with
# Cairo and Pango.
render_inc = include_directories('.')
render_deps = [pipeline_dep, cairo_dep, pangocairo_dep, glib_dep]
render_lib = static_library('vrrender', files('plot.c', 'series.c', 'figkit.c', 'figures.c', 'modefig.c', 'sweepfig.c', 'speedmap.c',
    'studyfig.c', 'schematic.c', 'schemkit.c', 'schemnet.c', 'doc.c', 'template.c', 'words.c', 'placeholders.c', 'tabkit.c', 'tables.c', 'text.c', 'report.c'),
  include_directories: render_inc, dependencies: render_deps)
render_dep = declare_dependency(link_with: render_lib, include_directories: render_inc, dependencies: render_deps)

# everything: the program, the fuzzer and the end-to-end tests
core_dep = declare_dependency(dependencies: [pipeline_dep, render_dep, lapack_dep])
