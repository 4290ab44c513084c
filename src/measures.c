/* measures — sensitivities, what-if changes and a tuned absorber. */
#include "measures.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef CMPLX /* glibc hides C11's CMPLX from clang */
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#endif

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

/* The exact steady state of a variant: new modes (the modal damping follows
 * them), base forces from its own ground springs, the direct solve. */
static enum vr_status variant(const struct vr_case *c, size_t N, double *M, double *K,
			      const double *C, bool modal, double w, double *amp, struct vr_diag *d)
{
	size_t n = c->n;
	enum vr_status s;
	struct vr_modal *md = NULL;
	struct vr_harmonic *hv = NULL;
	double *zeta = calloc(N, sizeof *zeta), *fr = calloc(N, sizeof *fr), *fi = calloc(N, sizeof *fi);
	if (!zeta || !fr || !fi) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	for (size_t k = 0; k < N; k++) /* modal: ratios follow the new modes; else C says it all */
		zeta[k] = modal ? c->zeta[k < n ? k : n - 1] : 0;
	for (size_t j = 0; j < n; j++) {
		double kg = 0, cg = 0;
		for (size_t i = 0; i < N; i++) {
			kg += K[j * N + i];
			cg += C[j * N + i];
		}
		double complex y = c->base_given ? c->base_amp * cexp(CMPLX(0, c->base_phase)) : 0;
		double complex F = CMPLX(c->force_re[j], c->force_im[j]) + CMPLX(kg, w * cg) * y;
		fr[j] = creal(F);
		fi[j] = cimag(F);
	}
	if ((s = vr_modal_solve(N, M, K, &md, d)) ||
	    (s = vr_response_harmonic(N, M, K, C, md, zeta, fr, fi, w, &hv, d)))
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

static void amplitudes(const double complex *X, size_t n, double *amp)
{
	for (size_t j = 0; j < n; j++)
		amp[j] = cabs(X[j]);
}

/* The nominal model at another speed, on its own modes: the forces follow
 * the speed only through the floor's push (k + i w c) y. */
static enum vr_status at_speed(const struct vr_case *c, const struct vr_model *m, const struct vr_modal *modes,
			       double w, double *fr, double *fi, struct vr_harmonic **hv, double *amp, struct vr_diag *d)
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

static const char *end_name(const struct vr_case *c, size_t j)
{
	return j == VR_GROUND ? "ground" : c->names[j];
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
	double complex *y;         /* count, workspace */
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
		LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, (const lapack_complex_double *)z->lu, (lapack_int)n,
			       z->ipiv, (lapack_complex_double *)g, (lapack_int)n);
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
 * adds the floor's push through a changed element to the ground (floor: b
 * is the floor, not merely absent as for the absorber's reduced spring).  Exact for the
 * nominal damping matrix, held as the sensitivities hold it.  On return g
 * holds X'. */
static void update(const struct zsolver *z, const struct vr_case *c, const double complex *X, size_t a, size_t b,
		   bool floor, double complex delta, double complex *g, double complex *Xn)
{
	size_t n = z->n;
	zsolve(z, a, b, g);
	double complex y = c->base_given && floor ? c->base_amp * cexp(CMPLX(0, c->base_phase)) : 0;
	for (size_t i = 0; i < n; i++)
		Xn[i] = X[i] + delta * y * g[i];
	double complex uX = (a != VR_GROUND ? Xn[a] : 0) - (b != VR_GROUND ? Xn[b] : 0);
	double complex ug = (a != VR_GROUND ? g[a] : 0) - (b != VR_GROUND ? g[b] : 0);
	double complex f = delta * uX / (1 + delta * ug);
	for (size_t i = 0; i < n; i++)
		Xn[i] -= g[i] * f;
}

enum vr_status vr_measures_compute(const struct vr_case *c, const struct vr_model *m,
				   const struct vr_modal *modes, const struct vr_harmonic *h,
				   size_t target, struct vr_measures **out, struct vr_diag *d)
{
	size_t n = c->n, N1 = n + 1, nm = modes->basis;
	/* Up to VR_DIRECT_MAX DOF every what-if is a new model solved from
	 * scratch (new modes, new modal damping); above, each is an exact
	 * low-rank update of the nominal dynamic stiffness, damping held. */
	bool large = n > VR_DIRECT_MAX;
	enum vr_status s = VR_OK;
	bool topo = c->form == VR_FORM_TOPOLOGY;
	size_t nsp = topo ? c->nsprings : 0;
	size_t maxsens = n + 2 * nsp, maxmeas = 3 * nsp + 4;
	struct vr_measures *ms = calloc(1, sizeof *ms);
	size_t big = large ? 0 : N1 * N1;
	double *Cm = h->direct || !large ? calloc(n * n, sizeof *Cm) : NULL, *M2 = calloc(big, sizeof *M2),
	       *K2 = calloc(big, sizeof *K2), *C2 = calloc(big, sizeof *C2), *fr = NULL, *fi = NULL;
	double complex *Z = h->direct ? calloc(n * n, sizeof *Z) : NULL, *X = calloc(n, sizeof *X),
		       *lam = calloc(n, sizeof *lam), *g = calloc(n, sizeof *g), *Xn = calloc(n, sizeof *Xn),
		       *den = calloc(nm, sizeof *den), *ywork = calloc(nm, sizeof *ywork);
	lapack_int *ipiv = calloc(n, sizeof *ipiv);
	struct vr_harmonic *hv = NULL;
	size_t *pick = NULL;
	*out = NULL;
	if (!ms || (!large && (!M2 || !K2 || !C2)) || ((h->direct || !large) && !Cm) || (h->direct && !Z) || !X ||
	    !lam || !g || !Xn || !den || !ywork || !ipiv || !(ms->sens = calloc(maxsens, sizeof *ms->sens)) ||
	    !(ms->meas = calloc(maxmeas, sizeof *ms->meas))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	ms->n = n;
	ms->target = target;
	double w = h->omega, A = h->amp[target];
	for (size_t j = 0; j < n; j++)
		X[j] = CMPLX(h->re[j], h->im[j]);
	for (size_t k = 0; k < nm; k++)
		den[k] = CMPLX(modes->lambda[k] - w * w, w * h->modal_c[k]);
	if (Cm && (s = vr_modal_damping(modes, m->M, c->zeta, Cm, d)))
		goto fail;
	if (h->direct) {
		for (size_t i = 0; i < n * n; i++)
			Z[i] = CMPLX(m->K[i] - w * w * m->M[i], w * ((m->C ? m->C[i] : 0) + Cm[i]));
		if (LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, (lapack_complex_double *)Z,
				   (lapack_int)n, ipiv)) {
			s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "dynamic stiffness singular in the sensitivity solve");
			goto fail;
		}
	}
	struct zsolver zs = {n, Z, ipiv, modes, den, ywork};

	/* sensitivities by the adjoint: Z is symmetric, so with lam = Z^-1 e_t
	 * the target's dX = -lam^T (dZ X), one solve for every parameter */
	zsolve(&zs, target, VR_GROUND, lam);
	for (size_t p = 0; p < n + 2 * nsp; p++) {
		size_t a, b;
		double complex scale;
		struct vr_sensitivity *sv = &ms->sens[ms->nsens];
		if (p < n) {
			a = p;
			b = VR_GROUND;
			scale = -w * w;
			snprintf(sv->name, sizeof sv->name, "mass %s", c->names[p]);
			snprintf(sv->unit, sizeof sv->unit, "kg");
			sv->value = m->M[p * n + p];
		} else {
			const struct vr_spring *sp = &c->springs[(p - n) / 2];
			bool damper = (p - n) % 2;
			a = sp->a;
			b = sp->b;
			scale = damper ? CMPLX(0, w) : 1;
			snprintf(sv->name, sizeof sv->name, "%s %s (%s–%s)", damper ? "damper" : "spring",
				 sp->name ? sp->name : "", end_name(c, a), end_name(c, b));
			snprintf(sv->unit, sizeof sv->unit, damper ? "N s/m" : "N/m");
			sv->value = damper ? sp->damping : sp->stiffness;
		}
		double complex ux = (a != VR_GROUND ? X[a] : 0) - (b != VR_GROUND ? X[b] : 0);
		double complex ul = (a != VR_GROUND ? lam[a] : 0) - (b != VR_GROUND ? lam[b] : 0);
		double complex dX = -scale * ux * ul;
		sv->index = p;
		sv->dA_dp = A > 0 ? creal(conj(X[target]) * dX) / A : 0;
		sv->normalized = A > 0 ? sv->value / A * sv->dA_dp : 0;
		ms->nsens++;
	}
	qsort(ms->sens, ms->nsens, sizeof *ms->sens, by_sensitivity);

	/* what-if changes, each exact: EVAL is the solve that fills me->amp */
#define TRY(KIND, EVAL, fmt, ...)                                                                              \
	do {                                                                                             \
		struct vr_measure *me = &ms->meas[ms->nmeas];                                            \
		snprintf(me->what, sizeof me->what, fmt, __VA_ARGS__);                                   \
		me->kind = (KIND);                                                                       \
		if (!(me->amp = calloc(N1, sizeof *me->amp))) {                                          \
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");                        \
			goto fail;                                                                       \
		}                                                                                        \
		s = (EVAL);                                                                              \
		if (s == VR_E_DATA) { /* this change cannot be solved: leave it out, say so */          \
			char why_[sizeof d->msg];                                                        \
			snprintf(why_, sizeof why_, "%s", d->msg);                                       \
			vr_diag_clear_error(d);                                                          \
			vr_warn(d, c->path, 0, 0, "what-if '%s' left out: %s", me->what, why_);         \
			free(me->amp);                                                                   \
			me->amp = NULL;                                                                  \
			s = VR_OK;                                                                       \
		} else if (s) {                                                                          \
			free(me->amp);                                                                   \
			me->amp = NULL;                                                                  \
			goto fail;                                                                       \
		} else {                                                                                 \
			ms->nmeas++;                                                                     \
		}                                                                                        \
	} while (0)
#define COPY_NOMINAL()                                                                                   \
	do {                                                                                             \
		memcpy(M2, m->M, n * n * sizeof *M2);                                                    \
		memcpy(K2, m->K, n * n * sizeof *K2);                                                    \
		if (m->C)                                                                                \
			memcpy(C2, m->C, n * n * sizeof *C2);                                            \
		else                                                                                     \
			memset(C2, 0, n * n * sizeof *C2);                                               \
	} while (0)
/* the low-rank update of element (a, b) by delta; Xn's amplitudes into the measure */
#define UPDATED(a_, b_, floor_, delta_)                                                                  \
	(update(&zs, c, X, a_, b_, floor_, delta_, g, Xn), amplitudes(Xn, n, ms->meas[ms->nmeas].amp), VR_OK)
	/* which springs get what-ifs: all of them, or on a large model the
	 * VR_WHATIF_SPRINGS whose stiffness or damper matters most (the
	 * sensitivities above rank every one) */
	size_t npick = 0;
	if (!(pick = calloc(nsp ? nsp : 1, sizeof *pick))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	for (size_t i = 0; i < ms->nsens && npick < nsp; i++) {
		size_t p = ms->sens[i].index;
		if (p < n || (large && npick >= VR_WHATIF_SPRINGS))
			continue;
		size_t sp = (p - n) / 2;
		bool seen = false;
		for (size_t k = 0; k < npick; k++)
			seen |= pick[k] == sp;
		if (!seen)
			pick[npick++] = sp;
	}
	ms->springs_tried = npick;
	ms->springs_total = nsp;
	for (size_t q = 0; q < npick; q++) {
		const struct vr_spring *sp = &c->springs[pick[q]];
		static const double factors[2] = {0.5, 2};
		for (int f = 0; f < 2; f++) {
			double dk = (factors[f] - 1) * sp->stiffness;
			if (!large) {
				COPY_NOMINAL();
				vr_model_stamp(K2, n, sp->a, sp->b, dk);
			}
			TRY(VR_MEASURE_SPRING, large ? UPDATED(sp->a, sp->b, sp->a == VR_GROUND || sp->b == VR_GROUND, dk) : variant(c, n, M2, K2, C2, true, w, ms->meas[ms->nmeas].amp, d),
			    "%s %s (%s–%s) ×%g", factors[f] < 1 ? "soften" : "stiffen", sp->name ? sp->name : "spring",
			    end_name(c, sp->a), end_name(c, sp->b), factors[f]);
		}
		/* a damper: doubled if there is one, else added with 10 % of critical
		 * damping for the lighter mass on that spring */
		double mref = (double)INFINITY;
		if (sp->a != VR_GROUND)
			mref = fmin(mref, m->M[sp->a * n + sp->a]);
		if (sp->b != VR_GROUND)
			mref = fmin(mref, m->M[sp->b * n + sp->b]);
		double add = sp->damping > 0 ? sp->damping : 2 * 0.1 * sqrt(sp->stiffness * mref);
		if (!large) {
			COPY_NOMINAL();
			vr_model_stamp(C2, n, sp->a, sp->b, add);
		}
		char what[200];
		if (sp->damping > 0)
			snprintf(what, sizeof what, "double the damper of %s (%s–%s)", sp->name ? sp->name : "spring",
				 end_name(c, sp->a), end_name(c, sp->b));
		else
			snprintf(what, sizeof what, "add %.3g N s/m across %s (%s–%s)", add, sp->name ? sp->name : "spring",
				 end_name(c, sp->a), end_name(c, sp->b));
		TRY(VR_MEASURE_DAMPER, large ? UPDATED(sp->a, sp->b, sp->a == VR_GROUND || sp->b == VR_GROUND, CMPLX(0, w * add)) : variant(c, n, M2, K2, C2, true, w, ms->meas[ms->nmeas].amp, d),
		    "%s", what);
	}
	static const double speeds[2] = {0.9, 1.1};
	if (large && (!(fr = calloc(n, sizeof *fr)) || !(fi = calloc(n, sizeof *fi)))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	for (int f = 0; f < 2; f++) {
		double wv = w * speeds[f];
		if (!large)
			COPY_NOMINAL();
		TRY(VR_MEASURE_SPEED, large ? at_speed(c, m, modes, wv, fr, fi, &hv, ms->meas[ms->nmeas].amp, d)
			  : variant(c, n, M2, K2, C2, true, wv, ms->meas[ms->nmeas].amp, d),
		    "run at %.4g rpm (%+.0f %%)", wv * 60 / (2 * M_PI), (speeds[f] - 1) * 100);
	}
	/* a tuned absorber on the target: one more DOF.  Its own equation
	 * eliminated, it is a spring-damper s = k + i w c to a free mass m_a,
	 * i.e. delta = -w^2 m_a s / (s - w^2 m_a) on the target's diagonal. */
	vr_measures_den_hartog(VR_TVA_MASS_RATIO, m->M[target * n + target], w, &ms->tva_mass, &ms->tva_k, &ms->tva_c);
	double ka = ms->tva_mass * w * w, ca = 2 * 0.01 * ms->tva_mass * w;
	const double tune[2][2] = {{ms->tva_k, ms->tva_c}, {ka, ca}};
	for (int which = 0; which < 2; which++) {
		double complex sa = CMPLX(tune[which][0], w * tune[which][1]), free_ = sa - w * w * ms->tva_mass;
		if (!large) {
			memset(M2, 0, N1 * N1 * sizeof *M2);
			memset(K2, 0, N1 * N1 * sizeof *K2);
			memset(C2, 0, N1 * N1 * sizeof *C2);
			for (size_t i = 0; i < n; i++)
				for (size_t j = 0; j < n; j++) {
					M2[i * N1 + j] = m->M[i * n + j];
					K2[i * N1 + j] = m->K[i * n + j];
					/* the structure keeps its own damping (physical plus its
					 * modal damping, now as a fixed matrix); the absorber
					 * brings only its damper */
					C2[i * N1 + j] = (m->C ? m->C[i * n + j] : 0) + Cm[i * n + j];
				}
			M2[n * N1 + n] = ms->tva_mass;
			vr_model_stamp(K2, N1, target, n, tune[which][0]);
			vr_model_stamp(C2, N1, target, n, tune[which][1]);
		}
		/* Den Hartog's, then one tuned exactly to the speed (Frahm), lightly
		 * damped: a machine that runs at one speed is better served by it,
		 * it stops the target, and its own motion is the price */
		char what[200];
		if (which == 0)
			snprintf(what, sizeof what, "absorber %.3g kg on %s, Den Hartog (μ = %g %%)", ms->tva_mass,
				 c->names[target], VR_TVA_MASS_RATIO * 100);
		else
			snprintf(what, sizeof what, "absorber %.3g kg on %s tuned to %.4g Hz (ζ = 1 %%)", ms->tva_mass,
				 c->names[target], w / (2 * M_PI));
		size_t before = ms->nmeas;
		TRY(which ? VR_MEASURE_FRAHM : VR_MEASURE_DEN_HARTOG, large ? UPDATED(target, VR_GROUND, false, -w * w * ms->tva_mass * sa / free_)
			  : variant(c, N1, M2, K2, C2, false, w, ms->meas[ms->nmeas].amp, d),
		    "%s", what);
		if (ms->nmeas > before) {
			struct vr_measure *me = &ms->meas[ms->nmeas - 1];
			if (large) /* the absorber follows the target: x_a = s X_t / (s - w^2 m_a) */
				me->amp[n] = cabs(sa * Xn[target] / free_);
			me->absorber_amp = me->amp[n];
		}
	}
	ms->frahm_k = ka;
	ms->frahm_c = ca;
#undef TRY
#undef COPY_NOMINAL
#undef UPDATED
	for (size_t i = 0; i < ms->nmeas; i++) {
		struct vr_measure *me = &ms->meas[i];
		me->target_change = A > 0 ? me->amp[target] / A - 1 : 0;
		for (size_t j = 0; j < n; j++) {
			double ch = h->amp[j] > 0 ? me->amp[j] / h->amp[j] - 1 : 0;
			if (j != target && ch > me->worst_other) {
				me->worst_other = ch;
				me->worst_dof = j;
			}
		}
	}
	qsort(ms->meas, ms->nmeas, sizeof *ms->meas, by_gain);
	*out = ms;
	goto done;
fail:
	vr_measures_free(ms);
done:
	free(pick);
	vr_harmonic_free(hv);
	free(Cm);
	free(M2);
	free(K2);
	free(C2);
	free(fr);
	free(fi);
	free(Z);
	free(X);
	free(lam);
	free(g);
	free(Xn);
	free(den);
	free(ywork);
	free(ipiv);
	return s;
}
