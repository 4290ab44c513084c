/* cost — the operations a case asks for, before it runs (see cost.h). */
#include "cost.h"

#include "run.h"

void vr_cost_estimate(const struct vr_case *c, unsigned plan, struct vr_cost *out)
{
	double n = (double)c->n, n2 = n * n, n3 = n2 * n;
	double m = c->modes && c->modes < c->n ? (double)c->modes : n;
	bool excited = c->excited;
	*out = (struct vr_cost){.solve = 10 * n3};
	/* the steady state: a complex LU with dashpots, else the modal sum */
	double steady = excited ? 11 * n3 + 8 * n * m : 0;
	double orders = 1 + (double)c->norders;
	out->steady = steady * orders;
	if (excited && (c->frf_on || (plan & VR_NEED_FRF)))
		out->frf = (double)c->frf_points * 8 * n2;
	if (excited && (c->sweep_on || (plan & VR_NEED_SPEED)))
		out->speed = (double)c->sweep_points * 8 * n2 * orders;
	if (c->transient_on || (excited && (plan & VR_NEED_TRANSIENT)))
		out->transient = (double)c->transient_samples * 2 * n * m;
	if (excited && (c->measures_on || (plan & VR_NEED_MEASURES)))
		/* a dozen what-ifs: re-solved whole up to 100 DOF, rank-one updates above */
		out->measures = c->n <= 100 ? 12 * (out->solve + steady) : 12 * 8 * n2;
	if (c->study.on)
		out->study = (double)c->study.nvalues * (out->solve + steady);
	out->total = out->solve + out->steady + out->frf + out->speed + out->transient + out->measures + out->study;
}

enum vr_status vr_cost_check(const struct vr_case *c, unsigned plan, struct vr_diag *d)
{
	struct vr_cost k;
	vr_cost_estimate(c, plan, &k);
	if (k.total <= VR_COST_CEILING || c->allow_cost)
		return VR_OK;
	/* blamed on its largest part, where the case asks for it */
	const struct {
		double v;
		const char *what;
		struct vr_loc loc;
	} part[] = {
		{k.solve + k.steady, "the model's size", c->dof_loc ? c->dof_loc[0] : (struct vr_loc){0}},
		{k.frf, "analysis.frequency_response's points", c->loc_frf_points},
		{k.speed, "analysis.speed_sweep's points", c->loc_sweep_points},
		{k.transient, "analysis.transient's samples", c->loc_transient_samples},
		{k.measures, "analysis.measures", (struct vr_loc){0}},
		{k.study, "the study's values", c->study.loc_v},
	};
	size_t big = 0;
	for (size_t i = 1; i < sizeof part / sizeof part[0]; i++)
		big = part[i].v > part[big].v ? i : big;
	return vr_fail(d, VR_E_DATA, c->path, part[big].loc.line, part[big].loc.col,
		       "the case asks for about %.2g floating-point operations, %.2g of them for %s, above the %.0e "
		       "a run takes on unasked (expected a smaller request, or analysis.allow_cost: true to run it "
		       "anyway)",
		       k.total, part[big].v, part[big].what, VR_COST_CEILING);
}
