/* plot — Pango text, ticks, number formatting and axes (series.c draws the data). */
#include "plot.h"
#include "format.h"

#include <cairo-pdf.h>
#include <glib.h>
#include <math.h>
#include <pango/pangocairo.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const struct vr_fonts vr_fonts_default = {"DejaVu Sans", 9, 10, 11, 16};

static const double palette[][3] = {
	{0.000, 0.447, 0.698}, /* blue */
	{0.835, 0.369, 0.000}, /* vermillion */
	{0.000, 0.620, 0.451}, /* bluish green */
	{0.800, 0.475, 0.655}, /* reddish purple */
	{0.902, 0.624, 0.000}, /* orange */
	{0.337, 0.706, 0.914}, /* sky blue */
	{0.000, 0.000, 0.000}, /* black */
};
#define NPALETTE (sizeof palette / sizeof palette[0])

static const double dashes[][4] = {
	{0, 0, 0, 0},	  /* solid */
	{5, 2.5, 0, 0},	  /* dashed */
	{1.2, 1.8, 0, 0}, /* dotted */
	{6, 2, 1.2, 2},	  /* dash-dot */
};
static const int ndash[] = {0, 2, 2, 4};

void vr_plot_rgb(cairo_t *cr, size_t i)
{
	if (i == VR_GREY)
		cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
	else
		cairo_set_source_rgb(cr, palette[i % NPALETTE][0], palette[i % NPALETTE][1], palette[i % NPALETTE][2]);
}

void vr_plot_style(cairo_t *cr, size_t i, double width)
{
	bool solid = i & VR_SOLID;
	i &= ~(size_t)VR_SOLID;
	vr_plot_rgb(cr, i);
	cairo_set_line_width(cr, width);
	size_t d = solid ? 0 : i == VR_GREY ? 1 : (i / NPALETTE + i) % 4; /* grey: a reference curve, dashed */
	cairo_set_dash(cr, dashes[d], ndash[d], 0);
}

double vr_plot_shrink(double s)
{
	return s >= 1 ? 1 : fmax(1.0 / 32, floor(s * 32) / 32);
}

void vr_plot_prepare(cairo_t *cr)
{
	cairo_font_options_t *fo = cairo_font_options_create();
	cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
	cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
	cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
	cairo_set_font_options(cr, fo);
	cairo_font_options_destroy(fo);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

static void lcache_attach(cairo_t *cr);

/* A PDF surface that writes nothing: its font options are the report's
 * (and the SVGs'), so Pango gives the measurer the very fonts the pages
 * are drawn with.  An image surface's differ in one field, which made
 * every font twice: its fontconfig substitution, its load and the sample
 * text Pango lays out for its metrics (3 % of a -f pdf run).  It keeps
 * the texts it lays out (lcache, below). */
cairo_t *vr_plot_measurer(void)
{
	cairo_surface_t *s = cairo_pdf_surface_create_for_stream(NULL, NULL, 1, 1);
	cairo_t *cr = cairo_create(s);
	cairo_surface_destroy(s); /* the context holds its own reference */
	vr_plot_prepare(cr);
	lcache_attach(cr);
	return cr;
}

/* One Pango context per cairo_t, kept as the cairo_t's user data: fonts are
 * then looked up once per figure or page, not once per string, and the
 * context dies with the cairo_t (no state outside it). */
static const cairo_user_data_key_t context_key;

/* A Pango context set up for cr's surface and font options, as every
 * text here is laid out. */
static PangoContext *context_new(cairo_t *cr)
{
	/* the thread's font map at 72 dpi too: Pango measures a font's metrics
	 * in a context of the map's own, which at its default 96 dpi asks for
	 * the same font at another size, a second font (fontconfig
	 * substitution, load) for each one drawn */
	PangoCairoFontMap *fm = PANGO_CAIRO_FONT_MAP(pango_cairo_font_map_get_default());
	if (pango_cairo_font_map_get_resolution(fm) != 72)
		pango_cairo_font_map_set_resolution(fm, 72);
	PangoContext *ctx = pango_cairo_create_context(cr);
	/* 72 dpi: one Pango point is one user unit on every surface */
	pango_cairo_context_set_resolution(ctx, 72);
	/* glyphs where the font puts them: rounded to whole device units
	 * (points, at 72 dpi) the spacing is uneven, and the PDF gets a
	 * correction after every glyph */
	pango_context_set_round_glyph_positions(ctx, FALSE);
	cairo_font_options_t *fo = cairo_font_options_create();
	cairo_get_font_options(cr, fo);
	pango_cairo_context_set_font_options(ctx, fo);
	cairo_font_options_destroy(fo);
	return ctx;
}

static PangoContext *context_for(cairo_t *cr)
{
	PangoContext *ctx = cairo_get_user_data(cr, &context_key);
	if (!ctx) {
		ctx = context_new(cr);
		if (cairo_set_user_data(cr, &context_key, ctx, g_object_unref) != CAIRO_STATUS_SUCCESS) {
			g_object_unref(ctx);
			return NULL;
		}
	} else {
		pango_cairo_update_context(cr, ctx);
	}
	return ctx;
}

/* Letters of mathematics: Greek, modifier letters (ᵀ) and subscripts;
 * they join the letters and digits next to them into one symbol (x₁). */
static bool math_letter(gunichar c)
{
	return (c >= 0x370 && c <= 0x3ff) || (c >= 0x1d00 && c <= 0x1dbf) || (c >= 0x2080 && c <= 0x209f);
}

/* Superscripts: a power of ten's (10⁵) is mathematics, a unit's (m²) is
 * part of the unit. */
static bool superscript(gunichar c)
{
	return c == 0xb2 || c == 0xb3 || c == 0xb9 || (c >= 0x2070 && c <= 0x207f);
}

/* Signs of mathematics, each a symbol of its own: ‖, arrows, operators
 * (−, √, ≤) and technical signs. */
static bool math_sign(gunichar c)
{
	return c == 0x2016 || (c >= 0x2190 && c <= 0x23ff);
}

static void regular_range(PangoAttrList *al, size_t from, size_t to)
{
	PangoAttribute *a = pango_attr_weight_new(PANGO_WEIGHT_NORMAL);
	a->start_index = (guint)from;
	a->end_index = (guint)to;
	pango_attr_list_insert(al, a);
}

/* Whether bytes [from, to) of the text meet a raised or lowered span
 * (markup's <sub>, <sup>): Q<sub>i0</sub> is a symbol as much as φᵢ. */
static bool meets_rise(GSList *attrs, size_t from, size_t to)
{
	for (GSList *i = attrs; i; i = i->next) {
		const PangoAttribute *a = i->data;
		if ((a->klass->type == PANGO_ATTR_RISE || a->klass->type == PANGO_ATTR_BASELINE_SHIFT) &&
		    a->start_index < to && a->end_index > from)
			return true;
	}
	return false;
}

/* Symbols keep the regular weight inside bold text, as mathematics does in
 * LaTeX without \boldmath (a bold x reads as a vector): a run of letters and
 * digits with a mathematical letter or a subscript in it (x₁, ω,
 * Q<sub>i0</sub>), a power of ten (10⁵) and each sign (√).  Units (m²) and
 * the words around them stay bold.  It also keeps the bold face's glyphs to
 * the PDF's one-byte (WinAnsi) subset, a font program fewer. */
static void regular_symbols(PangoAttrList *al, const char *text)
{
	GSList *attrs = pango_attr_list_get_attributes(al);
	const char *run = NULL; /* the current run of letters and digits */
	bool math = false, number = false;
	for (const char *p = text;; p = g_utf8_next_char(p)) {
		gunichar c = g_utf8_get_char(p);
		bool sup = superscript(c);
		if (c && !math_sign(c) && (g_unichar_isalnum(c) || math_letter(c) || sup)) {
			number = run ? number : g_unichar_isdigit(c);
			run = run ? run : p;
			math = math || math_letter(c) || (sup && number);
			continue;
		}
		if (run && (math || meets_rise(attrs, (size_t)(run - text), (size_t)(p - text))))
			regular_range(al, (size_t)(run - text), (size_t)(p - text));
		run = NULL;
		math = false;
		if (c == 0)
			break;
		if (math_sign(c))
			regular_range(al, (size_t)(p - text), (size_t)(g_utf8_next_char(p) - text));
	}
	g_slist_free_full(attrs, (GDestroyNotify)pango_attribute_destroy);
}

/* No ligatures: "ff" stays two letters a reader's search finds in every
 * viewer, and the PDF needs no composite glyph for them. */
static void settle_attributes(PangoLayout *l, bool bold, const char *markup)
{
	PangoAttrList *al = pango_layout_get_attributes(l);
	al = al ? pango_attr_list_ref(al) : pango_attr_list_new();
	pango_attr_list_insert_before(al, pango_attr_font_features_new("liga=0"));
	if (bold || strstr(markup, "<b>"))
		regular_symbols(al, pango_layout_get_text(l));
	pango_layout_set_attributes(l, al);
	pango_attr_list_unref(al);
}

static PangoLayout *layout_new(PangoContext *ctx, cairo_t *cr, const struct vr_fonts *f, double size, bool bold,
			       double width, enum vr_align ha, const char *markup)
{
	PangoLayout *l = ctx ? pango_layout_new(ctx) : pango_cairo_create_layout(cr);
	/* the family as a name: from_string would read style words in it
	 * ("Rotated-Left" turns every glyph, "Bold" emboldens every text) */
	PangoFontDescription *fd = pango_font_description_new();
	pango_font_description_set_family(fd, f->family);
	pango_font_description_set_size(fd, (gint)lround(size * PANGO_SCALE));
	pango_font_description_set_weight(fd, bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
	pango_layout_set_font_description(l, fd);
	pango_font_description_free(fd);
	if (width > 0) {
		pango_layout_set_width(l, (int)(width * PANGO_SCALE));
		pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
		pango_layout_set_alignment(l, ha == VR_LEFT    ? PANGO_ALIGN_LEFT
					      : ha == VR_RIGHT ? PANGO_ALIGN_RIGHT
							       : PANGO_ALIGN_CENTER);
	}
	/* most texts are plain: no markup parser for them */
	if (strpbrk(markup, "<&"))
		pango_layout_set_markup(l, markup, -1);
	else
		pango_layout_set_text(l, markup, -1);
	settle_attributes(l, bold, markup);
	return l;
}

/* Laid-out texts kept for reuse on one thread: the report's build measures
 * every paragraph, cell and caption, and its pages draw the same texts
 * again (headers and footers over and over); each is laid out (itemized,
 * shaped, broken into lines) once, 16 % of a -f pdf run's instructions.
 * The layouts belong to a Pango context of the cache's own that nothing
 * updates: a context follows its cairo_t's matrix, and a change there (a
 * scaled table) lays every layout of it out again.  Under a scale or a
 * rotation cairo scales the unscaled layout: unhinted and unrounded, its
 * glyphs fall where Pango puts them at the scaled size (the snapshot
 * cases' PDFs and SVGs are the same byte for byte), and no scaled size is
 * a font to find and load.  Only a cairo_t whose surface gives the
 * measurer's font options shares the cache (PDF pages, SVG figures). */
#define LCACHE_MAX 4096 /* layouts kept at most (the paper case keeps 589: 1 MiB more peak memory) */
struct lcache {
	int refs;
	GHashTable *h; /* "family|size|bold|width|align|markup" -> PangoLayout */
	PangoContext *ctx;
};
static const cairo_user_data_key_t lcache_key;

static void lcache_unref(void *p)
{
	struct lcache *c = p;
	if (--c->refs)
		return;
	g_hash_table_destroy(c->h);
	g_object_unref(c->ctx);
	free(c);
}

static void lcache_attach(cairo_t *cr)
{
	struct lcache *c = calloc(1, sizeof *c);
	if (!c)
		return; /* texts are laid out each time: slower, the same */
	c->refs = 1;
	c->h = g_hash_table_new_full(g_str_hash, g_str_equal, g_free, g_object_unref);
	c->ctx = context_new(cr);
	if (cairo_set_user_data(cr, &lcache_key, c, lcache_unref) != CAIRO_STATUS_SUCCESS)
		lcache_unref(c);
}

void vr_plot_share_layouts(cairo_t *measurer, cairo_t *cr)
{
	struct lcache *c = cairo_get_user_data(measurer, &lcache_key);
	if (c && cairo_set_user_data(cr, &lcache_key, c, lcache_unref) == CAIRO_STATUS_SUCCESS)
		c->refs++;
}

/* The cache's key: the bits of size and width, the weight and alignment,
 * then family and markup (printf's %a made this 1 % of a run). */
static char *lcache_key_of(const struct vr_fonts *f, double size, bool bold, double width, enum vr_align ha,
			   const char *markup)
{
	size_t nf = strlen(f->family), nm = strlen(markup);
	char *k = g_malloc(4 * sizeof(double) + 2 + nf + 1 + nm + 1), *p = k; /* two letters a byte */
	unsigned char bits[2 * sizeof(double)];
	memcpy(bits, &size, sizeof size);
	memcpy(bits + sizeof size, &width, sizeof width);
	for (size_t i = 0; i < sizeof bits; i++)
		*p++ = (char)('A' + (bits[i] & 15)), *p++ = (char)('A' + (bits[i] >> 4));
	*p++ = bold ? 'b' : 'r';
	*p++ = (char)('0' + (width > 0 ? (int)ha : 0));
	memcpy(p, f->family, nf);
	p[nf] = '|';
	memcpy(p + nf + 1, markup, nm + 1);
	return k;
}

/* A text laid out for cr; the caller unrefs it and changes nothing in it
 * (it may be the cache's). */
static PangoLayout *layout(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double width,
			   enum vr_align ha, const char *markup)
{
	struct lcache *c = cairo_get_user_data(cr, &lcache_key);
	if (!c)
		return layout_new(context_for(cr), cr, f, size, bold, width, ha, markup);
	char *key = lcache_key_of(f, size, bold, width, ha, markup);
	PangoLayout *l = g_hash_table_lookup(c->h, key);
	if (l) {
		g_free(key);
		return g_object_ref(l);
	}
	l = layout_new(c->ctx, cr, f, size, bold, width, ha, markup);
	if (g_hash_table_size(c->h) < LCACHE_MAX)
		g_hash_table_insert(c->h, key, g_object_ref(l));
	else
		g_free(key);
	return l;
}

static void extent(PangoLayout *l, double *w, double *h)
{
	PangoRectangle ink, logical;
	pango_layout_get_extents(l, &ink, &logical);
	if (w)
		*w = (double)logical.width / PANGO_SCALE;
	if (h)
		*h = (double)logical.height / PANGO_SCALE;
}

void vr_plot_text_size(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double width, const char *markup,
		       double *w, double *h)
{
	PangoLayout *l = layout(cr, f, size, bold, width, VR_LEFT, markup);
	extent(l, w, h);
	g_object_unref(l);
}

/* The boxes of the texts drawn so far on one figure or page, in device
 * space (so translations and scales between them do not matter), and how
 * many pairs of them overprint: the layout's own record, which the tests
 * read, and what vr_plot_label consults. */
struct vr_place {
	double (*box)[4]; /* x0, y0, x1, y1 */
	size_t n, cap, overlaps;
	char first[160]; /* the first overprinting pair, for a test's message */
};

static const cairo_user_data_key_t place_key;

static void place_free(void *p)
{
	struct vr_place *pl = p;
	free(pl->box);
	free(pl);
}

void vr_plot_place_begin(cairo_t *cr)
{
	struct vr_place *pl = calloc(1, sizeof *pl);
	if (pl && cairo_set_user_data(cr, &place_key, pl, place_free) != CAIRO_STATUS_SUCCESS)
		place_free(pl);
}

size_t vr_plot_place_overlaps(cairo_t *cr, char *first, size_t size)
{
	const struct vr_place *pl = cairo_get_user_data(cr, &place_key);
	if (first && size)
		snprintf(first, size, "%s", pl ? pl->first : "");
	return pl ? pl->overlaps : 0;
}

/* Where a laid-out text's ink falls in device space. */
static void ink_box(cairo_t *cr, PangoLayout *l, double x, double y, double b[4])
{
	PangoRectangle ink;
	pango_layout_get_extents(l, &ink, NULL);
	double cx[4] = {ink.x, ink.x + ink.width, ink.x, ink.x + ink.width};
	double cy[4] = {ink.y, ink.y, ink.y + ink.height, ink.y + ink.height};
	b[0] = b[1] = (double)INFINITY;
	b[2] = b[3] = -(double)INFINITY;
	for (int i = 0; i < 4; i++) {
		double px = x + cx[i] / PANGO_SCALE, py = y + cy[i] / PANGO_SCALE;
		cairo_user_to_device(cr, &px, &py);
		b[0] = fmin(b[0], px);
		b[1] = fmin(b[1], py);
		b[2] = fmax(b[2], px);
		b[3] = fmax(b[3], py);
	}
}

/* The rule of the layout check: more than 1 pt across and 2 pt down. */
static bool boxes_meet(const double a[4], const double b[4])
{
	return fmin(a[2], b[2]) - fmax(a[0], b[0]) > 1 && fmin(a[3], b[3]) - fmax(a[1], b[1]) > 2;
}

static size_t place_hits(const struct vr_place *pl, const double b[4])
{
	size_t hits = 0;
	for (size_t i = 0; pl && i < pl->n; i++)
		hits += boxes_meet(pl->box[i], b);
	return hits;
}

static void place_add(struct vr_place *pl, const double b[4], const char *markup)
{
	size_t hits = place_hits(pl, b);
	if (hits && !pl->overlaps)
		snprintf(pl->first, sizeof pl->first, "'%.60s' at (%.0f, %.0f)", markup, b[0], b[1]);
	pl->overlaps += hits;
	if (pl->n == pl->cap) {
		size_t cap = pl->cap ? 2 * pl->cap : 256;
		double(*nb)[4] = realloc(pl->box, cap * sizeof *nb);
		if (!nb)
			return; /* the record is only for checking: drawing goes on */
		pl->box = nb;
		pl->cap = cap;
	}
	memcpy(pl->box[pl->n++], b, sizeof pl->box[0]);
}

/* Lay out and position one text; *x, *y become its top-left corner. */
static PangoLayout *positioned(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double *x, double *y,
			       enum vr_align ha, enum vr_valign va, double width, const char *markup)
{
	PangoLayout *l = layout(cr, f, size, bold, width, ha, markup);
	double w, h;
	extent(l, &w, &h);
	double bw = width > 0 ? width : w;
	*x += ha == VR_LEFT ? 0 : ha == VR_CENTER ? -bw / 2 : -bw;
	*y += va == VR_TOP ? 0 : va == VR_MIDDLE ? -h / 2 : -h;
	return l;
}

/* Draw a positioned layout, recording its ink box (box, when the caller has
 * it already) where a placer is attached; without one nothing is measured. */
static void show(cairo_t *cr, PangoLayout *l, double x, double y, const char *markup, const double *box)
{
	struct vr_place *pl = cairo_get_user_data(cr, &place_key);
	double b[4];
	if (pl && !box) {
		ink_box(cr, l, x, y, b);
		box = b;
	}
	if (pl)
		place_add(pl, box, markup);
	cairo_move_to(cr, x, y);
	pango_cairo_show_layout(cr, l);
	cairo_new_path(cr);
}

void vr_plot_text(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double x, double y, enum vr_align ha,
		  enum vr_valign va, double width, const char *markup)
{
	PangoLayout *l = positioned(cr, f, size, bold, &x, &y, ha, va, width, markup);
	show(cr, l, x, y, markup, NULL);
	g_object_unref(l);
}

bool vr_plot_label(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double x, double y, enum vr_align ha,
		   enum vr_valign va, double air, const char *markup)
{
	PangoLayout *l = positioned(cr, f, size, bold, &x, &y, ha, va, 0, markup);
	double b[4];
	ink_box(cr, l, x, y, b);
	double padded[4] = {b[0] - air, b[1] - 1, b[2] + air, b[3] + 1};
	bool free_ = !place_hits(cairo_get_user_data(cr, &place_key), padded);
	if (free_)
		show(cr, l, x, y, markup, b);
	g_object_unref(l);
	return free_;
}

static double nice_step(double raw)
{
	double mag = pow(10, floor(log10(raw)));
	static const double m[] = {1, 2, 5, 10};
	for (int i = 0; i < 4; i++)
		if (m[i] * mag >= raw * (1 - 1e-9))
			return m[i] * mag;
	return 10 * mag;
}

static double smaller_step(double step)
{
	double mag = pow(10, floor(log10(step) + 1e-9));
	double m = step / mag;
	return m > 4.5 ? 2 * mag : m > 1.5 ? mag : 0.5 * mag;
}

static size_t tick_count(double lo, double hi, double step, bool expand)
{
	double a = expand ? floor(lo / step + 1e-9) : ceil(lo / step - 1e-9);
	double b = expand ? ceil(hi / step - 1e-9) : floor(hi / step + 1e-9);
	return b >= a ? (size_t)(b - a) + 1 : 0;
}

void vr_plot_ticks(double lo, double hi, size_t max, bool expand, struct vr_ticks *t)
{
	if (!isfinite(lo) || !isfinite(hi)) { /* never loop on NaN: an empty unit axis */
		lo = 0;
		hi = 1;
	}
	if (!(hi > lo)) {
		double pad = lo != 0 ? fabs(lo) * 0.1 : 1;
		lo -= pad;
		hi += pad;
	}
	if (max < 2)
		max = 2;
	if (max > VR_TICKS_MAX)
		max = VR_TICKS_MAX;
	/* the finest 1-2-5 step whose ticks still number at most max */
	double step = nice_step((hi - lo) / (double)(max - 1));
	while (tick_count(lo, hi, step, expand) > max)
		step = nice_step(step * 1.0001);
	for (double s = smaller_step(step); tick_count(lo, hi, s, expand) <= max; s = smaller_step(s))
		step = s;
	while (tick_count(lo, hi, step, expand) < 2)
		step = smaller_step(step);
	double a = expand ? floor(lo / step + 1e-9) : ceil(lo / step - 1e-9);
	size_t n = tick_count(lo, hi, step, expand);
	t->lo = expand ? a * step : lo;
	t->hi = expand ? (a + (double)(n - 1)) * step : hi;
	t->step = step;
	t->n = n;
	for (size_t i = 0; i < n; i++) {
		double v = (a + (double)i) * step;
		t->v[i] = fabs(v) < step * 1e-9 ? 0 : v;
	}
}

/* A tick label: a number, or 10ⁿ on a logarithmic axis. */
/* plain: a log axis whose ticks all lie within 0.01 .. 1000 reads them as
 * plain numbers; any other has every label as a power of ten. */
static void tick_label(char *buf, size_t size, double v, double step, double scale, bool log10axis, bool plain)
{
	if (!log10axis) {
		vr_format_num(buf, size, v * scale, step * scale, 0);
		return;
	}
	long e = lround(floor(v + 1e-9));
	long m = lround(pow(10, v - (double)e)); /* 1, 2, 5 or another integer multiple of the decade */
	if (m >= 10) {
		e++;
		m = 1;
	}
	if (plain) { /* 0.02, 0.5, 2, 50, 200 */
		snprintf(buf, size, "%g", (double)m * pow(10, (double)e));
		return;
	}
	char p[48];
	vr_format_pow10(p, sizeof p, e);
	if (m == 1)
		snprintf(buf, size, "%s", p);
	else
		snprintf(buf, size, "%ld×%s", m, p);
}

static bool plain_log(const struct vr_ticks *t)
{
	return t->n && t->v[0] >= -2 - 1e-9 && t->v[t->n - 1] <= 3 + 1e-9;
}

/* Widest tick label.  Digits are tabular in the fonts we use, so the label
 * with the most characters is the widest: measure only that one. */
static void label_width(cairo_t *cr, const struct vr_fonts *f, const struct vr_ticks *t, double scale, bool log10axis,
			double *wmax, double *hmax)
{
	char best[64] = "0";
	long bestlen = 0;
	for (size_t i = 0; i < t->n; i++) {
		char buf[64];
		tick_label(buf, sizeof buf, t->v[i], t->step, scale, log10axis, plain_log(t));
		long len = g_utf8_strlen(buf, -1);
		if (len > bestlen) {
			bestlen = len;
			memcpy(best, buf, sizeof best);
		}
	}
	vr_plot_text_size(cr, f, f->small, false, 0, best, wmax, hmax);
}

/* Ticks of a log axis over [lo, hi] (log10 values), the limits kept where
 * the data put them: the decades inside, every k-th when there are more
 * than max; on a short range, with fewer than three decades inside, also
 * 2 and 5 times them, then every integer multiple, so that at least three
 * ticks are labelled. */
static void log_ticks(double lo, double hi, size_t max, struct vr_ticks *t)
{
	static const double sets[3][9] = {{1}, {1, 2, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
	static const size_t nset[3] = {1, 3, 9};
	if (!(hi > lo)) {
		lo -= 0.5;
		hi += 0.5;
	}
	t->lo = lo;
	t->hi = hi;
	t->step = 1;
	max = max < 2 ? 2 : max > VR_TICKS_MAX ? VR_TICKS_MAX : max;
	double ndec = floor(hi + 1e-9) - ceil(lo - 1e-9) + 1;
	if (ndec >= 3) {
		double every = ceil(ndec / (double)max);
		t->n = 0;
		for (double e = ceil(lo - 1e-9); e <= hi + 1e-9 && t->n < VR_TICKS_MAX; e += 1)
			if (fmod(e, every) == 0)
				t->v[t->n++] = e;
		if (t->n >= 2)
			return;
	}
	for (int k = 1; k < 3; k++) {
		t->n = 0;
		for (double e = floor(lo) - 1; e <= ceil(hi); e += 1)
			for (size_t i = 0; i < nset[k]; i++) {
				double v = e + log10(sets[k][i]);
				if (v >= lo - 1e-9 && v <= hi + 1e-9 && t->n < VR_TICKS_MAX)
					t->v[t->n++] = v;
			}
		if (t->n >= 3 && t->n <= max)
			return;
		if (t->n > max && k == 2) { /* too many for the room: the 1-2-5 set again */
			k = 0;
			max = VR_TICKS_MAX;
		}
	}
	if (t->n < 2) {
		t->n = 2;
		t->v[0] = lo;
		t->v[1] = hi;
	}
}

void vr_plot_axes(cairo_t *cr, const struct vr_fonts *f, double bx, double by, double bw, double bh, double xlo,
		  double xhi, double ylo, double yhi, bool yexpand, double xscale, double yscale, bool xlabels,
		  bool ylabels, const char *xtitle, const char *ytitle, struct vr_axes *a)
{
	double th = 0, lh, wmax, hmax;
	vr_plot_text_size(cr, f, f->small, false, 0, "0", NULL, &lh);
	if (xtitle || ytitle)
		vr_plot_text_size(cr, f, f->small, false, 0, "Ag", NULL, &th);
	double bottom = (xlabels ? lh + 3 : 0) + (xtitle ? th + 2 : 0) + 3;
	double top = lh / 2 + 1;
	double h = bh - bottom - top;
	size_t ymax = (size_t)fmax(3, fmin(9, floor(h / (2.2 * lh)) + 1));
	if (a->ylog)
		log_ticks(ylo, yhi, ymax, &a->yt);
	else
		vr_plot_ticks(ylo, yhi, ymax, yexpand, &a->yt);
	label_width(cr, f, &a->yt, yscale, a->ylog, &wmax, &hmax);
	double left = (ylabels ? wmax + 5 : 2) + (ytitle ? th + 3 : 0);
	double right = 4;
	double w = bw - left - right;
	/* fewest overlaps first: drop ticks until the labels have room */
	for (size_t xmax = (size_t)fmax(3, fmin(12, floor(w / 45) + 1)); xmax >= 2; xmax--) {
		if (a->xlog)
			log_ticks(xlo, xhi, xmax, &a->xt);
		else
			vr_plot_ticks(xlo, xhi, xmax, false, &a->xt);
		label_width(cr, f, &a->xt, xscale, a->xlog, &wmax, &hmax);
		double spacing = w * a->xt.step / (a->xt.hi - a->xt.lo);
		if (!xlabels || wmax + 8 <= spacing)
			break;
	}
	if (xlabels)
		right = fmax(right, wmax / 2 + 1);
	a->x = bx + left;
	a->y = by + top;
	a->w = bw - left - right;
	a->h = h;
	a->xscale = xscale;
	a->yscale = yscale;
}

void vr_plot_map(const struct vr_axes *a, double x, double y, double *px, double *py)
{
	*px = a->x + (x - a->xt.lo) / (a->xt.hi - a->xt.lo) * a->w;
	*py = a->y + a->h - (y - a->yt.lo) / (a->yt.hi - a->yt.lo) * a->h;
}

/* The grid at the ticks, the minor grid at 2..9 on logarithmic axes, and
 * the zero line of a linear y axis that crosses it. */
static void grid(cairo_t *cr, const struct vr_axes *a)
{
	double px, py;
	cairo_set_source_rgb(cr, 0.86, 0.86, 0.86);
	for (size_t i = 0; i < a->xt.n; i++) {
		vr_plot_map(a, a->xt.v[i], a->yt.lo, &px, &py);
		cairo_move_to(cr, px, a->y);
		cairo_line_to(cr, px, a->y + a->h);
	}
	for (size_t i = 0; i < a->yt.n; i++) {
		vr_plot_map(a, a->xt.lo, a->yt.v[i], &px, &py);
		cairo_move_to(cr, a->x, py);
		cairo_line_to(cr, a->x + a->w, py);
	}
	cairo_stroke(cr);
	/* minor grid at 2..9 on logarithmic axes */
	cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);
	cairo_set_line_width(cr, 0.3);
	for (int axis = 0; axis < 2; axis++) {
		const struct vr_ticks *t = axis ? &a->yt : &a->xt;
		if (!(axis ? a->ylog : a->xlog))
			continue;
		for (double e = floor(t->lo); e < t->hi; e++)
			for (int k = 2; k <= 9; k++) {
				double v = e + log10(k);
				if (v <= t->lo || v >= t->hi)
					continue;
				vr_plot_map(a, axis ? a->xt.lo : v, axis ? v : a->yt.lo, &px, &py);
				if (axis) {
					cairo_move_to(cr, a->x, py);
					cairo_line_to(cr, a->x + a->w, py);
				} else {
					cairo_move_to(cr, px, a->y);
					cairo_line_to(cr, px, a->y + a->h);
				}
			}
	}
	cairo_stroke(cr);
	if (!a->ylog && a->yt.lo < 0 && a->yt.hi > 0) {
		vr_plot_map(a, a->xt.lo, 0, &px, &py);
		cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
		cairo_set_line_width(cr, 0.6);
		cairo_move_to(cr, a->x, py);
		cairo_line_to(cr, a->x + a->w, py);
		cairo_stroke(cr);
	}
}

void vr_plot_frame(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, bool xlabels, bool ylabels,
		   const char *xtitle, const char *ytitle)
{
	char buf[64];
	double px, py, lh;
	cairo_save(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_set_line_width(cr, 0.4);
	grid(cr, a);
	vr_plot_rgb(cr, VR_GREY);
	cairo_set_line_width(cr, 0.6);
	cairo_rectangle(cr, a->x, a->y, a->w, a->h);
	cairo_stroke(cr);
	cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
	vr_plot_text_size(cr, f, f->small, false, 0, "0", NULL, &lh);
	if (xlabels)
		for (size_t i = 0; i < a->xt.n; i++) {
			vr_plot_map(a, a->xt.v[i], a->yt.lo, &px, &py);
			tick_label(buf, sizeof buf, a->xt.v[i], a->xt.step, a->xscale, a->xlog, plain_log(&a->xt));
			vr_plot_text(cr, f, f->small, false, px, a->y + a->h + 2.5, VR_CENTER, VR_TOP, 0, buf);
		}
	double wmax = 0, hmax;
	if (ylabels) {
		label_width(cr, f, &a->yt, a->yscale, a->ylog, &wmax, &hmax);
		for (size_t i = 0; i < a->yt.n; i++) {
			vr_plot_map(a, a->xt.lo, a->yt.v[i], &px, &py);
			tick_label(buf, sizeof buf, a->yt.v[i], a->yt.step, a->yscale, a->ylog, plain_log(&a->yt));
			/* a label at the frame's bottom or top edge sits inside it: clear of
			 * the x labels at the corner and of a panel above or below */
			enum vr_valign va = py > a->y + a->h - 0.5 ? VR_BOTTOM : py < a->y + 0.5 ? VR_TOP : VR_MIDDLE;
			vr_plot_text(cr, f, f->small, false, a->x - 4,
				     va == VR_BOTTOM ? py + 1
				     : va == VR_TOP  ? py - 1
						     : py,
				     VR_RIGHT, va, 0, buf);
		}
	}
	if (xtitle)
		vr_plot_text(cr, f, f->small, false, a->x + a->w / 2, a->y + a->h + (xlabels ? lh + 4 : 3), VR_CENTER,
			     VR_TOP, 0, xtitle);
	if (ytitle) {
		double tw, th;
		vr_plot_text_size(cr, f, f->small, false, 0, ytitle, &tw, &th);
		cairo_save(cr);
		cairo_translate(cr, a->x - (ylabels ? wmax + 5 : 2) - th - 2, a->y + a->h / 2);
		cairo_rotate(cr, -M_PI / 2);
		vr_plot_text(cr, f, f->small, false, 0, 0, VR_CENTER, VR_TOP, 0, ytitle);
		cairo_restore(cr);
	}
	cairo_restore(cr);
}
