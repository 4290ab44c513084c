/* report — pages: the document built from the template's sections,
 * paginated, drawn onto PDF pages; the standalone figures as SVG and PNG.
 * See report.h for the contract. */
#include "report.h"
#include "threads.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <glib.h>
#include <pango/pango.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "doc.h"
#include "format.h"
#include "tables.h"
#include "template.h"
#include "text.h"

/* The SHA-256 of the bytes the case was parsed from, not of the file read
 * again: a pipe or a file changed since gives no second read. */
static void sha256_case(const struct vr_case *c, char out[65])
{
	char *hex = g_compute_checksum_for_data(G_CHECKSUM_SHA256, c->bytes, c->nbytes);
	snprintf(out, 65, "%s", hex ? hex : "");
	g_free(hex);
}

/* A figure section's block, sized for the page; none when its analysis
 * did not run.  A caption is text of the template's: its placeholders
 * filled in. */
static enum vr_status figure_block(struct vr_doc *d, cairo_t *cr, const struct vr_template *t,
				   const struct vr_section *se, const struct vr_results *r, struct vr_diag *dg)
{
	const struct vr_figure *fig = vr_figure_find(se->name);
	char buf[8192], title[200];
	enum vr_status s;
	if (fig->available && !fig->available(r))
		return VR_OK; /* that analysis did not run: nothing to show */
	if (se->caption && (s = vr_text_expand(se->caption, r, buf, sizeof buf, t->path, se->line, se->col, dg)))
		return s;
	struct vr_block *b = vr_doc_add(d);
	if (!b)
		return VR_OK; /* the arena's failure is said once, at the end */
	b->kind = B_FIGURE;
	b->fig = fig;
	b->fig_h = fmin(fig->height(cr, &t->fonts, r, t->pw - t->ml - t->mr), t->ph - t->mt - t->mb - 40);
	b->caption = vr_doc_str(&d->a, "<b>Figure %d.</b> %s", ++d->nfig,
				se->caption ? buf : vr_figure_title(fig, r, title, sizeof title));
	b->before = 8;
	return VR_OK;
}

/* What one section adds to the document: nothing at all when what it
 * shows was not computed (a figure or table of an analysis left out). */
static enum vr_status section(struct vr_doc *d, cairo_t *cr, const struct vr_template *t, const struct vr_section *se,
			      const struct vr_results *r, const struct vr_report_opts *o, struct vr_diag *dg)
{
	const struct vr_fonts *f = &t->fonts;
	double cw = t->pw - t->ml - t->mr;
	char buf[8192];
	enum vr_status s;
	struct vr_block *b;
	switch (se->kind) {
	case S_TITLE:
		vr_text_front(d, r, o, f);
		break;
	case S_HEADING: /* held by build until something follows it */
		break;
	case S_PARAGRAPH:
		if ((s = vr_text_expand(se->text, r, buf, sizeof buf, t->path, se->line, se->col, dg)))
			return s;
		vr_doc_text(d, buf, f->body, false, 5);
		break;
	case S_FIGURE:
		return figure_block(d, cr, t, se, r, dg);
	case S_TABLE:
		if (se->caption &&
		    (s = vr_text_expand(se->caption, r, buf, sizeof buf, t->path, se->line, se->col, dg)))
			return s;
		for (size_t which = 0; which < 3; which++) {
			struct vr_table *tb = vr_table_make(&d->a, se->name, r, which);
			if (!tb)
				continue;
			if (!(b = vr_doc_add(d)))
				break;
			b->kind = B_TABLE;
			b->tab = tb;
			b->caption = vr_doc_str(&d->a, "Table %d. %s", ++d->ntab,
						se->caption && which == 0 ? vr_doc_str(&d->a, "%s", buf) : tb->title);
			b->before = 8;
			vr_doc_measure_table(cr, f, tb, cw);
		}
		if (!strcmp(se->name, "matrices") && r->c->n > 10)
			vr_doc_text(d,
				    vr_doc_str(&d->a,
					       "The %zu×%zu matrices are too large to print; they are "
					       "in the case file.",
					       r->c->n, r->c->n),
				    f->small, false, 6);
		break;
	case S_CONCLUSIONS:
		vr_text_conclusions(d, r, f);
		break;
	case S_PROVENANCE:
		vr_text_provenance(d, r, o, f);
		break;
	case S_VALIDATION: /* these open with a heading of their own, placeholders and all */
	case S_MEASURES:
		if ((s = vr_text_expand(se->text, r, buf, sizeof buf, t->path, se->line, se->col, dg)))
			return s;
		if (se->kind == S_VALIDATION)
			vr_text_validation(d, r, buf, f, cw, cr);
		else
			vr_text_measures(d, r, buf, f);
		break;
	case S_PAGEBREAK:
		if ((b = vr_doc_add(d)))
			b->kind = B_BREAK;
		break;
	}
	return VR_OK;
}

/* A heading held back until its section shows something, then put before
 * what it shows (block nb0 on): a heading over nothing is left out, and the
 * numbers count only the headings printed. */
static void heading_at(struct vr_doc *d, const char *text, double size, size_t nb0)
{
	size_t nb = d->nb;
	vr_doc_heading(d, text, size);
	if (d->nb != nb + 1)
		return;
	struct vr_block h = d->b[nb];
	memmove(&d->b[nb0 + 1], &d->b[nb0], (nb - nb0) * sizeof *d->b);
	d->b[nb0] = h;
}

static enum vr_status build(struct vr_doc *d, cairo_t *cr, const struct vr_template *t, const struct vr_results *r,
			    const struct vr_report_opts *o, struct vr_diag *dg)
{
	const struct vr_fonts *f = &t->fonts;
	double cw = t->pw - t->ml - t->mr;
	char pending[8192];
	bool held = false;
	enum vr_status s;
	for (size_t i = 0; i < t->ns; i++) {
		const struct vr_section *se = &t->s[i];
		if (se->when != VR_WHEN_ALWAYS && (se->when == VR_WHEN_EXCITED) != r->c->excited)
			continue;
		if (se->kind == S_HEADING) {
			if ((s = vr_text_expand(se->text, r, pending, sizeof pending, t->path, se->line, se->col, dg)))
				return s;
			held = true;
			continue;
		}
		if (se->kind == S_MEASURES || se->kind == S_VALIDATION)
			held = false; /* these open with a heading of their own: what was held has ended */
		size_t nb0 = d->nb;
		if ((s = section(d, cr, t, se, r, o, dg)))
			return s;
		if (held && d->nb > nb0 && se->kind != S_PAGEBREAK) {
			heading_at(d, pending, f->heading, nb0);
			held = false;
		}
	}
	if (d->a.failed)
		return vr_fail(dg, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	/* measure */
	for (size_t i = 0; i < d->nb; i++) {
		struct vr_block *b = &d->b[i];
		double h = 0;
		if (b->kind == B_TEXT) {
			vr_plot_text_size(cr, f, b->size, b->bold, cw, b->markup, NULL, &h);
		} else if (b->kind == B_FIGURE) {
			double capth;
			vr_plot_text_size(cr, f, f->small, false, cw, b->caption, NULL, &capth);
			h = b->fig_h + 4 + capth;
		} else if (b->kind == B_TABLE) {
			h = vr_doc_title_h(cr, f) + vr_doc_rows_h(b->tab, b->tab->rows) + vr_doc_note_h(cr, f, b->tab);
		}
		b->h = h;
	}
	return VR_OK;
}

static bool place(struct vr_doc *d, size_t block, size_t page, double y, size_t r0, size_t r1)
{
	if (d->np == d->capp) {
		size_t cap = d->capp ? 2 * d->capp : 64;
		struct vr_placed *np = vr_doc_alloc(&d->a, cap * sizeof *np);
		if (!np)
			return false;
		if (d->p)
			memcpy(np, d->p, d->np * sizeof *np);
		d->p = np;
		d->capp = cap;
	}
	d->p[d->np++] = (struct vr_placed){block, page, y, r0, r1};
	return true;
}

/* Whether block j may go before a figure that does not fit the page: a
 * paragraph or a short table, not a heading (that would start the next
 * section above the figure of this one). */
static bool may_float_up(const struct vr_block *b)
{
	return (b->kind == B_TEXT && !b->keep_next && !b->outline) || (b->kind == B_TABLE && b->tab->rows <= 10);
}

/* Table block i from *y on *page, split at rows where it does not fit,
 * its header repeated on each page it continues on. */
static void split_table(struct vr_doc *d, cairo_t *cr, const struct vr_template *t, size_t i, double before,
			size_t *page, double *y)
{
	double top = t->mt, bottom = t->ph - t->mb;
	const struct vr_table *tb = d->b[i].tab;
	double head = vr_doc_title_h(cr, &t->fonts), note = vr_doc_note_h(cr, &t->fonts, tb);
	size_t row = 1;
	while (row < tb->rows) {
		double avail = bottom - (*y + before) - head - 4 - tb->rowh;
		size_t fit = avail > 0 ? (size_t)(avail / tb->rowh) : 0, left = tb->rows - row;
		if (fit >= left && (double)left * tb->rowh > avail - note)
			fit = left - 1; /* the last rows fit but not their note: both go on */
		if (fit < 3 && *y > top) {
			(*page)++;
			*y = top;
			before = 0;
			continue;
		}
		if (fit < 1)
			fit = 1;
		size_t end = row + fit < tb->rows ? row + fit : tb->rows;
		if (end < tb->rows && tb->rows - end < 3 && end - row > 3 + (3 - (tb->rows - end)))
			end -= 3 - (tb->rows - end); /* never carry fewer than three rows over */
		place(d, i, *page, *y + before, row, end);
		*y += before + head + vr_doc_rows_h(tb, end - row + 1);
		if (end == tb->rows)
			*y += note;
		row = end;
		if (row < tb->rows) {
			(*page)++;
			*y = top;
			before = 0;
		}
	}
}

static void paginate(struct vr_doc *d, cairo_t *cr, const struct vr_template *t)
{
	double top = t->mt, bottom = t->ph - t->mb, y = top;
	size_t page = 0;
	bool *done = vr_doc_alloc(&d->a, (d->nb ? d->nb : 1) * sizeof *done);
	if (!done)
		return;
	memset(done, 0, (d->nb ? d->nb : 1) * sizeof *done);
	for (size_t i = 0; i < d->nb; i++) {
		struct vr_block *b = &d->b[i];
		if (done[i])
			continue;
		if (b->kind == B_FIGURE && y > top) { /* a figure that may shrink a little finishes the page */
			double avail = bottom - (y + b->before), over = b->h - avail;
			if (over > 0 && over <= b->fig_h * (1 - b->fig->squeeze)) {
				b->fig_h -= over;
				b->h -= over;
			}
		}
		if (b->kind == B_FIGURE && y > top && y + (y > top ? b->before : 0) + b->h > bottom)
			/* the paragraphs and short tables after a figure that does not
			 * fit go first, rather than leaving the page's foot empty */
			for (size_t j = i + 1; j < d->nb && may_float_up(&d->b[j]); j++) {
				const struct vr_block *n = &d->b[j];
				if (y + n->before + n->h > bottom)
					break;
				place(d, j, page, y + n->before, 1, n->kind == B_TABLE ? n->tab->rows : 0);
				y += n->before + n->h;
				done[j] = true;
			}
		if (b->kind == B_BREAK) {
			if (y > top) {
				page++;
				y = top;
			}
			continue;
		}
		double before = y > top ? b->before : 0;
		double need = b->h;
		/* a heading stays with what follows, and so does whatever it keeps
		 * with in turn (a lead-in paragraph with its list) */
		for (size_t k = i; d->b[k].keep_next && k + 1 < d->nb && need < bottom - top; k++) {
			const struct vr_block *nx = &d->b[k + 1];
			need += nx->before + (nx->kind == B_TABLE ? vr_doc_title_h(cr, &t->fonts) + 4 * nx->tab->rowh
								  : nx->h); /* figures and paragraphs do not split */
		}
		need = fmin(need, bottom - top);
		/* short tables move whole; long ones split at rows */
		if (b->kind == B_TABLE && b->tab->rows > 10 && y + before + b->h > bottom) {
			split_table(d, cr, t, i, before, &page, &y);
			continue;
		}
		if (y + before + need > bottom && y > top) {
			page++;
			y = top;
			before = 0;
		}
		place(d, i, page, y + before, 1, b->kind == B_TABLE ? b->tab->rows : 0);
		y += before + b->h;
	}
	d->pages = page + 1;
}

#define TOC_PAGES 8 /* a report this long gets a table of contents */

/* The contents of a long report, after the summary: inserted once a first
 * pagination has shown the length, the document paginated again with it,
 * then each row given the page its heading landed on (the rows were
 * measured with a two-digit page, so the layout does not move). */
static void contents(struct vr_doc *d, cairo_t *cr, const struct vr_template *t)
{
	size_t nh = 0, first = d->nb;
	for (size_t i = 0; i < d->nb; i++)
		if (d->b[i].outline && !nh++)
			first = i;
	if (d->pages < TOC_PAGES || !nh)
		return;
	struct vr_table *tb = vr_doc_table_new(&d->a, nh + 1, 2);
	if (!tb || !vr_doc_add(d))
		return;
	const char *hd[] = {"section", "page"};
	vr_doc_table_header(tb, hd);
	tb->align[0] = VR_LEFT;
	for (size_t i = 0, row = 1; i < d->nb - 1; i++)
		if (d->b[i].outline) {
			CELL(tb, row, 0) = d->b[i].outline;
			CELL(tb, row++, 1) = "88";
		}
	vr_doc_measure_table(cr, &t->fonts, tb, t->pw - t->ml - t->mr);
	memmove(&d->b[first + 1], &d->b[first], (d->nb - 1 - first) * sizeof *d->b);
	d->b[first] = (struct vr_block){.kind = B_TABLE, .tab = tb, .caption = "Contents", .before = 10};
	d->b[first].h = vr_doc_title_h(cr, &t->fonts) + vr_doc_rows_h(tb, tb->rows);
	d->np = 0;
	paginate(d, cr, t);
	size_t row = 1;
	for (size_t i = 0; i < d->np; i++)
		if (d->b[d->p[i].block].outline && row < tb->rows)
			CELL(tb, row++, 1) = vr_doc_str(&d->a, "%zu", d->p[i].page + 1);
}

/* A heading's bookmark: its words, not its markup (a PDF viewer shows
 * "&amp;" as it stands). Markup that does not parse is shown raw. */
static void bookmark(cairo_t *cr, const char *markup, size_t page, double x, double y)
{
	char link[64], *plain = NULL;
	snprintf(link, sizeof link, "page=%zu pos=[%g %g]", page + 1, x, y);
	bool ok = pango_parse_markup(markup, -1, 0, NULL, &plain, NULL, NULL);
	cairo_pdf_surface_add_outline(cairo_get_target(cr), CAIRO_PDF_OUTLINE_ROOT, ok ? plain : markup, link, 0);
	g_free(plain);
}

static void draw_page(cairo_t *cr, struct vr_doc *d, const struct vr_template *t, const struct vr_results *r,
		      const struct vr_report_opts *o, size_t page)
{
	const struct vr_fonts *f = &t->fonts;
	double cw = t->pw - t->ml - t->mr;
	vr_plot_prepare(cr);
	vr_plot_place_begin(cr); /* this page's texts, so that labels can keep clear of them */
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	for (size_t i = 0; i < d->np; i++) {
		const struct vr_placed *p = &d->p[i];
		if (p->page != page)
			continue;
		const struct vr_block *b = &d->b[p->block];
		cairo_set_source_rgb(cr, 0.08, 0.08, 0.08);
		if (b->kind == B_TEXT) {
			if (b->outline)
				bookmark(cr, b->outline, page, t->ml, p->y);
			vr_plot_text(cr, f, b->size, b->bold, t->ml, p->y, VR_LEFT, VR_TOP, cw, b->markup);
		} else if (b->kind == B_FIGURE) {
			struct vr_figure_opts fo = *o->figure;
			fo.fonts = f;
			cairo_save(cr);
			cairo_translate(cr, t->ml, p->y);
			b->fig->draw(cr, r, &fo, cw, b->fig_h);
			cairo_restore(cr);
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			vr_plot_text(cr, f, f->small, false, t->ml, p->y + b->fig_h + 4, VR_LEFT, VR_TOP, cw,
				     b->caption);
		} else if (b->kind == B_TABLE) {
			cairo_save(cr);
			cairo_translate(cr, t->ml, p->y);
			cairo_scale(cr, b->tab->scale, b->tab->scale);
			vr_doc_draw_table(cr, f, b->tab, 0, 0, p->row0, p->row1, b->caption, p->row0 > 1);
			cairo_restore(cr);
		}
	}
	/* footer: where this came from, and where we are */
	char left[600], right[64], name[400];
	const char *base = strrchr(r->c->path, '/');
	vr_format_escape(name, sizeof name, base ? base + 1 : r->c->path);
	snprintf(left, sizeof left, "%s · SHA-256 %.12s · vibreport %s", name, d->sha, o->version);
	snprintf(right, sizeof right, "page %zu of %zu", page + 1, d->pages);
	cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
	cairo_set_line_width(cr, 0.4);
	cairo_move_to(cr, t->ml, t->ph - t->mb + 14);
	cairo_line_to(cr, t->pw - t->mr, t->ph - t->mb + 14);
	cairo_stroke(cr);
	vr_plot_text(cr, f, f->small, false, t->ml, t->ph - t->mb + 18, VR_LEFT, VR_TOP, 0, left);
	vr_plot_text(cr, f, f->small, false, t->pw - t->mr, t->ph - t->mb + 18, VR_RIGHT, VR_TOP, 0, right);
}

static cairo_status_t write_fn(void *closure, const unsigned char *data, unsigned int len)
{
	return fwrite(data, 1, len, (FILE *)closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

static enum vr_status surface_done(cairo_surface_t *s, cairo_t *cr, const char *what, struct vr_diag *d)
{
	cairo_status_t st = cr ? cairo_status(cr) : CAIRO_STATUS_SUCCESS;
	if (cr)
		cairo_destroy(cr);
	cairo_surface_finish(s);
	if (st == CAIRO_STATUS_SUCCESS)
		st = cairo_surface_status(s);
	cairo_surface_destroy(s);
	if (st == CAIRO_STATUS_WRITE_ERROR)
		return vr_fail(d, VR_E_IO, what, 0, 0, "write failed (expected room on the disk)");
	if (st != CAIRO_STATUS_SUCCESS)
		return vr_fail(d, VR_E_INTERNAL, what, 0, 0, "cairo: %s", cairo_status_to_string(st));
	return VR_OK;
}

static enum vr_status write_pdf(struct vr_out *out, struct vr_doc *d, const struct vr_template *t,
				const struct vr_results *r, const struct vr_report_opts *o, cairo_t *measure,
				struct vr_diag *dg)
{
	FILE *f;
	enum vr_status s = vr_out_open(out, "report.pdf", &f, dg);
	if (s)
		return s;
	cairo_surface_t *surf = cairo_pdf_surface_create_for_stream(write_fn, f, t->pw, t->ph);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_TITLE, r->c->title);
	const struct vr_front *fr = &r->c->front;
	char subject[600], iso[32];
	snprintf(subject, sizeof subject, "Vibration analysis report%s%s%s%s", fr->project ? ": " : "",
		 fr->project ? fr->project : "", fr->client ? ", for " : "", fr->client ? fr->client : "");
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_SUBJECT, subject);
	if (fr->author)
		cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_AUTHOR, fr->author);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_CREATOR, "vibreport");
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_KEYWORDS, "modal analysis, steady-state response");
	/* SOURCE_DATE_EPOCH to the second; otherwise the report's date at
	 * midnight UTC, so two runs on one day give the same bytes */
	vr_text_pdf_date(r, o, iso, sizeof iso);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_CREATE_DATE, iso);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_MOD_DATE, iso);
	cairo_t *cr = cairo_create(surf);
	vr_plot_share_layouts(measure, cr); /* what the build measured, drawn as laid out */
	for (size_t p = 0; p < d->pages; p++) {
		draw_page(cr, d, t, r, o, p);
		cairo_show_page(cr);
	}
	s = surface_done(surf, cr, "report.pdf", dg);
	enum vr_status s2 = vr_out_close(out, f, dg);
	return s ? s : s2;
}

/* A standalone figure file.  The main thread opens the file (every file
 * of the output exists before any is drawn); the thread that takes the job
 * sizes, draws, finishes and closes it. */
struct figjob {
	const struct vr_figure *fig;
	bool png;
	FILE *f;
	cairo_surface_t *surf; /* an SVG's, made before the threads start */
	char rel[128];
	double w, h, m, sc;
	struct vr_diag d;
	enum vr_status s;
};

static cairo_status_t svg_write_fn(void *closure, const unsigned char *data, unsigned int len)
{
	struct figjob *j = closure;
	return fwrite(data, 1, len, j->f) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* The work beside the PDF: the side work first (job 0, the exports: for a
 * large model the longest job), then the figures.  Both threads take the
 * next job as they come free, the PDF's thread once its pages are done. */
struct figwork {
	struct figjob *jobs;
	size_t n;
	atomic_size_t next; /* the next job to take: 0 the side work, k the figure k - 1 */
	const struct vr_template *t;
	const struct vr_results *r;
	const struct vr_report_opts *o;
	struct vr_out *out;  /* the figures' files are closed by the thread that drew them */
	enum vr_status side; /* what o->side.run returned */
	struct vr_diag sd;   /* and said */
};

/* The figure's size and surface.  Cairo numbers every surface it makes
 * across the process and an SVG names its page group by that number
 * ("surface12"), so the SVGs' surfaces are made on the main thread, in the
 * registry's order, before any other thread makes one: the same case gives
 * the same bytes.  An image is made by the thread that draws it (its
 * pixels are only held while it is drawn). */
static cairo_surface_t *figure_surface(struct figjob *j, const struct vr_template *t, const struct vr_results *r,
				       const struct vr_report_opts *o, cairo_t *measure)
{
	j->w = t->pw - t->ml - t->mr;
	j->h = j->fig->height(measure, &t->fonts, r, j->w) + 8;
	j->m = 8;
	j->sc = j->png ? o->dpi / 72 : 1;
	if (j->png)
		return cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil((j->w + 2 * j->m) * j->sc),
						  (int)ceil((j->h + 2 * j->m) * j->sc));
	return cairo_svg_surface_create_for_stream(svg_write_fn, j, j->w + 2 * j->m, j->h + 2 * j->m);
}

static void figure_render(struct figjob *j, const struct figwork *w, cairo_t *measure)
{
	const struct vr_template *t = w->t;
	const struct vr_results *r = w->r;
	const struct vr_report_opts *o = w->o;
	cairo_surface_t *surf = j->png ? figure_surface(j, t, r, o, measure) : j->surf;
	cairo_t *cr = cairo_create(surf);
	j->surf = NULL;
	if (!j->png)
		vr_plot_share_layouts(measure, cr); /* the tick labels and legends figures share */
	cairo_scale(cr, j->sc, j->sc);
	vr_plot_prepare(cr);
	vr_plot_place_begin(cr);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	cairo_translate(cr, j->m, j->m);
	struct vr_figure_opts fo = *o->figure;
	fo.fonts = &t->fonts;
	j->fig->draw(cr, r, &fo, j->w, j->h);
	cairo_status_t st = cairo_status(cr);
	if (j->png && st == CAIRO_STATUS_SUCCESS) {
		cairo_surface_flush(surf);
		st = cairo_surface_write_to_png_stream(surf, write_fn, j->f);
	}
	if (st != CAIRO_STATUS_SUCCESS) {
		cairo_destroy(cr);
		cairo_surface_destroy(surf);
		j->s = vr_fail(&j->d, st == CAIRO_STATUS_WRITE_ERROR ? VR_E_IO : VR_E_INTERNAL, j->rel, 0, 0,
			       "cairo: %s", cairo_status_to_string(st));
	} else {
		j->s = surface_done(surf, cr, j->rel, &j->d);
	}
	/* here, so that its writeback starts on this thread (vr_out_flush) */
	enum vr_status s = vr_out_close(w->out, j->f, j->s ? NULL : &j->d);
	j->s = j->s ? j->s : s;
	j->f = NULL;
}

/* Figures, on either thread: *measure is that thread's measurer, whose
 * laid-out texts the SVGs draw with, made when the first figure comes
 * (a -f pdf run's figure thread only writes the data). */
static void figure_jobs(struct figwork *w, cairo_t **measure)
{
	for (size_t k; (k = atomic_fetch_add(&w->next, 1)) <= w->n;)
		if (k > 0) {
			if (!*measure)
				*measure = vr_plot_measurer();
			figure_render(&w->jobs[k - 1], w, *measure);
		} else if (w->o->side.run) {
			w->side = w->o->side.run(w->o->side.ctx, &w->sd);
		}
}

static void *figure_worker(void *arg)
{
	cairo_t *measure = NULL;
	figure_jobs(arg, &measure);
	if (measure)
		cairo_destroy(measure);
	return NULL;
}

static enum vr_status figure_open(struct vr_out *out, struct figjob *j, struct vr_diag *dg)
{
	snprintf(j->rel, sizeof j->rel, "figures/%s.%s", j->fig->name, j->png ? "png" : "svg");
	return vr_out_open(out, j->rel, &j->f, dg);
}

/* The side work's warnings and error into dg, its error first. */
static void side_done(struct figwork *w, enum vr_status *s, struct vr_diag *dg)
{
	for (size_t i = 0; i < w->sd.nwarn; i++) {
		const struct vr_warning *x = &w->sd.warn[i];
		vr_warn(dg, x->file, x->line, x->col, "%s", x->msg);
	}
	if (w->side) {
		if (dg)
			vr_diag_clear_error(dg);
		*s = vr_fail(dg, w->side, w->sd.file, w->sd.line, w->sd.col, "%s", w->sd.msg);
	}
	vr_diag_free(&w->sd);
}

enum vr_status vr_report_write(struct vr_out *o, const struct vr_template *t, const struct vr_results *r,
			       const struct vr_report_opts *opts, struct vr_diag *dg)
{
	struct vr_doc d = {0};
	enum vr_status s = VR_OK;
	sha256_case(r->c, d.sha);
	cairo_t *cr = vr_plot_measurer(); /* to measure text before anything is drawn */
	/* standalone figures on the second core while the PDF is laid out */
	struct figjob jobs[2 * 16];
	struct figwork work = {.jobs = jobs, .t = t, .r = r, .o = opts, .out = o};
	atomic_init(&work.next, 0);
	pthread_t worker;
	bool threaded = false;
	memset(jobs, 0, sizeof jobs);
	for (size_t i = 0; i < vr_nfigures && i < 16; i++) {
		bool drawable = !vr_figures[i].available || vr_figures[i].available(r),
		     listed = vr_template_listed(opts->figures, vr_figures[i].name);
		if (!drawable && listed && opts->figures)
			vr_warn(dg, NULL, 0, 0,
				"--figures %s: the case has nothing for it to draw (its analysis did not run)",
				vr_figures[i].name);
		for (int png = 0; png < 2 && drawable && listed; png++)
			if (png ? opts->png : opts->svg) {
				struct figjob *j = &jobs[work.n++];
				j->fig = &vr_figures[i];
				j->png = png;
				if ((s = figure_open(o, j, dg)))
					goto done;
				if (!png)
					j->surf = figure_surface(j, t, r, opts, cr);
			}
	}
	threaded = vr_threads_start(&worker, figure_worker, &work);
	if (!threaded)
		figure_jobs(&work, &cr);
	if (opts->pdf) {
		if ((s = build(&d, cr, t, r, opts, dg)))
			goto done;
		paginate(&d, cr, t);
		contents(&d, cr, t);
		if (d.a.failed) {
			s = vr_fail(dg, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto done;
		}
		if ((s = write_pdf(o, &d, t, r, opts, cr, dg)))
			goto done;
	}
done:
	if (threaded) {
		if (!s)
			figure_jobs(&work, &cr); /* what is left of the figures */
		pthread_join(worker, NULL);
	}
	side_done(&work, &s, dg);
	for (size_t i = 0; i < work.n; i++) {
		struct figjob *j = &jobs[i];
		if (!s && j->s)
			s = vr_fail(dg, j->s, j->d.file, j->d.line, j->d.col, "%s", j->d.msg);
		if (j->surf) /* not drawn: an earlier error */
			cairo_surface_destroy(j->surf);
		if (j->f) {
			enum vr_status s2 = vr_out_close(o, j->f, dg);
			s = s ? s : s2;
		}
	}
	cairo_destroy(cr);
	vr_doc_arena_free(&d.a);
	return s;
}
