/* placeholders — the registry of a template's ${name} (see placeholders.h). */
#include "placeholders.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "case.h"
#include "critical.h"
#include "format.h"
#include "modal.h"
#include "response.h"
#include "words.h"

static void num(char *buf, size_t size, double v, int sig)
{
	vr_format_num(buf, size, v, 0, sig);
}

static void p_title(const struct vr_results *r, char *buf, size_t size)
{
	vr_format_escape(buf, size, r->c->title);
}

static void p_description(const struct vr_results *r, char *buf, size_t size)
{
	vr_format_escape(buf, size, r->c->description ? r->c->description : "");
}

static void p_source(const struct vr_results *r, char *buf, size_t size)
{
	vr_format_escape(buf, size, r->c->source ? r->c->source : "");
}

static void p_case(const struct vr_results *r, char *buf, size_t size)
{
	vr_format_escape(buf, size, r->c->path);
}

static void p_dof(const struct vr_results *r, char *buf, size_t size)
{
	snprintf(buf, size, "%zu", r->c->n);
}

/* What the model is made of, in words: lumped masses each along one axis,
 * discs each turning about one, or the mix of both (with rigid bodies). */
static void p_idealisation(const struct vr_results *r, char *buf, size_t size)
{
	const struct vr_case *c = r->c;
	size_t rot = 0;
	for (size_t j = 0; j < c->n; j++)
		rot += vr_case_kind(c, j) == VR_ROTATION;
	if (rot == 0 && c->nbodies == 0 && c->n == 1)
		snprintf(buf, size, "a single lumped mass on springs. It moves along one axis");
	else if (rot == 0 && c->nbodies == 0)
		snprintf(buf, size, "%zu lumped masses joined by springs. Each mass moves along one axis", c->n);
	else if (rot == c->n)
		snprintf(buf, size, "%zu disc%s joined by torsional springs. Each disc turns about one axis", c->n,
			 c->n == 1 ? "" : "s");
	else if (c->nbodies) { /* a body is a translation and its pitch */
		size_t masses = c->n - 2 * c->nbodies - (rot - c->nbodies);
		char more[64] = "";
		if (masses)
			snprintf(more, sizeof more, " and %zu lumped mass%s", masses, masses == 1 ? "" : "es");
		snprintf(buf, size,
			 "%zu rigid bod%s%s on springs, %zu degrees of freedom in all. Each body moves along one axis "
			 "and pitches about its centre of mass, its springs and forces acting at lever arms",
			 c->nbodies, c->nbodies == 1 ? "y" : "ies", more, c->n);
	} else
		snprintf(buf, size,
			 "%zu degrees of freedom joined by springs, %zu translation%s along one axis and %zu "
			 "rotation%s about one",
			 c->n, c->n - rot, c->n - rot == 1 ? "" : "s", rot, rot == 1 ? "" : "s");
}

static void p_springs(const struct vr_results *r, char *buf, size_t size)
{
	snprintf(buf, size, "%zu", r->c->nsprings);
}

static void p_omega(const struct vr_results *r, char *buf, size_t size)
{
	num(buf, size, r->h->omega, -5);
}

static void p_speed_rpm(const struct vr_results *r, char *buf, size_t size)
{
	num(buf, size, r->h->omega * 60 / (2 * M_PI), -5);
}

static void p_frequency_hz(const struct vr_results *r, char *buf, size_t size)
{
	num(buf, size, r->h->omega / (2 * M_PI), -4);
}

static void p_largest(const struct vr_results *r, char *buf, size_t size)
{
	vr_format_escape(buf, size, r->c->labels[r->h->largest]);
}

static void p_largest_amplitude(const struct vr_results *r, char *buf, size_t size)
{
	vr_words_length(r, r->h->largest, buf, size, r->h->amp[r->h->largest]);
}

static void p_lowest_frequency(const struct vr_results *r, char *buf, size_t size)
{
	const struct vr_modal *m = r->modes;
	num(buf, size, m->omega[m->rigid < m->count ? m->rigid : 0], 6);
}

static void p_highest_frequency(const struct vr_results *r, char *buf, size_t size)
{
	num(buf, size, r->modes->omega[r->modes->count - 1], 6);
}

static void p_nearest_mode(const struct vr_results *r, char *buf, size_t size)
{
	snprintf(buf, size, "%zu", vr_words_nearest_mode(r) + 1);
}

static void p_nearest_frequency(const struct vr_results *r, char *buf, size_t size)
{
	num(buf, size, r->modes->omega[vr_words_nearest_mode(r)], 6);
}

/* API 684's separation of the nearest mode, of the operating speed */
static void p_margin(const struct vr_results *r, char *buf, size_t size)
{
	char tmp[64];
	double sep = vr_critical_separation(r->h->omega, r->modes->omega[vr_words_nearest_mode(r)]);
	num(tmp, sizeof tmp, fabs(sep) * 100, 4);
	snprintf(buf, size, "%s %%", tmp);
}

/* how the reported steady state was found */
static void p_method(const struct vr_results *r, char *buf, size_t size)
{
	const struct vr_harmonic *h = r->h;
	const struct vr_modal *m = r->modes;
	char res[48];
	num(res, sizeof res, h->residual, 2);
	if (h->direct)
		snprintf(buf, size, "the exact solution of (K − ω²M + iωC)X = F");
	else if (m->count == m->n)
		snprintf(buf, size,
			 "the modal sum over all %zu modes, exact for modal damping (the residual of "
			 "(K − ω²M + iωC)X = F is %s)",
			 m->n, res);
	else
		snprintf(buf, size,
			 "the modal sum over the lowest %zu of %zu modes: the others are left out, and the "
			 "residual ‖(K − ω²M + iωC)X − F‖/‖F‖ = %s says by how much",
			 m->count, m->n, res);
}

static void p_rigid_modes(const struct vr_results *r, char *buf, size_t size)
{
	snprintf(buf, size, "%zu", r->modes->rigid);
}

/* In the order the manual lists them. */
const struct vr_placeholder vr_placeholders[] = {
	{.name = "title", .about = "the case's title", .text = p_title},
	{.name = "description", .about = "the case's description", .text = p_description},
	{.name = "source", .about = "the case's source (a paper, a textbook)", .text = p_source},
	{.name = "case", .about = "the case file's path", .text = p_case},
	{.name = "dof", .about = "the number of degrees of freedom", .text = p_dof},
	{.name = "idealisation",
	 .about = "what the model is made of: lumped masses, discs, rigid bodies or the mix",
	 .text = p_idealisation},
	{.name = "springs", .about = "the number of springs", .text = p_springs},
	{.name = "omega", .forced = true, .about = "the forcing frequency in rad/s", .text = p_omega},
	{.name = "speed",
	 .forced = true,
	 .about = "the operating speed in the case's own terms (rpm, else Hz)",
	 .text = vr_words_speed},
	{.name = "speed_rpm", .forced = true, .about = "the operating speed in rpm", .text = p_speed_rpm},
	{.name = "frequency_hz", .forced = true, .about = "the forcing frequency in Hz", .text = p_frequency_hz},
	{.name = "zeta", .about = "the damping, in words", .text = vr_words_zeta},
	{.name = "largest", .forced = true, .about = "the DOF with the largest steady amplitude", .text = p_largest},
	{.name = "largest_amplitude",
	 .forced = true,
	 .about = "that amplitude, with its unit",
	 .text = p_largest_amplitude},
	{.name = "lowest_frequency",
	 .about = "the lowest elastic natural frequency in rad/s",
	 .text = p_lowest_frequency},
	{.name = "highest_frequency", .about = "the highest natural frequency in rad/s", .text = p_highest_frequency},
	{.name = "nearest_mode", .forced = true, .about = "the mode nearest the forcing", .text = p_nearest_mode},
	{.name = "nearest_frequency",
	 .forced = true,
	 .about = "its natural frequency in rad/s",
	 .text = p_nearest_frequency},
	{.name = "margin",
	 .forced = true,
	 .about = "its separation from the operating speed (API 684), in percent",
	 .text = p_margin},
	{.name = "rigid_modes", .about = "the number of rigid-body modes", .text = p_rigid_modes},
	{.name = "method", .forced = true, .about = "how the steady state was found", .text = p_method},
};
const size_t vr_nplaceholders = sizeof vr_placeholders / sizeof vr_placeholders[0];

const struct vr_placeholder *vr_placeholders_find(const char *name)
{
	for (size_t i = 0; i < vr_nplaceholders; i++)
		if (!strcmp(vr_placeholders[i].name, name))
			return &vr_placeholders[i];
	return NULL;
}

void vr_placeholders_names(char *buf, size_t size)
{
	size_t o = 0;
	buf[0] = 0;
	for (size_t i = 0; i < vr_nplaceholders && o < size; i++) {
		int n = snprintf(buf + o, size - o, "%s%s", i ? ", " : "", vr_placeholders[i].name);
		o += n > 0 ? (size_t)n : 0;
	}
}

void vr_placeholders_roff(FILE *f)
{
	for (size_t i = 0; i < vr_nplaceholders; i++)
		fprintf(f, ".TP\n.B ${%s}\n%c%s%s.\n", vr_placeholders[i].name,
			toupper((unsigned char)vr_placeholders[i].about[0]), vr_placeholders[i].about + 1,
			vr_placeholders[i].forced ? " (needs an excitation)" : "");
}
