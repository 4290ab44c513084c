/* cliopts — the options table and what is made from it (see cliopts.h). */
#include "cliopts.h"

#include <stdio.h>
#include <string.h>

#include "figures.h"

const struct vr_cliformat vr_cliformats[] = {
	{.name = "pdf", .bit = VR_F_PDF, .dflt = true},	 {.name = "svg", .bit = VR_F_SVG, .dflt = true},
	{.name = "png", .bit = VR_F_PNG, .dflt = false}, {.name = "json", .bit = VR_F_JSON, .dflt = true},
	{.name = "csv", .bit = VR_F_CSV, .dflt = true},
};
const size_t vr_ncliformats = sizeof vr_cliformats / sizeof vr_cliformats[0];

bool vr_cliopts_formats(const char *list, unsigned *bits, char *why, size_t size)
{
	*bits = 0;
	for (const char *p = list; *p;) {
		size_t len = strcspn(p, ","), i = 0;
		while (i < vr_ncliformats &&
		       !(strlen(vr_cliformats[i].name) == len && !strncmp(vr_cliformats[i].name, p, len)))
			i++;
		if (i == vr_ncliformats) {
			int n = snprintf(why, size, "unknown format '%.*s' (expected a comma list of", (int)len, p);
			for (size_t j = 0; j < vr_ncliformats && n >= 0 && (size_t)n < size; j++)
				n += snprintf(why + n, size - (size_t)n, " %s", vr_cliformats[j].name);
			if (n >= 0 && (size_t)n < size)
				snprintf(why + n, size - (size_t)n, ")");
			return false;
		}
		*bits |= vr_cliformats[i].bit;
		p += len + (p[len] == ',');
	}
	if (!*bits) {
		snprintf(why, size, "empty format list (expected e.g. json,csv)");
		return false;
	}
	return true;
}

/* In --help's order.  "@LIST@" in a man paragraph is the formats' or the
 * figures' names, "@DEFAULT@" the default formats. */
const struct vr_cliopt vr_cliopts[] = {
	{.name = "output",
	 .key = 'o',
	 .value = "DIR",
	 .help = "output folder (default out/<case file stem>/; with several\ncases, DIR/<case file stem>/ for each)",
	 .brief = "output folder",
	 .man = "Output folder (default\n.IR out/STEM/ ;\nwith several cases,\n.IR DIR/STEM/\nfor each).",
	 .complete = VR_COMPLETE_DIR},
	{.name = "format",
	 .key = 'f',
	 .value = "LIST",
	 .help = "comma list of: ",
	 .brief = "comma list of formats",
	 .man = "Comma list of\n@LIST@\n(default @DEFAULT@).",
	 .complete = VR_COMPLETE_FORMATS},
	{.name = "template",
	 .key = 't',
	 .value = "NAME",
	 .help = "report template: a name in the templates folder\n(report, paper) or a path (default report)",
	 .brief = "report template",
	 .man = "Report template: a name in the templates folder\n.RB ( report \", \" paper )\nor a path (default "
		"report).",
	 .complete = VR_COMPLETE_TEMPLATE,
	 .words = "report paper"},
	{.name = "dpi",
	 .key = VR_OPT_DPI,
	 .value = "N",
	 .help = "resolution of PNG figures (default 150)",
	 .brief = "resolution of PNG figures",
	 .man = "Resolution of PNG figures, 36 to 1200 (default 150)."},
	{.name = "strict",
	 .key = VR_OPT_STRICT,
	 .help = "exit 1 when a reference value mismatches (after writing)",
	 .brief = "exit 1 when a reference value mismatches",
	 .man = "Exit 1 when a reference value mismatches, after writing everything."},
	{.name = "set",
	 .key = VR_OPT_SET,
	 .value = "PATH=VALUE",
	 .help = "change one value of every case before the run, e.g.\nsprings.k1.stiffness=2e5 (repeatable; paths as "
		 "study.parameter)",
	 .brief = "change one value of every case (PATH=VALUE)",
	 .man = "Change one value of every case before the run, e.g.\n.BR springs.k1.stiffness=2e5 ;\nrepeatable, up "
		"to 64 times; the paths of\n.BR study.parameter .",
	 .repeats = true},
	{.name = "jobs",
	 .key = 'j',
	 .value = "N",
	 .help = "with several cases, process N at once (default: the cores)",
	 .brief = "cases processed at once",
	 .man = "With several cases, process N at once (default: the cores)."},
	{.name = "check",
	 .key = VR_OPT_CHECK,
	 .help = "validate and solve, write nothing",
	 .brief = "validate and solve, write nothing",
	 .man = "Validate and solve, write nothing; every check a writing run makes."},
	{.name = "init",
	 .key = VR_OPT_INIT,
	 .value = "FILE",
	 .help = "write a commented starting case (two masses, a force) to FILE",
	 .brief = "write a commented starting case",
	 .man = "Write a commented starting case (two masses, two springs, a dashpot, a\nforce, a frequency response) "
		"to "
		"FILE, which must not exist.\nIts first line is the yaml\\-language\\-server modeline with the "
		"absolute\npath of the installed case.schema.json.",
	 .complete = VR_COMPLETE_FILE},
	{.name = "schema",
	 .key = VR_OPT_SCHEMA,
	 .help = "print the case files' JSON Schema (draft 2020-12) and exit",
	 .brief = "print the case files JSON Schema",
	 .man = "Print the case files' JSON Schema (draft 2020-12) and exit.\nIt is generated from the parser's own "
		"key "
		"tables; editors that read the\nyaml\\-language\\-server modeline\n.RB ( \"# "
		"yaml\\-language\\-server: $schema=PATH\" )\noffer completion and inline errors with it."},
	{.name = "junit",
	 .key = VR_OPT_JUNIT,
	 .value = "FILE",
	 .help = "the reference values and numerical checks as JUnit XML",
	 .brief = "reference values and checks as JUnit XML",
	 .man = "Write the reference values and the numerical checks of every case as\nJUnit XML: one test suite per "
		"case, a mismatch as a failure with the\ncomparison's note, a value that cannot be compared as "
		"skipped, a case that\ndid not run as an error with its diagnostic.",
	 .complete = VR_COMPLETE_FILE},
	{.name = "diagnostics",
	 .key = VR_OPT_DIAGNOSTICS,
	 .value = "FORMAT",
	 .help = "errors and warnings as text (default) or json, one object a line",
	 .brief = "errors and warnings as text or json",
	 .man = "Errors and warnings as\n.B text\n(default,\n.IR FILE : LINE : COL \": error: \" ... )\nor\n.BR json "
		":\none object a line with\n.BR file \", \" line \", \" column \", \" severity \", \" message \" "
		"and \" hint\n(the message's closing \\(lqexpected\\(rq part), for editors and tools.",
	 .complete = VR_COMPLETE_WORDS,
	 .words = "text json"},
	{.name = "figures",
	 .key = VR_OPT_FIGURES,
	 .value = "LIST",
	 .help = "only these figures, in the report and as files (e.g. modes,frequency_response)",
	 .brief = "only these figures",
	 .man = "Only the figures in the comma list, in the report (in the template's\norder; one the template does "
		"not place comes at its end) and as files:\n@LIST@.",
	 .complete = VR_COMPLETE_FIGURES},
	{.name = "timings",
	 .key = VR_OPT_TIMINGS,
	 .help = "print the wall time of each stage on stderr",
	 .brief = "wall time of each stage on stderr",
	 .man = "Print the wall time of each stage and the peak memory on stderr."},
	{.name = "quiet",
	 .key = 'q',
	 .help = "print only errors and warnings",
	 .brief = "print only errors and warnings",
	 .man = "Print only errors and warnings."},
	{.name = "help",
	 .key = 'h',
	 .help = "show this help and exit",
	 .brief = "show the help",
	 .man = "Show the usage and exit."},
	{.name = "version",
	 .key = 'V',
	 .help = "show the version and library versions and exit",
	 .brief = "show the version",
	 .man = "Show the version and the library versions and exit."},
};
const size_t vr_ncliopts = sizeof vr_cliopts / sizeof vr_cliopts[0];
_Static_assert(sizeof vr_cliopts / sizeof vr_cliopts[0] <= VR_CLIOPTS_MAX, "VR_CLIOPTS_MAX is too small");

static bool short_key(const struct vr_cliopt *o)
{
	return o->key > 0 && o->key < 128;
}

void vr_cliopts_getopt(struct option *longopts, char *shortopts)
{
	char *s = shortopts;
	*s++ = ':';
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		longopts[i] = (struct option){o->name, o->value ? required_argument : no_argument, NULL, o->key};
		if (short_key(o)) {
			*s++ = (char)o->key;
			if (o->value)
				*s++ = ':';
		}
	}
	longopts[vr_ncliopts] = (struct option){0};
	*s = 0;
}

const struct vr_cliopt *vr_cliopts_find(const char *arg, const char **value)
{
	*value = NULL;
	if (strncmp(arg, "--", 2) || !arg[2])
		return NULL;
	const char *name = arg + 2, *eq = strchr(name, '=');
	size_t len = eq ? (size_t)(eq - name) : strlen(name);
	const struct vr_cliopt *found = NULL;
	size_t nfound = 0;
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		if (strncmp(o->name, name, len))
			continue;
		if (strlen(o->name) == len) { /* exact: no prefix can be ambiguous with it */
			found = o;
			nfound = 1;
			break;
		}
		found = o;
		nfound++;
	}
	if (nfound != 1)
		return NULL;
	*value = eq ? eq + 1 : NULL;
	return found;
}

/* The default formats as a comma list. */
static void default_formats(FILE *f)
{
	for (size_t i = 0, n = 0; i < vr_ncliformats; i++)
		if (vr_cliformats[i].dflt)
			fprintf(f, "%s%s", n++ ? "," : "", vr_cliformats[i].name);
}

/* A text's lines, the first after the option's column, the rest indented to it. */
static void help_lines(FILE *f, const char *text)
{
	for (const char *p = text; *p;) {
		size_t len = strcspn(p, "\n");
		fprintf(f, "%.*s", (int)len, p);
		p += len;
		if (*p == '\n') {
			p++;
			fprintf(f, "\n%22s", "");
		}
	}
}

void vr_cliopts_usage(FILE *f)
{
	fputs("usage: vibreport [OPTIONS] CASE.yaml...\n"
	      "Vibration analysis of a lumped-mass model: modes, steady-state response, report.\n\n",
	      f);
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		char left[64];
		int n = snprintf(left, sizeof left, "  %c%c%s--%s%s%s", short_key(o) ? '-' : ' ',
				 short_key(o) ? o->key : ' ', short_key(o) ? ", " : "  ", o->name, o->value ? " " : "",
				 o->value ? o->value : "");
		fprintf(f, "%s%*s", left, n < 22 ? 22 - n : 2, "");
		help_lines(f, o->help);
		if (o->complete == VR_COMPLETE_FORMATS) {
			for (size_t k = 0; k < vr_ncliformats; k++)
				fprintf(f, "%s%s", k ? "," : "", vr_cliformats[k].name);
			fprintf(f, "\n%22s(default ", "");
			default_formats(f);
			fputc(')', f);
		}
		fputc('\n', f);
	}
	fputs("\nExit status: 0 ok, 1 reference mismatch with --strict, 64 usage, 65 invalid case data, 66 cannot open "
	      "input,\n70 internal error, 73 cannot create output, 74 I/O error (the worst case wins).\n",
	      f);
}

/* An option's name in roff, its hyphens as \- . */
static void roff_name(FILE *f, const char *dashes, const char *name)
{
	fputs(dashes, f);
	for (const char *p = name; *p; p++)
		fputs(*p == '-' ? "\\-" : (char[]){*p, 0}, f);
}

static void roff_list(FILE *f, const struct vr_cliopt *o)
{
	if (o->complete == VR_COMPLETE_FORMATS) {
		fputs(".BR", f);
		for (size_t k = 0; k < vr_ncliformats; k++)
			fprintf(f, "%s%s", k ? " \", \" " : " ", vr_cliformats[k].name);
	} else {
		for (size_t k = 0; k < vr_nfigures; k++)
			fprintf(f, "%s%s", k ? ", " : "", vr_figures[k].name);
	}
}

void vr_cliopts_roff(FILE *f)
{
	fputs(".SH OPTIONS\n", f);
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		fputs(".TP\n", f);
		if (short_key(o)) {
			fprintf(f, ".BR \\-%c \", \" ", o->key);
			roff_name(f, "\\-\\-", o->name);
			if (o->value)
				fprintf(f, " \" \\fI%s\\fR\"", o->value);
		} else {
			fputs(o->value ? ".BI " : ".B ", f);
			roff_name(f, "\\-\\-", o->name);
			if (o->value)
				fprintf(f, " \" %s\"", o->value);
		}
		fputc('\n', f);
		for (const char *p = o->man; *p;) {
			if (!strncmp(p, "@LIST@", 6)) {
				roff_list(f, o);
				p += 6;
			} else if (!strncmp(p, "@DEFAULT@", 9)) {
				default_formats(f);
				p += 9;
			} else {
				fputc(*p++, f);
			}
		}
		fputc('\n', f);
	}
}

/* The words a shell offers after o, space-separated; false: none. */
static bool words(FILE *f, const struct vr_cliopt *o)
{
	switch (o->complete) {
	case VR_COMPLETE_FORMATS:
		for (size_t k = 0; k < vr_ncliformats; k++)
			fprintf(f, "%s%s", k ? " " : "", vr_cliformats[k].name);
		fputc(' ', f);
		default_formats(f);
		return true;
	case VR_COMPLETE_FIGURES:
		for (size_t k = 0; k < vr_nfigures; k++)
			fprintf(f, "%s%s", k ? " " : "", vr_figures[k].name);
		return true;
	case VR_COMPLETE_WORDS:
	case VR_COMPLETE_TEMPLATE:
		fputs(o->words, f);
		return true;
	default:
		return false;
	}
}

void vr_cliopts_bash(FILE *f)
{
	fputs("# bash completion for vibreport (installed into share/bash-completion/completions),\n"
	      "# made by the build from src/cli/cliopts.c\n"
	      "_vibreport()\n{\n\tlocal cur prev\n\tcur=${COMP_WORDS[COMP_CWORD]}\n\tprev=${COMP_WORDS[COMP_CWORD-1]}\n"
	      "\tcase $prev in\n",
	      f);
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		if (!o->value)
			continue;
		fputc('\t', f);
		if (short_key(o))
			fprintf(f, "-%c | ", o->key);
		fprintf(f, "--%s) ", o->name);
		if (o->complete == VR_COMPLETE_DIR)
			fputs("COMPREPLY=($(compgen -d -- \"$cur\"))", f);
		else if (o->complete == VR_COMPLETE_FILE)
			fputs("COMPREPLY=($(compgen -f -- \"$cur\"))", f);
		else if (o->complete != VR_COMPLETE_NOTHING) {
			fputs("COMPREPLY=($(compgen -W \"", f);
			words(f, o);
			fputs("\" -- \"$cur\")", f);
			if (o->complete == VR_COMPLETE_TEMPLATE)
				fputs(" $(compgen -f -X '!*.yaml' -- \"$cur\")", f);
			fputc(')', f);
		}
		fputs(o->complete == VR_COMPLETE_NOTHING ? "return ;;\n" : "; return ;;\n", f);
	}
	fputs("\tesac\n\tif [[ $cur == -* ]]; then\n\t\tCOMPREPLY=($(compgen -W \"", f);
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		if (short_key(o))
			fprintf(f, "-%c ", o->key);
		fprintf(f, "--%s%s", o->name, i + 1 < vr_ncliopts ? " " : "");
	}
	fputs("\" -- \"$cur\"))\n\telse\n\t\tCOMPREPLY=($(compgen -f -X '!*.y*ml' -- \"$cur\") $(compgen -d -- "
	      "\"$cur\"))\n\tfi\n}\ncomplete -o filenames -F _vibreport vibreport\n",
	      f);
}

void vr_cliopts_zsh(FILE *f)
{
	fputs("#compdef vibreport\n# zsh completion for vibreport (installed into share/zsh/site-functions),\n"
	      "# made by the build from src/cli/cliopts.c\n_arguments -s \\\n",
	      f);
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		bool alone = o->key == 'h' || o->key == 'V';
		fputc('\t', f);
		if (alone) /* nothing else goes with it */
			fprintf(f, "'(- *)'{-%c,--%s}'", o->key, o->name);
		else if (short_key(o)) /* the pair excludes itself */
			fprintf(f, "'(-%c --%s)'{-%c,--%s}'", o->key, o->name, o->key, o->name);
		else
			fprintf(f, "'%s--%s", o->repeats ? "*" : "", o->name);
		fprintf(f, "[%s]", o->brief);
		if (o->value) {
			fprintf(f, ":%s:", o->value);
			if (o->complete == VR_COMPLETE_DIR)
				fputs("_files -/", f);
			else if (o->complete == VR_COMPLETE_FILE)
				fputs("_files", f);
			else if (o->complete == VR_COMPLETE_FORMATS || o->complete == VR_COMPLETE_FIGURES) {
				fputs("_sequence compadd - ", f);
				words(f, o);
			} else if (o->complete != VR_COMPLETE_NOTHING) {
				fputc('(', f);
				words(f, o);
				fputc(')', f);
			}
		}
		fputs("' \\\n", f);
	}
	fputs("\t'*:case file:_files -g \"*.y(a|)ml\"'\n", f);
}

void vr_cliopts_fish(FILE *f)
{
	fputs("# fish completion for vibreport (installed into share/fish/vendor_completions.d),\n"
	      "# made by the build from src/cli/cliopts.c\n",
	      f);
	for (size_t i = 0; i < vr_ncliopts; i++) {
		const struct vr_cliopt *o = &vr_cliopts[i];
		fputs("complete -c vibreport", f);
		if (short_key(o))
			fprintf(f, " -s %c", o->key);
		fprintf(f, " -l %s", o->name);
		if (o->value) {
			bool file = o->complete == VR_COMPLETE_DIR || o->complete == VR_COMPLETE_FILE ||
				    o->complete == VR_COMPLETE_TEMPLATE;
			fputs(file ? " -r" : " -x", f);
			if (o->complete == VR_COMPLETE_DIR) {
				fputs(" -a '(__fish_complete_directories)'", f);
			} else if (o->complete != VR_COMPLETE_NOTHING && o->complete != VR_COMPLETE_FILE) {
				fputs(" -a '", f);
				words(f, o);
				fputc('\'', f);
			}
		}
		fprintf(f, " -d '%s'\n", o->brief);
	}
}

bool vr_cliopts_json_diagnostics(int argc, char **argv)
{
	bool json = false;
	for (int i = 1; i < argc && strcmp(argv[i], "--"); i++) {
		const char *value;
		const struct vr_cliopt *o = vr_cliopts_find(argv[i], &value);
		if (o && o->key == VR_OPT_DIAGNOSTICS) {
			value = value ? value : i + 1 < argc ? argv[++i] : "";
			json = !strcmp(value, "json");
		} else if (o && o->value && !value) {
			i++; /* its value, which may look like an option */
		} else if (!o && argv[i][0] == '-' && argv[i][1] != '-') {
			for (const char *c = argv[i] + 1; *c; c++) { /* -qo DIR: a value after the cluster */
				size_t k = 0;
				while (k < vr_ncliopts && vr_cliopts[k].key != (unsigned char)*c)
					k++;
				if (k < vr_ncliopts && vr_cliopts[k].value) {
					i += !c[1];
					break;
				}
			}
		}
	}
	return json;
}
