/* model — matrices from springs or from the case's own matrices. */
#include "model.h"

#include <lapacke.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define TILE 64 /* A[i][j] against A[j][i] tile by tile: the transposed reads stay in cache */

double vr_model_asymmetry(size_t n, const double *A)
{
	double big = 0, defect = 0;
	for (size_t i0 = 0; i0 < n; i0 += TILE)
		for (size_t j0 = 0; j0 < n; j0 += TILE)
			for (size_t i = i0; i < i0 + TILE && i < n; i++)
				for (size_t j = j0; j < j0 + TILE && j < n; j++) {
					/* plain compares: the entries are finite, and fmax's NaN rules cost 3x here */
					double a = fabs(A[i * n + j]), e = fabs(A[i * n + j] - A[j * n + i]);
					big = a > big ? a : big;
					defect = e > defect ? e : defect;
				}
	return big > 0 ? defect / big : 0;
}

void vr_model_stamp(double *A, size_t n, size_t a, size_t b, double v)
{
	if (a != VR_GROUND)
		A[a * n + a] += v;
	if (b != VR_GROUND)
		A[b * n + b] += v;
	if (a != VR_GROUND && b != VR_GROUND) {
		A[a * n + b] -= v;
		A[b * n + a] -= v;
	}
}

void vr_model_stamp_spring(double *A, size_t n, const struct vr_spring *sp, double v)
{
	size_t dof[4];
	double w[4];
	size_t nt = vr_case_spring_terms(sp, dof, w);
	if (sp->ra == VR_GROUND && sp->rb == VR_GROUND) {
		vr_model_stamp(A, n, sp->a, sp->b, v); /* no lever: the plain two-end stamp */
		return;
	}
	for (size_t i = 0; i < nt; i++)
		for (size_t j = 0; j < nt; j++)
			A[dof[i] * n + dof[j]] += v * w[i] * w[j];
}

/* Symmetric matrix from the case: reject visible asymmetry, remove round-off. */
static enum vr_status symmetric(const struct vr_case *c, double *A, const char *what, struct vr_loc loc, double *defect,
				struct vr_diag *d)
{
	size_t n = c->n;
	double s = vr_model_asymmetry(n, A);
	*defect = fmax(*defect, s);
	if (s > VR_SYMMETRY_TOL) {
		for (size_t i = 0; i < n; i++)
			for (size_t j = i + 1; j < n; j++)
				if (fabs(A[i * n + j] - A[j * n + i]) >
				    VR_SYMMETRY_TOL * fmax(fabs(A[i * n + j]), fabs(A[j * n + i])))
					return vr_fail(d, VR_E_DATA, c->path, loc.line, loc.col,
						       "%s matrix is not symmetric: entry (%zu,%zu) = %g "
						       "but (%zu,%zu) = %g (expected a symmetric matrix)",
						       what, i + 1, j + 1, A[i * n + j], j + 1, i + 1, A[j * n + i]);
	}
	for (size_t i0 = 0; i0 < n; i0 += TILE)
		for (size_t j0 = i0; j0 < n; j0 += TILE)
			for (size_t i = i0; i < i0 + TILE && i < n; i++)
				for (size_t j = j0 > i + 1 ? j0 : i + 1; j < j0 + TILE && j < n; j++)
					A[i * n + j] = A[j * n + i] = 0.5 * (A[i * n + j] + A[j * n + i]);
	return VR_OK;
}

/* M must be positive definite; how well conditioned it is decides how many
 * digits the eigenvectors keep, so the estimate is kept and reported. */
static enum vr_status check_mass(const struct vr_case *c, const double *M, double *cond, struct vr_diag *d)
{
	size_t n = c->n;
	bool diagonal = true;
	double lo = (double)INFINITY, hi = 0;
	for (size_t i = 0; i < n && diagonal; i++) {
		for (size_t j = 0; j < n && diagonal; j++)
			diagonal = i == j || M[i * n + j] == 0;
		lo = fmin(lo, M[i * n + i]);
		hi = fmax(hi, M[i * n + i]);
	}
	if (diagonal && lo > 0) { /* lumped masses: the condition number is plain, no O(n^3) factor */
		*cond = hi / lo;
		return VR_OK;
	}
	double *L = malloc(n * n * sizeof *L), anorm = 0, rcond = 0;
	if (!L)
		return vr_fail(d, VR_E_NOMEM, c->path, 0, 0, "out of memory");
	memcpy(L, M, n * n * sizeof *L);
	for (size_t j = 0; j < n; j++) { /* 1-norm: largest column sum */
		double sum = 0;
		for (size_t i = 0; i < n; i++)
			sum += fabs(M[i * n + j]);
		anorm = fmax(anorm, sum);
	}
	lapack_int info = LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', (lapack_int)n, L, (lapack_int)n);
	if (!info)
		info = LAPACKE_dpocon(LAPACK_ROW_MAJOR, 'L', (lapack_int)n, L, (lapack_int)n, anorm, &rcond);
	free(L);
	if (info > 0)
		return vr_fail(d, VR_E_DATA, c->path, c->loc_M.line, c->loc_M.col,
			       "mass matrix is not positive definite: the leading minor of order %d "
			       "(up to DOF '%s') is not positive (expected a positive-definite M)",
			       (int)info, c->names[info - 1]);
	if (info < 0)
		return vr_fail(d, VR_E_INTERNAL, c->path, 0, 0, "dpotrf/dpocon argument %d invalid", (int)-info);
	*cond = rcond > 0 ? 1 / rcond : (double)INFINITY;
	return VR_OK;
}

static enum vr_status check_damping(const struct vr_case *c, const double *C, struct vr_diag *d)
{
	size_t n = c->n;
	double *A = malloc(n * n * sizeof *A), *w = malloc(n * sizeof *w);
	enum vr_status s = VR_OK;
	if (!A || !w) {
		s = vr_fail(d, VR_E_NOMEM, c->path, 0, 0, "out of memory");
		goto done;
	}
	memcpy(A, C, n * n * sizeof *A);
	lapack_int info = LAPACKE_dsyevd(LAPACK_ROW_MAJOR, 'N', 'L', (lapack_int)n, A, (lapack_int)n, w);
	if (info) {
		s = vr_fail(d, VR_E_INTERNAL, c->path, 0, 0,
			    "eigenvalues of the damping matrix did not converge (dsyevd info %d)", (int)info);
		goto done;
	}
	double big = fmax(fabs(w[0]), fabs(w[n - 1]));
	if (w[0] < -1e-10 * big)
		s = vr_fail(d, VR_E_DATA, c->path, c->loc_C.line, c->loc_C.col,
			    "damping matrix is not positive semidefinite: eigenvalue %g (expected "
			    "C >= 0: negative damping feeds energy in)",
			    w[0]);
done:
	free(A);
	free(w);
	return s;
}

/* How support s pushes DOF j per metre (k) and per m/s (c) of its motion:
 * its grounded springs (topology), its vectors, or K's and C's row sums. */
static void support_push(const struct vr_model *m, const struct vr_case *c, size_t s, size_t j, double *k, double *cd)
{
	const struct vr_support *sup = &c->supports[s];
	*k = *cd = 0;
	if (c->form == VR_FORM_MATRICES) {
		*k = sup->k ? sup->k[j] : m->k_ground[j];
		*cd = sup->c ? sup->c[j] : sup->k ? 0 : m->c_ground[j];
		return;
	}
	for (size_t i = 0; i < c->nsprings; i++) { /* the floor end pulls along the spring's terms */
		const struct vr_spring *sp = &c->springs[i];
		size_t dof[4];
		double w[4];
		size_t nt = sp->support == s ? vr_case_floor_terms(sp, dof, w) : 0;
		for (size_t t = 0; t < nt; t++)
			if (dof[t] == j) {
				*k += w[t] * sp->stiffness;
				*cd += w[t] * sp->damping;
			}
	}
}

/* The floor load vectors: every moving support's push times its motion. */
static enum vr_status floor_load(struct vr_model *m, const struct vr_case *c, struct vr_diag *d)
{
	size_t n = m->n;
	m->base_power = c->base_power;
	if (!c->base_given)
		return VR_OK;
	if (!(m->gk_re = calloc(4 * n, sizeof *m->gk_re)))
		return vr_fail(d, VR_E_NOMEM, c->path, 0, 0, "out of memory");
	m->gk_im = m->gk_re + n;
	m->gc_re = m->gk_re + 2 * n;
	m->gc_im = m->gk_re + 3 * n;
	for (size_t s = 0; s < c->nsupports; s++) {
		double yr = c->supports[s].y_re, yi = c->supports[s].y_im;
		for (size_t j = 0; (yr != 0 || yi != 0) && j < n; j++) {
			double k, cd;
			support_push(m, c, s, j, &k, &cd);
			m->gk_re[j] += k * yr;
			m->gk_im[j] += k * yi;
			m->gc_re[j] += cd * yr;
			m->gc_im[j] += cd * yi;
		}
	}
	return VR_OK;
}

/* What ties each DOF to the floor: row sums of K and C (for springs this
 * is exactly the grounded springs), round-off of the diagonal read 0. */
static void ground_sums(struct vr_model *m)
{
	size_t n = m->n;
	for (size_t i = 0; i < n; i++) {
		for (size_t j = 0; j < n; j++) {
			m->k_ground[i] += m->K[i * n + j];
			m->c_ground[i] += m->C ? m->C[i * n + j] : 0;
		}
		double scale = fabs(m->K[i * n + i]) * 1e-12;
		if (fabs(m->k_ground[i]) <= scale)
			m->k_ground[i] = 0;
		if (!m->C || fabs(m->c_ground[i]) <= fabs(m->C[i * n + i]) * 1e-12)
			m->c_ground[i] = 0;
	}
}

enum vr_status vr_model_assemble(struct vr_case *c, struct vr_model **out, struct vr_diag *d)
{
	size_t n = c->n;
	enum vr_status s = VR_OK;
	struct vr_model *m = calloc(1, sizeof *m);
	*out = NULL;
	if (!m || !(m->f_re = calloc(n, sizeof *m->f_re)) || !(m->f_im = calloc(n, sizeof *m->f_im)) ||
	    !(m->k_ground = calloc(n, sizeof *m->k_ground)) || !(m->c_ground = calloc(n, sizeof *m->c_ground))) {
		s = vr_fail(d, VR_E_NOMEM, c->path, 0, 0, "out of memory");
		goto fail;
	}
	m->n = n;
	if (c->form == VR_FORM_TOPOLOGY) {
		bool dashpots = false;
		for (size_t k = 0; k < c->nsprings; k++)
			dashpots |= c->springs[k].damping > 0;
		if (!(m->M = calloc(n * n, sizeof *m->M)) || !(m->K = calloc(n * n, sizeof *m->K)) ||
		    (dashpots && !(m->C = calloc(n * n, sizeof *m->C)))) {
			s = vr_fail(d, VR_E_NOMEM, c->path, 0, 0, "out of memory");
			goto fail;
		}
		for (size_t i = 0; i < n; i++)
			m->M[i * n + i] = c->mass[i];
		for (size_t k = 0; k < c->nsprings; k++) {
			const struct vr_spring *sp = &c->springs[k];
			vr_model_stamp_spring(m->K, n, sp, sp->stiffness);
			if (m->C)
				vr_model_stamp_spring(m->C, n, sp, sp->damping);
		}
	} else {
		/* the case's matrices become the model's: a large model is held once */
		m->M = c->M;
		m->K = c->K;
		m->C = c->C;
		c->M = c->K = c->C = NULL;
		if ((s = symmetric(c, m->M, "mass", c->loc_M, &m->symmetry, d)) ||
		    (s = symmetric(c, m->K, "stiffness", c->loc_K, &m->symmetry, d)) ||
		    (m->C && (s = symmetric(c, m->C, "damping", c->loc_C, &m->symmetry, d))) ||
		    (s = check_mass(c, m->M, &m->mass_condition, d)) || (m->C && (s = check_damping(c, m->C, d))))
			goto fail;
	}
	if (c->form == VR_FORM_TOPOLOGY) {
		double lo = (double)INFINITY, hi = 0;
		for (size_t i = 0; i < n; i++) {
			lo = fmin(lo, c->mass[i]);
			hi = fmax(hi, c->mass[i]);
		}
		m->mass_condition = hi / lo;
	}
	if (m->mass_condition > VR_ILL_CONDITIONED) {
		struct vr_loc at = c->form == VR_FORM_MATRICES ? c->loc_M : c->dof_loc[0];
		vr_warn(d, c->path, at.line, at.col,
			"mass matrix is ill-conditioned (condition number %.3g): mode shapes may lose about "
			"%.0f of their 16 digits",
			m->mass_condition, log10(m->mass_condition));
	}
	for (size_t i = 0; m->C && i < n * n; i++)
		if (m->C[i] != 0)
			m->physical_damping = true;
	if (!m->physical_damping) { /* an all-zero C is no dashpots at all */
		free(m->C);
		m->C = NULL;
	}
	ground_sums(m);
	if ((s = floor_load(m, c, d)))
		goto fail;
	vr_model_forces_at(m, c, c->omega, m->f_re, m->f_im);
	*out = m;
	return VR_OK;
fail:
	vr_model_free(m);
	return s;
}

void vr_forcing_at(const struct vr_forcing *f, size_t j, double w, double *re, double *im)
{
	*re = f->f_re[j];
	*im = f->f_im[j];
	if (f->u_re) {
		*re += f->u_re[j] * (w * w);
		*im += f->u_im[j] * (w * w);
	}
	if (f->gk_re) {
		double gr, gi;
		vr_forcing_floor(f->gk_re[j], f->gk_im[j], f->gc_re[j], f->gc_im[j], f->power, w, &gr, &gi);
		*re += gr;
		*im += gi;
	}
}

struct vr_forcing vr_model_forcing(const struct vr_model *m, const struct vr_case *c)
{
	return (struct vr_forcing){c->force_re, c->force_im,   m->gk_re,  m->gk_im, m->gc_re,
				   m->gc_im,	m->base_power, c->unb_re, c->unb_im};
}

void vr_model_forces_at(const struct vr_model *m, const struct vr_case *c, double w, double *fr, double *fi)
{
	struct vr_forcing f = vr_model_forcing(m, c);
	for (size_t j = 0; j < m->n; j++)
		vr_forcing_at(&f, j, w, &fr[j], &fi[j]);
}

void vr_model_free(struct vr_model *m)
{
	if (!m)
		return;
	free(m->M);
	free(m->K);
	free(m->C);
	free(m->f_re);
	free(m->f_im);
	free(m->k_ground);
	free(m->c_ground);
	free(m->gk_re); /* the four floor vectors are one block */
	free(m);
}
