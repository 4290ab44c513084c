/* doc — the arena, blocks and table layout; see doc.h. */
#include "doc.h"

#include <glib.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "format.h"

void *vr_doc_alloc(struct vr_arena *a, size_t size)
{
	size = (size + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	if (!a->head || a->head->size - a->head->used < size) {
		size_t cs = size > 65536 ? size : 65536;
		struct vr_chunk *c = malloc(sizeof *c + cs);
		if (!c) {
			a->failed = true;
			return NULL;
		}
		c->next = a->head;
		c->used = 0;
		c->size = cs;
		a->head = c;
	}
	void *p = (char *)a->head->data + a->head->used;
	a->head->used += size;
	memset(p, 0, size);
	return p;
}

char *vr_doc_str(struct vr_arena *a, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int len = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	char *s = len >= 0 ? vr_doc_alloc(a, (size_t)len + 1) : NULL;
	if (!s)
		return "";
	va_start(ap, fmt);
	vsnprintf(s, (size_t)len + 1, fmt, ap);
	va_end(ap);
	return s;
}

void vr_doc_arena_free(struct vr_arena *a)
{
	for (struct vr_chunk *c = a->head, *n; c; c = n) {
		n = c->next;
		free(c);
	}
	a->head = NULL;
}

char *vr_doc_num(struct vr_arena *a, double v, int sig)
{
	char b[64];
	vr_format_num(b, sizeof b, v, 0, sig);
	return vr_doc_str(a, "%s", b);
}

char *vr_doc_esc(struct vr_arena *a, const char *s)
{
	size_t size = 5 * strlen(s) + 1; /* the longest escape, "&amp;", per byte */
	char *b = vr_doc_alloc(a, size);
	if (b)
		vr_format_escape(b, size, s);
	return b ? b : "";
}

struct vr_block *vr_doc_add(struct vr_doc *d)
{
	if (d->nb == d->capb) {
		size_t cap = d->capb ? 2 * d->capb : 64;
		struct vr_block *nb = vr_doc_alloc(&d->a, cap * sizeof *nb);
		if (!nb)
			return NULL;
		if (d->b)
			memcpy(nb, d->b, d->nb * sizeof *nb);
		d->b = nb;
		d->capb = cap;
	}
	struct vr_block *b = &d->b[d->nb++];
	memset(b, 0, sizeof *b);
	return b;
}

void vr_doc_text(struct vr_doc *d, const char *markup, double size, bool bold, double before)
{
	struct vr_block *b = vr_doc_add(d);
	if (!b)
		return;
	b->kind = B_TEXT;
	b->markup = vr_doc_str(&d->a, "%s", markup);
	b->size = size;
	b->bold = bold;
	b->before = before;
}

void vr_doc_heading(struct vr_doc *d, const char *markup, double size)
{
	const char *p = markup;
	while ((*p >= '0' && *p <= '9') || *p == '.')
		p++;
	if (p > markup && *p == ' ')
		while (*p == ' ')
			p++;
	else
		p = markup;
	char *text = vr_doc_str(&d->a, "%d  %s", ++d->nsec, p);
	vr_doc_text(d, text, size, true, 14);
	if (!d->nb || !text)
		return;
	d->b[d->nb - 1].keep_next = true;
	d->b[d->nb - 1].outline = text;
}

void vr_doc_measure_table(cairo_t *cr, const struct vr_fonts *f, struct vr_table *t, double maxw)
{
	double lh;
	vr_plot_text_size(cr, f, f->small, false, 0, "Ag", NULL, &lh);
	t->rowh = lh + 4;
	t->width = 0;
	/* tables repeat their cells ("ok", "not comparable [2]", "—"): measure each
	 * distinct text once */
	GHashTable *seen = g_hash_table_new_full(g_str_hash, g_str_equal, g_free, g_free);
	for (size_t j = 0; j < t->cols; j++) {
		t->w[j] = 0;
		for (size_t i = 0; i < t->rows; i++) {
			char *key = g_strconcat(i == 0 ? "b" : "r", CELL(t, i, j), NULL);
			double *hit = g_hash_table_lookup(seen, key), w;
			if (hit) {
				w = *hit;
				g_free(key);
			} else {
				vr_plot_text_size(cr, f, f->small, i == 0, 0, CELL(t, i, j), &w, NULL);
				double *v = g_new(double, 1);
				*v = w;
				g_hash_table_insert(seen, key, v);
			}
			t->w[j] = fmax(t->w[j], w);
		}
		t->w[j] += 12;
		t->width += t->w[j];
	}
	g_hash_table_destroy(seen);
	t->scale = 1;
	t->pad = 12;
	if (t->width > maxw) { /* tighten the padding first */
		t->pad = fmax(4, 12 - (t->width - maxw) / (double)t->cols);
		t->width = 0;
		for (size_t j = 0; j < t->cols; j++) {
			t->w[j] -= 12 - t->pad;
			t->width += t->w[j];
		}
	}
	if (t->width > maxw) /* then shrink it as a whole */
		t->scale = vr_plot_shrink(maxw / t->width);
}

double vr_doc_rows_h(const struct vr_table *t, size_t rows)
{
	return (t->rowh * (double)rows + 4) * t->scale;
}

void vr_doc_draw_table(cairo_t *cr, const struct vr_fonts *f, const struct vr_table *t, double x0, double y0,
		       size_t row0, size_t row1, const char *title, bool continued)
{
	double y = y0, maxw = t->width;
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	char head[400];
	snprintf(head, sizeof head, "%s%s", title, continued ? " (continued)" : "");
	vr_plot_text(cr, f, f->small, true, x0, y, VR_LEFT, VR_TOP, 0, head);
	double th;
	vr_plot_text_size(cr, f, f->small, true, 0, head, NULL, &th);
	y += th + 3;
	cairo_set_line_width(cr, 0.8);
	cairo_move_to(cr, x0, y);
	cairo_line_to(cr, x0 + maxw, y);
	cairo_stroke(cr);
	for (size_t pass = 0; pass < 2; pass++) {
		size_t from = pass ? row0 : 0, to = pass ? row1 : 1;
		for (size_t i = from; i < to; i++) {
			double x = x0;
			if (pass && (i - row0) % 2 == 1) {
				cairo_set_source_rgb(cr, 0.955, 0.955, 0.955);
				cairo_rectangle(cr, x0, y, maxw, t->rowh);
				cairo_fill(cr);
			}
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			for (size_t j = 0; j < t->cols; j++) {
				double cx = t->align[j] == VR_LEFT    ? x + t->pad / 2
					    : t->align[j] == VR_RIGHT ? x + t->w[j] - t->pad / 2
								      : x + t->w[j] / 2;
				vr_plot_text(cr, f, f->small, i == 0, cx, y + t->rowh / 2, t->align[j], VR_MIDDLE, 0,
					     CELL(t, i, j));
				x += t->w[j];
			}
			y += t->rowh;
		}
		if (!pass) {
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			cairo_set_line_width(cr, 0.5);
			cairo_move_to(cr, x0, y);
			cairo_line_to(cr, x0 + maxw, y);
			cairo_stroke(cr);
		}
	}
	cairo_set_line_width(cr, 0.8);
	cairo_move_to(cr, x0, y);
	cairo_line_to(cr, x0 + maxw, y);
	cairo_stroke(cr);
	if (t->note && row1 == t->rows) {
		cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
		vr_plot_text(cr, f, f->small, false, x0, y + 3, VR_LEFT, VR_TOP, fmax(maxw, 400), t->note);
	}
}

double vr_doc_title_h(cairo_t *cr, const struct vr_fonts *f)
{
	double th;
	vr_plot_text_size(cr, f, f->small, true, 0, "Ag", NULL, &th);
	return th + 3;
}

double vr_doc_note_h(cairo_t *cr, const struct vr_fonts *f, const struct vr_table *t)
{
	double h = 0;
	if (t->note)
		vr_plot_text_size(cr, f, f->small, false, fmax(t->width, 400), t->note, NULL, &h);
	return t->note ? h + 4 : 0;
}

struct vr_table *vr_doc_table_new(struct vr_arena *a, size_t rows, size_t cols)
{
	struct vr_table *t = vr_doc_alloc(a, sizeof *t);
	if (!t)
		return NULL;
	t->rows = rows;
	t->cols = cols;
	t->cell = vr_doc_alloc(a, rows * cols * sizeof *t->cell);
	t->align = vr_doc_alloc(a, cols * sizeof *t->align);
	t->w = vr_doc_alloc(a, cols * sizeof *t->w);
	if (!t->cell || !t->align || !t->w)
		return NULL;
	for (size_t i = 0; i < rows * cols; i++)
		t->cell[i] = "";
	for (size_t j = 1; j < cols; j++)
		t->align[j] = VR_RIGHT;
	return t;
}

void vr_doc_table_header(struct vr_table *t, const char *const *titles)
{
	for (size_t j = 0; j < t->cols; j++)
		CELL(t, 0, j) = (char *)titles[j];
}
