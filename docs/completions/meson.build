# The bash, zsh and fish completions, made from the options table
# (src/cli/cliopts.c) by genopts; bash's under the program's name.
custom_target('bash-completion', output: 'vibreport', command: [genopts, 'bash', '@OUTPUT@'],
  build_by_default: true, install: true, install_dir: get_option('datadir') / 'bash-completion' / 'completions')
custom_target('zsh-completion', output: '_vibreport', command: [genopts, 'zsh', '@OUTPUT@'],
  build_by_default: true, install: true, install_dir: get_option('datadir') / 'zsh' / 'site-functions')
custom_target('fish-completion', output: 'vibreport.fish', command: [genopts, 'fish', '@OUTPUT@'],
  build_by_default: true, install: true, install_dir: get_option('datadir') / 'fish' / 'vendor_completions.d')
