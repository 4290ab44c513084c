/* diag — the one status enum and the one diagnostic every stage reports through.
 *
 * Every fallible function returns an enum vr_status and, on failure, fills a
 * struct vr_diag with the location (file, 1-based line and column, 0 when not
 * known) and a message "what is wrong (what was expected)".  Only the first
 * error is kept: later ones are usually consequences of it.  Warnings are
 * kept in the same struct, in order, so two cases can run in one process
 * without sharing anything.  Nothing here prints; main.c formats the
 * diagnostics and chooses the exit code.
 */
#ifndef VR_DIAG_H
#define VR_DIAG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

enum vr_status {
	VR_OK = 0,
	VR_E_USAGE,	/* bad command line (EX_USAGE 64) */
	VR_E_DATA,	/* invalid case data (EX_DATAERR 65) */
	VR_E_NOINPUT,	/* cannot open an input file (EX_NOINPUT 66) */
	VR_E_INTERNAL,	/* a bug or a numerical failure we did not expect (EX_SOFTWARE 70) */
	VR_E_CANTCREAT, /* cannot create an output file or folder (EX_CANTCREAT 73) */
	VR_E_IO,	/* read or write failed midway (EX_IOERR 74) */
	VR_E_NOMEM,	/* out of memory (EX_SOFTWARE 70) */
	VR_E_STRICT,	/* outputs written, but a reference value mismatched (exit 1) */
};

/* A warning: the run goes on, the caller shows it (terminal, report). */
struct vr_warning {
	char *file;	  /* path, or NULL when not about a file */
	size_t line, col; /* 1-based, 0 = unknown */
	char *msg;	  /* "what is odd: what it means" */
};

struct vr_diag {
	enum vr_status status;	 /* VR_OK until the first error */
	char file[4096];	 /* path as given, "" when not about a file; a longer one ends in "…" */
	size_t line;		 /* 1-based, 0 = unknown */
	size_t col;		 /* 1-based, 0 = unknown */
	char msg[1024];		 /* "what is wrong (what was expected)"; a longer one ends in "…" */
	char hint[1024];	 /* what was expected: msg's closing parenthesised part, "" without one */
	struct vr_warning *warn; /* nwarn warnings in the order given, owned (vr_diag_free) */
	size_t nwarn, capwarn;
	bool warn_failed; /* a warning could not be kept (out of memory) */
};

/* Short name of a status, like strerror. Never NULL. */
const char *vr_strerror(enum vr_status s);

/* The sysexits code main() returns for a status. */
int vr_exit_code(enum vr_status s);

/* Record an error unless one is already recorded; returns the status that is
 * now recorded (so `return vr_fail(d, ...)` propagates the first error).
 * d may be NULL (the error is then only returned). file may be NULL.  Every
 * message ends in what was expected, in parentheses, as the GCC form has
 * it: that part is also kept apart as d->hint, for the JSON diagnostics. */
enum vr_status vr_fail(struct vr_diag *d, enum vr_status s, const char *file, size_t line, size_t col, const char *fmt,
		       ...) __attribute__((format(printf, 6, 7)));

/* Keep a warning in d (d may be NULL: dropped); library code never prints,
 * main shows d->warn after the run.  file may be NULL. */
void vr_warn(struct vr_diag *d, const char *file, size_t line, size_t col, const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));

/* Forget the recorded error, keeping the warnings: an error that the caller
 * turns into a warning (an analysis left out). */
void vr_diag_clear_error(struct vr_diag *d);

/* Free the warnings; d itself belongs to the caller.  NULL is a no-op. */
void vr_diag_free(struct vr_diag *d);

/* s with what a terminal would act on escaped: C0 and C1 controls and
 * DEL as \\xNN, the bidi overrides and isolates as \\u{NNNN}, so that a
 * case file's text cannot recolour or reorder a line (diagnostics, and
 * the summary lines of stdout). */
void vr_diag_put_safe(FILE *f, const char *s);

/* One diagnostic as the line printed for it, newline included (malloc'd;
 * NULL without memory): FILE:LINE:COL: KIND: message with every part's
 * terminal controls and bidi overrides escaped, or (json) one JSON object
 * {file, line, column, severity, message, hint}: hint NULL or "" is none,
 * and the message is msg less its closing " (hint)". */
char *vr_diag_line(bool json, const char *file, size_t line, size_t col, const char *kind, const char *msg,
		   const char *hint);

#endif
