/* The plot engine: ticks, number formatting, SI prefixes, the bounded
 * envelope, and every figure drawing cleanly on every surface type. */
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "analyse.h"
#include "check.h"
#include "format.h"
#include "figures.h"
#include "pipeline.h"
#include "plot.h"
#include "series.h"
#include "tables.h"

static void test_ticks(void)
{
	static const struct {
		double lo, hi; /* data range */
		size_t max;    /* at most this many ticks */
		bool expand;
		double step;  /* expected step */
		double first; /* expected first tick */
		size_t n;     /* expected count */
	} t[] = {
		{0, 1, 6, false, 0.2, 0, 6},
		{0, 0.2, 5, false, 0.05, 0, 5},
		{0, 0.2, 6, false, 0.05, 0, 5},
		{-34.8, 34.8, 5, true, 20, -40, 5},
		{-34.8, 34.8, 9, true, 10, -40, 9},
		{0, 103, 6, false, 20, 0, 6},
		{3, 97, 11, false, 10, 10, 9},
		{-1.1e-6, 1.1e-6, 5, true, 1e-6, -2e-6, 5},
		{0.013, 0.047, 4, false, 0.01, 0.02, 3},
		{5, 5, 5, true, 0.5, 4.5, 3},
		{-5, 5, 3, true, 5, -5, 3},
		{1e5, 1e6, 10, false, 1e5, 1e5, 10},
	};
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
		struct vr_ticks k;
		vr_plot_ticks(t[i].lo, t[i].hi, t[i].max, t[i].expand, &k);
		CHECK(fabs(k.step - t[i].step) < 1e-12 * t[i].step, "ticks %zu: step %g (expected %g)", i, k.step,
		      t[i].step);
		CHECK(k.n == t[i].n, "ticks %zu: %zu ticks (expected %zu)", i, k.n, t[i].n);
		CHECK(fabs(k.v[0] - t[i].first) < 1e-9 * t[i].step, "ticks %zu: first %g (expected %g)", i, k.v[0],
		      t[i].first);
		CHECK(k.n <= t[i].max && k.n >= 2, "ticks %zu within bounds", i);
		for (size_t j = 0; j < k.n; j++) {
			double m = k.v[j] / k.step;
			CHECK(fabs(m - round(m)) < 1e-9, "ticks %zu: tick %g is a multiple of the step", i, k.v[j]);
			CHECK(k.v[j] >= k.lo - 1e-12 && k.v[j] <= k.hi + 1e-12, "ticks %zu: inside the axis", i);
			double mant = k.step / pow(10, floor(log10(k.step) + 1e-12));
			CHECK(fabs(mant - 1) < 1e-9 || fabs(mant - 2) < 1e-9 || fabs(mant - 5) < 1e-9,
			      "ticks %zu: 1-2-5 step (%g)", i, mant);
		}
		if (t[i].expand)
			CHECK(k.lo <= t[i].lo && k.hi >= t[i].hi, "ticks %zu: expanded range covers the data", i);
	}
}

static void test_format(void)
{
	static const struct {
		double v, step;
		int sig;
		const char *out;
	} t[] = {
		{0, 0.05, 0, "0"},
		{0.05, 0.05, 0, "0.05"},
		{0.1, 0.05, 0, "0.10"},
		{-20, 10, 0,
		 "\xe2\x88\x92"
		 "20"},
		{-1e-17, 0.5, 0, "0"},
		{41.869430782378721, 0, 6, "41.8694"},
		{149.15411749582913, 0, 6, "149.154"},
		{3.4774545999092573e-05, 0, 4, "3.477×10⁻⁵"},
		{-1.5183963726171562e-05, 0, 5,
		 "\xe2\x88\x92"
		 "1.5184×10⁻⁵"},
		{2e5, 0, -3, "2×10⁵"},
		{1750, 0, -5, "1750"},
		{183.25957145940458, 0, -5, "183.26"},
		{9.99996e-5, 0, 4, "1.000×10⁻⁴"},
		{0.05, 0, -3, "0.05"},
		{12345.6, 0, 3, "12346"},
	};
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
		char buf[64];
		vr_format_num(buf, sizeof buf, t[i].v, t[i].step, t[i].sig);
		CHECK(!strcmp(buf, t[i].out), "format(%g, %g, %d) = '%s' (expected '%s')", t[i].v, t[i].step, t[i].sig,
		      buf, t[i].out);
	}
	const char *p;
	CHECK(vr_format_si(3.4e-5, &p) == 1e6 && !strcmp(p, "µ"), "SI: 34 µm");
	CHECK(vr_format_si(0.034, &p) == 1e3 && !strcmp(p, "m"), "SI: 34 ms");
	CHECK(vr_format_si(0.2, &p) == 1e3 && !strcmp(p, "m"), "SI: 200 ms");
	CHECK(vr_format_si(2.5, &p) == 1 && !strcmp(p, ""), "SI: unity");
	char sub[32];
	vr_format_subscript(sub, sizeof sub, "x", 12);
	CHECK(!strcmp(sub, "x₁₂"), "subscript %s", sub);
}

static cairo_status_t count_bytes(void *closure, const unsigned char *data, unsigned int len)
{
	(void)data;
	*(size_t *)closure += len;
	return CAIRO_STATUS_SUCCESS;
}

struct svgbuf {
	char *p;
	size_t n, cap;
};

static cairo_status_t keep_bytes(void *closure, const unsigned char *data, unsigned int len)
{
	struct svgbuf *b = closure;
	if (b->n + len + 1 > b->cap) {
		size_t cap = 2 * (b->n + len + 1);
		char *q = realloc(b->p, cap);
		if (!q)
			return CAIRO_STATUS_NO_MEMORY;
		b->p = q;
		b->cap = cap;
	}
	memcpy(b->p + b->n, data, len);
	b->n += len;
	b->p[b->n] = 0;
	return CAIRO_STATUS_SUCCESS;
}

/* The vertices of path d (its "M x y L x y ..."), at most max; moves[k]
 * (when given) says whether vertex k starts a subpath. */
static size_t path_vertices(const char *d, double (*v)[2], bool *moves, size_t max)
{
	size_t n = 0;
	const char *q = d;
	while (*q && *q != '"') {
		bool move = false;
		for (; *q == ' ' || *q == 'M' || *q == 'L'; q++)
			move = move || *q == 'M';
		char *e;
		double x = strtod(q, &e), y = e > q ? strtod(e, &e) : 0;
		if (e == q)
			break;
		if (v && n < max) {
			v[n][0] = x;
			v[n][1] = y;
		}
		if (moves && n < max)
			moves[n] = move;
		n++;
		q = e;
	}
	return n;
}

/* The vertices of the SVG's longest path (the trace; the clip is a box). */
static size_t svg_vertices(const char *svg, double (*v)[2], bool *moves, size_t max)
{
	const char *longest = NULL;
	size_t best = 0;
	for (const char *d = strstr(svg, " d=\""); d; d = strstr(d + 1, " d=\"")) {
		size_t n = path_vertices(d + 4, NULL, NULL, 0);
		if (n > best) {
			best = n;
			longest = d + 4;
		}
	}
	return longest ? path_vertices(longest, v, moves, max) : 0;
}

static double seg_dist(const double p[2], const double a[2], const double b[2])
{
	double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
	double u = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0;
	u = u < 0 ? 0 : u > 1 ? 1 : u;
	return hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy);
}

/* n samples drawn as a series on a 500 x 300 pt SVG, y over [-1.2, 1.2]:
 * the vertices vr_plot_series drew; the SVG in *b, its axes in *a. */
static size_t series_svg(const double *x, const double *y, size_t n, struct vr_axes *a, struct svgbuf *b)
{
	cairo_surface_t *s = cairo_svg_surface_create_for_stream(keep_bytes, b, 500, 300);
	cairo_t *cr = cairo_create(s);
	vr_plot_axes(cr, &vr_fonts_default, 0, 0, 500, 300, 0, 1, -1.2, 1.2, true, 1, 1, true, true, NULL, NULL, a);
	size_t nv = vr_series_draw(cr, a, x, y, n, 0, 1);
	cairo_destroy(cr);
	cairo_surface_finish(s);
	cairo_surface_destroy(s);
	return nv;
}

/* The largest distance of a sample with |y| <= ymax from the polyline of
 * got vertices v (a segment into a vertex that starts a subpath, mv[k],
 * is not drawn); how many samples counted in *counted. */
static double worst_gap(const struct vr_axes *a, const double *x, const double *y, size_t n, double ymax,
			double (*v)[2], const bool *mv, size_t got, size_t *counted)
{
	double worst = 0;
	*counted = 0;
	for (size_t i = 0; i < n && got >= 2; i++) {
		if (fabs(y[i]) > ymax)
			continue;
		double px, py, best = INFINITY;
		vr_plot_map(a, x[i], y[i], &px, &py);
		for (size_t k = 0; k + 1 < got; k++)
			if (!mv || !mv[k + 1])
				best = fmin(best, seg_dist((double[2]){px, py}, v[k], v[k + 1]));
		worst = fmax(worst, best);
		++*counted;
	}
	return worst;
}

/* A trace drawn with fewer vertices than samples stays within 0.1 pt of
 * every sample, plus the 1/8-unit grid its vertices land on (0.09 pt
 * diagonal): a smooth curve with a wiggle too small to see, 1500 samples
 * (below the column envelope's threshold), checked sample by sample
 * against the polyline in the SVG. */
static void test_simplify_bound(void)
{
	enum { N = 1500 };
	static double x[N], y[N], v[N][2];
	for (size_t i = 0; i < N; i++) {
		x[i] = (double)i / (N - 1);
		y[i] = sin(2 * M_PI * 3 * x[i]) + 0.002 * sin(2 * M_PI * 400 * x[i]);
	}
	struct svgbuf b = {0};
	struct vr_axes a = {0};
	size_t nv = series_svg(x, y, N, &a, &b), counted;
	size_t got = b.p ? svg_vertices(b.p, v, NULL, N) : 0;
	CHECK(got <= nv && got + nv / 20 >= nv && nv > 10 && nv < N / 3,
	      "%zu vertices drawn, %zu in the SVG (cairo drops a repeated point), of %d samples", nv, got, N);
	double worst = worst_gap(&a, x, y, N, INFINITY, v, NULL, got, &counted);
	CHECK(worst <= 0.1 + 0.0884 + 1e-6, "every sample within 0.19 pt of the trace (%.4f)", worst);
	free(b.p);
}

/* A curve far off scale (the paper's printed response is 25 times the
 * exact one, which sets the axes) is drawn only where it passes through the
 * panel: one subpath per pass, each vertex within the panel widened by the
 * stroke, and every sample inside the panel within the simplification's
 * bound of the subpath drawn there. */
static void test_offscale_clip(void)
{
	enum { N = 1500 };
	static double x[N], y[N], v[N][2];
	static bool mv[N];
	for (size_t i = 0; i < N; i++) {
		x[i] = (double)i / (N - 1);
		y[i] = 25 * sin(2 * M_PI * 3 * x[i] + 0.3);
	}
	struct svgbuf b = {0};
	struct vr_axes a = {0};
	size_t nv = series_svg(x, y, N, &a, &b);
	size_t got = b.p ? svg_vertices(b.p, v, mv, N) : 0, passes = 0, outside = 0;
	for (size_t k = 0; k < got; k++) {
		passes += mv[k];
		outside += v[k][0] < a.x - 2.1 || v[k][0] > a.x + a.w + 2.1 || v[k][1] < a.y - 2.1 ||
			   v[k][1] > a.y + a.h + 2.1;
	}
	CHECK(passes == 6 && outside == 0 && nv <= 6 * 4,
	      "3 periods at 25x the scale: %zu subpaths (6), %zu of %zu vertices outside the widened panel", passes,
	      outside, nv);
	size_t inside;
	double worst = worst_gap(&a, x, y, N, 1.2, v, mv, got, &inside);
	CHECK(inside > 20 && worst <= 0.1 + 0.0884 + 1e-6, "%zu samples in the panel, each within 0.19 pt (%.4f)",
	      inside, worst);
	free(b.p);
}

/* Where needle first occurs in the n bytes at hay (a PDF holds NULs). */
static const char *find(const char *hay, size_t n, const char *needle)
{
	size_t k = strlen(needle);
	for (size_t i = 0; hay && i + k <= n; i++)
		if (!memcmp(hay + i, needle, k))
			return hay + i;
	return NULL;
}

static size_t occurrences(const char *hay, size_t n, const char *needle)
{
	size_t c = 0;
	for (const char *p = find(hay, n, needle); p; p = find(p + 1, n - (size_t)(p + 1 - hay), needle))
		c++;
	return c;
}

/* Text faces: no ligatures (the SVG draws "Stiffness" as nine glyphs, where
 * DejaVu's ff ligature would make it eight), and symbols inside bold text
 * set regular (LaTeX's mathematics in a bold heading), so a bold heading
 * with ω, x₁, 10⁵ and Q<sub>i0</sub> puts no bold glyph in the PDF's
 * composite (non-WinAnsi) font, while the regular face has one. */
static void test_text_faces(void)
{
	struct svgbuf b = {0};
	cairo_surface_t *s = cairo_svg_surface_create_for_stream(keep_bytes, &b, 200, 50);
	cairo_t *cr = cairo_create(s);
	vr_plot_text(cr, &vr_fonts_default, 10, false, 5, 5, VR_LEFT, VR_TOP, 0, "Stiffness");
	cairo_destroy(cr);
	cairo_surface_finish(s);
	cairo_surface_destroy(s);
	size_t glyphs = occurrences(b.p, b.n, "<use xlink:href=\"#glyph");
	CHECK(glyphs == 9, "\"Stiffness\" is %zu glyphs (9: no ligature)", glyphs);
	free(b.p);
	b = (struct svgbuf){0};
	s = cairo_pdf_surface_create_for_stream(keep_bytes, &b, 300, 50);
	cr = cairo_create(s);
	vr_plot_text(cr, &vr_fonts_default, 10, true, 5, 5, VR_LEFT, VR_TOP, 0,
		     "Mode 1 — ω (rad/s), x₁, K (N/m × 10⁵), Q<sub>i0</sub> (N/√kg)");
	vr_plot_text(cr, &vr_fonts_default, 10, false, 5, 25, VR_LEFT, VR_TOP, 0, "ω");
	cairo_destroy(cr);
	cairo_surface_finish(s);
	cairo_surface_destroy(s);
	const char *type0 = find(b.p, b.n, "/Subtype /Type0");
	const char *font = type0 ? find(type0, b.n - (size_t)(type0 - b.p), "/BaseFont /") : NULL;
	const char *plus = font ? memchr(font, '+', 20) : NULL;
	CHECK(plus && occurrences(b.p, b.n, "/Subtype /Type0") == 1 && !strncmp(plus, "+DejaVuSans\n", 12),
	      "one composite font, the regular face's (%.30s)", font ? font : "none");
	CHECK(occurrences(b.p, b.n, "DejaVuSans-Bold") > 0, "the bold face is in the PDF");
	free(b.p);
}

/* Two pages of texts as the report draws them, measured first: a wrapped
 * paragraph, a centred one, a table's cells under a scale, a label
 * under a second scale, a rotated axis title, the same texts again after
 * them, a footer on each page.  share: the page draws with the
 * measurer's laid-out texts. */
static void shared_pages(bool share, struct svgbuf *b)
{
	static const char *const texts[] = {"A paragraph long enough to wrap onto a second line of the column, with "
					    "<b>bold</b> and x₁ in it.",
					    "Mode 2: 123.4 Hz", "page 1 of 2"};
	cairo_t *m = vr_plot_measurer();
	cairo_surface_t *s = cairo_pdf_surface_create_for_stream(keep_bytes, b, 300, 300);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "2026-01-01T00:00:00Z");
	cairo_t *cr = cairo_create(s);
	vr_plot_prepare(cr);
	if (share)
		vr_plot_share_layouts(m, cr);
	double h;
	for (size_t i = 0; i < 3; i++)
		vr_plot_text_size(m, &vr_fonts_default, 9, false, 200, texts[i], NULL, &h);
	for (int page = 0; page < 2; page++) {
		vr_plot_text(cr, &vr_fonts_default, 9, false, 10, 10, VR_LEFT, VR_TOP, 200, texts[0]);
		vr_plot_text(cr, &vr_fonts_default, 9, false, 150, 60, VR_CENTER, VR_TOP, 200, texts[0]);
		cairo_save(cr);
		cairo_scale(cr, 0.875, 0.875); /* a table shrunk to the column (vr_plot_shrink's steps) */
		vr_plot_text(cr, &vr_fonts_default, 9, true, 10, 130, VR_LEFT, VR_TOP, 0, texts[1]);
		cairo_scale(cr, 0.875, 0.875); /* a schematic shrunk inside it */
		vr_plot_text(cr, &vr_fonts_default, 9, false, 10, 170, VR_LEFT, VR_TOP, 0, "m₃ = 12 kg");
		cairo_rotate(cr, -M_PI / 2); /* an axis title */
		vr_plot_text(cr, &vr_fonts_default, 9, false, -250, 20, VR_CENTER, VR_TOP, 0, texts[1]);
		cairo_restore(cr);
		vr_plot_text(cr, &vr_fonts_default, 9, true, 10, 160, VR_LEFT, VR_TOP, 0, texts[1]);
		vr_plot_text(cr, &vr_fonts_default, 9, false, 290, 280, VR_RIGHT, VR_TOP, 0, texts[2]);
		cairo_show_page(cr);
	}
	cairo_destroy(cr);
	cairo_surface_finish(s);
	cairo_surface_destroy(s);
	cairo_destroy(m);
}

/* Texts laid out once for the measurer and the pages: the same PDF, byte for
 * byte, as each laid out where it is drawn.  A cache whose layouts follow
 * the page's matrix lays them out again after the scaled table, and the
 * texts after it come out at 8.999989 pt.  The cache's unscaled layouts
 * drawn under the scales and the rotation are scaled by cairo, and every
 * glyph must fall where Pango puts it at the scaled size: at the steps of
 * vr_plot_shrink that size is a whole number of Pango units (at 0.9 Pango
 * rounds 8.1 pt to 8.099609). */
static void test_shared_layouts(void)
{
	struct svgbuf a = {0}, b = {0};
	shared_pages(false, &a);
	shared_pages(true, &b);
	CHECK(a.n > 0 && a.n == b.n && !memcmp(a.p, b.p, a.n), "a shared layout draws as its own (%zu and %zu bytes)",
	      a.n, b.n);
	free(a.p);
	free(b.p);
}

/* A label keeps its air clear of the texts placed beside it (less the
 * 1 pt the layout check allows): "mode 9" 1.5 pt after the advance of
 * "mode 7" (inks about 2.7 pt apart) is refused with 4.5 pt of air (the
 * marker labels'), taken with 2.5 (the schematic's), and taken with 4.5
 * once 6 pt away; a label over a placed text is refused with any. */
static void test_label_air(void)
{
	cairo_surface_t *s = cairo_svg_surface_create_for_stream(count_bytes, &(size_t){0}, 300, 60);
	cairo_t *cr = cairo_create(s);
	vr_plot_prepare(cr);
	vr_plot_place_begin(cr);
	const struct vr_fonts *f = &vr_fonts_default;
	double w;
	vr_plot_text_size(cr, f, f->small, false, 0, "mode 7", &w, NULL);
	vr_plot_text(cr, f, f->small, false, 10, 10, VR_LEFT, VR_TOP, 0, "mode 7");
	/* the ink starts a little right of the origin and ends before the advance */
	CHECK(!vr_plot_label(cr, f, f->small, false, 10 + w + 1.5, 10, VR_LEFT, VR_TOP, 4.5, "mode 9"),
	      "a label 1.5 pt from another is refused with 4.5 pt of air");
	CHECK(vr_plot_label(cr, f, f->small, false, 10 + w + 1.5, 30, VR_LEFT, VR_TOP, 4.5, "mode 9"),
	      "the same label in a free row is taken");
	CHECK(vr_plot_label(cr, f, f->small, false, 150, 10, VR_LEFT, VR_TOP, 2.5, "mode 5"),
	      "a label far from the rest is taken");
	double w5;
	vr_plot_text_size(cr, f, f->small, false, 0, "mode 5", &w5, NULL);
	CHECK(vr_plot_label(cr, f, f->small, false, 150 + w5 + 1.5, 10, VR_LEFT, VR_TOP, 2.5, "mode 6"),
	      "1.5 pt from another is enough with 2.5 pt of air");
	double w6;
	vr_plot_text_size(cr, f, f->small, false, 0, "mode 6", &w6, NULL);
	CHECK(vr_plot_label(cr, f, f->small, false, 150 + w5 + 1.5 + w6 + 6, 10, VR_LEFT, VR_TOP, 4.5, "mode 8"),
	      "6 pt from another is enough with 4.5 pt of air");
	CHECK(!vr_plot_label(cr, f, f->small, false, 12, 10, VR_LEFT, VR_TOP, 0, "over"),
	      "a label over a text is refused");
	CHECK(vr_plot_place_overlaps(cr, NULL, 0) == 0, "nothing overprints");
	cairo_destroy(cr);
	cairo_surface_destroy(s);
}

/* 10^6 samples draw in vertices bounded by the plot width, and the SVG stays small. */
static void test_envelope(void)
{
	size_t n = 1000000;
	double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
	if (!x || !y)
		abort();
	for (size_t i = 0; i < n; i++) {
		x[i] = (double)i / (double)n;
		y[i] = sin(2 * M_PI * 40 * x[i]) + 0.3 * sin(2 * M_PI * 1234 * x[i]);
	}
	size_t bytes = 0;
	cairo_surface_t *s = cairo_svg_surface_create_for_stream(count_bytes, &bytes, 500, 300);
	cairo_t *cr = cairo_create(s);
	struct vr_axes a = {0};
	vr_plot_axes(cr, &vr_fonts_default, 0, 0, 500, 300, 0, 1, -1.5, 1.5, true, 1, 1, true, true, "t", "y", &a);
	vr_plot_frame(cr, &vr_fonts_default, &a, true, true, "t", "y");
	size_t v = vr_series_draw(cr, &a, x, y, n, 0, 1);
	CHECK(v <= (size_t)ceil(a.w * 10 + 1) * 4, "envelope: %zu vertices for %g pt", v, a.w);
	CHECK(v > 2 * (size_t)a.w, "envelope keeps every column (%zu)", v);
	CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS, "drawing ok");
	cairo_destroy(cr);
	cairo_surface_finish(s);
	cairo_surface_destroy(s);
	CHECK(bytes < 200000, "10^6-sample SVG is %zu bytes (bound 200 kB)", bytes);
	/* sparse data are drawn exactly: every turning point is a vertex ... */
	s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 100, 100);
	cr = cairo_create(s);
	for (size_t i = 0; i < 300; i++) {
		x[i] = (double)i / 299;
		y[i] = i % 2 ? 1 : -1;
	}
	v = vr_series_draw(cr, &a, x, y, 300, 0, 1);
	CHECK(v == 300, "sparse zig-zag exact (%zu of 300 vertices)", v);
	/* ... and collinear points add nothing */
	for (size_t i = 0; i < 500; i++) {
		x[i] = (double)i / 499;
		y[i] = -1 + 2 * x[i];
	}
	v = vr_series_draw(cr, &a, x, y, 500, 0, 1);
	CHECK(v == 2, "a straight line of 500 samples is 2 vertices (%zu)", v);
	cairo_destroy(cr);
	cairo_surface_destroy(s);
	free(x);
	free(y);
}

/* Every figure draws on PDF, SVG and image surfaces without a cairo error. */
static void test_figures(const char *root)
{
	static const char *const cases[] = {"lathe-paper.yaml", "lathe.yaml"};
	for (size_t c = 0; c < 2; c++) {
		char path[1024];
		snprintf(path, sizeof path, "%s/cases/%s", root, cases[c]);
		struct pipeline p;
		struct vr_diag d = {0};
		/* with every optional analysis, so that each figure is drawn */
		CHECK(pipeline_plan(path, VR_NEED_ALL, &p, &d) == VR_OK, "%s: %s", cases[c], d.msg);
		struct vr_figure_opts fo = {.fonts = &vr_fonts_default};
		for (size_t i = 0; i < vr_nfigures && !d.status; i++) {
			if (!strcmp(vr_figures[i].name, "study") && !p.r.study)
				continue; /* a study: in the case file only (the golden test draws one) */
			CHECK(!vr_figures[i].available || vr_figures[i].available(&p.r), "%s has its data",
			      vr_figures[i].name);
			cairo_t *m = vr_plot_measurer();
			double w = 483, h = vr_figures[i].height(m, &vr_fonts_default, &p.r, w);
			cairo_destroy(m);
			CHECK(h > 100 && h < 760, "%s height %g fits a page", vr_figures[i].name, h);
			size_t bytes = 0;
			cairo_surface_t *surf[3] = {
				cairo_pdf_surface_create_for_stream(count_bytes, &bytes, w, h),
				cairo_svg_surface_create_for_stream(count_bytes, &bytes, w, h),
				cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)w, (int)h),
			};
			for (int k = 0; k < 3; k++) {
				cairo_t *cr = cairo_create(surf[k]);
				vr_plot_prepare(cr);
				vr_figures[i].draw(cr, &p.r, &fo, w, h);
				CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS, "%s on surface %d: %s",
				      vr_figures[i].name, k, cairo_status_to_string(cairo_status(cr)));
				cairo_destroy(cr);
				cairo_surface_finish(surf[k]);
				CHECK(cairo_surface_status(surf[k]) == CAIRO_STATUS_SUCCESS, "surface ok");
				cairo_surface_destroy(surf[k]);
			}
		}
		size_t pair[2];
		vr_figkit_exploded_pair(&p.r, pair);
		CHECK(pair[0] == 0 && pair[1] == 3, "%s: exploded pair is x1/x4 as in the paper (%zu, %zu)", cases[c],
		      pair[0] + 1, pair[1] + 1);
		pipeline_free(&p);
	}
}

/* One format and one unit per table column: the 20-mass chain's
 * modal amplitudes are in one form, all plain or all m×10ⁿ; its amplitudes are all in the header's unit, so no cell
 * carries one. */
static void test_columns(const char *root)
{
	char path[1024];
	struct vr_diag d = {0};
	struct pipeline p;
	snprintf(path, sizeof path, "%s/tests/data/chain-modes.yaml", root);
	CHECK(pipeline_run(path, &p, &d) == VR_OK, "%s", d.msg);
	if (d.status)
		return;
	struct vr_arena a = {0};
	struct vr_table *t = vr_table_make(&a, "modal", &p.r, 0);
	CHECK(t != NULL, "modal table");
	size_t sci = 0;
	for (size_t i = 1; t && i < t->rows; i++)
		sci += strstr(CELL(t, i, 3), "×10") != NULL;
	CHECK(t && (sci == 0 || sci == t->rows - 1), "q column in one format (%zu of %zu in ×10ⁿ)", sci,
	      t ? t->rows - 1 : 0);
	t = vr_table_make(&a, "amplitudes", &p.r, 0);
	CHECK(t && strstr(CELL(t, 0, 2), "m)") != NULL, "amplitude unit in the header: '%s'", t ? CELL(t, 0, 2) : "");
	for (size_t i = 1; t && i < t->rows; i++)
		CHECK(!strchr(CELL(t, i, 2), 'm'), "amplitude cell %zu without a unit: '%s'", i, CELL(t, i, 2));
	vr_doc_arena_free(&a);
	pipeline_free(&p);
	vr_diag_free(&d);
}

int main(int argc, char **argv)
{
	test_columns(argc > 1 ? argv[1] : ".");
	test_ticks();
	test_format();
	test_envelope();
	test_simplify_bound();
	test_offscale_clip();
	test_text_faces();
	test_shared_layouts();
	test_label_air();
	test_figures(argc > 1 ? argv[1] : ".");
	return check_summary("plot");
}
