/* Golden images: each figure of the paper case rendered at 48 dpi and compared
 * with tests/golden/NAME.png by pixel difference with a tolerance (fonts and
 * anti-aliasing may move a few pixels between library versions; a changed
 * figure moves many).  VR_REGENERATE_GOLDEN=1 rewrites the references: look
 * at the new pictures before committing them. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "figures.h"
#include "pipeline.h"
#include "plot.h"

#define DPI 48.0
#define CHANNEL_TOL 64     /* a pixel differs when a channel moves more than this */
#define PIXEL_FRACTION 0.01 /* at most this share of pixels may differ */

static cairo_surface_t *render(const struct vr_figure *fig, const struct vr_results *r)
{
	double w = 483, h = fig->height(r, w), sc = DPI / 72;
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)(w * sc), (int)(h * sc));
	cairo_t *cr = cairo_create(s);
	cairo_scale(cr, sc, sc);
	vr_plot_prepare(cr);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	struct vr_figure_opts fo = {.fonts = &vr_fonts_default};
	fig->draw(cr, r, &fo, w, h);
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

int main(int argc, char **argv)
{
	const char *root = argc > 1 ? argv[1] : ".";
	bool regen = getenv("VR_REGENERATE_GOLDEN") && !strcmp(getenv("VR_REGENERATE_GOLDEN"), "1");
	char path[1024];
	snprintf(path, sizeof path, "%s/cases/lathe.yaml", root);
	struct pipeline p;
	struct vr_diag d = {0};
	CHECK(pipeline_run(path, &p, &d) == VR_OK, "%s", d.msg);
	for (size_t i = 0; i < vr_nfigures && !d.status; i++) {
		if (vr_figures[i].available && !vr_figures[i].available(&p.r))
			continue; /* an optional analysis this run did not do */
		cairo_surface_t *got = render(&vr_figures[i], &p.r);
		snprintf(path, sizeof path, "%s/tests/golden/%s.png", root, vr_figures[i].name);
		if (regen) {
			CHECK(cairo_surface_write_to_png(got, path) == CAIRO_STATUS_SUCCESS, "write %s", path);
			printf("regenerated %s\n", path);
		} else {
			cairo_surface_t *want = cairo_image_surface_create_from_png(path);
			compare(vr_figures[i].name, got, want);
			cairo_surface_destroy(want);
		}
		cairo_surface_destroy(got);
	}
	pipeline_free(&p);
	return check_summary("golden");
}
