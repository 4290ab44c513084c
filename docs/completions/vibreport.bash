# bash completion for vibreport (installed into share/bash-completion/completions)
_vibreport()
{
	local cur prev
	cur=${COMP_WORDS[COMP_CWORD]}
	prev=${COMP_WORDS[COMP_CWORD-1]}
	case $prev in
	-o | --output) COMPREPLY=($(compgen -d -- "$cur")); return ;;
	-f | --format) COMPREPLY=($(compgen -W "pdf svg png json csv pdf,svg,json,csv json,csv" -- "$cur")); return ;;
	-t | --template) COMPREPLY=($(compgen -W "report paper" -- "$cur") $(compgen -f -X '!*.yaml' -- "$cur")); return ;;
	--diagnostics) COMPREPLY=($(compgen -W "text json" -- "$cur")); return ;;
	--figures) COMPREPLY=($(compgen -W "schematic modes responses exploded frequency_response speed_sweep transient study critical_speed_map" -- "$cur")); return ;;
	--junit | --init) COMPREPLY=($(compgen -f -- "$cur")); return ;;
	--dpi | -j | --jobs | --set) return ;;
	esac
	if [[ $cur == -* ]]; then
		COMPREPLY=($(compgen -W "-o --output -f --format -t --template --dpi --strict --set -j --jobs --check --init --schema --junit --diagnostics --figures --timings -q --quiet -h --help -V --version" -- "$cur"))
	else
		COMPREPLY=($(compgen -f -X '!*.y*ml' -- "$cur") $(compgen -d -- "$cur"))
	fi
}
complete -o filenames -F _vibreport vibreport
