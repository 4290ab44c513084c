/* diag — the one status enum and the one diagnostic every stage reports through.
 *
 * Every fallible function returns an enum vr_status and, on failure, fills a
 * struct vr_diag with the location (file, 1-based line and column, 0 when not
 * known) and a message "what is wrong (what was expected)".  Only the first
 * error is kept: later ones are usually consequences of it.  Nothing here
 * prints; main.c formats the diagnostic and chooses the exit code.
 */
#ifndef VR_DIAG_H
#define VR_DIAG_H

#include <stddef.h>

enum vr_status {
	VR_OK = 0,
	VR_E_USAGE,     /* bad command line (EX_USAGE 64) */
	VR_E_DATA,      /* invalid case data (EX_DATAERR 65) */
	VR_E_NOINPUT,   /* cannot open an input file (EX_NOINPUT 66) */
	VR_E_INTERNAL,  /* a bug or a numerical failure we did not expect (EX_SOFTWARE 70) */
	VR_E_CANTCREAT, /* cannot create an output file or folder (EX_CANTCREAT 73) */
	VR_E_IO,        /* read or write failed midway (EX_IOERR 74) */
	VR_E_NOMEM,     /* out of memory (EX_SOFTWARE 70) */
	VR_E_STRICT,    /* outputs written, but a reference value mismatched (exit 1) */
};

struct vr_diag {
	enum vr_status status; /* VR_OK until the first error */
	char file[512];        /* path as given, "" when not about a file */
	size_t line;           /* 1-based, 0 = unknown */
	size_t col;            /* 1-based, 0 = unknown */
	char msg[768];         /* "what is wrong (what was expected)" */
	int warnings;          /* count of warnings emitted through vr_warn */
};

/* Short name of a status, like strerror. Never NULL. */
const char *vr_strerror(enum vr_status s);

/* The sysexits code main() returns for a status. */
int vr_exit_code(enum vr_status s);

/* Record an error unless one is already recorded; returns the status that is
 * now recorded (so `return vr_fail(d, ...)` propagates the first error).
 * d may be NULL (the error is then only returned). file may be NULL. */
enum vr_status vr_fail(struct vr_diag *d, enum vr_status s, const char *file,
		       size_t line, size_t col, const char *fmt, ...)
	__attribute__((format(printf, 6, 7)));

/* Warnings go to a callback so library code never prints; main installs one
 * that writes "FILE:LINE:COL: warning: ..." to stderr.  NULL = silent. */
typedef void (*vr_warn_fn)(const char *file, size_t line, size_t col, const char *msg);
void vr_warn_set_handler(vr_warn_fn fn);
void vr_warn(struct vr_diag *d, const char *file, size_t line, size_t col,
	     const char *fmt, ...) __attribute__((format(printf, 5, 6)));

#endif
