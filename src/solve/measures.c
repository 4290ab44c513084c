/* measures — sensitivities, what-if changes and a tuned absorber. */
#include "measures.h"
#include "format.h"

#include "cplx.h"
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void vr_measures_den_hartog(double mu, double m, double w, double *ma, double *ka, double *ca)
{
	double wa = w / (1 + mu), za = sqrt(3 * mu / (8 * pow(1 + mu, 3)));
	*ma = mu * m;
	*ka = *ma * wa * wa;
	*ca = 2 * za * *ma * wa;
}

void vr_measures_free(struct vr_measures *ms)
{
	if (!ms)
		return;
	for (size_t i = 0; i < ms->nmeas; i++)
		free(ms->meas[i].amp);
	free(ms->meas);
	free(ms->sens);
	free(ms);
}

static void amplitudes(const double complex *X, size_t n, double *amp)
{
	for (size_t j = 0; j < n; j++)
		amp[j] = cabs(X[j]);
}

/* The nominal model at another speed, on its own modes: the forces follow
 * the speed only through the floor's push (k + i w c) y. */
static enum vr_status at_speed(const struct vr_case *c, const struct vr_model *m, const struct vr_modal *modes,
			       double w, double *fr, double *fi, struct vr_harmonic **hv, double *amp,
			       struct vr_diag *d)
{
	size_t n = c->n;
	vr_model_forces_at(m, c, w, fr, fi);
	vr_harmonic_free(*hv);
	*hv = NULL;
	enum vr_status s = vr_response_harmonic(n, m->M, m->K, m->physical_damping ? m->C : NULL, modes, c->zeta, fr,
						fi, w, hv, d);
	if (!s)
		memcpy(amp, (*hv)->amp, n * sizeof *amp);
	return s;
}

/* Largest |normalized| first; values equal to round-off (symmetric springs)
 * keep the parameters' order, so the ranking does not flip with the BLAS. */
static int by_sensitivity(const void *a, const void *b)
{
	const struct vr_sensitivity *x = a, *y = b;
	double kx = fabs(x->normalized), ky = fabs(y->normalized);
	if (fabs(kx - ky) > 1e-9 * fmax(kx, ky))
		return kx < ky ? 1 : -1;
	double dx = fabs(x->dA_dp), dy = fabs(y->dA_dp);
	if (fabs(dx - dy) > 1e-9 * fmax(dx, dy))
		return dx < dy ? 1 : -1;
	return x->index < y->index ? -1 : x->index > y->index;
}

static int by_gain(const void *a, const void *b)
{
	const struct vr_measure *x = a, *y = b;
	return x->target_change > y->target_change ? 1 : x->target_change < y->target_change ? -1 : 0;
}

/* Z^-1 u for u = e_a - e_b (VR_GROUND drops a term): by the LU of Z, or,
 * when the steady state is a modal sum, as Phi diag(1/den) Phi^T u in
 * O(n count) with no n x n matrix at all. */
struct zsolver {
	size_t n;
	const double complex *lu; /* n*n LU of Z, or NULL: modal */
	const lapack_int *ipiv;
	const struct vr_modal *modes;
	const double complex *den; /* count: lambda_k - w^2 + i w c_k */
	double complex *y;	   /* count, workspace */
};

static void zsolve(const struct zsolver *z, size_t a, size_t b, double complex *g)
{
	size_t n = z->n;
	if (z->lu) {
		memset(g, 0, n * sizeof *g);
		if (a != VR_GROUND)
			g[a] += 1;
		if (b != VR_GROUND)
			g[b] -= 1;
		LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, (const lapack_complex_double *)z->lu,
			       (lapack_int)n, z->ipiv, (lapack_complex_double *)g, (lapack_int)n);
		return;
	}
	const struct vr_modal *m = z->modes;
	for (size_t k = 0; k < m->basis; k++) {
		const double *p = m->phi + k * n;
		z->y[k] = ((a != VR_GROUND ? p[a] : 0) - (b != VR_GROUND ? p[b] : 0)) / z->den[k];
	}
	for (size_t i = 0; i < n; i++)
		g[i] = 0;
	for (size_t k = 0; k < m->basis; k++) {
		const double *p = m->phi + k * n;
		for (size_t i = 0; i < n; i++)
			g[i] += p[i] * z->y[k];
	}
}

/* A change of one element between a and b, delta (N/m, complex: i w c for a
 * damper) in the dynamic stiffness, by Sherman-Morrison on the nominal Z:
 * X' = X0 - g delta (u^T X0) / (1 + delta u^T g) with g = Z^-1 u, where X0
 * adds the floor's push delta y through a changed element to the ground (y:
 * the floor's motion under it; 0 for the absorber's reduced spring, whose
 * other end is a free mass, not the floor).  Exact for the
 * nominal damping matrix, held as the sensitivities hold it.  On return g
 * holds X'. */
static void update(const struct zsolver *z, const double complex *X, size_t a, size_t b, double complex y,
		   double complex delta, double complex *g, double complex *Xn)
{
	size_t n = z->n;
	zsolve(z, a, b, g);
	for (size_t i = 0; i < n; i++)
		Xn[i] = X[i] + delta * y * g[i];
	double complex uX = (a != VR_GROUND ? Xn[a] : 0) - (b != VR_GROUND ? Xn[b] : 0);
	double complex ug = (a != VR_GROUND ? g[a] : 0) - (b != VR_GROUND ? g[b] : 0);
	double complex f = delta * uX / (1 + delta * ug);
	for (size_t i = 0; i < n; i++)
		Xn[i] -= g[i] * f;
}

/* Everything one vr_measures_compute call works with; work_free owns the
 * buffers.  Up to VR_WHATIF_EXACT_MAX DOF (small) every what-if is a new
 * model in M2/K2/C2 solved from scratch (new modes, new modal damping);
 * above (large), each is an exact low-rank update of the nominal dynamic
 * stiffness, damping held, and M2/K2/C2 are not allocated. */
struct work {
	const struct vr_case *c;
	const struct vr_model *m;
	const struct vr_modal *modes;
	const struct vr_harmonic *h;
	size_t n, N1, target;
	bool large;
	double w, A;
	double *Ct, *M2, *K2, *C2, *fr, *fi; /* Ct: the total damping, dashpots and modal */
	double complex *Z, *X, *lam, *g, *Xn, *den, *ywork;
	lapack_int *ipiv;
	size_t *pick;
	struct vr_harmonic *hv;
	struct zsolver zs;
	struct vr_measures *ms;
};

static void work_free(struct work *k)
{
	vr_measures_free(k->ms);
	free(k->pick);
	vr_harmonic_free(k->hv);
	free(k->Ct);
	free(k->M2);
	free(k->K2);
	free(k->C2);
	free(k->fr);
	free(k->fi);
	free(k->Z);
	free(k->X);
	free(k->lam);
	free(k->g);
	free(k->Xn);
	free(k->den);
	free(k->ywork);
	free(k->ipiv);
}

static enum vr_status work_alloc(struct work *k, struct vr_diag *d)
{
	size_t n = k->n, nm = k->modes->basis, nsp = k->c->form == VR_FORM_TOPOLOGY ? k->c->nsprings : 0;
	size_t big = k->large ? 0 : k->N1 * k->N1;
	bool direct = k->h->direct;
	k->ms = calloc(1, sizeof *k->ms);
	k->Ct = direct || !k->large ? calloc(n * n, sizeof *k->Ct) : NULL;
	k->M2 = calloc(big, sizeof *k->M2);
	k->K2 = calloc(big, sizeof *k->K2);
	k->C2 = calloc(big, sizeof *k->C2);
	k->fr = k->large ? calloc(n, sizeof *k->fr) : NULL; /* at_speed's forces */
	k->fi = k->large ? calloc(n, sizeof *k->fi) : NULL;
	k->Z = direct ? calloc(n * n, sizeof *k->Z) : NULL;
	k->X = calloc(n, sizeof *k->X);
	k->lam = calloc(n, sizeof *k->lam);
	k->g = calloc(n, sizeof *k->g);
	k->Xn = calloc(n, sizeof *k->Xn);
	k->den = calloc(nm, sizeof *k->den);
	k->ywork = calloc(nm, sizeof *k->ywork);
	k->ipiv = calloc(n, sizeof *k->ipiv);
	k->pick = calloc(nsp ? nsp : 1, sizeof *k->pick);
	if (!k->ms || (!k->large && (!k->M2 || !k->K2 || !k->C2)) || ((direct || !k->large) && !k->Ct) ||
	    (direct && !k->Z) || (k->large && (!k->fr || !k->fi)) || !k->X || !k->lam || !k->g || !k->Xn || !k->den ||
	    !k->ywork || !k->ipiv || !k->pick || !(k->ms->sens = calloc(n + 2 * nsp, sizeof *k->ms->sens)) ||
	    !(k->ms->meas = calloc(3 * nsp + 4, sizeof *k->ms->meas)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	k->ms->n = n;
	k->ms->target = k->target;
	k->ms->springs_total = nsp;
	return VR_OK;
}

/* The nominal dynamic stiffness, factored when the steady state was a
 * direct solve, and the modal denominators when it was a modal sum. */
static enum vr_status work_nominal(struct work *k, struct vr_diag *d)
{
	const struct vr_model *m = k->m;
	size_t n = k->n;
	double w = k->w;
	for (size_t j = 0; j < n; j++)
		k->X[j] = CMPLX(k->h->re[j], k->h->im[j]);
	for (size_t i = 0; i < k->modes->basis; i++)
		k->den[i] = CMPLX(k->modes->lambda[i] - w * w, w * k->h->modal_c[i]);
	enum vr_status s;
	if (k->Ct && (s = vr_modal_damping_total(k->modes, m->M, k->c->zeta, m->C, k->Ct, d)))
		return s;
	if (k->h->direct) {
		for (size_t i = 0; i < n * n; i++)
			k->Z[i] = CMPLX(m->K[i] - w * w * m->M[i], w * k->Ct[i]);
		if (LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, (lapack_complex_double *)k->Z,
				   (lapack_int)n, k->ipiv))
			return vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
				       "dynamic stiffness singular in the sensitivity solve");
	}
	k->zs = (struct zsolver){n, k->Z, k->ipiv, k->modes, k->den, k->ywork};
	return VR_OK;
}

/* A spring's stretch in X and in lam (the adjoint) along its terms. */
static void stretch(const struct vr_spring *sp, const double complex *X, const double complex *lam, double complex *ux,
		    double complex *ul)
{
	size_t dof[4];
	double w[4];
	if (sp->ra == VR_GROUND && sp->rb == VR_GROUND)
		return; /* the two ends' difference already */
	*ux = *ul = 0;
	for (size_t t = 0, nt = vr_case_spring_terms(sp, dof, w); t < nt; t++) {
		*ux += w[t] * X[dof[t]];
		*ul += w[t] * lam[dof[t]];
	}
}

/* Sensitivities by the adjoint: Z is symmetric, so with lam = Z^-1 e_t the
 * target's dX = -lam^T (dZ X), one solve for every parameter. */
static void sensitivities(struct work *k)
{
	const struct vr_case *c = k->c;
	struct vr_measures *ms = k->ms;
	size_t n = k->n, nsp = ms->springs_total;
	double w = k->w, A = k->A;
	const double complex *X = k->X, *lam = k->lam;
	zsolve(&k->zs, k->target, VR_GROUND, k->lam);
	for (size_t p = 0; p < n + 2 * nsp; p++) {
		size_t a, b;
		double complex scale;
		struct vr_sensitivity *sv = &ms->sens[ms->nsens];
		if (p < n) {
			a = p;
			b = VR_GROUND;
			scale = -w * w;
			snprintf(sv->name, sizeof sv->name, "mass %s", c->names[p]);
			sv->dim = vr_case_dim(c, p, VR_DIM_MASS);
			snprintf(sv->unit, sizeof sv->unit, "%s", vr_units_si(sv->dim));
			sv->value = k->m->M[p * n + p];
		} else {
			const struct vr_spring *sp = &c->springs[(p - n) / 2];
			bool damper = (p - n) % 2;
			a = sp->a;
			b = sp->b;
			scale = damper ? CMPLX(0, w) : 1;
			snprintf(sv->name, sizeof sv->name, "%s %s (%s–%s)", damper ? "damper" : "spring",
				 sp->name ? sp->name : "", vr_case_end_name(c, a), vr_case_end_name(c, b));
			sv->dim = vr_case_dim(c, a != VR_GROUND ? a : b, damper ? VR_DIM_DAMPING : VR_DIM_STIFFNESS);
			snprintf(sv->unit, sizeof sv->unit, "%s", vr_units_si(sv->dim));
			sv->value = damper ? sp->damping : sp->stiffness;
		}
		double complex ux = (a != VR_GROUND ? X[a] : 0) - (b != VR_GROUND ? X[b] : 0);
		double complex ul = (a != VR_GROUND ? lam[a] : 0) - (b != VR_GROUND ? lam[b] : 0);
		if (p >= n) /* a spring's stretch, a body end's lever included */
			stretch(&c->springs[(p - n) / 2], X, lam, &ux, &ul);
		double complex dX = -scale * ux * ul;
		sv->index = p;
		sv->dA_dp = A > 0 ? creal(conj(X[k->target]) * dX) / A : 0;
		sv->normalized = A > 0 ? sv->value / A * sv->dA_dp : 0;
		ms->nsens++;
	}
	qsort(ms->sens, ms->nsens, sizeof *ms->sens, by_sensitivity);
}

/* Which springs get what-ifs: all of them, or above VR_DIRECT_MAX DOF the
 * VR_WHATIF_SPRINGS whose stiffness or damper matters most (the
 * sensitivities rank every one). */
static size_t pick_springs(struct work *k)
{
	const struct vr_measures *ms = k->ms;
	size_t n = k->n, npick = 0;
	for (size_t i = 0; i < ms->nsens && npick < ms->springs_total; i++) {
		size_t p = ms->sens[i].index;
		if (p < n || (n > VR_DIRECT_MAX && npick >= VR_WHATIF_SPRINGS))
			continue;
		size_t sp = (p - n) / 2;
		bool seen = false;
		for (size_t j = 0; j < npick; j++)
			seen |= k->pick[j] == sp;
		if (!seen)
			k->pick[npick++] = sp;
	}
	return npick;
}

/* One what-if.  Small: the variant model already in M2/K2/C2 (N DOF, modal
 * damping or not) at speed wv.  Large: element (a, b) changed by delta, or
 * for a speed change the nominal model at wv. */
struct change {
	enum vr_measure_kind kind;
	size_t spring; /* VR_MEASURE_SPRING, _DAMPER: which */
	double factor; /* VR_MEASURE_SPRING: the stiffness multiplier */
	size_t N;
	bool modal;
	double wv;
	size_t a, b;
	bool floor;
	double complex delta;
};

/* The floor's motion under a changed grounded element at the what-if's
 * speed (its support's displacement phasor), or 0. */
static double complex change_floor(const struct vr_case *c, const struct change *ch)
{
	const struct vr_spring *sp = ch->floor ? &c->springs[ch->spring] : NULL;
	if (!sp || sp->support == SIZE_MAX)
		return 0;
	double yr, yi;
	vr_case_floor_at(c, sp->support, ch->wv, &yr, &yi);
	return CMPLX(yr, yi);
}

/* The exact steady state of a small what-if: the variant model in M2/K2/C2
 * (N DOF) on new modes (the modal damping follows them), the direct solve.
 * Its forces are the nominal model's at the what-if's speed, plus what a
 * changed grounded element adds of the floor's push; an absorber's DOF has
 * none. */
static enum vr_status variant(const struct work *k, const struct change *ch, double *amp, struct vr_diag *d)
{
	const struct vr_case *c = k->c;
	size_t n = c->n, N = ch->N;
	enum vr_status s;
	struct vr_modal *md = NULL;
	struct vr_harmonic *hv = NULL;
	double *zeta = calloc(N, sizeof *zeta), *fr = calloc(N, sizeof *fr), *fi = calloc(N, sizeof *fi);
	if (!zeta || !fr || !fi) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < N; i++) /* modal: ratios follow the new modes; else C says it all */
		zeta[i] = ch->modal ? c->zeta[i < n ? i : n - 1] : 0;
	vr_model_forces_at(k->m, c, ch->wv, fr, fi);
	double complex push = ch->delta * change_floor(c, ch);
	if (push != 0) { /* along the changed spring's terms: a body end's lever takes its moment */
		const struct vr_spring *sp = &c->springs[ch->spring];
		size_t dof[4];
		double w[4];
		for (size_t t = 0, nt = vr_case_floor_terms(sp, dof, w); t < nt; t++) {
			fr[dof[t]] += w[t] * creal(push);
			fi[dof[t]] += w[t] * cimag(push);
		}
	}
	if ((s = vr_modal_solve(N, k->M2, k->K2, &md, d)))
		goto done;
	if (ch->modal && c->rayleigh.on) /* Rayleigh's ratios follow the variant's frequencies */
		vr_modal_rayleigh(md->omega, md->count, md->rigid, c->rayleigh.alpha, c->rayleigh.beta, zeta);
	if ((s = vr_response_harmonic(N, k->M2, k->K2, k->C2, md, zeta, fr, fi, ch->wv, &hv, d)))
		goto done;
	memcpy(amp, hv->amp, N * sizeof *amp);
done:
	vr_harmonic_free(hv);
	vr_modal_free(md);
	free(zeta);
	free(fr);
	free(fi);
	return s;
}

static enum vr_status evaluate(struct work *k, const struct change *ch, double *amp, struct vr_diag *d)
{
	if (!k->large)
		return variant(k, ch, amp, d);
	if (ch->kind == VR_MEASURE_SPEED)
		return at_speed(k->c, k->m, k->modes, ch->wv, k->fr, k->fi, &k->hv, amp, d);
	update(&k->zs, k->X, ch->a, ch->b, change_floor(k->c, ch), ch->delta, k->g, k->Xn);
	amplitudes(k->Xn, k->n, amp);
	return VR_OK;
}

/* Evaluate a what-if into the next measure; one that cannot be solved
 * (VR_E_DATA) is left out with a warning that says why. */
static enum vr_status try_change(struct work *k, const struct change *ch, const char *what, struct vr_diag *d)
{
	struct vr_measures *ms = k->ms;
	struct vr_measure *me = &ms->meas[ms->nmeas];
	snprintf(me->what, sizeof me->what, "%s", what);
	me->kind = ch->kind;
	me->spring = ch->spring;
	me->factor = ch->factor;
	if (!(me->amp = calloc(k->N1, sizeof *me->amp)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s = evaluate(k, ch, me->amp, d);
	if (!s) {
		ms->nmeas++;
		return VR_OK;
	}
	free(me->amp);
	me->amp = NULL;
	if (s != VR_E_DATA)
		return s;
	char why[sizeof d->msg];
	snprintf(why, sizeof why, "%s", d->msg);
	vr_diag_clear_error(d);
	vr_warn(d, k->c->path, 0, 0, "what-if '%s' left out: %s", me->what, why);
	return VR_OK;
}

static void copy_nominal(struct work *k)
{
	size_t nn = k->n * k->n;
	memcpy(k->M2, k->m->M, nn * sizeof *k->M2);
	memcpy(k->K2, k->m->K, nn * sizeof *k->K2);
	if (k->m->C)
		memcpy(k->C2, k->m->C, nn * sizeof *k->C2);
	else
		memset(k->C2, 0, nn * sizeof *k->C2);
}

/* A spring halved and doubled, then its damper doubled, or one added with
 * 10 % of critical damping for the lighter mass on that spring. */
static enum vr_status spring_changes(struct work *k, const struct vr_spring *sp, struct vr_diag *d)
{
	static const double factors[2] = {0.5, 2};
	const struct vr_case *c = k->c;
	size_t n = k->n;
	const char *name = sp->name ? sp->name : "spring", *ea = vr_case_end_name(c, sp->a),
		   *eb = vr_case_end_name(c, sp->b);
	struct change ch = {.spring = (size_t)(sp - c->springs),
			    .N = n,
			    .modal = true,
			    .wv = k->w,
			    .a = sp->a,
			    .b = sp->b,
			    .floor = sp->a == VR_GROUND || sp->b == VR_GROUND};
	char what[200];
	enum vr_status s;
	for (int f = 0; f < 2; f++) {
		double dk = (factors[f] - 1) * sp->stiffness;
		if (!k->large) {
			copy_nominal(k);
			vr_model_stamp_spring(k->K2, n, sp, dk);
		}
		ch.kind = VR_MEASURE_SPRING;
		ch.factor = factors[f];
		ch.delta = dk;
		snprintf(what, sizeof what, "%s %s (%s–%s) ×%g", factors[f] < 1 ? "soften" : "stiffen", name, ea, eb,
			 factors[f]);
		if ((s = try_change(k, &ch, what, d)))
			return s;
	}
	double mref = (double)INFINITY;
	if (sp->a != VR_GROUND)
		mref = fmin(mref, k->m->M[sp->a * n + sp->a]);
	if (sp->b != VR_GROUND)
		mref = fmin(mref, k->m->M[sp->b * n + sp->b]);
	double add = sp->damping > 0 ? sp->damping : 2 * 0.1 * sqrt(sp->stiffness * mref);
	if (!k->large) {
		copy_nominal(k);
		vr_model_stamp_spring(k->C2, n, sp, add);
	}
	if (sp->damping > 0)
		snprintf(what, sizeof what, "double the damper of %s (%s–%s)", name, ea, eb);
	else {
		char v[48], cu[40];
		enum vr_dim cd = vr_case_dim(c, sp->a != VR_GROUND ? sp->a : sp->b, VR_DIM_DAMPING);
		double sc = vr_units_pick(c->shown, cd, add, cu, sizeof cu);
		vr_format_num(v, sizeof v, add * sc, 0, -3);
		snprintf(what, sizeof what, "add %s %s across %s (%s–%s)", v, cu, name, ea, eb);
	}
	ch.kind = VR_MEASURE_DAMPER;
	ch.delta = CMPLX(0, k->w * add);
	return try_change(k, &ch, what, d);
}

static enum vr_status speed_changes(struct work *k, struct vr_diag *d)
{
	static const double speeds[2] = {0.9, 1.1};
	for (int f = 0; f < 2; f++) {
		struct change ch = {.kind = VR_MEASURE_SPEED,
				    .factor = speeds[f],
				    .N = k->n,
				    .modal = true,
				    .wv = k->w * speeds[f]};
		char what[200];
		snprintf(what, sizeof what, "run at %.4g rpm (%+.0f %%)", ch.wv * 60 / (2 * M_PI),
			 (speeds[f] - 1) * 100);
		if (!k->large)
			copy_nominal(k);
		enum vr_status s = try_change(k, &ch, what, d);
		if (s)
			return s;
	}
	return VR_OK;
}

/* The model with an absorber (kd N/m, cd N s/m) on the target as DOF n.
 * The structure keeps its own damping (physical plus its modal damping,
 * now as a fixed matrix); the absorber brings only its damper. */
static void absorber_model(struct work *k, double kd, double cd)
{
	size_t n = k->n, N1 = k->N1;
	const struct vr_model *m = k->m;
	memset(k->M2, 0, N1 * N1 * sizeof *k->M2);
	memset(k->K2, 0, N1 * N1 * sizeof *k->K2);
	memset(k->C2, 0, N1 * N1 * sizeof *k->C2);
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++) {
			k->M2[i * N1 + j] = m->M[i * n + j];
			k->K2[i * N1 + j] = m->K[i * n + j];
			k->C2[i * N1 + j] = k->Ct[i * n + j];
		}
	k->M2[n * N1 + n] = k->ms->tva_mass;
	vr_model_stamp(k->K2, N1, k->target, n, kd);
	vr_model_stamp(k->C2, N1, k->target, n, cd);
}

/* A tuned absorber on the target: Den Hartog's, then one tuned exactly to
 * the speed (Frahm), lightly damped: a machine that runs at one speed is
 * better served by it, it stops the target, and its own motion is the
 * price.  Its own equation eliminated, the absorber is a spring-damper
 * s = k + i w c to a free mass m_a, i.e. delta = -w^2 m_a s / (s - w^2 m_a)
 * on the target's diagonal. */
static enum vr_status absorber_changes(struct work *k, struct vr_diag *d)
{
	struct vr_measures *ms = k->ms;
	size_t n = k->n, t = k->target;
	double w = k->w;
	const struct vr_modal *md = k->modes;
	/* the mode to tune against: the elastic mode nearest the forcing that
	 * moves the target (the one whose resonance the machine is near) */
	double top = 0;
	for (size_t q = md->rigid; q < md->count; q++)
		top = fmax(top, fabs(md->phi[q * n + t]));
	size_t km = SIZE_MAX;
	for (size_t q = md->rigid; q < md->count; q++)
		if (fabs(md->phi[q * n + t]) > 1e-3 * top &&
		    (km == SIZE_MAX || fabs(log(md->omega[q] / w)) < fabs(log(md->omega[km] / w))))
			km = q;
	if (km == SIZE_MAX)
		return VR_OK; /* the target moves in no elastic mode: no absorber can act */
	ms->tva_mode = km;
	ms->tva_mode_mass = 1 / (md->phi[km * n + t] * md->phi[km * n + t]);
	/* the absorber's mass is a share of the target's own; against the mode
	 * its ratio is mu = m_a / m_kj, which Den Hartog's tuning takes */
	ms->tva_mu = VR_TVA_MASS_RATIO * k->m->M[t * n + t] / ms->tva_mode_mass;
	vr_measures_den_hartog(ms->tva_mu, ms->tva_mode_mass, md->omega[km], &ms->tva_mass, &ms->tva_k, &ms->tva_c);
	ms->frahm_k = ms->tva_mass * w * w;
	ms->frahm_c = 0;
	const double tune[2][2] = {{ms->tva_k, ms->tva_c}, {ms->frahm_k, ms->frahm_c}};
	for (int which = 0; which < 2; which++) {
		double complex sa = CMPLX(tune[which][0], w * tune[which][1]), free_ = sa - w * w * ms->tva_mass;
		/* the undamped absorber tuned to w makes the target's dynamic
		 * stiffness infinite: a finite stand-in 1e15 times the target's own
		 * holds it still to round-off in the low-rank update */
		double zt = fabs(k->m->K[t * n + t] - w * w * k->m->M[t * n + t]) + w * w * k->m->M[t * n + t];
		double complex delta = cabs(free_) > 1e-12 * cabs(sa) ? -w * w * ms->tva_mass * sa / free_ : 1e15 * zt;
		struct change ch = {.kind = which ? VR_MEASURE_FRAHM : VR_MEASURE_DEN_HARTOG,
				    .N = k->N1,
				    .wv = w,
				    .a = t,
				    .b = VR_GROUND,
				    .delta = delta};
		if (!k->large)
			absorber_model(k, tune[which][0], tune[which][1]);
		char what[VR_UNIT_NAME + 400], ma[48], fa[48];
		char mu[VR_UNIT_NAME + 8];
		double msc = vr_units_pick(k->c->shown, vr_case_dim(k->c, t, VR_DIM_MASS), ms->tva_mass, mu, sizeof mu);
		vr_format_num(ma, sizeof ma, ms->tva_mass * msc, 0, -3);
		vr_format_num(fa, sizeof fa, w / (2 * M_PI), 0, -4);
		char fk[48];
		vr_format_num(fk, sizeof fk, md->omega[km] / (2 * M_PI) / (1 + ms->tva_mu), 0, -4);
		if (which == 0)
			snprintf(what, sizeof what,
				 "absorber %s %s on %s, Den Hartog against mode %zu (μ = %.2g %%, %s Hz)", ma, mu,
				 k->c->names[t], km + 1, ms->tva_mu * 100, fk);
		else
			snprintf(what, sizeof what, "absorber %s %s on %s, undamped, tuned to the forcing %s Hz", ma,
				 mu, k->c->names[t], fa);
		size_t before = ms->nmeas;
		enum vr_status s = try_change(k, &ch, what, d);
		if (s)
			return s;
		if (ms->nmeas > before) {
			struct vr_measure *me = &ms->meas[ms->nmeas - 1];
			if (k->large) { /* the absorber follows the target: x_a = X_t' - f / s, f = delta X_t' the
					 * absorber's force, formed as update() forms it (no cancellation when the
					 * target is held still) */
				double complex f = delta * k->X[t] / (1 + delta * k->g[t]);
				me->amp[n] = cabs(k->Xn[t] - f / sa);
			}
			me->absorber_amp = me->amp[n];
		}
	}
	return VR_OK;
}

/* Each what-if's gain at the target and its worst side effect, best first. */
static void rank_changes(struct vr_measures *ms, const struct vr_harmonic *h, double A)
{
	double big = 0;
	for (size_t j = 0; j < ms->n; j++)
		big = fmax(big, h->amp[j]);
	double floor_ = 1e-12 * big;
	for (size_t i = 0; i < ms->nmeas; i++) {
		struct vr_measure *me = &ms->meas[i];
		for (size_t j = 0; j < ms->n; j++) /* below round-off an amplitude is 0: at rest */
			me->amp[j] = me->amp[j] < floor_ ? 0 : me->amp[j];
		me->target_change = A > floor_ ? me->amp[ms->target] / A - 1 : 0;
		for (size_t j = 0; j < ms->n; j++) {
			double ch = h->amp[j] > floor_ ? me->amp[j] / h->amp[j] - 1 : 0; /* no % of a zero baseline */
			if (j != ms->target && ch > me->worst_other) {
				me->worst_other = ch;
				me->worst_dof = j;
			}
		}
	}
	qsort(ms->meas, ms->nmeas, sizeof *ms->meas, by_gain);
}

enum vr_status vr_measures_compute(const struct vr_case *c, const struct vr_model *m, const struct vr_modal *modes,
				   const struct vr_harmonic *h, size_t target, struct vr_measures **out,
				   struct vr_diag *d)
{
	struct work k = {.c = c,
			 .m = m,
			 .modes = modes,
			 .h = h,
			 .n = c->n,
			 .N1 = c->n + 1,
			 .target = target,
			 .large = c->n > VR_WHATIF_EXACT_MAX,
			 .w = h->omega,
			 .A = h->amp[target]};
	*out = NULL;
	enum vr_status s;
	if ((s = work_alloc(&k, d)) || (s = work_nominal(&k, d)))
		goto done;
	sensitivities(&k);
	size_t npick = pick_springs(&k);
	k.ms->springs_tried = npick;
	for (size_t q = 0; q < npick && !s; q++) {
		const struct vr_spring *sp = &c->springs[k.pick[q]];
		/* the low-rank update of a large model changes two ends; a lever's
		 * spring is tried on models solved whole only */
		if (!k.large || (sp->ra == VR_GROUND && sp->rb == VR_GROUND))
			s = spring_changes(&k, sp, d);
	}
	if (s || (s = speed_changes(&k, d)) || (s = absorber_changes(&k, d)))
		goto done;
	rank_changes(k.ms, h, k.A);
	*out = k.ms;
	k.ms = NULL;
done:
	work_free(&k);
	return s;
}

/* An absorber-like DOF: a mass on one spring alone, to a mass ten times
 * its own. */
static bool absorber_like(const struct vr_case *c, size_t j)
{
	size_t links = 0, other = VR_GROUND;
	for (size_t i = 0; i < c->nsprings; i++) {
		const struct vr_spring *sp = &c->springs[i];
		if (sp->a == j || sp->b == j) {
			links++;
			other = sp->a == j ? sp->b : sp->a;
		}
	}
	return c->mass && links == 1 && other != VR_GROUND && other < c->n && c->mass[other] >= 10 * c->mass[j];
}

size_t vr_measures_default_target(const struct vr_case *c, const struct vr_harmonic *h)
{
	size_t best = SIZE_MAX;
	for (size_t j = 0; j < c->n; j++) {
		double fr, fi;
		vr_case_force_at(c, j, h->omega, &fr, &fi);
		if ((fr != 0 || fi != 0) && !absorber_like(c, j) && (best == SIZE_MAX || h->amp[j] > h->amp[best]))
			best = j;
	}
	for (size_t j = 0; best == SIZE_MAX && j < c->n; j++)
		if (vr_case_kind(c, j) == VR_TRANSLATION && !absorber_like(c, j) &&
		    (best == SIZE_MAX || h->amp[j] > h->amp[best]))
			best = j;
	return best == SIZE_MAX ? h->largest : best;
}
