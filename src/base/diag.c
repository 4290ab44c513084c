/* diag — status names, exit codes and the single place errors are recorded.
 * Put a breakpoint on vr_fail to catch every error at its origin. */
#include "diag.h"
#include "format.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
	const char *name; /* what vr_strerror prints */
	int exit_code;	  /* sysexits.h value */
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

/* A text cut to fit size bytes ends in "…", on a whole character. */
static void mark_cut(char *buf, size_t size)
{
	size_t at = size - 4; /* room for the three bytes of "…" and the NUL */
	while (at > 0 && ((unsigned char)buf[at] & 0xc0) == 0x80)
		at--; /* not inside a character */
	memcpy(buf + at, "\u2026", 4);
}

/* The closing parenthesised part of msg (balanced, after a space), the
 * "(expected ...)" every error ends in, into hint without its parentheses. */
static void hint_of(const char *msg, char *hint, size_t size)
{
	size_t n = strlen(msg), depth = 0;
	hint[0] = 0;
	for (size_t i = n; n > 1 && msg[n - 1] == ')' && i-- > 0;) {
		depth += msg[i] == ')';
		depth -= msg[i] == '(';
		if (depth == 0 && i > 0 && msg[i - 1] == ' ') {
			snprintf(hint, size, "%.*s", (int)(n - i - 2), msg + i + 1);
			return;
		}
	}
}

enum vr_status vr_fail(struct vr_diag *d, enum vr_status s, const char *file, size_t line, size_t col, const char *fmt,
		       ...)
{
	if (!d)
		return s;
	if (d->status != VR_OK)
		return d->status;
	d->status = s;
	int n = snprintf(d->file, sizeof d->file, "%s", file ? file : "");
	if (n >= (int)sizeof d->file)
		mark_cut(d->file, sizeof d->file);
	d->line = line;
	d->col = col;
	va_list ap;
	va_start(ap, fmt);
	n = vsnprintf(d->msg, sizeof d->msg, fmt, ap);
	va_end(ap);
	if (n >= (int)sizeof d->msg)
		mark_cut(d->msg, sizeof d->msg);
	hint_of(d->msg, d->hint, sizeof d->hint);
	return s;
}

void vr_warn(struct vr_diag *d, const char *file, size_t line, size_t col, const char *fmt, ...)
{
	if (!d)
		return;
	char msg[768];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (d->nwarn == d->capwarn) {
		size_t cap = d->capwarn ? 2 * d->capwarn : 8;
		struct vr_warning *w = realloc(d->warn, cap * sizeof *w);
		if (!w) {
			d->warn_failed = true;
			return;
		}
		d->warn = w;
		d->capwarn = cap;
	}
	struct vr_warning *w = &d->warn[d->nwarn];
	*w = (struct vr_warning){file ? strdup(file) : NULL, line, col, strdup(msg)};
	if (!w->msg || (file && !w->file)) {
		free(w->file);
		free(w->msg);
		d->warn_failed = true;
		return;
	}
	d->nwarn++;
}

void vr_diag_clear_error(struct vr_diag *d)
{
	d->status = VR_OK;
	d->file[0] = d->msg[0] = d->hint[0] = 0;
	d->line = d->col = 0;
}

void vr_diag_free(struct vr_diag *d)
{
	if (!d)
		return;
	for (size_t i = 0; i < d->nwarn; i++) {
		free(d->warn[i].file);
		free(d->warn[i].msg);
	}
	free(d->warn);
	d->warn = NULL;
	d->nwarn = d->capwarn = 0;
}

/* s with what a terminal would act on escaped: C0 controls and DEL as
 * \xNN, the bidi overrides and isolates (U+202A-202E, U+2066-2069) as
 * \u{NNNN}, so a case file's text cannot recolour or reorder the line. */
void vr_diag_put_safe(FILE *f, const char *s)
{
	while (*s) {
		size_t len;
		unsigned cp = vr_format_control(s, &len);
		if (!cp)
			fputc(*s, f);
		else if (cp < 0xa0)
			fprintf(f, "\\x%02x", cp);
		else
			fprintf(f, "\\u{%04x}", cp);
		s += len ? len : 1;
	}
}

/* A diagnostic as a JSON object: the message without its closing
 * " (hint)", and the hint. */
static void put_json(FILE *f, const char *file, size_t line, size_t col, const char *kind, const char *msg,
		     const char *hint)
{
	hint = hint ? hint : "";
	size_t n = strlen(msg), h = strlen(hint);
	if (*hint && n >= h + 3 && msg[n - 1] == ')' && !strncmp(msg + n - h - 1, hint, h) &&
	    !strncmp(msg + n - h - 3, " (", 2))
		n -= h + 3;
	char *what = strndup(msg, n);
	if (!what)
		return;
	fputs("{\"file\": ", f);
	if (file && *file)
		vr_format_json_string(f, file);
	else
		fputs("null", f);
	if (file && *file && line)
		fprintf(f, ", \"line\": %zu, \"column\": %zu", line, col);
	else
		fputs(", \"line\": null, \"column\": null", f);
	fprintf(f, ", \"severity\": \"%s\", \"message\": ", kind);
	vr_format_json_string(f, what);
	free(what);
	fputs(", \"hint\": ", f);
	if (*hint)
		vr_format_json_string(f, hint);
	else
		fputs("null", f);
	fputc('}', f);
}

char *vr_diag_line(bool json, const char *file, size_t line, size_t col, const char *kind, const char *msg,
		   const char *hint)
{
	char *buf = NULL;
	size_t size = 0;
	FILE *f = open_memstream(&buf, &size);
	if (!f)
		return NULL;
	if (json) {
		put_json(f, file, line, col, kind, msg, hint);
	} else {
		vr_diag_put_safe(f, file && *file ? file : "vibreport");
		if (file && *file && line)
			fprintf(f, ":%zu:%zu", line, col);
		fprintf(f, ": %s: ", kind);
		vr_diag_put_safe(f, msg);
	}
	fputc('\n', f);
	if (fclose(f)) {
		free(buf);
		return NULL;
	}
	return buf;
}
