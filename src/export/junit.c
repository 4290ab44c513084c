/* junit — see junit.h.  The words of a check are the report's: a check
 * above round-off "larger than round-off: inspect the model". */
#include "junit.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "format.h"
#include "modal.h"
#include "model.h"
#include "quantity.h"
#include "reference.h"
#include "refnote.h"
#include "response.h"

void vr_junit_attr(FILE *f, const char *s)
{
	fputc('"', f);
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		size_t n = *p < 0x80 ? 1 : vr_format_utf8_len((const char *)p);
		if (*p == '&')
			fputs("&amp;", f);
		else if (*p == '<')
			fputs("&lt;", f);
		else if (*p == '>')
			fputs("&gt;", f);
		else if (*p == '"')
			fputs("&quot;", f);
		else if (*p == '\t' || *p == '\n')
			fprintf(f, "&#%d;", *p);
		else if ((*p < 0x20 || *p == 0x7f) || n == 0 ||
			 (n == 3 && p[0] == 0xef && p[1] == 0xbf && p[2] >= 0xbe))
			fputs("\xef\xbf\xbd", f); /* not XML 1.0's Char (U+FFFE, U+FFFF: noncharacters), or not UTF-8 */
		else {
			fwrite(p, 1, n, f);
			p += n - 1;
		}
	}
	fputc('"', f);
}

/* One reference row: its name, and for a mismatch or a row that cannot be
 * compared its note (or the numbers when the row has none). */
static void ref_case(FILE *f, const struct vr_case *c, const struct vr_ref_row *w)
{
	char name[160], note[1024];
	snprintf(name, sizeof name, "%s %s", vr_quantity_name(w->quantity), w->item);
	fputs("    <testcase classname=\"reference\" name=", f);
	vr_junit_attr(f, name);
	if (w->status == VR_REF_OK) {
		fputs("/>\n", f);
		return;
	}
	if (!vr_refnote(c, w, note, sizeof note))
		snprintf(note, sizeof note,
			 "expected %.10g, computed %.10g: relative error %.3g above the tolerance %.3g", w->expected,
			 w->computed, w->rel_error, w->tolerance);
	fputs(">\n      ", f);
	fputs(w->status == VR_REF_MISMATCH ? "<failure type=\"mismatch\" message=" : "<skipped message=", f);
	vr_junit_attr(f, note);
	fputs("/>\n    </testcase>\n", f);
}

/* One numerical check against round-off (1e-10), or the mass matrix's
 * condition against VR_ILL_CONDITIONED. */
static void check_case(FILE *f, const char *name, double v, double limit, const char *why)
{
	char msg[200];
	fputs("    <testcase classname=\"checks\" name=", f);
	vr_junit_attr(f, name);
	if (v <= limit) {
		fputs("/>\n", f);
		return;
	}
	snprintf(msg, sizeof msg, "%.3g, above %.3g: %s", v, limit, why);
	fputs(">\n      <failure type=\"check\" message=", f);
	vr_junit_attr(f, msg);
	fputs("/>\n    </testcase>\n", f);
}

void vr_junit_suite(FILE *f, const struct vr_results *r, double seconds)
{
	const struct vr_modal *m = r->modes;
	const struct vr_ref_result *ref = r->ref;
	size_t nref = ref ? ref->nrows : 0;
	bool steady = r->h && !r->model->physical_damping; /* with dashpots the two ways differ by design */
	double v[5] = {m->orthonormality, m->residual, r->model->symmetry, r->model->mass_condition,
		       steady ? r->h->modal_difference : 0};
	double lim[5] = {1e-10, 1e-10, 1e-10, VR_ILL_CONDITIONED, 1e-10};
	size_t nchk = steady ? 5 : 4, failed = 0;
	for (size_t i = 0; i < nchk; i++)
		failed += v[i] > lim[i];
	fputs("  <testsuite name=", f);
	vr_junit_attr(f, r->c->path);
	fprintf(f, " tests=\"%zu\" failures=\"%zu\" errors=\"0\" skipped=\"%zu\" time=\"%.3f\">\n", nref + nchk,
		(ref ? ref->count[VR_REF_MISMATCH] : 0) + failed, ref ? ref->count[VR_REF_NOT_COMPARABLE] : 0, seconds);
	for (size_t i = 0; i < nref; i++)
		ref_case(f, r->c, &ref->rows[i]);
	static const char *const names[5] = {"M-orthonormality max|Phi^T M Phi - I|",
					     "eigen residual |K phi - w^2 M phi| (relative)",
					     "input symmetry defect (relative)", "mass matrix condition number",
					     "modal superposition against the direct solve"};
	for (size_t i = 0; i < nchk; i++)
		check_case(f, names[i], v[i], lim[i],
			   i == 3 ? "ill-conditioned: digits are lost" : "larger than round-off: inspect the model");
	fputs("  </testsuite>\n", f);
}

void vr_junit_error(FILE *f, const char *path, const struct vr_diag *d)
{
	char msg[sizeof d->file + sizeof d->msg + 64];
	if (d->file[0] && d->line)
		snprintf(msg, sizeof msg, "%s:%zu:%zu: error: %s", d->file, d->line, d->col, d->msg);
	else
		snprintf(msg, sizeof msg, "%s: error: %s", d->file[0] ? d->file : path, d->msg);
	fputs("  <testsuite name=", f);
	vr_junit_attr(f, path);
	fputs(" tests=\"1\" failures=\"0\" errors=\"1\" skipped=\"0\" time=\"0\">\n"
	      "    <testcase classname=\"vibreport\" name=\"run\">\n      <error type=",
	      f);
	vr_junit_attr(f, vr_strerror(d->status));
	fputs(" message=", f);
	vr_junit_attr(f, msg);
	fputs("/>\n    </testcase>\n  </testsuite>\n", f);
}

enum vr_status vr_junit_begin(const char *file, char *const *cases, size_t ncases, struct vr_junit_batch *b,
			      struct vr_diag *d)
{
	struct stat js, cs;
	b->file = file;
	b->dir[0] = b->tmp[0] = 0;
	b->ncases = ncases;
	for (size_t i = 0; stat(file, &js) == 0 && i < ncases; i++)
		if (stat(cases[i], &cs) == 0 && cs.st_dev == js.st_dev && cs.st_ino == js.st_ino)
			return vr_fail(d, VR_E_USAGE, file, 0, 0,
				       "--junit names the case file %s (expected a file of its own for the results)",
				       cases[i]);
	if ((size_t)snprintf(b->dir, sizeof b->dir, "%s.XXXXXX", file) >= sizeof b->dir || !mkdtemp(b->dir)) {
		int e = errno;
		b->dir[0] = 0;
		return vr_fail(d, VR_E_CANTCREAT, file, 0, 0,
			       "cannot write the JUnit file: %s (expected a folder one "
			       "can write)",
			       strerror(e));
	}
	return VR_OK;
}

void vr_junit_on_signal(const struct vr_junit_batch *b)
{
	char path[sizeof b->dir + 24];
	size_t len = strlen(b->dir);
	if (!len || len + 23 > sizeof path)
		return;
	memcpy(path, b->dir, len);
	path[len] = '/';
	for (size_t i = 0; i < b->ncases; i++) { /* "DIR/<i>", written by hand: no snprintf in a handler */
		char digits[21];
		size_t n = 0, v = i;
		do
			digits[n++] = (char)('0' + v % 10);
		while ((v /= 10) && n < sizeof digits);
		for (size_t k = 0; k < n; k++)
			path[len + 1 + k] = digits[n - 1 - k];
		path[len + 1 + n] = 0;
		unlink(path);
	}
	if (b->tmp[0])
		unlink(b->tmp);
	rmdir(b->dir);
}

void vr_junit_part(const struct vr_junit_batch *b, size_t index, char *buf, size_t size)
{
	snprintf(buf, size, "%s/%zu", b->dir, index);
}

enum vr_status vr_junit_end(struct vr_junit_batch *b, char *const *cases, size_t ncases, struct vr_diag *d)
{
	char part[4300], buf[8192], *tmp = b->tmp;
	snprintf(tmp, sizeof b->tmp, "%s/junit.XXXXXX", b->dir);
	int fd = mkstemp(tmp);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
	if (fd >= 0 && !f)
		close(fd);
	if (f)
		fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"vibreport\">\n", f);
	for (size_t i = 0; i < ncases; i++) {
		vr_junit_part(b, i, part, sizeof part);
		FILE *p = fopen(part, "r");
		size_t n;
		while (f && p && (n = fread(buf, 1, sizeof buf, p)) > 0)
			fwrite(buf, 1, n, f);
		if (f && !p) {
			struct vr_diag e = {.status = VR_E_INTERNAL};
			snprintf(e.msg, sizeof e.msg, "the run ended without a result (expected it to finish)");
			vr_junit_error(f, cases[i], &e);
		}
		if (p)
			fclose(p);
		unlink(part);
	}
	if (f)
		fputs("</testsuites>\n", f);
	enum vr_status s = VR_OK;
	bool made = f != NULL, written = made && !(ferror(f) | fclose(f));
	if (!written || rename(tmp, b->file)) /* a write that failed midway (a full disk) is I/O */
		s = vr_fail(d, made && !written ? VR_E_IO : VR_E_CANTCREAT, b->file, 0, 0,
			    "cannot write the JUnit file: %s (expected a folder one can write)", strerror(errno));
	unlink(tmp);
	rmdir(b->dir);
	return s;
}
