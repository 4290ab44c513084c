/* caseexcite — the case file's damping: and excitation: blocks.
 *
 * Part of the case stage (casewalk.h): fills the case's modal damping
 * ratios and its forcing (speed, fixed forces and unbalances as phasors,
 * floor motion), checking types and ranges; what the forcing does to the
 * model is model's and response's job.
 */
#include "caseexcite.h"

#include <math.h>
#include <string.h>

enum vr_status vr_caseexcite_damping(struct vr_casewalk *x, yaml_node_t *map)
{
	static const struct vr_field tab[] = {{"ratio", false}};
	struct vr_case *c = x->c;
	yaml_node_t *v[1];
	enum vr_status s;
	if ((s = fields(x, map, "damping", tab, 1, v)) || !v[0])
		return s;
	c->loc_zeta = loc_of(v[0]);
	if (v[0]->type == YAML_SEQUENCE_NODE) {
		if (seq_len(v[0]) != c->n)
			return at(x, v[0],
				  "damping ratio lists %zu values (expected one number, or %zu: one "
				  "per mode)",
				  seq_len(v[0]), c->n);
		for (size_t i = 0; i < c->n; i++)
			if ((s = vr_schema_number_range(&x->y, seq_at(x, v[0], i), "damping ratio", &c->zeta[i],
							false)))
				return s;
		return VR_OK;
	}
	double z;
	if ((s = vr_schema_number_range(&x->y, v[0], "damping ratio", &z, false)))
		return s;
	for (size_t i = 0; i < c->n; i++)
		c->zeta[i] = z;
	return VR_OK;
}

/* One force: a fixed amplitude (N), or a rotating unbalance m e (kg m)
 * whose force m e w^2 follows the speed; several on one mass add as
 * phasors. */
static enum vr_status parse_force(struct vr_casewalk *x, yaml_node_t *m, const struct vr_field *ftab)
{
	struct vr_case *c = x->c;
	yaml_node_t *f[4];
	size_t j;
	double amp, ph = 0;
	enum vr_status s;
	if ((s = fields(x, m, "a force", ftab, 4, f)) ||
	    (s = vr_casewalk_dof_ref(x, f[0], "force location", false, &j)))
		return s;
	if (!f[1] == !f[3])
		return at(x, m, "%s (expected exactly one of amplitude (N) or unbalance (m e, kg m))",
			  f[1] ? "a force with both amplitude and unbalance"
			       : "a force without amplitude or unbalance");
	if ((s = vr_schema_number_range(&x->y, f[1] ? f[1] : f[3], f[1] ? "force amplitude" : "unbalance", &amp,
					false)) ||
	    (s = f[2] ? vr_schema_number(&x->y, f[2], "force phase", &ph) : VR_OK))
		return s;
	if (f[3] && !c->unb_re && (!ALLOC(x, c->unb_re, c->n) || !ALLOC(x, c->unb_im, c->n)))
		return x->y.d->status;
	(f[1] ? c->force_re : c->unb_re)[j] += amp * cos(ph);
	(f[1] ? c->force_im : c->unb_im)[j] += amp * sin(ph);
	return VR_OK;
}

enum vr_status vr_caseexcite_parse(struct vr_casewalk *x, yaml_node_t *map)
{
	static const struct vr_field tab[] = {
		{"speed_rpm", false}, {"omega", false}, {"frequency_hz", false}, {"forces", false}, {"base", false}};
	static const struct vr_field btab[] = {{"amplitude", true}, {"phase", false}};
	static const struct vr_field ftab[] = {
		{"at", true}, {"amplitude", false}, {"phase", false}, {"unbalance", false}};
	struct vr_case *c = x->c;
	yaml_node_t *v[5];
	enum vr_status s;
	yaml_node_t *bv[2];
	if ((s = fields(x, map, "excitation", tab, 5, v)))
		return s;
	if (!v[3] && !v[4])
		return at(x, map, "no forces and no base motion (expected forces: [...] or base: {amplitude: ...})");
	if (v[4]) {
		if ((s = fields(x, v[4], "excitation.base", btab, 2, bv)) ||
		    (s = vr_schema_number_range(&x->y, bv[0], "base amplitude (m)", &c->base_amp, false)) ||
		    (bv[1] && (s = vr_schema_number(&x->y, bv[1], "base phase", &c->base_phase))))
			return s;
		c->base_given = true;
	}
	int given = -1;
	for (int i = 0; i < 3; i++) {
		if (!v[i])
			continue;
		if (given >= 0)
			return at(x, v[i],
				  "both %s and %s are given (expected exactly one of speed_rpm, omega, "
				  "frequency_hz)",
				  tab[given].key, tab[i].key);
		given = i;
	}
	if (given < 0)
		return at(x, map, "no forcing speed (expected exactly one of speed_rpm, omega, frequency_hz)");
	c->speed_kind = (enum vr_speed_kind)given;
	c->loc_speed = loc_of(v[given]);
	if ((s = vr_schema_number_range(&x->y, v[given], tab[given].key, &c->speed_value, true)))
		return s;
	static const double to_omega[] = {
		[VR_SPEED_RPM] = 2 * M_PI / 60, [VR_SPEED_OMEGA] = 1, [VR_SPEED_HZ] = 2 * M_PI};
	c->omega = c->speed_value * to_omega[given];
	if (!isfinite(c->omega))
		return at(x, v[given], "%s overflows (expected a finite speed)", tab[given].key);
	if (v[3] && (s = list(x, v[3], "forces")))
		return s;
	if (v[3] && seq_len(v[3]) == 0)
		return at(x, v[3], "forces is an empty list (expected at least one force)");
	for (size_t i = 0; v[3] && i < seq_len(v[3]) && !s; i++)
		s = parse_force(x, seq_at(x, v[3], i), ftab);
	for (size_t j = 0; j < c->n && !s; j++) { /* at the running speed, with m e w^2 */
		double fr, fi;
		vr_case_force_at(c, j, c->omega, &fr, &fi);
		c->force_amp[j] = hypot(fr, fi);
		c->force_phase[j] = c->force_amp[j] > 0 ? atan2(fi, fr) : 0;
	}
	return s;
}
