/* diag — status names, exit codes and the single place errors are recorded.
 * Put a breakpoint on vr_fail to catch every error at its origin. */
#include "diag.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const struct {
	const char *name; /* what vr_strerror prints */
	int exit_code;    /* sysexits.h value */
} status_table[] = {
	[VR_OK] = {"ok", 0},
	[VR_E_USAGE] = {"usage error", 64},
	[VR_E_DATA] = {"invalid case data", 65},
	[VR_E_NOINPUT] = {"cannot open input", 66},
	[VR_E_INTERNAL] = {"internal error", 70},
	[VR_E_CANTCREAT] = {"cannot create output", 73},
	[VR_E_IO] = {"input/output error", 74},
	[VR_E_NOMEM] = {"out of memory", 70},
	[VR_E_STRICT] = {"reference mismatch", 1},
};

const char *vr_strerror(enum vr_status s)
{
	if ((size_t)s >= sizeof status_table / sizeof status_table[0])
		return "unknown status";
	return status_table[s].name;
}

int vr_exit_code(enum vr_status s)
{
	if ((size_t)s >= sizeof status_table / sizeof status_table[0])
		return 70;
	return status_table[s].exit_code;
}

enum vr_status vr_fail(struct vr_diag *d, enum vr_status s, const char *file,
		       size_t line, size_t col, const char *fmt, ...)
{
	if (!d)
		return s;
	if (d->status != VR_OK)
		return d->status;
	d->status = s;
	snprintf(d->file, sizeof d->file, "%s", file ? file : "");
	d->line = line;
	d->col = col;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(d->msg, sizeof d->msg, fmt, ap);
	va_end(ap);
	return s;
}

static vr_warn_fn warn_handler;

void vr_warn_set_handler(vr_warn_fn fn)
{
	warn_handler = fn;
}

void vr_warn(struct vr_diag *d, const char *file, size_t line, size_t col,
	     const char *fmt, ...)
{
	char msg[768];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (d)
		d->warnings++;
	if (warn_handler)
		warn_handler(file, line, col, msg);
}
