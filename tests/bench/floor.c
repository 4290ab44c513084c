/* floor — the benchmark's floor (not a test): what Pango and Cairo alone
 * take to draw as much as a vibreport run draws, with nothing else.
 *
 * It writes OUT/report.pdf (PAGES pages) and OUT/figures/N.svg (SURFACES
 * files), drawing as many texts (of DISTINCT different strings of about
 * MEAN_BYTES bytes) and path vertices into each as tests/bench/drawcount
 * counted in the real run, in the cheapest way the libraries allow: one
 * font map, one laid-out PangoLayout per distinct text reused for every
 * drawing of it, polylines of 64 vertices stroked at once.  The PDF and the
 * SVGs are drawn on two threads, as vibreport draws them.
 *
 * Given TEXTS (drawcount's DRAWCOUNT_TEXTS file), the texts are instead the
 * run's own layouts, deserialized (text, markup's attributes, font, width,
 * wrap, alignment) in a context at 72 dpi without hinted metrics, as
 * vibreport lays them out, each drawn as often as the run drew it: the same
 * content, with the fonts, wrapped paragraphs and markup it costs Pango.
 * usage: floor OUT PDF_TEXTS DISTINCT MEAN_BYTES VERTICES PAGES SVG_TEXTS DISTINCT MEAN_BYTES VERTICES SURFACES [TEXTS]
 */
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <pango/pangocairo.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

struct job {
	const char *out;
	bool pdf;
	unsigned long texts, distinct, bytes, vertices, surfaces; /* surfaces: pages for the PDF */
	const char *texts_file;					  /* NULL: synthetic texts */
	unsigned long *order;					  /* content mode: the layout of each drawing */
};

/* Distinct text i, about bytes long: words and numbers as a report has. */
static void text_of(unsigned long i, unsigned long bytes, char *buf, size_t size)
{
	static const char *const words[] = {"Mode", "frequency", "amplitude", "Hz", "mm", "phase", "of", "the"};
	size_t len = (size_t)snprintf(buf, size, "%lu", i);
	for (unsigned long k = i; len + 1 < bytes && len + 12 < size; k = k * 7 + 3)
		len += (size_t)snprintf(buf + len, size - len, " %s", words[k % 8]);
}

/* texts and vertices spread over nsurf pages (or files) of cr's surface. */
static void draw_share(cairo_t *cr, PangoLayout **lay, const struct job *j, unsigned long page)
{
	unsigned long texts = j->texts / j->surfaces + (page < j->texts % j->surfaces);
	unsigned long verts = j->vertices / j->surfaces + (page < j->vertices % j->surfaces);
	for (unsigned long t = 0; t < texts; t++) {
		cairo_move_to(cr, 40 + (double)(t % 4) * 120, 40 + (double)(t / 4 % 60) * 12);
		size_t k = j->order ? j->order[page * (j->texts / j->surfaces) + t] : (page * 131 + t) % j->distinct;
		pango_cairo_show_layout(cr, lay[k]);
	}
	cairo_new_path(cr);
	cairo_set_line_width(cr, 0.8);
	for (unsigned long v = 0; v < verts; v++) {
		double x = 40 + (double)(v % 64) * 8, y = 100 + (double)(v / 64 % 50) * 12 + (double)(v % 7);
		if (v % 64 == 0)
			cairo_move_to(cr, x, y);
		else
			cairo_line_to(cr, x, y);
		if (v % 64 == 63 || v + 1 == verts)
			cairo_stroke(cr);
	}
}

/* The run's layouts of this job's kind from j->texts_file, j->distinct of
 * them, and j->order: layout i as often as the run drew it, in turn, the
 * pages taking equal shares (j->texts, cut to a multiple of the pages).
 * The context is set up as vibreport's are. */
static PangoLayout **read_layouts(struct job *j, PangoContext *ctx)
{
	cairo_font_options_t *fo = cairo_font_options_create();
	cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
	cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
	pango_cairo_context_set_font_options(ctx, fo);
	cairo_font_options_destroy(fo);
	pango_cairo_context_set_resolution(ctx, 72);
	FILE *f = fopen(j->texts_file, "r");
	GPtrArray *lay = g_ptr_array_new();
	GArray *order = g_array_new(FALSE, FALSE, sizeof(unsigned long));
	int kind;
	unsigned long n;
	size_t len;
	while (f && fscanf(f, "%d %lu %zu", &kind, &n, &len) == 3 && fgetc(f) == '\n') {
		char *json = g_try_malloc(len);
		if (!json || fread(json, 1, len, f) != len) {
			g_free(json);
			break;
		}
		GBytes *b = g_bytes_new_take(json, len);
		PangoLayout *l = kind == (j->pdf ? 0 : 1) ? pango_layout_deserialize(ctx, b, 0, NULL) : NULL;
		g_bytes_unref(b);
		for (unsigned long r = 0, at = lay->len; l && r < n; r++)
			g_array_append_val(order, at);
		if (l)
			g_ptr_array_add(lay, l);
	}
	if (f)
		fclose(f);
	unsigned long pages = j->surfaces ? j->surfaces : 1;
	j->texts = order->len - order->len % pages; /* whole shares: at most a page's worth fewer */
	j->distinct = lay->len;
	j->order = (unsigned long *)(void *)g_array_free(order, FALSE);
	return (PangoLayout **)g_ptr_array_free(lay, FALSE);
}

/* j->distinct (at least one) synthetic texts of about j->bytes each. */
static PangoLayout **synthetic_layouts(struct job *j, PangoContext *ctx)
{
	j->distinct = j->distinct ? j->distinct : 1;
	PangoLayout **lay = g_new0(PangoLayout *, j->distinct);
	PangoFontDescription *fd = pango_font_description_from_string("DejaVu Sans 9");
	char buf[512];
	for (unsigned long i = 0; i < j->distinct; i++) {
		lay[i] = pango_layout_new(ctx);
		pango_layout_set_font_description(lay[i], fd);
		text_of(i, j->bytes, buf, sizeof buf);
		pango_layout_set_text(lay[i], buf, -1);
	}
	pango_font_description_free(fd);
	return lay;
}

static void *run(void *arg)
{
	struct job *j = arg;
	if (!j->texts && !j->vertices)
		return NULL;
	PangoFontMap *fm = pango_cairo_font_map_new();
	PangoContext *ctx = pango_font_map_create_context(fm);
	PangoLayout **lay = j->texts_file ? read_layouts(j, ctx) : synthetic_layouts(j, ctx);
	char path[4096];
	struct job share = *j;
	share.surfaces = j->surfaces ? j->surfaces : 1;
	cairo_surface_t *s = NULL;
	for (unsigned long p = 0; lay && p < share.surfaces; p++) {
		if (j->pdf && !s) {
			snprintf(path, sizeof path, "%s/report.pdf", j->out);
			s = cairo_pdf_surface_create(path, 595.3, 841.9);
		} else if (!j->pdf) {
			snprintf(path, sizeof path, "%s/figures/%lu.svg", j->out, p);
			s = cairo_svg_surface_create(path, 500, 360);
		}
		cairo_t *cr = cairo_create(s);
		pango_cairo_update_context(cr, ctx);
		draw_share(cr, lay, &share, p);
		if (j->pdf)
			cairo_show_page(cr);
		cairo_destroy(cr);
		if (!j->pdf) {
			cairo_surface_destroy(s);
			s = NULL;
		}
	}
	if (s)
		cairo_surface_destroy(s);
	for (unsigned long i = 0; lay && i < j->distinct; i++)
		g_object_unref(lay[i]);
	g_free(lay);
	g_free(j->order);
	g_object_unref(ctx);
	g_object_unref(fm);
	return NULL;
}

int main(int argc, char **argv)
{
	if (argc != 12 && argc != 13) {
		fprintf(stderr, "usage: floor OUT PDF_TEXTS DISTINCT MEAN_BYTES VERTICES PAGES SVG_TEXTS DISTINCT "
				"MEAN_BYTES VERTICES SURFACES [TEXTS]\n");
		return 64;
	}
	unsigned long v[10];
	for (int i = 0; i < 10; i++)
		v[i] = strtoul(argv[i + 2], NULL, 10);
	char figs[4200];
	snprintf(figs, sizeof figs, "%s/figures", argv[1]);
	mkdir(argv[1], 0777);
	mkdir(figs, 0777);
	const char *texts = argc == 13 ? argv[12] : NULL;
	struct job pdf = {argv[1], true, v[0], v[1], v[2], v[3], v[4], texts, NULL};
	struct job svg = {argv[1], false, v[5], v[6], v[7], v[8], v[9], texts, NULL};
	pthread_t t;
	if (pthread_create(&t, NULL, run, &svg))
		return 70;
	run(&pdf);
	pthread_join(t, NULL);
	return 0;
}
