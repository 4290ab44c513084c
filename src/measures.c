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
static enum vr_status variant(const struct vr_case *c, size_t N, const double *M, const double *K,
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

static int by_sensitivity(const void *a, const void *b)
{
	const struct vr_sensitivity *x = a, *y = b;
	double kx = fabs(x->normalized), ky = fabs(y->normalized);
	if (kx != ky)
		return kx < ky ? 1 : -1;
	return fabs(x->dA_dp) < fabs(y->dA_dp) ? 1 : fabs(x->dA_dp) > fabs(y->dA_dp) ? -1 : 0;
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

enum vr_status vr_measures_compute(const struct vr_case *c, const struct vr_model *m,
				   const struct vr_modal *modes, const struct vr_harmonic *h,
				   size_t target, struct vr_measures **out, struct vr_diag *d)
{
	size_t n = c->n, N1 = n + 1;
	enum vr_status s = VR_OK;
	bool topo = c->form == VR_FORM_TOPOLOGY;
	size_t nsp = topo ? c->nsprings : 0;
	size_t maxsens = n + 2 * nsp, maxmeas = 3 * nsp + 4;
	struct vr_measures *ms = calloc(1, sizeof *ms);
	double *Cm = calloc(n * n, sizeof *Cm), *M2 = calloc(N1 * N1, sizeof *M2), *K2 = calloc(N1 * N1, sizeof *K2),
	       *C2 = calloc(N1 * N1, sizeof *C2), *amp = calloc(N1, sizeof *amp);
	double complex *Z = calloc(n * n, sizeof *Z), *X = calloc(n, sizeof *X), *r = calloc(n, sizeof *r);
	lapack_int *ipiv = calloc(n, sizeof *ipiv);
	*out = NULL;
	if (!ms || !Cm || !M2 || !K2 || !C2 || !amp || !Z || !X || !r || !ipiv ||
	    !(ms->sens = calloc(maxsens, sizeof *ms->sens)) || !(ms->meas = calloc(maxmeas, sizeof *ms->meas))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	ms->n = n;
	ms->target = target;
	double w = h->omega, A = h->amp[target];

	/* sensitivities: one factorisation, one solve per parameter */
	if ((s = vr_modal_damping(modes, m->M, c->zeta, Cm, d)))
		goto fail;
	for (size_t i = 0; i < n * n; i++)
		Z[i] = CMPLX(m->K[i] - w * w * m->M[i], w * (m->C[i] + Cm[i]));
	for (size_t j = 0; j < n; j++)
		X[j] = CMPLX(h->re[j], h->im[j]);
	if (LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, (lapack_complex_double *)Z, (lapack_int)n,
			   ipiv)) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "dynamic stiffness singular in the sensitivity solve");
		goto fail;
	}
	/* parameter p enters Z as scale * (its stamp between a and b): dX = -Z^-1 (scale stamp X) */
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
		for (size_t j = 0; j < n; j++)
			r[j] = 0;
		if (a != VR_GROUND)
			r[a] += scale * (X[a] - (b != VR_GROUND ? X[b] : 0));
		if (b != VR_GROUND)
			r[b] += scale * (X[b] - (a != VR_GROUND ? X[a] : 0));
		LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, (lapack_complex_double *)Z, (lapack_int)n, ipiv,
			       (lapack_complex_double *)r, (lapack_int)n);
		double complex dX = -r[target];
		sv->dA_dp = A > 0 ? creal(conj(X[target]) * dX) / A : 0;
		sv->normalized = A > 0 ? sv->value / A * sv->dA_dp : 0;
		ms->nsens++;
	}
	qsort(ms->sens, ms->nsens, sizeof *ms->sens, by_sensitivity);

	/* what-if changes, each solved exactly */
#define TRY(fmt, ...)                                                                                    \
	do {                                                                                             \
		struct vr_measure *me = &ms->meas[ms->nmeas];                                            \
		snprintf(me->what, sizeof me->what, fmt, __VA_ARGS__);                                   \
		if (!(me->amp = calloc(N1, sizeof *me->amp))) {                                          \
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");                        \
			goto fail;                                                                       \
		}                                                                                        \
		s = variant(c, NV, M2, K2, C2, NV == n, wv, me->amp, d);                                 \
		if (s == VR_E_DATA) { /* this change cannot be solved: leave it out, say so */          \
			char why_[sizeof d->msg];                                                        \
			snprintf(why_, sizeof why_, "%s", d->msg);                                       \
			*d = (struct vr_diag){.warnings = d->warnings};                                  \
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
		memcpy(C2, m->C, n * n * sizeof *C2);                                                    \
	} while (0)
	size_t NV = n;
	double wv = w;
	for (size_t i = 0; i < nsp; i++) {
		const struct vr_spring *sp = &c->springs[i];
		static const double factors[2] = {0.5, 2};
		for (int f = 0; f < 2; f++) {
			COPY_NOMINAL();
			vr_model_stamp(K2, n, sp->a, sp->b, (factors[f] - 1) * sp->stiffness);
			TRY("%s %s (%s–%s) ×%g", factors[f] < 1 ? "soften" : "stiffen", sp->name ? sp->name : "spring",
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
		COPY_NOMINAL();
		vr_model_stamp(C2, n, sp->a, sp->b, add);
		char cbuf[32];
		snprintf(cbuf, sizeof cbuf, "%.3g", add);
		if (sp->damping > 0)
			TRY("double the damper of %s (%s–%s)", sp->name ? sp->name : "spring", end_name(c, sp->a),
			    end_name(c, sp->b));
		else
			TRY("add %s N s/m across %s (%s–%s)", cbuf, sp->name ? sp->name : "spring", end_name(c, sp->a),
			    end_name(c, sp->b));
	}
	static const double speeds[2] = {0.9, 1.1};
	for (int f = 0; f < 2; f++) {
		COPY_NOMINAL();
		wv = w * speeds[f];
		TRY("run at %.4g rpm (%+.0f %%)", wv * 60 / (2 * M_PI), (speeds[f] - 1) * 100);
	}
	wv = w;
	/* a tuned absorber on the target: one more DOF */
	vr_measures_den_hartog(VR_TVA_MASS_RATIO, m->M[target * n + target], w, &ms->tva_mass, &ms->tva_k, &ms->tva_c);
	memset(M2, 0, N1 * N1 * sizeof *M2);
	memset(K2, 0, N1 * N1 * sizeof *K2);
	memset(C2, 0, N1 * N1 * sizeof *C2);
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++) {
			M2[i * N1 + j] = m->M[i * n + j];
			K2[i * N1 + j] = m->K[i * n + j];
			C2[i * N1 + j] = m->C[i * n + j];
		}
	/* the structure keeps its own damping (physical plus its modal damping,
	 * now as a fixed matrix); the absorber brings only its damper */
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++)
			C2[i * N1 + j] += Cm[i * n + j];
	M2[n * N1 + n] = ms->tva_mass;
	vr_model_stamp(K2, N1, target, n, ms->tva_k);
	vr_model_stamp(C2, N1, target, n, ms->tva_c);
	NV = N1;
	size_t before = ms->nmeas;
	TRY("absorber %.3g kg on %s, Den Hartog (μ = %g %%)", ms->tva_mass, c->names[target], VR_TVA_MASS_RATIO * 100);
	if (ms->nmeas > before)
		ms->meas[ms->nmeas - 1].absorber_amp = ms->meas[ms->nmeas - 1].amp[n];
	/* A machine that runs at one speed is better served by an absorber tuned
	 * exactly to it (Frahm), lightly damped: it stops the target, and its
	 * own motion is the price. */
	double ka = ms->tva_mass * w * w, ca = 2 * 0.01 * ms->tva_mass * w;
	vr_model_stamp(K2, N1, target, n, ka - ms->tva_k);
	vr_model_stamp(C2, N1, target, n, ca - ms->tva_c);
	before = ms->nmeas;
	TRY("absorber %.3g kg on %s tuned to %.4g Hz (ζ = 1 %%)", ms->tva_mass, c->names[target], w / (2 * M_PI));
	if (ms->nmeas > before)
		ms->meas[ms->nmeas - 1].absorber_amp = ms->meas[ms->nmeas - 1].amp[n];
	ms->frahm_k = ka;
	ms->frahm_c = ca;
#undef TRY
#undef COPY_NOMINAL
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
	free(Cm);
	free(M2);
	free(K2);
	free(C2);
	free(amp);
	free(Z);
	free(X);
	free(r);
	free(ipiv);
	return s;
}
