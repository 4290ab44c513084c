/* cliopts — the command line's options, once.
 *
 * One table names every option: its long and short names, its value, its
 * line of --help, its paragraph of vibreport(1) and what a shell completes
 * after it.  getopt's tables, --help, the man page's OPTIONS and the bash,
 * zsh and fish completions are all made from it (the last two by the
 * build's genopts), so none can fall behind another.  The output formats
 * are a table of their own here, the figures' names the render registry's.
 */
#ifndef VR_CLIOPTS_H
#define VR_CLIOPTS_H

#include <getopt.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* Output formats, in the order --help lists them. */
enum { VR_F_PDF = 1, VR_F_SVG = 2, VR_F_PNG = 4, VR_F_JSON = 8, VR_F_CSV = 16 };
struct vr_cliformat {
	const char *name; /* as given to --format */
	unsigned bit;	  /* VR_F_* */
	bool dflt;	  /* in the default set (png only on request) */
};
extern const struct vr_cliformat vr_cliformats[];
extern const size_t vr_ncliformats;

/* A --format list ("pdf,json") into VR_F_* bits; false with the one-line
 * reason in why (size bytes) for an unknown or empty one. */
bool vr_cliopts_formats(const char *list, unsigned *bits, char *why, size_t size);

/* What a shell offers as an option's value. */
enum vr_clicomplete {
	VR_COMPLETE_NOTHING,  /* a number or a free text */
	VR_COMPLETE_DIR,      /* a folder */
	VR_COMPLETE_FILE,     /* any file */
	VR_COMPLETE_TEMPLATE, /* the shipped templates' names, or a file */
	VR_COMPLETE_FORMATS,  /* vr_cliformats' names, or comma lists of them */
	VR_COMPLETE_FIGURES,  /* the figure registry's names */
	VR_COMPLETE_WORDS,    /* the words of .words */
};

struct vr_cliopt {
	const char *name;  /* long name, without "--" */
	int key;	   /* the short letter, or a code of 256 and up */
	const char *value; /* the value's name in --help ("DIR"), NULL: takes none */
	const char *help;  /* --help's description (lines after the first start with "\n") */
	const char *brief; /* the completions' description, a few words */
	const char *man;   /* vibreport(1)'s paragraph, roff */
	enum vr_clicomplete complete;
	const char *words; /* VR_COMPLETE_WORDS: space-separated */
	bool repeats;	   /* may be given more than once */
};
extern const struct vr_cliopt vr_cliopts[];
extern const size_t vr_ncliopts;
#define VR_CLIOPTS_MAX 32 /* vr_ncliopts at most: getopt's tables are sized by it */

/* Keys of the options without a short letter. */
enum {
	VR_OPT_DPI = 256,
	VR_OPT_STRICT,
	VR_OPT_SET,
	VR_OPT_CHECK,
	VR_OPT_INIT,
	VR_OPT_SCHEMA,
	VR_OPT_JUNIT,
	VR_OPT_DIAGNOSTICS,
	VR_OPT_FIGURES,
	VR_OPT_TIMINGS,
};

/* getopt_long's tables: longopts holds VR_CLIOPTS_MAX + 1 entries,
 * shortopts 2 * VR_CLIOPTS_MAX + 2 bytes (":" first, so that a missing value
 * is told apart from an unknown option). */
void vr_cliopts_getopt(struct option *longopts, char *shortopts);

/* The option an argument "--NAME" or "--NAME=VALUE" names as getopt_long
 * takes it: exactly, or by a prefix of one option alone; NULL otherwise.
 * *value: after '=' (NULL without one). */
const struct vr_cliopt *vr_cliopts_find(const char *arg, const char **value);

/* Whether the command line asks for --diagnostics json, read as
 * getopt_long will take it (abbreviated too, a short option's value
 * skipped), before the options' own errors are said. */
bool vr_cliopts_json_diagnostics(int argc, char **argv);

/* --help, whole. */
void vr_cliopts_usage(FILE *f);

/* vibreport(1)'s OPTIONS section (from .SH OPTIONS on), roff. */
void vr_cliopts_roff(FILE *f);

/* The completion scripts. */
void vr_cliopts_bash(FILE *f);
void vr_cliopts_zsh(FILE *f);
void vr_cliopts_fish(FILE *f);

#endif
