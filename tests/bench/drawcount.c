/* drawcount — an LD_PRELOAD shim for the benchmark (not a test): counts what
 * a program draws with Pango and Cairo, per kind of surface (PDF, SVG,
 * other), so that tests/bench/floor can draw the same amount.  On exit it
 * prints one line to stderr, floor's arguments:
 *   drawcount: PDF_TEXTS DISTINCT MEAN_BYTES VERTICES PAGES  SVG_TEXTS DISTINCT MEAN_BYTES VERTICES SURFACES
 * A vertex is a move_to, line_to or curve_to (a rectangle is four).
 * With DRAWCOUNT_TEXTS=FILE it also writes each distinct layout drawn, in
 * Pango's own serialization (text, attributes, font, width, wrap,
 * alignment), with its kind and how often it was drawn, for floor's
 * content mode: per layout a line "KIND COUNT BYTES", the bytes, "\n".
 * usage: LD_PRELOAD=build/tests/libdrawcount.so PROGRAM ...
 */
#define _GNU_SOURCE
#include <cairo.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <dlfcn.h>
#include <pango/pangocairo.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { PDF, SVG, OTHER, NKINDS };

/* The counts, per kind; distinct texts by a hash set of their text. */
struct counts {
	unsigned long texts, bytes, vertices, pages, surfaces;
	unsigned long long *seen;
	size_t nseen, capseen;
};

static int kind_of_target(cairo_surface_t *t);
static struct counts count[NKINDS];
/* With DRAWCOUNT_TEXTS: per kind, each distinct layout drawn (its
 * serialization) -> how often, and the layouts in the order first drawn
 * (the table's own keys) */
static GHashTable *drawn[NKINDS];
static GPtrArray *first[NKINDS];
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER; /* the SVGs are drawn on a worker thread */

static void add(cairo_t *cr, unsigned long vertices)
{
	pthread_mutex_lock(&lock);
	count[kind_of_target(cairo_get_target(cr))].vertices += vertices;
	pthread_mutex_unlock(&lock);
}

static int kind_of_target(cairo_surface_t *t)
{
	switch (cairo_surface_get_type(t)) {
	case CAIRO_SURFACE_TYPE_PDF:
		return PDF;
	case CAIRO_SURFACE_TYPE_SVG:
		return SVG;
	default:
		return OTHER;
	}
}

static unsigned long long hash(const char *s)
{
	unsigned long long h = 1469598103934665603ULL;
	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 1099511628211ULL;
	return h;
}

static void note_text(struct counts *c, const char *text)
{
	unsigned long long h = hash(text ? text : "");
	for (size_t i = 0; i < c->nseen; i++)
		if (c->seen[i] == h)
			return;
	if (c->nseen == c->capseen) {
		size_t cap = c->capseen ? 2 * c->capseen : 256;
		unsigned long long *p = realloc(c->seen, cap * sizeof *p);
		if (!p)
			return;
		c->seen = p;
		c->capseen = cap;
	}
	c->seen[c->nseen++] = h;
}

/* One more drawing of layout on a surface of kind k (under the lock). */
static void note_layout(int k, PangoLayout *layout)
{
	GBytes *json = pango_layout_serialize(layout, PANGO_LAYOUT_SERIALIZE_DEFAULT);
	size_t n = GPOINTER_TO_SIZE(g_hash_table_lookup(drawn[k], json));
	if (!n)
		g_ptr_array_add(first[k], json);
	g_hash_table_insert(drawn[k], json, GSIZE_TO_POINTER(n + 1)); /* a key there already stays, json is freed */
}

__attribute__((constructor)) static void start(void)
{
	for (int k = 0; getenv("DRAWCOUNT_TEXTS") && k < NKINDS; k++) {
		drawn[k] = g_hash_table_new_full(g_bytes_hash, g_bytes_equal, (GDestroyNotify)g_bytes_unref, NULL);
		first[k] = g_ptr_array_new();
	}
}

/* The library's own function, found once (dlsym gives an object pointer:
 * POSIX's way to take it as a function pointer). */
#define REAL(name)                                                                                                     \
	static __typeof__(&name) real_##name;                                                                          \
	if (!real_##name)                                                                                              \
	*(void **)&real_##name = dlsym(RTLD_NEXT, #name)

void pango_cairo_show_layout(cairo_t *cr, PangoLayout *layout)
{
	REAL(pango_cairo_show_layout);
	pthread_mutex_lock(&lock);
	struct counts *c = &count[kind_of_target(cairo_get_target(cr))];
	const char *text = pango_layout_get_text(layout);
	c->texts++;
	c->bytes += text ? strlen(text) : 0;
	note_text(c, text);
	if (drawn[0])
		note_layout(kind_of_target(cairo_get_target(cr)), layout);
	pthread_mutex_unlock(&lock);
	real_pango_cairo_show_layout(cr, layout);
}

void cairo_move_to(cairo_t *cr, double x, double y)
{
	REAL(cairo_move_to);
	add(cr, 1);
	real_cairo_move_to(cr, x, y);
}

void cairo_line_to(cairo_t *cr, double x, double y)
{
	REAL(cairo_line_to);
	add(cr, 1);
	real_cairo_line_to(cr, x, y);
}

void cairo_curve_to(cairo_t *cr, double x1, double y1, double x2, double y2, double x3, double y3)
{
	REAL(cairo_curve_to);
	add(cr, 1);
	real_cairo_curve_to(cr, x1, y1, x2, y2, x3, y3);
}

void cairo_rectangle(cairo_t *cr, double x, double y, double w, double h)
{
	REAL(cairo_rectangle);
	add(cr, 4);
	real_cairo_rectangle(cr, x, y, w, h);
}

void cairo_show_page(cairo_t *cr)
{
	REAL(cairo_show_page);
	pthread_mutex_lock(&lock);
	count[kind_of_target(cairo_get_target(cr))].pages++;
	pthread_mutex_unlock(&lock);
	real_cairo_show_page(cr);
}

cairo_surface_t *cairo_svg_surface_create_for_stream(cairo_write_func_t fn, void *closure, double w, double h)
{
	REAL(cairo_svg_surface_create_for_stream);
	pthread_mutex_lock(&lock);
	count[SVG].surfaces++;
	pthread_mutex_unlock(&lock);
	return real_cairo_svg_surface_create_for_stream(fn, closure, w, h);
}

cairo_surface_t *cairo_svg_surface_create(const char *path, double w, double h)
{
	REAL(cairo_svg_surface_create);
	pthread_mutex_lock(&lock);
	count[SVG].surfaces++;
	pthread_mutex_unlock(&lock);
	return real_cairo_svg_surface_create(path, w, h);
}

static void write_layouts(const char *path)
{
	FILE *f = fopen(path, "w");
	for (int k = 0; f && k < NKINDS; k++) {
		for (guint i = 0; i < first[k]->len; i++) {
			GBytes *json = first[k]->pdata[i];
			size_t len;
			const void *data = g_bytes_get_data(json, &len);
			fprintf(f, "%d %zu %zu\n", k, GPOINTER_TO_SIZE(g_hash_table_lookup(drawn[k], json)), len);
			fwrite(data, 1, len, f);
			fputc('\n', f);
		}
	}
	if (!f || fclose(f))
		fprintf(stderr, "drawcount: cannot write %s\n", path);
}

__attribute__((destructor)) static void report(void)
{
	if (drawn[0])
		write_layouts(getenv("DRAWCOUNT_TEXTS"));
	/* the floor's arguments, in its order */
	fprintf(stderr, "drawcount: %lu %zu %lu %lu %lu  %lu %zu %lu %lu %lu\n", count[PDF].texts, count[PDF].nseen,
		count[PDF].texts ? count[PDF].bytes / count[PDF].texts : 0, count[PDF].vertices, count[PDF].pages,
		count[SVG].texts, count[SVG].nseen, count[SVG].texts ? count[SVG].bytes / count[SVG].texts : 0,
		count[SVG].vertices, count[SVG].surfaces);
}
