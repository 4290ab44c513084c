/* junit — see junit.h.  The words of a check are the report's: a check
 * above round-off "larger than round-off: inspect the model". */
#include "junit.h"

#include <math.h>
#include <string.h>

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
		else if ((*p < 0x20 || *p == 0x7f) || n == 0)
			fputs("\xef\xbf\xbd", f); /* not allowed in XML 1.0, or not UTF-8 */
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
	char msg[1400];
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
