/* export — results.json, through jsonw, which refuses non-finite numbers. */
#include "export.h"
#include "participation.h"
#include "format.h"
#include "jsonw.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "case.h"
#include "modal.h"
#include "model.h"
#include "measures.h"
#include "reference.h"
#include "refnote.h"

#define VR_VERSION_JSON 1

/* A flat array of x[i] * k on one line. */
static void scaled(struct vr_jsonw *w, const char *key, const double *x, size_t n, double k)
{
	vr_jsonw_member(w, key, true);
	fputc('[', w->f);
	for (size_t i = 0; i < n; i++) {
		if (i)
			fputs(", ", w->f);
		vr_jsonw_num_raw(w, key, x[i] * k);
	}
	fputc(']', w->f);
}

/* The DOFs a sweep's arrays hold (by name); beyond the memory budget only
 * the largest responders are held, and the CSV names the file that has
 * every DOF when it does. */
static void held(struct vr_jsonw *w, const struct vr_results *r, const size_t *keep, size_t nkeep, const char *csv)
{
	const struct vr_case *c = r->c;
	vr_jsonw_member(w, "dofs", true);
	fputc('[', w->f);
	for (size_t i = 0; i < nkeep; i++) {
		if (i)
			fputs(", ", w->f);
		vr_format_json_string(w->f, c->names[keep[i]]);
	}
	fputc(']', w->f);
	vr_jsonw_member(w, "all_dofs", true);
	if (nkeep < c->n && vr_results_csv_ncols(r) == c->n)
		vr_format_json_string(w->f, csv);
	else
		fputs("null", w->f);
}

/* Frequencies, rigid-body count, degenerate groups and shapes. */
static void json_modes(struct vr_jsonw *w, const struct vr_modal *m, size_t n)
{
	FILE *f = w->f;
	vr_jsonw_integer(w, "modes", m->count);
	vr_jsonw_open(w, "natural_frequencies", '{');
	vr_jsonw_nums(w, "rad_s", m->omega, m->count, 1);
	vr_jsonw_member(w, "hz", true);
	fputc('[', f);
	for (size_t k = 0; k < m->count; k++) {
		if (k)
			fputs(", ", f);
		vr_jsonw_num_raw(w, "hz", m->omega[k] / (2 * M_PI));
	}
	fputc(']', f);
	vr_jsonw_close(w, '}', true);
	vr_jsonw_integer(w, "rigid_body_modes", m->rigid);
	vr_jsonw_member(w, "degenerate_groups", true);
	fputc('[', f);
	bool firstg = true;
	for (size_t k = 0; k < m->count; k++) {
		size_t g = vr_modal_group_size(m, k);
		if (g < 2)
			continue;
		fputs(firstg ? "[" : ", [", f);
		firstg = false;
		for (size_t j = 0; j < g; j++)
			fprintf(f, "%s%zu", j ? ", " : "", k + j + 1);
		fputc(']', f);
	}
	fputc(']', f);
	vr_jsonw_open(w, "mode_shapes", '[');
	for (size_t k = 0; k < m->count; k++)
		vr_jsonw_nums(w, NULL, m->phi + k * n, n, 1);
	vr_jsonw_close(w, ']', true);
}

/* Participation factors and effective modal masses of a unit support
 * motion along the axis (every translation 1, every rotation 0). */
static void json_participation(struct vr_jsonw *w, const struct vr_participation *p)
{
	if (!p)
		return;
	vr_jsonw_open(w, "participation", '{');
	vr_jsonw_text(w, "direction", "every translation 1, every rotation 0");
	vr_jsonw_nums(w, "factors", p->factor, p->count, 1);
	vr_jsonw_nums(w, "effective_mass", p->mass, p->count, 1);
	if (p->total > 0) {
		vr_jsonw_nums(w, "fraction", p->fraction, p->count, 1);
		vr_jsonw_nums(w, "cumulative", p->cumulative, p->count, 1);
	} else { /* no translation: no mass moves with the supports, no fraction of it */
		vr_jsonw_text(w, "fraction", NULL);
		vr_jsonw_text(w, "cumulative", NULL);
	}
	vr_jsonw_num(w, "total_mass", p->total);
	vr_jsonw_close(w, '}', true);
}

/* Rayleigh damping's coefficients, fitted or given, when the case has it. */
static void json_rayleigh(struct vr_jsonw *w, const struct vr_case *c)
{
	if (!c->rayleigh.on)
		return;
	vr_jsonw_open(w, "rayleigh", '{');
	vr_jsonw_num(w, "alpha_1_s", c->rayleigh.alpha);
	vr_jsonw_num(w, "beta_s", c->rayleigh.beta);
	vr_jsonw_member(w, "fitted", true);
	fputs(c->rayleigh.fit ? "true" : "false", w->f);
	vr_jsonw_close(w, '}', true);
}

/* The floor's motion: the quantity given, and each support's motion in it
 * and as a displacement at the running speed. */
static void json_base(struct vr_jsonw *w, const struct vr_case *c, double omega)
{
	static const char *const q[3] = {"displacement", "velocity", "acceleration"};
	vr_jsonw_open(w, "base", '{');
	vr_jsonw_text(w, "quantity", q[c->base_power]);
	vr_jsonw_open(w, "supports", '[');
	for (size_t s = 0; s < c->nsupports; s++) {
		const struct vr_support *sup = &c->supports[s];
		double yr, yi;
		vr_case_floor_at(c, s, omega, &yr, &yi);
		vr_jsonw_open(w, NULL, '{');
		vr_jsonw_text(w, "name", sup->name);
		vr_jsonw_num(w, "amplitude", hypot(sup->y_re, sup->y_im));
		vr_jsonw_num(w, "phase_rad", atan2(sup->y_im, sup->y_re));
		vr_jsonw_num(w, "displacement_amplitude", hypot(yr, yi));
		vr_jsonw_num(w, "displacement_phase_rad", atan2(yi, yr));
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	vr_jsonw_close(w, '}', true);
}

/* With several forcing orders: each order's exact steady state (the
 * running speed's is amplitude/phase_rad above), and the peak of the sum. */
static void json_orders(struct vr_jsonw *w, const struct vr_results *r)
{
	const struct vr_case *c = r->c;
	size_t n = c->n;
	vr_jsonw_open(w, "orders", '[');
	for (size_t k = 0; k <= c->norders; k++) {
		const struct vr_harmonic *h = k ? r->oh[k - 1] : r->h;
		vr_jsonw_open(w, NULL, '{');
		vr_jsonw_num(w, "order", k ? c->orders[k - 1].order : 1);
		vr_jsonw_num(w, "omega_rad_s", h->omega);
		vr_jsonw_nums(w, "amplitude", h->amp, n, 1);
		vr_jsonw_nums(w, "phase_rad", h->phase, n, 1);
		scaled(w, "velocity", h->amp, n, h->omega);
		scaled(w, "acceleration", h->amp, n, h->omega * h->omega);
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	vr_jsonw_nums(w, "peak", r->peak, n, 1);
}

/* The RMS velocity, sqrt(sum_k (w_k A_k)^2 / 2) over every forcing order k
 * (ISO 20816's broadband value of a steady state), and the peak-to-peak
 * displacement, max x - min x of the orders' sum (2 A for one order). */
static void json_rms(struct vr_jsonw *w, const struct vr_results *r)
{
	const struct vr_case *c = r->c;
	size_t n = c->n;
	vr_jsonw_member(w, "velocity_rms", true);
	fputc('[', w->f);
	for (size_t j = 0; j < n; j++) {
		double s = 0;
		for (size_t k = 0; k <= c->norders; k++) {
			const struct vr_harmonic *h = k ? r->oh[k - 1] : r->h;
			s += h->omega * h->amp[j] * (h->omega * h->amp[j]) / 2;
		}
		vr_jsonw_num_raw(w, "velocity_rms", sqrt(s));
		fputs(j + 1 < n ? ", " : "", w->f);
	}
	fputc(']', w->f);
	if (r->p2p)
		vr_jsonw_nums(w, "peak_to_peak", r->p2p, n, 1);
	else
		scaled(w, "peak_to_peak", r->h->amp, n, 2);
}

/* The excitation at the operating point and the steady state it drives. */
static void json_steady(struct vr_jsonw *w, const struct vr_results *r)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	size_t n = c->n;
	FILE *f = w->f;
	vr_jsonw_open(w, "excitation", '{');
	vr_jsonw_num(w, "omega_rad_s", h->omega);
	vr_jsonw_num(w, "frequency_hz", h->omega / (2 * M_PI));
	vr_jsonw_num(w, "speed_rpm", h->omega * 60 / (2 * M_PI));
	vr_jsonw_nums(w, "force_amplitude", c->force_amp, n, 1);
	vr_jsonw_nums(w, "force_phase_rad", c->force_phase, n, 1);
	if (c->unb_re) { /* m e of each rotating unbalance; the force amplitudes above include m e w^2 */
		vr_jsonw_member(w, "unbalance_kg_m", true);
		fputc('[', w->f);
		for (size_t j = 0; j < n; j++) {
			if (j)
				fputs(", ", w->f);
			vr_jsonw_num_raw(w, "unbalance_kg_m", hypot(c->unb_re[j], c->unb_im[j]));
		}
		fputc(']', w->f);
	}
	if (c->base_given)
		json_base(w, c, h->omega);
	vr_jsonw_close(w, '}', true);

	vr_jsonw_open(w, "modal", '{');
	vr_jsonw_nums(w, "damping_ratio", c->zeta, m->count, 1);
	json_rayleigh(w, c);
	vr_jsonw_nums(w, "force", h->modal_force, m->count, 1);
	vr_jsonw_nums(w, "force_phase_rad", h->modal_force_phase, m->count, 1);
	vr_jsonw_nums(w, "amplitude", h->modal_amp, m->count, 1);
	vr_jsonw_nums(w, "phase_rad", h->modal_phase, m->count, 1);
	vr_jsonw_close(w, '}', true);

	vr_jsonw_open(w, "response", '{');
	vr_jsonw_text(w, "method", h->direct ? "direct" : "modal");
	if (c->norders) { /* several orders: each order's amplitudes, and the peak of their sum */
		json_orders(w, r);
	} else {
		vr_jsonw_nums(w, "amplitude", h->amp, n, 1);
		vr_jsonw_nums(w, "phase_rad", h->phase, n, 1);
		scaled(w, "velocity", h->amp, n, h->omega);		   /* m/s: w A */
		scaled(w, "acceleration", h->amp, n, h->omega * h->omega); /* m/s^2: w^2 A */
	}
	json_rms(w, r);
	if (c->base_given) { /* |X_j| / |Y|, Y the largest support displacement at the running speed */
		double y = vr_case_base_peak(c) / pow(h->omega, (double)c->base_power);
		scaled(w, "transmissibility", h->amp, n, 1 / y);
	}
	vr_jsonw_text(w, "largest", c->names[vr_results_largest(r)]);
	vr_jsonw_num(w, "modal_superposition_difference", h->modal_difference);
	vr_jsonw_num(w, "residual", h->residual);
	vr_jsonw_num(w, "backward_error", h->backward);
	vr_jsonw_member(w, "physical_damping", true);
	fputs(r->model->physical_damping ? "true" : "false", f);
	vr_jsonw_close(w, '}', true);

	vr_jsonw_open(w, "damping_check", '{');
	vr_jsonw_member(w, "proportional", true);
	fputs(!r->model->physical_damping || r->caughey < 1e-8 ? "true" : "false", f);
	vr_jsonw_num(w, "caughey_residual", r->caughey);
	vr_jsonw_num(w, "modal_superposition_difference", h->modal_difference);
	vr_jsonw_close(w, '}', true);
}

/* A modal analysis (no excitation): the damping the modes carry, and no
 * steady state. */
static void json_modal_only(struct vr_jsonw *w, const struct vr_results *r)
{
	vr_jsonw_open(w, "modal", '{');
	vr_jsonw_nums(w, "damping_ratio", r->c->zeta, r->modes->count, 1);
	json_rayleigh(w, r->c);
	vr_jsonw_close(w, '}', true);
	vr_jsonw_open(w, "damping_check", '{');
	vr_jsonw_member(w, "proportional", true);
	fputs(!r->model->physical_damping || r->caughey < 1e-8 ? "true" : "false", w->f);
	vr_jsonw_num(w, "caughey_residual", r->caughey);
	vr_jsonw_close(w, '}', true);
}

/* A load phasor re + i im as amplitude and lag. */
static void json_load(struct vr_jsonw *w, const char *name, double re, double im, const char *unit)
{
	vr_jsonw_open(w, name, '{');
	vr_jsonw_num(w, "amplitude", hypot(re, im));
	vr_jsonw_num(w, "phase_rad", atan2(-im, re));
	vr_jsonw_text(w, "unit", unit);
	vr_jsonw_close(w, '}', true);
}

/* The floor's loads, forces and torques apart, each support's and the
 * total, and the force transmissibility where it is defined (elements.h):
 * null with the reason otherwise. */
static void json_transmitted(struct vr_jsonw *w, const struct vr_case *c, const struct vr_elements *el)
{
	static const char *const why[] = {[VR_TR_NO_FORCE] = "no applied force at the running speed",
					  [VR_TR_BASE] = "the floor moves: see response.transmissibility, |X_j|/|Y|",
					  [VR_TR_KINDS] = "forces and torques are applied together",
					  [VR_TR_PHASES] = "the applied forces are not in one phase",
					  [VR_TR_NO_GROUND] = "nothing of the applied load's kind is grounded"};
	vr_jsonw_open(w, "transmitted", '{');
	const struct vr_floor_load *t = &el->total;
	if (el->has_force || !el->has_torque)
		json_load(w, "force", t->f_re, t->f_im, "N");
	if (el->has_torque)
		json_load(w, "torque", t->t_re, t->t_im, "N m");
	vr_jsonw_open(w, "supports", '[');
	for (size_t s = 0; s < el->nsup; s++) {
		const struct vr_floor_load *l = &el->sup[s];
		vr_jsonw_open(w, NULL, '{');
		char name[32];
		snprintf(name, sizeof name, "base %zu", s + 1); /* a topology case's supports are its base entries */
		vr_jsonw_text(w, "support",
			      s == c->nsupports	    ? "floor"
			      : c->supports[s].name ? c->supports[s].name
						    : name);
		if (el->has_force || !el->has_torque)
			json_load(w, "force", l->f_re, l->f_im, "N");
		if (el->has_torque)
			json_load(w, "torque", l->t_re, l->t_im, "N m");
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	vr_jsonw_member(w, "transmissibility", true);
	if (el->why == VR_TR_DEFINED) {
		vr_jsonw_num_raw(w, "transmissibility", el->ratio);
		vr_jsonw_num(w, "applied", el->applied);
		vr_jsonw_text(w, "applied_unit", el->kind == VR_TRANSLATION ? "N" : "N m");
	} else {
		fputs("null", w->f);
		vr_jsonw_text(w, "transmissibility_reason", why[el->why]);
	}
	vr_jsonw_close(w, '}', true);
}

/* Every spring and dashpot's relative motion and force, and what goes into
 * the floor. */
static void json_elements(struct vr_jsonw *w, const struct vr_case *c, const struct vr_elements *el)
{
	vr_jsonw_open(w, "elements", '[');
	for (size_t i = 0; i < el->n; i++) {
		const struct vr_spring *sp = &c->springs[i];
		const struct vr_element *e = &el->e[i];
		vr_jsonw_open(w, NULL, '{');
		vr_jsonw_text(w, "name", sp->name);
		vr_jsonw_member(w, "between", true);
		fputc('[', w->f);
		vr_format_json_string(w->f, vr_case_end_name(c, sp->a));
		fputs(", ", w->f);
		vr_format_json_string(w->f, vr_case_end_name(c, sp->b));
		fputc(']', w->f);
		vr_jsonw_num(w, "relative_amplitude", hypot(e->rel_re, e->rel_im));
		vr_jsonw_num(w, "relative_phase_rad", atan2(-e->rel_im, e->rel_re)); /* a lag, as response.phase_rad */
		vr_jsonw_num(w, "force_amplitude", hypot(e->force_re, e->force_im));
		vr_jsonw_num(w, "force_phase_rad", atan2(-e->force_im, e->force_re));
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	json_transmitted(w, c, el);
}

/* The damped modes, and the overdamped roots apart. */
static void json_cmodes(struct vr_jsonw *w, const struct vr_cmodes *cm)
{
	vr_jsonw_open(w, "complex_modes", '[');
	for (size_t k = 0; k < cm->count; k++) {
		const struct vr_cmode *m = &cm->m[k];
		vr_jsonw_open(w, NULL, '{');
		vr_jsonw_num(w, "omega_n_rad_s", m->omega_n);
		vr_jsonw_num(w, "omega_d_rad_s", m->omega_d);
		vr_jsonw_num(w, "zeta", m->zeta);
		vr_jsonw_nums(w, "shape_re", m->shape_re, cm->n, 1);
		vr_jsonw_nums(w, "shape_im", m->shape_im, cm->n, 1);
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	vr_jsonw_nums(w, "overdamped_roots_1_s", cm->overdamped, cm->noverdamped, 1);
}

/* The frequency response functions H_kj of frequency_response.inputs, on
 * the frequency response's grid: receptance, mobility or accelerance. */
static void json_transfer(struct vr_jsonw *w, const struct vr_results *r)
{
	static const char *const names[3] = {"receptance", "mobility", "accelerance"};
	const struct vr_transfer *t = r->transfer;
	vr_jsonw_text(w, "transfer_quantity", names[t->power]);
	vr_jsonw_open(w, "transfer", '[');
	for (size_t i = 0; i < t->nin; i++)
		for (size_t o = 0; o < t->nout; o++) {
			size_t q = i * t->nout + o, np = t->nin * t->nout;
			vr_jsonw_open(w, NULL, '{');
			vr_jsonw_text(w, "input", r->c->names[t->in[i]]);
			vr_jsonw_text(w, "output", r->c->names[t->out[o]]);
			for (int part = 0; part < 2; part++) {
				const double *v = part ? t->lag : t->amp;
				const char *key = part ? "phase_rad" : "amplitude";
				vr_jsonw_member(w, key, true);
				fputc('[', w->f);
				for (size_t p = 0; p < t->npts; p++) {
					fputs(p ? ", " : "", w->f);
					vr_jsonw_num_raw(w, key, v[p * np + q]);
				}
				fputc(']', w->f);
			}
			vr_jsonw_close(w, '}', true);
		}
	vr_jsonw_close(w, ']', true);
}

/* A frequency or speed sweep: the axis, the held DOFs and their curves. */
static void json_sweep(struct vr_jsonw *w, const struct vr_results *r, const struct vr_sweep *sw, bool speed)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	FILE *f = w->f;
	vr_jsonw_open(w, speed ? "speed_sweep" : "frequency_response", '{');
	vr_jsonw_member(w, speed ? "speed_rpm" : "frequency_hz", true);
	fputc('[', f);
	for (size_t p = 0; p < sw->npts; p++) {
		if (p)
			fputs(", ", f);
		vr_jsonw_num_raw(w, "sweep", sw->omega[p] * (speed ? 60 : 1) / (2 * M_PI));
	}
	fputc(']', f);
	vr_jsonw_text(w, "method",
		      sw->method == VR_SWEEP_DIRECT	? "direct"
		      : sw->method == VR_SWEEP_DASHPOTS ? "modal_dashpots"
							: "modal");
	if (!speed) /* what amplitude holds: m, m/s or m/s^2 per unit of forcing */
		vr_jsonw_text(w, "quantity",
			      sw->power == 1   ? "velocity"
			      : sw->power == 2 ? "acceleration"
			      : sw->tf_amp     ? "transmitted_force"
					       : "displacement");
	if (sw->tf_amp) { /* the force into the floor (amplitude below stays the held displacements) */
		vr_jsonw_open(w, "transmitted", '{');
		vr_jsonw_nums(w, "amplitude", sw->tf_amp, sw->npts, 1);
		vr_jsonw_nums(w, "phase_rad", sw->tf_lag, sw->npts, 1);
		vr_jsonw_close(w, '}', true);
	}
	held(w, r, sw->keep, sw->nkeep, speed ? "speed-sweep.csv" : "frequency-response.csv");
	vr_jsonw_open(w, "amplitude", '[');
	for (size_t p = 0; p < sw->npts; p++)
		vr_jsonw_nums(w, NULL, sw->amp + p * sw->nkeep, sw->nkeep, 1);
	vr_jsonw_close(w, ']', true);
	vr_jsonw_open(w, "phase_rad", '[');
	for (size_t p = 0; p < sw->npts; p++)
		vr_jsonw_nums(w, NULL, sw->phase + p * sw->nkeep, sw->nkeep, 1);
	vr_jsonw_close(w, ']', true);
	vr_jsonw_num(w, "modal_superposition_difference", sw->modal_difference);
	vr_jsonw_integer(w, "direct_points", sw->checked);
	if (sw->method == VR_SWEEP_DASHPOTS)
		vr_jsonw_integer(w, "dashpot_rank", sw->rank);
	vr_jsonw_num(w, "residual", sw->residual);
	if (speed) {
		vr_jsonw_num(w, "separation_margin", c->sweep_margin);
		vr_jsonw_member(w, "critical_speeds_rpm", true);
		fputc('[', f);
		for (size_t kk = m->rigid; kk < m->count; kk++) {
			char buf[32];
			vr_format_shortest(buf, m->omega[kk] * 60 / (2 * M_PI));
			fprintf(f, "%s%s", kk > m->rigid ? ", " : "", buf);
		}
		fputc(']', f);
	}
	if (!speed && r->transfer)
		json_transfer(w, r);
	vr_jsonw_close(w, '}', true);
}

/* n rows of m numbers (v[i * m + k]), one row to a line. */
static void matrix_rows(struct vr_jsonw *w, const char *key, const double *v, size_t n, size_t m)
{
	vr_jsonw_open(w, key, '[');
	for (size_t i = 0; i < n; i++)
		vr_jsonw_nums(w, NULL, v + i * m, m, 1);
	vr_jsonw_close(w, ']', true);
}

/* The parameter study: each value's frequencies and tracked amplitudes. */
static void json_study(struct vr_jsonw *w, const struct vr_case *c, const struct vr_study_result *sr)
{
	vr_jsonw_open(w, "study", '{');
	vr_jsonw_text(w, "parameter", sr->parameter);
	vr_jsonw_text(w, "unit", sr->unit);
	vr_jsonw_nums(w, "values", sr->values, sr->n, 1);
	matrix_rows(w, "natural_frequencies_hz", sr->freq, sr->n, sr->nf);
	if (sr->ntrack) {
		const char *names[8];
		for (size_t k = 0; k < sr->ntrack; k++)
			names[k] = c->names[sr->track[k]];
		vr_jsonw_strs(w, "track", names, sr->ntrack);
		matrix_rows(w, "amplitude", sr->amp, sr->n, sr->ntrack);
	}
	vr_jsonw_close(w, '}', true);
}

/* The critical speeds with the run-up's resonances (rpm, as the run-up). */
static void json_critical(struct vr_jsonw *w, const struct vr_case *c, const struct vr_criticals *cs)
{
	double rpm = 60 / (2 * M_PI);
	vr_jsonw_open(w, "critical_speeds", '{');
	vr_jsonw_num(w, "margin", cs->margin);
	vr_jsonw_num(w, "operating_rpm", cs->operating * rpm);
	vr_jsonw_text(w, "separation_of", "operating_speed"); /* API 684: (N_op - N_c) / N_op */
	vr_jsonw_text(w, "forcing", cs->unbalance ? "unbalance" : "fixed_amplitude");
	vr_jsonw_open(w, "list", '[');
	for (size_t i = 0; i < cs->count; i++) {
		const struct vr_critical *k = &cs->c[i];
		vr_jsonw_open(w, NULL, '{');
		vr_jsonw_integer(w, "mode", k->mode + 1);
		vr_jsonw_integer(w, "modes_in_group", k->group);
		vr_jsonw_num(w, "order", k->order);
		vr_jsonw_num(w, "critical_speed_rpm", k->speed * rpm);
		vr_jsonw_member(w, "in_run_up", true);
		fputs(k->in_range ? "true" : "false", w->f);
		if (k->in_range) { /* a peak of its own, or null and the mode whose peak hides it */
			vr_jsonw_member(w, "peak_rpm", true);
			if (k->peaked)
				vr_jsonw_num_raw(w, "peak_rpm", k->peak * rpm);
			else
				fputs("null", w->f);
		}
		if (k->merged_with != SIZE_MAX)
			vr_jsonw_integer(w, "merged_with", k->merged_with + 1);
		if (k->peaked)
			vr_jsonw_text(w, "dof", c->names[k->dof]);
		if (k->banded) {
			vr_jsonw_num(w, "half_power_low_rpm", k->n1 * rpm);
			vr_jsonw_num(w, "half_power_high_rpm", k->n2 * rpm);
			vr_jsonw_num(w, "amplification_factor", k->af);
		}
		vr_jsonw_num(w, "separation", k->separation);
		vr_jsonw_member(w, "inside_margin", true);
		fputs(k->inside ? "true" : "false", w->f);
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	vr_jsonw_close(w, '}', true);
}

static void json_transient(struct vr_jsonw *w, const struct vr_transient *tr, size_t n)
{
	vr_jsonw_open(w, "transient", '{');
	vr_jsonw_text(w, "method", tr->state ? "exact state-space" : tr->exact ? "exact modal" : "newmark");
	vr_jsonw_num(w, "duration_s", tr->duration);
	vr_jsonw_integer(w, "samples", tr->samples);
	if (!tr->exact) { /* the step Newmark took, and its estimated error relative to the peak */
		vr_jsonw_num(w, "step_s", tr->step);
		vr_jsonw_num(w, "error_estimate", tr->error);
	}
	vr_jsonw_nums(w, "peak", tr->peak, n, 1);
	vr_jsonw_nums(w, "settling_time_s", tr->settle, n, 1);
	vr_jsonw_close(w, '}', true);
}

static void json_measures(struct vr_jsonw *w, const struct vr_case *c, const struct vr_measures *ms)
{
	size_t n = c->n;
	vr_jsonw_open(w, "measures", '{');
	vr_jsonw_text(w, "target", c->names[ms->target]);
	vr_jsonw_open(w, "sensitivity", '[');
	for (size_t i = 0; i < ms->nsens; i++) {
		vr_jsonw_open(w, NULL, '{');
		vr_jsonw_text(w, "parameter", ms->sens[i].name);
		vr_jsonw_text(w, "unit", ms->sens[i].unit);
		vr_jsonw_num(w, "value", ms->sens[i].value);
		vr_jsonw_num(w, "d_amplitude_d_parameter", ms->sens[i].dA_dp);
		vr_jsonw_num(w, "normalized", ms->sens[i].normalized);
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	vr_jsonw_open(w, "changes", '[');
	for (size_t i = 0; i < ms->nmeas; i++) {
		vr_jsonw_open(w, NULL, '{');
		vr_jsonw_text(w, "change", ms->meas[i].what);
		vr_jsonw_nums(w, "amplitude", ms->meas[i].amp, n, 1);
		vr_jsonw_num(w, "target_change", ms->meas[i].target_change);
		vr_jsonw_num(w, "worst_other_change", ms->meas[i].worst_other);
		if (ms->meas[i].absorber_amp > 0)
			vr_jsonw_num(w, "absorber_amplitude", ms->meas[i].absorber_amp);
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
	vr_jsonw_open(w, "absorber", '{');
	vr_jsonw_num(w, "mass_kg", ms->tva_mass);
	vr_jsonw_num(w, "stiffness_n_m", ms->tva_k);
	vr_jsonw_num(w, "damping_n_s_m", ms->tva_c);
	vr_jsonw_integer(w, "mode", ms->tva_mode + 1);
	vr_jsonw_num(w, "mode_effective_mass_kg", ms->tva_mode_mass);
	vr_jsonw_num(w, "mass_ratio", ms->tva_mu);
	vr_jsonw_num(w, "frahm_stiffness_n_m", ms->frahm_k);
	vr_jsonw_close(w, '}', true);
	vr_jsonw_close(w, '}', true);
}

/* One compared value, with its reason worded by refnote. */
static void json_ref_row(struct vr_jsonw *w, const struct vr_case *c, const struct vr_ref_row *v)
{
	FILE *f = w->f;
	vr_jsonw_open(w, NULL, '{');
	vr_jsonw_text(w, "quantity", vr_quantity_name(v->quantity));
	if (v->group) {
		vr_jsonw_member(w, "modes", true);
		fprintf(f, "[%zu, %zu]", v->first + 1, v->last + 1);
		vr_jsonw_text(w, "invariant",
			      v->quantity == VR_Q_MODE_SHAPE ? "sqrt(sum phi^2) over the group"
							     : "sqrt(sum of squares) over the group");
	}
	if (v->has_mode)
		vr_jsonw_integer(w, "mode", v->mode + 1);
	if (v->has_dof)
		vr_jsonw_text(w, "dof", c->names[v->dof]);
	if (v->has_rc) {
		vr_jsonw_integer(w, "row", v->row + 1);
		vr_jsonw_integer(w, "col", v->col + 1);
	}
	vr_jsonw_num(w, "expected", v->expected);
	vr_jsonw_num(w, "computed", v->computed);
	if (v->status == VR_REF_NOT_COMPARABLE)
		vr_jsonw_text(w, "relative_error", NULL);
	else
		vr_jsonw_num(w, "relative_error", v->rel_error);
	vr_jsonw_num(w, "tolerance", v->tolerance);
	vr_jsonw_text(w, "status",
		      v->status == VR_REF_NOT_COMPARABLE ? "not_comparable" : vr_ref_status_name(v->status));
	char note[1024];
	vr_refnote(c, v, note, sizeof note);
	vr_jsonw_text(w, "note", note);
	vr_jsonw_close(w, '}', true);
}

static void json_reference(struct vr_jsonw *w, const struct vr_case *c, const struct vr_ref_result *rr)
{
	vr_jsonw_open(w, "reference", '[');
	for (size_t i = 0; i < rr->nrows; i++)
		json_ref_row(w, c, &rr->rows[i]);
	vr_jsonw_close(w, ']', true);
	vr_jsonw_open(w, "reference_summary", '{');
	vr_jsonw_text(w, "source", c->ref.source);
	vr_jsonw_integer(w, "ok", rr->count[VR_REF_OK]);
	vr_jsonw_integer(w, "mismatch", rr->count[VR_REF_MISMATCH]);
	vr_jsonw_integer(w, "not_comparable", rr->count[VR_REF_NOT_COMPARABLE]);
	vr_jsonw_close(w, '}', true);
}

/* Each DOF's kind, and the unit of every field: SI always, whatever the
 * case's units: block makes the report print. */
static void json_units(struct vr_jsonw *w, const struct vr_case *c)
{
	static const char *const kind[2] = {"translation", "rotation"};
	vr_jsonw_member(w, "kinds", true);
	fputc('[', w->f);
	for (size_t j = 0; j < c->n; j++) {
		if (j)
			fputs(", ", w->f);
		vr_format_json_string(w->f, kind[vr_case_kind(c, j)]);
	}
	fputc(']', w->f);
	static const char *const units[][2] = {
		{"system", "SI; a rotation's displacement in rad, its force a torque"},
		{"displacement", "m (rad at a rotation)"},
		{"velocity", "m/s (rad/s)"},
		{"acceleration", "m/s^2 (rad/s^2)"},
		{"force", "N (N m at a rotation)"},
		{"mass", "kg (kg m^2 at a rotation)"},
		{"stiffness", "N/m (N m/rad)"},
		{"damping", "N s/m (N m s/rad)"},
		{"mode_shape", "1/sqrt(kg) (1/sqrt(kg m^2))"},
		{"participation",
		 "factors sqrt(kg), effective_mass and total_mass kg, fraction and cumulative of total_mass"},
		{"frequency", "rad/s in *_rad_s and rad_s, Hz in *_hz and hz, rpm in *_rpm"},
		{"time", "s"},
		{"phase", "rad"},
	};
	vr_jsonw_open(w, "units", '{');
	for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
		vr_jsonw_text(w, units[i][0], units[i][1]);
	vr_jsonw_close(w, '}', true);
}

enum vr_status vr_export_json(struct vr_out *o, const struct vr_results *r, struct vr_diag *d)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	FILE *f;
	enum vr_status s = vr_out_open(o, "results.json", &f, d);
	if (s)
		return s;
	struct vr_jsonw w = {.f = f};
	vr_jsonw_open(&w, NULL, '{');
	vr_jsonw_text(&w, "format", "vibreport-results");
	vr_jsonw_integer(&w, "version", VR_VERSION_JSON);
	vr_jsonw_text(&w, "title", c->title);
	vr_jsonw_text(&w, "case", c->path);
	vr_jsonw_text(&w, "analysis", r->h ? "forced" : "modal"); /* modal: no excitation, no response blocks */
	vr_jsonw_integer(&w, "dof", c->n);
	vr_jsonw_strs(&w, "names", (const char *const *)c->names, c->n);
	vr_jsonw_strs(&w, "labels", (const char *const *)c->labels, c->n);
	vr_jsonw_member(&w, "csv_dofs", true); /* the DOFs the CSVs hold (analysis.csv) */
	fputc('[', f);
	for (size_t i = 0; i < vr_results_csv_ncols(r); i++) {
		if (i)
			fputs(", ", f);
		vr_format_json_string(f, vr_results_csv_name(r, i));
	}
	fputc(']', f);
	json_units(&w, c);
	json_modes(&w, m, c->n);
	json_participation(&w, r->participation);
	if (r->h)
		json_steady(&w, r);
	else
		json_modal_only(&w, r);
	if (r->elements)
		json_elements(&w, c, r->elements);
	if (r->cmodes)
		json_cmodes(&w, r->cmodes);
	if (r->frf)
		json_sweep(&w, r, r->frf, false);
	if (r->speed)
		json_sweep(&w, r, r->speed, true);
	if (r->critical)
		json_critical(&w, c, r->critical);
	if (r->study)
		json_study(&w, c, r->study);
	if (r->transient)
		json_transient(&w, r->transient, c->n);
	if (r->measures)
		json_measures(&w, c, r->measures);
	if (r->ref)
		json_reference(&w, c, r->ref);
	vr_jsonw_open(&w, "checks", '{');
	vr_jsonw_num(&w, "orthonormality", m->orthonormality);
	vr_jsonw_num(&w, "eigen_residual", m->residual);
	vr_jsonw_integer(&w, "checked_modes", m->checked);
	vr_jsonw_num(&w, "symmetry", r->model->symmetry);
	vr_jsonw_close(&w, '}', true);
	vr_jsonw_close(&w, '}', true);
	fputc('\n', f);
	s = vr_out_close(o, f, d);
	if (!s && w.bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "results.json: non-finite value in '%s' (expected finite results; "
			    "this is a bug)",
			    w.bad);
	return s;
}
