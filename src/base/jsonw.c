/* jsonw — the indented JSON writer; see jsonw.h. */
#include "jsonw.h"
#include "format.h"

#include <math.h>

void vr_jsonw_indent(struct vr_jsonw *w)
{
	fputc('\n', w->f);
	for (int i = 0; i < w->depth; i++)
		fputs("  ", w->f);
}

void vr_jsonw_member(struct vr_jsonw *w, const char *key, bool newline)
{
	if (!w->first[w->depth])
		fputc(',', w->f);
	w->first[w->depth] = false;
	if (newline)
		vr_jsonw_indent(w);
	else if (!w->first[w->depth])
		fputc(' ', w->f);
	if (key) {
		vr_format_json_string(w->f, key);
		fputs(": ", w->f);
	}
}

void vr_jsonw_open(struct vr_jsonw *w, const char *key, char c)
{
	if (w->depth > 0)
		vr_jsonw_member(w, key, true);
	fputc(c, w->f);
	w->depth++;
	w->first[w->depth] = true;
}

void vr_jsonw_close(struct vr_jsonw *w, char c, bool newline)
{
	w->depth--;
	if (newline)
		vr_jsonw_indent(w);
	fputc(c, w->f);
}

void vr_jsonw_num_raw(struct vr_jsonw *w, const char *key, double v)
{
	if (!isfinite(v)) {
		if (!w->bad)
			w->bad = key ? key : "(array entry)";
		fputs("null", w->f);
		return;
	}
	if (v == 0)
		v = 0; /* no "-0" */
	char buf[32];
	fwrite(buf, 1, vr_format_shortest(buf, v), w->f);
}

void vr_jsonw_num(struct vr_jsonw *w, const char *key, double v)
{
	vr_jsonw_member(w, key, true);
	vr_jsonw_num_raw(w, key, v);
}

void vr_jsonw_integer(struct vr_jsonw *w, const char *key, size_t v)
{
	vr_jsonw_member(w, key, true);
	fprintf(w->f, "%zu", v);
}

void vr_jsonw_text(struct vr_jsonw *w, const char *key, const char *s)
{
	vr_jsonw_member(w, key, true);
	if (s)
		vr_format_json_string(w->f, s);
	else
		fputs("null", w->f);
}

void vr_jsonw_nums(struct vr_jsonw *w, const char *key, const double *x, size_t n, size_t stride)
{
	vr_jsonw_member(w, key, true);
	fputc('[', w->f);
	for (size_t i = 0; i < n; i++) {
		if (i)
			fputs(", ", w->f);
		vr_jsonw_num_raw(w, key, x[i * stride]);
	}
	fputc(']', w->f);
}

void vr_jsonw_strs(struct vr_jsonw *w, const char *key, const char *const *s, size_t n)
{
	vr_jsonw_member(w, key, true);
	fputc('[', w->f);
	for (size_t i = 0; i < n; i++) {
		if (i)
			fputs(", ", w->f);
		vr_format_json_string(w->f, s[i]);
	}
	fputc(']', w->f);
}
