/* caseset — one scalar of a case by its path; see caseset.h. */
#include "caseset.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"

/* The name between prefix and the next '.', into name; the rest after it. */
static const char *segment(const char *path, const char *prefix, char *name, size_t size)
{
	size_t lp = strlen(prefix);
	if (strncmp(path, prefix, lp))
		return NULL;
	const char *dot = strchr(path + lp, '.');
	if (!dot || (size_t)(dot - path - lp) >= size || dot == path + lp)
		return NULL;
	memcpy(name, path + lp, (size_t)(dot - path - lp));
	name[dot - path - lp] = 0;
	return dot + 1;
}

static bool named(const struct vr_case *c, const char *path, struct vr_param *p, char *why, size_t size)
{
	char name[80];
	const char *rest;
	if ((rest = segment(path, "masses.", name, sizeof name))) {
		size_t j = c->form == VR_FORM_TOPOLOGY ? vr_case_find_dof(c, name) : SIZE_MAX;
		if (j == SIZE_MAX || strcmp(rest, "mass")) {
			const char *near = vr_schema_nearest(name, (const char *const *)c->names, c->n);
			if (c->form != VR_FORM_TOPOLOGY)
				snprintf(why, size, "'%s': a matrix case has no masses list (expected a topology case)",
					 path);
			else if (near && strcmp(near, name))
				snprintf(why, size, "'%s' names no mass (did you mean 'masses.%s.mass'?)", path, near);
			else
				snprintf(why, size,
					 "'%s' names no mass (expected masses.NAME.mass with a mass of the case)",
					 path);
			return false;
		}
		*p = (struct vr_param){.kind = VR_P_MASS, .index = j};
		snprintf(p->unit, sizeof p->unit, "%s",
			 vr_units_si(vr_case_dim(c, j, VR_DIM_MASS))); /* kg·m² for a disc */
		return true;
	}
	if ((rest = segment(path, "springs.", name, sizeof name))) {
		for (size_t i = 0; c->form == VR_FORM_TOPOLOGY && i < c->nsprings; i++)
			if (c->springs[i].name && !strcmp(c->springs[i].name, name) &&
			    (!strcmp(rest, "stiffness") || !strcmp(rest, "damping"))) {
				bool k = !strcmp(rest, "stiffness");
				*p = (struct vr_param){.kind = k ? VR_P_STIFFNESS : VR_P_DAMPING, .index = i};
				/* a torsional spring's: that of the DOFs it joins (a lever's end is a translation) */
				const struct vr_spring *sp = &c->springs[i];
				size_t end = sp->a != VR_GROUND ? sp->a : sp->b;
				snprintf(p->unit, sizeof p->unit, "%s",
					 vr_units_si(vr_case_dim(c, end, k ? VR_DIM_STIFFNESS : VR_DIM_DAMPING)));
				return true;
			}
		const char *names[64];
		size_t nn = 0;
		for (size_t i = 0; i < c->nsprings && nn < 64; i++)
			if (c->springs[i].name)
				names[nn++] = c->springs[i].name;
		const char *near = vr_schema_nearest(name, names, nn);
		if (near && strcmp(near, name))
			snprintf(why, size, "'%s' names no spring (did you mean 'springs.%s.%s'?)", path, near, rest);
		else
			snprintf(why, size,
				 "'%s' names no spring property (expected springs.NAME.stiffness or "
				 "springs.NAME.damping "
				 "with a named spring)",
				 path);
		return false;
	}
	return false;
}

bool vr_caseset_resolve(const struct vr_case *c, const char *path, struct vr_param *p, char *why, size_t size)
{
	static const char *const speeds[3] = {"excitation.speed_rpm", "excitation.omega", "excitation.frequency_hz"};
	static const double to_si[3] = {2 * M_PI / 60, 1, 2 * M_PI};
	static const char *const units[3] = {"rpm", "rad/s", "Hz"};
	size_t i;
	char tail[32];
	why[0] = 0;
	if (strlen(path) >= sizeof p->path) {
		snprintf(why, size, "a path of %zu characters (expected a parameter path)", strlen(path));
		return false;
	}
	bool ok = named(c, path, p, why, size);
	for (int k = 0; !ok && !why[0] && k < 3; k++)
		if (!strcmp(path, speeds[k]) && c->excited) {
			*p = (struct vr_param){.kind = VR_P_SPEED, .to_si = to_si[k]};
			snprintf(p->unit, sizeof p->unit, "%s", units[k]);
			ok = true;
		}
	if (!ok && !why[0] && !strcmp(path, "damping.ratio") && !c->rayleigh.on) {
		*p = (struct vr_param){.kind = VR_P_RATIO};
		ok = true;
	}
	if (!ok && !why[0] && sscanf(path, "forces[%zu].%31s", &i, tail) == 2 && i < c->nforces &&
	    !strcmp(tail, c->forces[i].unbalance ? "unbalance" : "amplitude")) {
		*p = (struct vr_param){.kind = VR_P_FORCE, .index = i};
		snprintf(p->unit, sizeof p->unit, "%s",
			 c->forces[i].unbalance ? "kg m" : vr_units_si(vr_case_dim(c, c->forces[i].dof, VR_DIM_FORCE)));
		ok = true;
	}
	if (!ok && !why[0])
		snprintf(why, size,
			 "'%s' is not a parameter of this case (expected masses.NAME.mass, springs.NAME.stiffness or "
			 ".damping, damping.ratio, excitation.speed_rpm, .omega or .frequency_hz, or "
			 "forces[I].amplitude or .unbalance with I from 0 to %zu)",
			 path, c->nforces ? c->nforces - 1 : 0);
	if (ok)
		snprintf(p->path, sizeof p->path, "%s", path);
	return ok;
}

double vr_caseset_get(const struct vr_case *c, const struct vr_param *p)
{
	switch (p->kind) {
	case VR_P_MASS:
		return c->mass[p->index];
	case VR_P_STIFFNESS:
		return c->springs[p->index].stiffness;
	case VR_P_DAMPING:
		return c->springs[p->index].damping;
	case VR_P_RATIO:
		return c->zeta[0];
	case VR_P_SPEED:
		return c->omega / p->to_si;
	case VR_P_FORCE:
		return c->forces[p->index].amp;
	}
	return 0;
}

bool vr_caseset_apply(struct vr_case *c, const struct vr_param *p, double v, char *why, size_t size)
{
	bool positive = p->kind == VR_P_MASS || p->kind == VR_P_SPEED;
	if (!isfinite(v) || v < 0 || (positive && v == 0)) {
		snprintf(why, size, "%s = %g is out of range (expected a finite number %s 0)", p->path, v,
			 positive ? ">" : ">=");
		return false;
	}
	/* the case file's own limits, whatever the path a value comes by */
	double si = p->kind == VR_P_SPEED ? v * p->to_si : v;
	if (p->kind == VR_P_RATIO && v > 1000) {
		snprintf(why, size, "%s = %g is above 1000 (expected a ratio of critical damping, 0.05 for 5 %%)",
			 p->path, v);
		return false;
	}
	if (p->kind != VR_P_RATIO && si != 0 && (si < VR_PHYSICAL_MIN || si > VR_PHYSICAL_MAX)) {
		snprintf(why, size,
			 "%s = %g is %.3g %s in SI, outside 1e-30 to 1e30 (expected a physical value: beyond, the "
			 "solve's squares and products overflow or vanish)",
			 p->path, v, si, p->kind == VR_P_SPEED ? "rad/s" : p->unit);
		return false;
	}
	static const double to_omega[] = {
		[VR_SPEED_RPM] = 2 * M_PI / 60, [VR_SPEED_OMEGA] = 1, [VR_SPEED_HZ] = 2 * M_PI};
	switch (p->kind) {
	case VR_P_MASS:
		c->mass[p->index] = v;
		break;
	case VR_P_STIFFNESS:
		c->springs[p->index].stiffness = v;
		break;
	case VR_P_DAMPING:
		c->springs[p->index].damping = v;
		break;
	case VR_P_RATIO:
		for (size_t k = 0; k < c->n; k++)
			c->zeta[k] = v;
		break;
	case VR_P_SPEED:
		c->omega = v * p->to_si;
		c->speed_value = c->omega / to_omega[c->speed_kind];
		if (!c->t_end_given)
			c->t_end = c->t_start + 20 * M_PI / c->omega;
		break;
	case VR_P_FORCE:
		c->forces[p->index].amp = v;
		break;
	}
	return true;
}

enum vr_status vr_caseset_assign(struct vr_case *c, const char *assignment, struct vr_diag *d)
{
	const char *eq = strchr(assignment, '=');
	char path[256], why[400];
	struct vr_param p;
	double v;
	const char *bad;
	if (!eq || eq == assignment || (size_t)(eq - assignment) >= sizeof path)
		return vr_fail(d, VR_E_USAGE, "<command line>", 1, 1,
			       "--set '%.80s' is not PATH=VALUE (expected e.g. --set springs.k1.stiffness=2e5)",
			       assignment);
	memcpy(path, assignment, (size_t)(eq - assignment));
	path[eq - assignment] = 0;
	size_t sp = strcspn(path, " \t\n\r\v\f"); /* a path is one word: scanf would stop at a space */
	if (path[sp])
		return vr_fail(d, VR_E_USAGE, "<command line>", 1, sp + 1,
			       "--set '%.80s': the path holds a space (expected a path such as forces[0].amplitude, "
			       "without spaces)",
			       path);
	if (!vr_caseset_resolve(c, path, &p, why, sizeof why))
		return vr_fail(d, VR_E_USAGE, "<command line>", 1, 1, "--set %s", why);
	if (!vr_schema_parse_number(eq + 1, &v, &bad))
		return vr_fail(d, VR_E_USAGE, "<command line>", 1, (size_t)(eq - assignment) + 2,
			       "--set %s: '%.40s': %s (expected a finite decimal number)", path, eq + 1, bad);
	if (!vr_caseset_apply(c, &p, v, why, sizeof why))
		return vr_fail(d, VR_E_USAGE, "<command line>", 1, (size_t)(eq - assignment) + 2, "--set %s", why);
	return vr_case_forcing(c, d);
}
