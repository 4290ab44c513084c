/* Golden images: every figure, with every analysis it can draw, of two
 * models -- the 6-mass lathe and a uniform 300-mass chain, where the
 * figures switch to their large-model forms (largest responders, folded or
 * spy schematic, tick rugs) -- rendered at 48 dpi and compared with
 * tests/golden/MODEL-NAME.png by pixel difference with a tolerance (fonts and
 * anti-aliasing may move a few pixels between library versions; a changed
 * figure moves many).  Both models are analysed in this one process, the
 * second while the first is still held, so a run that leaked state into
 * the next would show here.  VR_REGENERATE_GOLDEN=1 rewrites the
 * references: look at the new pictures before committing them. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "figures.h"
#include "analyse.h"
#include "plot.h"

#define DPI	       48.0
#define CHANNEL_TOL    64   /* a pixel differs when a channel moves more than this */
#define PIXEL_FRACTION 0.01 /* at most this share of pixels may differ */

static cairo_surface_t *render(const struct vr_figure *fig, const struct vr_results *r)
{
	cairo_t *m = vr_plot_measurer();
	double w = 483, h = fig->height(m, &vr_fonts_default, r, w), sc = DPI / 72;
	cairo_destroy(m);
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)(w * sc), (int)(h * sc));
	cairo_t *cr = cairo_create(s);
	cairo_scale(cr, sc, sc);
	vr_plot_prepare(cr);
	vr_plot_place_begin(cr);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	struct vr_figure_opts fo = {.fonts = &vr_fonts_default};
	fig->draw(cr, r, &fo, w, h);
	char first[200];
	size_t over = vr_plot_place_overlaps(cr, first, sizeof first);
	CHECK(over == 0, "%s: %zu overprinting texts in the layout's own record (first %s)", fig->name, over, first);
	cairo_destroy(cr);
	cairo_surface_flush(s);
	return s;
}

static void compare(const char *name, cairo_surface_t *got, cairo_surface_t *want)
{
	int w = cairo_image_surface_get_width(got), h = cairo_image_surface_get_height(got);
	CHECK(cairo_surface_status(want) == CAIRO_STATUS_SUCCESS, "%s: reference readable", name);
	if (cairo_surface_status(want))
		return;
	cairo_surface_t *conv = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
	cairo_t *cr = cairo_create(conv);
	cairo_set_source_surface(cr, want, 0, 0);
	cairo_paint(cr);
	cairo_destroy(cr);
	cairo_surface_flush(conv);
	CHECK(cairo_image_surface_get_width(want) == w && cairo_image_surface_get_height(want) == h,
	      "%s: size %dx%d (reference %dx%d)", name, w, h, cairo_image_surface_get_width(want),
	      cairo_image_surface_get_height(want));
	const unsigned char *a = cairo_image_surface_get_data(got), *b = cairo_image_surface_get_data(conv);
	int sa = cairo_image_surface_get_stride(got), sb = cairo_image_surface_get_stride(conv);
	size_t differ = 0;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++)
			for (int c = 0; c < 3; c++)
				if (abs(a[y * sa + 4 * x + c] - b[y * sb + 4 * x + c]) > CHANNEL_TOL) {
					differ++;
					break;
				}
	double frac = (double)differ / ((double)w * h);
	CHECK(frac <= PIXEL_FRACTION, "%s: %.3f %% of pixels differ from the reference (limit %.1f %%)", name,
	      100 * frac, 100 * PIXEL_FRACTION);
	cairo_surface_destroy(conv);
}

/* A uniform fixed-free chain of n unit masses and 10 kN/m springs, forced
 * at the free end, 2 % modal damping (written here, not in a file, so the
 * size is a parameter), with a study of its first spring.  */
static char *chain_case(size_t n, size_t *len)
{
	size_t cap = 400 + n * 120;
	char *b = malloc(cap);
	if (!b)
		return NULL;
	size_t k = (size_t)snprintf(b, cap, "title: uniform chain of %zu masses\nmasses:\n", n);
	for (size_t i = 1; i <= n; i++)
		k += (size_t)snprintf(b + k, cap - k, "  - {name: m%zu, mass: 1}\n", i);
	k += (size_t)snprintf(b + k, cap - k, "springs:\n  - {name: k1, between: [m1, ground], stiffness: 1e4}\n");
	for (size_t i = 2; i <= n; i++)
		k += (size_t)snprintf(b + k, cap - k, "  - {name: k%zu, between: [m%zu, m%zu], stiffness: 1e4}\n", i,
				      i - 1, i);
	k += (size_t)snprintf(
		b + k, cap - k,
		"damping: {ratio: 0.02}\nexcitation:\n  speed_rpm: 600\n  forces: [{at: m%zu, amplitude: 10}]\n"
		"study: {parameter: springs.k1.stiffness, values: {from: 5.0e3, to: 2.0e4, points: 7}, track: [m1, "
		"m%zu]}\n",
		n, n);
	*len = k;
	return b;
}

/* Every figure of one analysed model against its references. */
static void figures(const char *root, const char *model, const struct vr_results *r, bool regen)
{
	char path[1024];
	for (size_t i = 0; i < vr_nfigures; i++) {
		/* every figure draws here, but the study's, which needs a study: in the case */
		bool optional = !strcmp(vr_figures[i].name, "study") && !r->study;
		CHECK(!vr_figures[i].available || vr_figures[i].available(r) || optional, "%s: %s drawable", model,
		      vr_figures[i].name);
		if (vr_figures[i].available && !vr_figures[i].available(r))
			continue;
		cairo_surface_t *got = render(&vr_figures[i], r);
		char name[128];
		snprintf(name, sizeof name, "%s-%s", model, vr_figures[i].name);
		snprintf(path, sizeof path, "%s/tests/golden/%s.png", root, name);
		if (regen) {
			CHECK(cairo_surface_write_to_png(got, path) == CAIRO_STATUS_SUCCESS, "write %s", path);
			printf("regenerated %s\n", path);
		} else {
			cairo_surface_t *want = cairo_image_surface_create_from_png(path);
			compare(name, got, want);
			cairo_surface_destroy(want);
		}
		cairo_surface_destroy(got);
	}
}

int main(int argc, char **argv)
{
	const char *root = argc > 1 ? argv[1] : ".";
	bool regen = getenv("VR_REGENERATE_GOLDEN") && !strcmp(getenv("VR_REGENERATE_GOLDEN"), "1");
	unsigned plan = VR_NEED_FRF | VR_NEED_SPEED | VR_NEED_TRANSIENT;
	char path[1024];
	snprintf(path, sizeof path, "%s/cases/lathe.yaml", root);
	struct vr_analyse_opts o = {.plan = plan, .draws = true};
	struct vr_run *lathe = NULL, *chain = NULL, *again = NULL;
	struct vr_diag d = {0};
	size_t len = 0;
	char *bytes = chain_case(300, &len);
	CHECK(bytes != NULL, "chain case");
	CHECK(vr_analyse(path, NULL, 0, &o, &lathe, &d) == VR_OK, "%s", d.msg);
	CHECK(bytes && vr_analyse("chain-300 (generated)", (unsigned char *)bytes, len, &o, &chain, &d) == VR_OK, "%s",
	      d.msg);
	if (lathe && chain) {
		CHECK(lathe->c->n == 6 && chain->c->n == 300, "sizes %zu, %zu", lathe->c->n, chain->c->n);
		figures(root, "lathe", &lathe->r, regen);
		figures(root, "chain300", &chain->r, regen);
		/* the lathe again after the chain: the same numbers to the last bit */
		CHECK(vr_analyse(path, NULL, 0, &o, &again, &d) == VR_OK, "%s", d.msg);
		CHECK(again && !memcmp(again->h->amp, lathe->h->amp, 6 * sizeof *lathe->h->amp) &&
			      !memcmp(again->modes->omega, lathe->modes->omega, 6 * sizeof *lathe->modes->omega),
		      "a second run of the lathe in the same process gives the same amplitudes and frequencies");
	}
	vr_run_free(again);
	vr_run_free(chain);
	vr_run_free(lathe);
	vr_diag_free(&d);
	free(bytes);
	return check_summary("golden");
}
