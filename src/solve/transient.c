/* transient — start-up from rest; see transient.h.  The modal closed form
 * when the damping is proportional, Newmark on the full system otherwise;
 * workspaces are allocated once per call, never inside the time loop. */
#include "transient.h"

#include "cmodes.h"

#include <cblas.h>
#include "cplx.h"
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void vr_transient_free(struct vr_transient *t)
{
	if (!t)
		return;
	free(t->x);
	free(t->keep);
	free(t->peak);
	free(t->settle);
	free(t);
}

/* One mode from q(0) = qs, q'(0) = vs: q'' + c q' + l q = sum_o Im(Q_o e^{i w_o t}) ...
 * written with the steady particular solution qp(t) = sum_o Im(P_o e^{i w_o t})
 * (none: a free vibration) and a homogeneous part that makes up the
 * difference at t = 0, where qp = qp0 and qp' = vp0. */
struct mode_free {
	double complex r1, r2; /* roots of s^2 + c s + l */
	double complex c1, c2; /* coefficients of e^{r1 t}, e^{r2 t} (or c1 + c2 t when equal) */
	bool repeated;
};

static struct mode_free mode_start(double l, double c, double qp0, double vp0, double qs, double vs)
{
	struct mode_free m = {0};
	/* the homogeneous part takes q from qp(0) to qs and q' from qp'(0) to vs */
	double q0 = qp0 - qs, v0 = vp0 - vs;
	double complex disc = csqrt(CMPLX(c * c / 4 - l, 0));
	m.r1 = -c / 2 + disc;
	m.r2 = -c / 2 - disc;
	if (cabs(m.r1 - m.r2) <= 1e-9 * (cabs(m.r1) + cabs(m.r2) + 1e-300)) {
		/* repeated root r: (c1 + c2 t) e^{rt}; rigid undamped modes have r = 0 */
		m.repeated = true;
		m.c1 = -q0;
		m.c2 = -v0 - m.r1 * m.c1;
	} else {
		/* c1 + c2 = -q0, r1 c1 + r2 c2 = -v0 */
		m.c2 = (-v0 + m.r1 * q0) / (m.r2 - m.r1);
		m.c1 = -q0 - m.c2;
	}
	return m;
}

/* The mode's free part at t, given e1 = e^{r1 t} and e2 = e^{r2 t}. */
static double mode_free_at(const struct mode_free *m, double t, double complex e1, double complex e2)
{
	if (m->repeated)
		return creal((m->c1 + m->c2 * t) * e1);
	return creal(m->c1 * e1 + m->c2 * e2);
}

/* The exponentials e^{rate t} of a history, sample after sample: e^{rate t}
 * times e^{rate h}, a product where cexp at every sample was most of the
 * closed form's time, and cexp itself every EXP_ANCHOR samples, so that no
 * more than that many roundings (a few 1e-15 together) build up. */
#define EXP_ANCHOR 16

struct exps {
	size_t n;
	double complex *rate, *step, *now; /* n each; step = e^{rate h} */
};

static void exps_advance(struct exps *x, size_t i, double t)
{
	if (i % EXP_ANCHOR == 0) {
		for (size_t j = 0; j < x->n; j++)
			x->now[j] = cexp(x->rate[j] * t);
		return;
	}
	for (size_t j = 0; j < x->n; j++) { /* written out: C's complex product calls __muldc3 for infinities */
		double a = creal(x->now[j]), b = cimag(x->now[j]), c = creal(x->step[j]), d = cimag(x->step[j]);
		x->now[j] = CMPLX(a * c - b * d, a * d + b * c);
	}
}

/* Forcing order o of a drive (0: the running speed's): its frequency and
 * force phasors. */
static double drive_order(const struct vr_drive *dr, size_t n, size_t o, const double **fr, const double **fi)
{
	*fr = o ? dr->hf[o - 1] : dr->f_re;
	*fi = o ? dr->hf[o - 1] + n : dr->f_im;
	return o ? dr->hs[o - 1]->omega : dr->h->omega;
}

/* The force of every order together at t, into r (n); none without a drive. */
static void force_at(const struct vr_drive *dr, size_t n, double t, double *r)
{
	for (size_t j = 0; j < n; j++)
		r[j] = 0;
	for (size_t o = 0; dr && o <= dr->nh; o++) {
		const double *fr, *fi;
		double w = drive_order(dr, n, o, &fr, &fi), sn = sin(w * t), cs = cos(w * t);
		for (size_t j = 0; j < n; j++)
			r[j] += fr[j] * sn + fi[j] * cs;
	}
}

/* Each DOF's running peak and the last time it was off its settled band:
 * off the steady state (dev) by more than 5 % of lim, or with no forcing
 * (dev NULL) above 5 % of its peak.  Branch-free over contiguous arrays,
 * so it runs in vector passes: at 2000 DOFs and 4000 samples this check
 * was most of the exact start-up's time. */
static void watch(size_t n, double t, const double *restrict x, const double *restrict dev, const double *restrict lim,
		  double *restrict peak, double *restrict settle)
{
	for (size_t j = 0; j < n; j++) { /* not fmax: a libm call each, where a select vectorizes */
		double a = fabs(x[j]);
		peak[j] = a > peak[j] ? a : peak[j];
	}
	if (dev)
		for (size_t j = 0; j < n; j++)
			settle[j] = fabs(dev[j]) > 0.05 * lim[j] ? t : settle[j];
	else
		for (size_t j = 0; j < n; j++)
			settle[j] = fabs(x[j]) > 0.05 * peak[j] ? t : settle[j];
}

/* One sample of a history: peaks, settling, the held DOFs, the sink.  dev
 * (n) is the caller's scratch for x less the steady state, formed order by
 * order across the DOFs. */
static enum vr_status sample(struct vr_transient *tr, const struct vr_drive *dr, size_t i, const double *x, double *dev,
			     const struct vr_rows *rows, struct vr_diag *d)
{
	size_t n = tr->n;
	double t = tr->duration * (double)i / (double)(tr->samples - 1);
	if (dr) {
		memcpy(dev, x, n * sizeof *dev);
		for (size_t o = 0; o <= dr->nh; o++) {
			const struct vr_harmonic *h = o ? dr->hs[o - 1] : dr->h;
			cblas_daxpy((int)n, -sin(h->omega * t), h->re, 1, dev, 1);
			cblas_daxpy((int)n, -cos(h->omega * t), h->im, 1, dev, 1);
		}
	}
	watch(n, t, x, dr ? dev : NULL, dr ? (dr->nh ? dr->peak : dr->h->amp) : NULL, tr->peak, tr->settle);
	for (size_t k = 0; k < tr->nkeep; k++)
		tr->x[i * tr->nkeep + k] = x[tr->keep[k]];
	return rows && rows->row ? rows->row(rows->ctx, t, x, NULL, d) : VR_OK;
}

double vr_transient_step(double w, double duration, size_t samples, double max_steps, size_t *sub, double *err)
{
	double dt = duration / (double)(samples - 1);
	double h = fmin(2 * M_PI / w / 40, sqrt(12 * VR_TRANSIENT_TOL / (w * w * w * duration)));
	double per = ceil(dt / h), cap = floor(max_steps / (double)(samples - 1));
	per = fmax(1, fmin(per, fmax(cap, 1))); /* a whole count, far below SIZE_MAX */
	*sub = (size_t)per;
	h = dt / per;
	*err = w * duration * (w * h) * (w * h) / 12;
	return h;
}

static enum vr_status newmark(size_t n, const double *M, const double *K, const double *Ct, const struct vr_drive *dr,
			      size_t sub, struct vr_transient *tr, const struct vr_start *start,
			      const struct vr_rows *rows, struct vr_diag *d)
{
	/* average acceleration: unconditionally stable, second order */
	size_t samples = tr->samples;
	double h = tr->step;
	enum vr_status s = VR_OK;
	double *Keff = malloc(n * n * sizeof *Keff), *u = calloc(n, sizeof *u), *v = calloc(n, sizeof *v),
	       *a = calloc(n, sizeof *a), *r = calloc(n, sizeof *r), *tmp = calloc(n, sizeof *tmp);
	lapack_int *ipiv = calloc(n, sizeof *ipiv);
	if (!Keff || !u || !v || !a || !r || !tmp || !ipiv) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < n * n; i++)
		Keff[i] = K[i] + 2 / h * Ct[i] + 4 / (h * h) * M[i];
	if (LAPACKE_dgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, Keff, (lapack_int)n, ipiv)) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "the Newmark iteration matrix is singular");
		goto done;
	}
	/* a(0) = M^-1 (F(0) - C v(0) - K u(0)), F(0) = sum of Im(F) */
	force_at(dr, n, 0, a);
	for (size_t j = 0; j < n; j++) {
		u[j] = start->x0 ? start->x0[j] : 0;
		v[j] = start->v0 ? start->v0[j] : 0;
	}
	int ni = (int)n;
	cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, -1, K, ni, u, 1, 1, a, 1);
	cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, -1, Ct, ni, v, 1, 1, a, 1);
	{
		double *Mf = malloc(n * n * sizeof *Mf);
		lapack_int *ip2 = calloc(n, sizeof *ip2);
		if (!Mf || !ip2) {
			free(Mf);
			free(ip2);
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto done;
		}
		memcpy(Mf, M, n * n * sizeof *Mf);
		LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, Mf, (lapack_int)n, ip2, a, (lapack_int)n);
		free(Mf);
		free(ip2);
	}
	if ((s = sample(tr, dr, 0, u, tmp, rows, d)))
		goto done;
	for (size_t k = 1; k < samples; k++) {
		for (size_t st = 0; st < sub; st++) {
			double t1 = ((double)(k - 1) * (double)sub + (double)st + 1) * h;
			/* r = F(t1) + M (4/h^2 u + 4/h v + a) + C (2/h u + v) */
			force_at(dr, n, t1, r);
			for (size_t j = 0; j < n; j++)
				tmp[j] = 4 / (h * h) * u[j] + 4 / h * v[j] + a[j];
			cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, 1, M, ni, tmp, 1, 1, r, 1);
			for (size_t j = 0; j < n; j++)
				tmp[j] = 2 / h * u[j] + v[j];
			cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, 1, Ct, ni, tmp, 1, 1, r, 1);
			LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, Keff, (lapack_int)n, ipiv, r,
				       (lapack_int)n);
			for (size_t j = 0; j < n; j++) {
				double un = r[j], vn = 2 / h * (un - u[j]) - v[j];
				a[j] = 4 / (h * h) * (un - u[j]) - 4 / h * v[j] - a[j];
				u[j] = un;
				v[j] = vn;
			}
		}
		if ((s = sample(tr, dr, k, u, tmp, rows, d)))
			goto done;
	}
done:
	free(Keff);
	free(u);
	free(v);
	free(a);
	free(r);
	free(tmp);
	free(ipiv);
	return s;
}

/* The modal side of newmark_modal: M = I, K = diag(lambda), C = diag(cz) +
 * W diag(c) W^T; the forces' projections per order; the state q, v, a. */
struct mstate {
	size_t nm, p, no;
	const double *lambda, *W, *c;
	double *cz, *pf;		  /* nm; 2 nm per order: Phi^T f_re, Phi^T f_im; then n of scratch */
	double *q, *v, *a, *r, *y, *Dinv; /* nm each */
	double *S, *zp;			  /* p x p (LU), p */
	lapack_int *ipiv;		  /* p */
};

/* r += C y in modal coordinates, O(N p). */
static void modal_damp(const struct mstate *s, const double *y, double *r)
{
	int nm = (int)s->nm, p = (int)s->p;
	for (size_t k = 0; k < s->nm; k++)
		r[k] += s->cz[k] * y[k];
	cblas_dgemv(CblasColMajor, CblasTrans, nm, p, 1, s->W, nm, y, 1, 0, s->zp, 1);
	for (size_t j = 0; j < s->p; j++)
		s->zp[j] *= s->c[j];
	cblas_dgemv(CblasColMajor, CblasNoTrans, nm, p, 1, s->W, nm, s->zp, 1, 1, r, 1);
}

/* The modal force of every order at t, into r (nm). */
static void modal_force(const struct mstate *s, const struct vr_drive *dr, size_t n, double t, double *r)
{
	memset(r, 0, s->nm * sizeof *r);
	for (size_t o = 0; dr && o < s->no; o++) {
		const double *fr, *fi, *pr = s->pf + 2 * o * s->nm, *pi = pr + s->nm;
		double w = drive_order(dr, n, o, &fr, &fi), sn = sin(w * t), cs = cos(w * t);
		for (size_t k = 0; k < s->nm; k++)
			r[k] += pr[k] * sn + pi[k] * cs;
	}
}

static void mstate_free(struct mstate *s)
{
	free(s->cz);
	free(s->pf);
	free(s->q);
	free(s->S);
	free(s->ipiv);
}

/* Projections, the start in modal coordinates (q = Phi^T M x), a(0), and
 * the iteration matrix D + (2/h) W diag(c) W^T by the Woodbury identity:
 * D^-1 kept, and diag(h / 2c) + W^T D^-1 W factored once. */
static enum vr_status mstate_init(struct mstate *s, size_t n, const double *M, const struct vr_modal *modes,
				  const double *zeta, const struct vr_dashpots *dp, const struct vr_drive *dr,
				  const struct vr_start *start, double h, struct vr_diag *d)
{
	size_t nm = s->nm = modes->basis, p = s->p = dp->p;
	s->no = dr ? dr->nh + 1 : 0;
	s->lambda = modes->lambda, s->W = dp->W, s->c = dp->c;
	s->cz = calloc(nm, sizeof *s->cz);
	s->pf = calloc(2 * nm * (s->no ? s->no : 1) + n, sizeof *s->pf);
	s->q = calloc(6 * nm, sizeof *s->q);
	s->S = calloc(p * p + p, sizeof *s->S);
	s->ipiv = calloc(p, sizeof *s->ipiv);
	if (!s->cz || !s->pf || !s->q || !s->S || !s->ipiv)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	s->v = s->q + nm, s->a = s->v + nm, s->r = s->a + nm, s->y = s->r + nm, s->Dinv = s->y + nm;
	s->zp = s->S + p * p;
	enum vr_status st = vr_response_modal_c(n, NULL, modes, zeta, s->cz, d);
	if (st)
		return st;
	int ni = (int)n, mi = (int)nm;
	double *mx = s->pf + 2 * nm * (s->no ? s->no : 1); /* n: M x */
	for (size_t o = 0; o < s->no; o++) {
		const double *fr, *fi;
		drive_order(dr, n, o, &fr, &fi);
		cblas_dgemv(CblasColMajor, CblasTrans, ni, mi, 1, modes->phi, ni, fr, 1, 0, s->pf + 2 * o * nm, 1);
		cblas_dgemv(CblasColMajor, CblasTrans, ni, mi, 1, modes->phi, ni, fi, 1, 0, s->pf + (2 * o + 1) * nm,
			    1);
	}
	for (int part = 0; part < 2; part++) { /* q = Phi^T M x0, v = Phi^T M v0 */
		const double *x = part ? start->v0 : start->x0;
		if (!x)
			continue;
		cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, 1, M, ni, x, 1, 0, mx, 1);
		cblas_dgemv(CblasColMajor, CblasTrans, ni, mi, 1, modes->phi, ni, mx, 1, 0, part ? s->v : s->q, 1);
	}
	modal_force(s, dr, n, 0, s->a); /* a(0) = F(0) - C v(0) - K q(0) */
	for (size_t k = 0; k < nm; k++) {
		s->a[k] -= s->lambda[k] * s->q[k];
		s->y[k] = -s->v[k];
	}
	modal_damp(s, s->y, s->a);
	for (size_t k = 0; k < nm; k++)
		s->Dinv[k] = 1 / (s->lambda[k] + 2 / h * s->cz[k] + 4 / (h * h));
	for (size_t i = 0; i < p; i++)
		for (size_t j = 0; j < p; j++) {
			double acc = i == j ? h / (2 * s->c[i]) : 0;
			for (size_t k = 0; k < nm; k++)
				acc += s->W[i * nm + k] * s->Dinv[k] * s->W[j * nm + k];
			s->S[j * p + i] = acc;
		}
	if (LAPACKE_dgetrf(LAPACK_COL_MAJOR, (lapack_int)p, (lapack_int)p, s->S, (lapack_int)p, s->ipiv))
		return vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "the Newmark iteration matrix is singular");
	return VR_OK;
}

/* One average-acceleration step of h to time t1. */
static void modal_step(struct mstate *s, const struct vr_drive *dr, size_t n, double h, double t1)
{
	size_t nm = s->nm;
	int mi = (int)nm, p = (int)s->p;
	modal_force(s, dr, n, t1, s->r); /* r = F + (4/h^2 q + 4/h v + a) + C (2/h q + v) */
	for (size_t k = 0; k < nm; k++) {
		s->r[k] += 4 / (h * h) * s->q[k] + 4 / h * s->v[k] + s->a[k];
		s->y[k] = 2 / h * s->q[k] + s->v[k];
	}
	modal_damp(s, s->y, s->r);
	for (size_t k = 0; k < nm; k++) /* y = D^-1 r, then the dashpots' part off it */
		s->y[k] = s->Dinv[k] * s->r[k];
	cblas_dgemv(CblasColMajor, CblasTrans, mi, p, 1, s->W, mi, s->y, 1, 0, s->zp, 1);
	LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)p, 1, s->S, (lapack_int)p, s->ipiv, s->zp, (lapack_int)p);
	cblas_dgemv(CblasColMajor, CblasNoTrans, mi, p, 1, s->W, mi, s->zp, 1, 0, s->r, 1);
	for (size_t k = 0; k < nm; k++) {
		double un = s->y[k] - s->Dinv[k] * s->r[k], vn = 2 / h * (un - s->q[k]) - s->v[k];
		s->a[k] = 4 / (h * h) * (un - s->q[k]) - 4 / h * s->v[k] - s->a[k];
		s->q[k] = un;
		s->v[k] = vn;
	}
}

/* Newmark's average acceleration in modal coordinates when every mode is
 * known and the dashpots are a few directions (vr_dashpots): a step costs
 * O(N p) where the physical one passes over three n x n matrices, and x =
 * Phi q is formed at the samples only.  The iteration is the physical one
 * in other coordinates, so its numbers are the same to roundoff. */
static enum vr_status newmark_modal(size_t n, const double *M, const struct vr_modal *modes, const double *zeta,
				    const struct vr_dashpots *dp, const struct vr_drive *dr, size_t sub,
				    struct vr_transient *tr, const struct vr_start *start, const struct vr_rows *rows,
				    struct vr_diag *d)
{
	size_t samples = tr->samples;
	double h = tr->step;
	struct mstate ms = {0};
	double *x = malloc(2 * n * sizeof *x); /* the sample, then sample's scratch */
	enum vr_status s = x ? mstate_init(&ms, n, M, modes, zeta, dp, dr, start, h, d)
			     : vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	for (size_t k = 0; !s && k < samples; k++) {
		for (size_t st = 0; k > 0 && st < sub; st++)
			modal_step(&ms, dr, n, h, ((double)(k - 1) * (double)sub + (double)st + 1) * h);
		cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, (int)ms.nm, 1, modes->phi, (int)n, ms.q, 1, 0, x, 1);
		s = sample(tr, dr, k, x, x + n, rows, d);
	}
	mstate_free(&ms);
	free(x);
	return s;
}

#define VR_BLOCK 256 /* samples formed per product Phi q */

/* Each mode's steady part per order, P[o*nm + k], and homogeneous part:
 * from the modal forces (none for a free vibration) and the start projected
 * onto the basis, q_k(0) = phi_k^T M x0, q_k'(0) = phi_k^T M v0
 * (mass-normalised).  The modal damping c_k does not depend on the order. */
static enum vr_status modal_start(size_t n, const double *M, const double *C, const struct vr_modal *modes,
				  const double *zeta, const struct vr_drive *dr, const struct vr_start *start,
				  double complex *P, struct mode_free *mf, struct vr_diag *d)
{
	size_t nm = modes->basis, no = dr ? dr->nh + 1 : 0;
	double *mx = calloc(2 * n, sizeof *mx), *q0 = calloc(2 * nm, sizeof *q0), *c = calloc(nm, sizeof *c);
	enum vr_status s = VR_OK;
	if (!mx || !q0 || !c) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	const double *st[2] = {start->x0, start->v0};
	for (int part = 0; part < 2; part++)
		if (st[part]) {
			cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, (int)n, 1, M, (int)n, st[part], 1, 0,
				    mx + part * n, 1);
			cblas_dgemv(CblasColMajor, CblasTrans, (int)n, (int)nm, 1, modes->phi, (int)n, mx + part * n, 1,
				    0, q0 + part * nm, 1);
		}
	if (!dr && (s = vr_response_modal_c(n, C, modes, zeta, c, d)))
		goto done;
	for (size_t k = 0; k < nm; k++) {
		double ck = dr ? dr->h->modal_c[k] : c[k], qp = 0, vp = 0;
		for (size_t o = 0; o < no; o++) {
			const struct vr_harmonic *h = o ? dr->hs[o - 1] : dr->h;
			double w = h->omega;
			double complex Q = h->modal_force[k] * cexp(CMPLX(0, h->modal_force_phase[k]));
			P[o * nm + k] = Q / CMPLX(modes->lambda[k] - w * w, w * ck);
			qp += cimag(P[o * nm + k]);
			vp += cimag(CMPLX(0, w) * P[o * nm + k]);
		}
		mf[k] = mode_start(modes->lambda[k], ck, qp, vp, q0[k], q0[nm + k]);
	}
done:
	free(mx);
	free(q0);
	free(c);
	return s;
}

/* The modal closed form: q_k(t), VR_BLOCK samples at a time, turned into x
 * by one product with Phi. */
static enum vr_status exact_run(size_t n, const double *M, const double *C, const struct vr_modal *modes,
				const double *zeta, const struct vr_drive *dr, const struct vr_start *start,
				struct vr_transient *tr, const struct vr_rows *rows, struct vr_diag *d)
{
	size_t nm = modes->basis, no = dr ? dr->nh + 1 : 0, samples = tr->samples;
	enum vr_status s = VR_OK;
	struct mode_free *mf = calloc(nm, sizeof *mf);
	double complex *P = calloc((no ? no : 1) * nm, sizeof *P);
	/* the exponentials: e^{r1 t}, e^{r2 t} of each mode, then each order's e^{i w t} */
	struct exps x = {.n = 2 * nm + no};
	x.rate = calloc(3 * x.n, sizeof *x.rate);
	double *q = malloc(nm * VR_BLOCK * sizeof *q), *xb = malloc(n * (VR_BLOCK + 1) * sizeof *xb);
	if (!mf || !P || !x.rate || !q || !xb) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	if ((s = modal_start(n, M, C, modes, zeta, dr, start, P, mf, d)))
		goto done;
	x.step = x.rate + x.n;
	x.now = x.step + x.n;
	for (size_t k = 0; k < nm; k++)
		x.rate[2 * k] = mf[k].r1, x.rate[2 * k + 1] = mf[k].r2;
	for (size_t o = 0; o < no; o++)
		x.rate[2 * nm + o] = CMPLX(0, o ? dr->hs[o - 1]->omega : dr->h->omega);
	double h = samples > 1 ? tr->duration / (double)(samples - 1) : 0;
	for (size_t j = 0; j < x.n; j++)
		x.step[j] = cexp(x.rate[j] * h);
	const double complex *e = x.now + 2 * nm;
	for (size_t i0 = 0; i0 < samples; i0 += VR_BLOCK) {
		size_t b = samples - i0 < VR_BLOCK ? samples - i0 : VR_BLOCK;
		for (size_t i = 0; i < b; i++) {
			double t = tr->duration * (double)(i0 + i) / (double)(samples - 1);
			exps_advance(&x, i0 + i, t);
			for (size_t k = 0; k < nm; k++) {
				double qk = no ? cimag(P[k] * e[0]) : 0;
				for (size_t o = 1; o < no; o++)
					qk += cimag(P[o * nm + k] * e[o]);
				q[i * nm + k] = qk + mode_free_at(&mf[k], t, x.now[2 * k], x.now[2 * k + 1]);
			}
		}
		cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)b, (int)nm, 1, modes->phi, (int)n,
			    q, (int)nm, 0, xb, (int)n);
		for (size_t i = 0; i < b; i++)
			if ((s = sample(tr, dr, i0 + i, xb + i * n, xb + VR_BLOCK * n, rows, d)))
				goto done;
	}
done:
	free(mf);
	free(P);
	free(x.rate);
	free(q);
	free(xb);
	return s;
}

/* The state-space eigenvectors V (2n x 2n complex, column-major) and
 * eigenvalues of [0 I; -M^-1 K  -M^-1 C] by dgeev; false when V is too
 * ill-conditioned to expand a state in (a defective matrix: rigid-body
 * motion, critically damped modes), where the caller integrates instead. */
static enum vr_status state_modes(size_t n, const double *M, const double *K, const double *Ct, double complex *V,
				  double complex *lam, bool *ok, struct vr_diag *d)
{
	size_t N = 2 * n;
	double *A = malloc(N * N * sizeof *A), *VR = malloc(N * N * sizeof *VR), *wr = malloc(2 * N * sizeof *wr);
	enum vr_status s = A && VR && wr ? vr_cmodes_state(n, M, K, Ct, A, d)
					 : vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	*ok = false;
	if (!s && LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', (lapack_int)N, A, (lapack_int)N, wr, wr + N, NULL, 1, VR,
				(lapack_int)N) == 0) {
		for (size_t j = 0; j < N; j++) {
			lam[j] = CMPLX(wr[j], wr[N + j]);
			bool pair = wr[N + j] != 0 && j + 1 < N;
			for (size_t i = 0; i < N;
			     i++) /* a pair's columns hold re, im of the first; the second is its conjugate */
				V[j * N + i] = pair ? CMPLX(VR[j * N + i], VR[(j + 1) * N + i]) : VR[j * N + i];
			if (pair) {
				j++;
				lam[j] = conj(lam[j - 1]);
				for (size_t i = 0; i < N; i++)
					V[j * N + i] = conj(V[(j - 1) * N + i]);
			}
		}
		*ok = true;
	}
	free(A);
	free(VR);
	free(wr);
	return s;
}

/* The exact history of a model with non-proportional dashpots: the steady
 * state of every order plus the free motion y(t) = V e^{L t} c of the
 * state-space modes, c = V^-1 y(0) taking the state from the steady
 * state's at t = 0 to the start.  V^-1 by an LU whose reciprocal condition
 * must exceed 1e-10 (else *done false and nothing is sampled). */
/* V (N x N, the state-space modes) factored into LU and ipiv; false when
 * it is singular or too ill-conditioned (rcond <= 1e-10) to solve with. */
static bool state_factor(size_t N, const double complex *V, double complex *LU, lapack_int *ipiv)
{
	double anorm = 0, rcond = 0;
	for (size_t j = 0; j < N; j++) { /* the 1-norm, for the condition estimate */
		double col = 0;
		for (size_t i = 0; i < N; i++)
			col += cabs(V[j * N + i]);
		anorm = fmax(anorm, col);
	}
	memcpy(LU, V, N * N * sizeof *LU);
	return LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)N, (lapack_int)N, (lapack_complex_double *)LU,
			      (lapack_int)N, ipiv) == 0 &&
	       LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', (lapack_int)N, (const lapack_complex_double *)LU, (lapack_int)N,
			      anorm, &rcond) == 0 &&
	       rcond > 1e-10;
}

/* y(0) less the steady state's into c (2n): x = sum Im(X e^{iwt}),
 * v = sum w Re X over the no forcing orders. */
static void state_start(size_t n, const struct vr_start *start, const struct vr_drive *dr, size_t no, double complex *c)
{
	for (size_t i = 0; i < n; i++) {
		double x0 = start->x0 ? start->x0[i] : 0, v0 = start->v0 ? start->v0[i] : 0;
		for (size_t o = 0; o < no; o++) {
			const struct vr_harmonic *h = o ? dr->hs[o - 1] : dr->h;
			x0 -= h->im[i];
			v0 -= h->omega * h->re[i];
		}
		c[i] = x0;
		c[n + i] = v0;
	}
}

static enum vr_status state_run(size_t n, const double *M, const double *K, const double *Ct, const struct vr_drive *dr,
				const struct vr_start *start, struct vr_transient *tr, const struct vr_rows *rows,
				bool *done, struct vr_diag *d)
{
	size_t N = 2 * n, no = dr ? dr->nh + 1 : 0, samples = tr->samples;
	double complex *V = malloc(N * N * sizeof *V), *LU = malloc(N * N * sizeof *LU), *c = malloc(N * sizeof *c);
	struct exps x = {.n = N + no};
	x.rate = calloc(3 * x.n, sizeof *x.rate);
	double *xb = malloc(2 * n * sizeof *xb);
	double complex *E = malloc(N * VR_BLOCK * sizeof *E), *XB = malloc(n * VR_BLOCK * sizeof *XB),
		       *eo = malloc((no ? no : 1) * VR_BLOCK * sizeof *eo);
	lapack_int *ipiv = malloc(N * sizeof *ipiv);
	bool ok = false;
	*done = false;
	enum vr_status s = V && LU && c && x.rate && xb && E && XB && eo && ipiv
				   ? state_modes(n, M, K, Ct, V, x.rate, &ok, d)
				   : vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	if (s || !ok || !state_factor(N, V, LU, ipiv))
		goto out;
	state_start(n, start, dr, no, c);
	LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)N, 1, (const lapack_complex_double *)LU, (lapack_int)N, ipiv,
		       (lapack_complex_double *)c, (lapack_int)N);
	x.step = x.rate + x.n;
	x.now = x.step + x.n;
	for (size_t o = 0; o < no; o++)
		x.rate[N + o] = CMPLX(0, o ? dr->hs[o - 1]->omega : dr->h->omega);
	double h = samples > 1 ? tr->duration / (double)(samples - 1) : 0;
	for (size_t j = 0; j < x.n; j++)
		x.step[j] = cexp(x.rate[j] * h);
	/* VR_BLOCK samples at a time: E holds c_r e^{lambda_r t} of each, and
	 * one complex product with V's displacement rows forms their free
	 * motion (a row at a time, it was 2n complex products per DOF) */
	for (size_t k0 = 0; !s && k0 < samples; k0 += VR_BLOCK) {
		size_t b = samples - k0 < VR_BLOCK ? samples - k0 : VR_BLOCK;
		for (size_t q = 0; q < b; q++) {
			double t = tr->duration * (double)(k0 + q) / (double)(samples - 1);
			exps_advance(&x, k0 + q, t);
			for (size_t r = 0; r < N; r++)
				E[q * N + r] = c[r] * x.now[r];
			for (size_t o = 0; o < no; o++)
				eo[q * (no ? no : 1) + o] = x.now[N + o];
		}
		const double complex one = 1, zero = 0;
		cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)b, (int)N, &one, V, (int)N, E,
			    (int)N, &zero, XB, (int)n);
		for (size_t q = 0; !s && q < b; q++) {
			for (size_t i = 0; i < n; i++) {
				double xi = creal(XB[q * n + i]);
				for (size_t o = 0; o < no; o++) {
					const struct vr_harmonic *hh = o ? dr->hs[o - 1] : dr->h;
					xi += cimag(CMPLX(hh->re[i], hh->im[i]) * eo[q * no + o]);
				}
				xb[i] = xi;
			}
			s = sample(tr, dr, k0 + q, xb, xb + n, rows, d);
		}
	}
	*done = !s;
out:
	free(V);
	free(LU);
	free(c);
	free(x.rate);
	free(xb);
	free(E);
	free(XB);
	free(eo);
	free(ipiv);
	return s;
}

/* An empty run of samples over duration: what it keeps and how; NULL
 * when out of memory. */
static struct vr_transient *transient_new(size_t n, size_t samples, double duration, bool exact,
					  const struct vr_drive *drive, const struct vr_start *start)
{
	struct vr_transient *tr = calloc(1, sizeof *tr);
	if (!tr || !(tr->keep = calloc(n, sizeof *tr->keep)) || !(tr->peak = calloc(n, sizeof *tr->peak)) ||
	    !(tr->settle = calloc(n, sizeof *tr->settle))) {
		vr_transient_free(tr);
		return NULL;
	}
	tr->n = n;
	tr->samples = samples;
	tr->duration = duration;
	tr->exact = exact;
	tr->forced = drive != NULL;
	tr->from_rest = !start->x0 && !start->v0;
	tr->nkeep = vr_sweep_keep(drive ? drive->h : NULL, n, samples, tr->keep);
	if (!(tr->x = calloc(samples * tr->nkeep, sizeof *tr->x))) {
		vr_transient_free(tr);
		return NULL;
	}
	return tr;
}

enum vr_status vr_transient_run(size_t n, const double *M, const double *K, const double *C,
				const struct vr_dashpots *dp, const struct vr_modal *modes, const double *zeta,
				const struct vr_drive *drive, const struct vr_start *start, double duration,
				size_t samples, enum vr_transient_method method, const struct vr_rows *rows,
				struct vr_transient **out, struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	bool exact = method == VR_TRANSIENT_MODAL;
	static const struct vr_start rest = {NULL, NULL};
	start = start ? start : &rest;
	drive = drive && drive->h ? drive : NULL;
	double wmax = modes->omega[modes->basis - 1];
	for (size_t o = 0; drive && o <= drive->nh; o++)
		wmax = fmax(wmax, o ? drive->hs[o - 1]->omega : drive->h->omega);
	struct vr_dashpots own = {0};
	double *Ct = NULL;
	*out = NULL;
	struct vr_transient *tr = transient_new(n, samples, duration, exact, drive, start);
	if (!tr) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	if (!exact && C && !dp && (s = vr_sweep_dashpots(n, C, modes, &own, d)))
		goto fail;
	dp = dp ? dp : &own;
	tr->modal = !exact && C && dp->p > 0;
	size_t sub = 1; /* Newmark's steps a sample: at most VR_NEWMARK_FLOPS of work in all */
	double per_step = tr->modal ? (double)n * (8 * (double)dp->p + 20) : 60 * (double)n * (double)n;
	if (!exact)
		tr->step = vr_transient_step(wmax, duration, samples, VR_NEWMARK_FLOPS / per_step, &sub, &tr->error);
	bool state = false;
	if (method == VR_TRANSIENT_STATE && n <= VR_STATE_MAX && modes->count == n) { /* the dashpots' exact form */
		if (!(Ct = calloc(n * n, sizeof *Ct))) {
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto fail;
		}
		if ((s = vr_modal_damping_total(modes, M, zeta, C, Ct, d)) ||
		    (s = state_run(n, M, K, Ct, drive, start, tr, rows, &state, d)))
			goto fail;
		if (state) {
			tr->exact = true;
			tr->state = true;
			tr->step = tr->error = 0;
			tr->modal = false;
		}
	}
	if (state) {
		/* done */
	} else if (exact) {
		if ((s = exact_run(n, M, C, modes, zeta, drive, start, tr, rows, d)))
			goto fail;
	} else if (tr->modal) {
		if ((s = newmark_modal(n, M, modes, zeta, dp, drive, sub, tr, start, rows, d)))
			goto fail;
	} else {
		if (!Ct && !(Ct = calloc(n * n, sizeof *Ct))) {
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto fail;
		}
		if ((s = vr_modal_damping_total(modes, M, zeta, C, Ct, d)) ||
		    (s = newmark(n, M, K, Ct, drive, sub, tr, start, rows, d)))
			goto fail;
	}
	*out = tr;
	goto done;
fail:
	vr_transient_free(tr);
done:
	vr_sweep_dashpots_free(&own);
	free(Ct);
	return s;
}
