/* sweepfig — the frequency response and the run-up, one kind of figure:
 * the held series of a sweep on a log-amplitude axis against frequency (with
 * an unwrapped lag panel) or motor speed (with separation-margin bands),
 * natural frequencies marked, the operating point placed first; see
 * sweepfig.h. */
#include "sweepfig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "critical.h"
#include "elements.h"
#include "format.h"
#include "modal.h"
#include "series.h"

#define MAX_MARKERS 24 /* more natural frequencies than this in a plot: a rug of ticks */

/* Elastic mode groups with omega in [lo, hi] rad/s. */
static size_t modes_in(const struct vr_modal *m, double lo, double hi)
{
	size_t c = 0;
	for (size_t k = m->rigid; k < m->count; k++)
		c += (k == m->rigid || m->group[k] != m->group[k - 1]) && m->omega[k] >= lo && m->omega[k] <= hi;
	return c;
}

#define MARKER_ROWS 2 /* text rows along a plot's top edge that marker labels may take */
/* Marker labels stand in a row ("mode 7  mode 9"): with the air other
 * labels keep (2.5 pt) two of them read as one word; 4.5 pt is about a
 * word space and a half at their size. */
#define MARKER_AIR 4.5

/* A marker's label in the first text row where it overprints nothing
 * already on the figure (vr_plot_label knows every text placed), to the
 * right of its line, or to its left where the right edge is near; none
 * free: left out. */
static bool marker_label(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double px, const char *label,
			 bool strong)
{
	double w;
	vr_plot_text_size(cr, f, f->small, strong, 0, label, &w, NULL);
	bool left = px + 2 + w > a->x + a->w;
	if (px < a->x || px > a->x + a->w || (left && px - 2 - w < a->x))
		return false;
	if (strong)
		cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
	else
		cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
	for (int row = 0; row < MARKER_ROWS; row++)
		if (vr_plot_label(cr, f, f->small, strong, left ? px - 2 : px + 2, a->y + 1 + 11 * row,
				  left ? VR_RIGHT : VR_LEFT, VR_TOP, MARKER_AIR, label))
			return true;
	return false;
}

/* The operating point's strong marker and its label, placed first. */
static void operating_marker(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double x)
{
	double px, py;
	vr_plot_map(a, x, a->yt.lo, &px, &py);
	vr_figkit_marker(cr, f, a, x, NULL, true, 0);
	marker_label(cr, f, a, px, "operating", true);
}

/* The natural frequencies inside a sweep's x range (scale: rad/s to the
 * axis unit; xlog: the axis is log10 of it), one group one marker.  Up to
 * MAX_MARKERS get a dashed line and a label where a text row has room
 * after the labels in lr; a denser spectrum gets short ticks along the
 * bottom edge instead, which stay readable.  Returns how many were inside
 * the range. */
static size_t mode_markers(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, const struct vr_modal *m,
			   double scale, bool xlog, bool speed_labels)
{
	size_t inside = 0;
	double pos[VR_MAX_DOF];
	for (size_t k = m->rigid; k < m->count; k++) {
		if (k > m->rigid && m->group[k] == m->group[k - 1])
			continue;
		double v = m->omega[k] * scale, px, py;
		vr_plot_map(a, xlog ? log10(v) : v, a->yt.lo, &px, &py);
		if (px >= a->x && px <= a->x + a->w)
			pos[inside++] = px;
	}
	if (inside > MAX_MARKERS) { /* along the bottom edge, clear of the labels at the top */
		cairo_save(cr);
		cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
		cairo_set_line_width(cr, 0.6);
		for (size_t i = 0; i < inside; i++) {
			cairo_move_to(cr, pos[i], a->y + a->h);
			cairo_line_to(cr, pos[i], a->y + a->h - 5);
		}
		cairo_stroke(cr);
		cairo_restore(cr);
		return inside;
	}
	for (size_t k = m->rigid; k < m->count; k++) {
		if (k > m->rigid && m->group[k] == m->group[k - 1])
			continue;
		double v = m->omega[k] * scale, px, py;
		vr_plot_map(a, xlog ? log10(v) : v, a->yt.lo, &px, &py);
		char lab[48];
		size_t gs = vr_modal_group_size(m, m->group[k]);
		if (speed_labels && gs > 1)
			snprintf(lab, sizeof lab, "modes %zu–%zu", k + 1, k + gs);
		else if (speed_labels)
			snprintf(lab, sizeof lab, "mode %zu", k + 1);
		else
			vr_format_subscript(lab, sizeof lab, "f", k + 1);
		vr_figkit_marker(cr, f, a, xlog ? log10(v) : v, NULL, false, 0);
		marker_label(cr, f, a, px, lab, false);
	}
	return inside;
}

/* The decades a sweep's shown series span (amplitude / ref, log10), at most
 * `decades` below the top: antiresonance dips would squash everything else. */
/* A held amplitude over the normaliser: ref w^-rp (floor motion given as a
 * velocity or acceleration is a displacement falling as w^-rp). */
static double normalised(const struct vr_sweep *sw, size_t p, size_t at, double ref, double rp)
{
	return sw->amp[p * sw->nkeep + at] * (rp ? pow(sw->omega[p], rp) : 1) / ref;
}

static void log_range(const struct vr_sweep *sw, const size_t *at, size_t k, double ref, double rp, double decades,
		      double *lo, double *hi)
{
	*lo = (double)INFINITY;
	*hi = -(double)INFINITY;
	for (size_t p = 0; p < sw->npts; p++)
		for (size_t i = 0; i < k; i++) {
			double v = normalised(sw, p, at[i], ref, rp);
			if (v > 0) {
				*lo = fmin(*lo, log10(v));
				*hi = fmax(*hi, log10(v));
			}
		}
	if (!(*hi > *lo)) {
		*lo = -1;
		*hi = 0;
	}
	*lo = fmax(*lo, *hi - decades);
	/* room above the peaks and a little below the floor */
	double span = *hi - *lo;
	*hi += fmax(0.05, 0.08 * span);
	*lo -= fmax(0.02, 0.02 * span);
}

/* Each shown series of a sweep on a log-amplitude axis; zeros sit below it. */
static void log_series(cairo_t *cr, const struct vr_axes *a, const struct vr_sweep *sw, const size_t *at,
		       const size_t *styles, size_t k, double ref, double rp, const double *x, double *y, double width)
{
	for (size_t i = 0; i < k; i++) {
		for (size_t p = 0; p < sw->npts; p++) {
			double v = normalised(sw, p, at[i], ref, rp);
			y[p] = v > 0 ? fmax(log10(v), a->yt.lo - 1) : a->yt.lo - 1;
		}
		vr_series_draw(cr, a, x, y, sw->npts, styles[i], width);
	}
}

bool vr_sweepfig_has_frf(const struct vr_results *r)
{
	return r->frf != NULL;
}

bool vr_sweepfig_has_speed(const struct vr_results *r)
{
	return r->speed != NULL;
}

/* What a frequency response is per unit of.  The response to the case's
 * forcing is a transfer function only when one load drives it: with one
 * fixed force F at DOF j, |X_k / F| is the receptance H_kj; with several
 * it is the operating deflection response, shown as it is. */
enum sweep_norm {
	NORM_FORCE,	/* the one fixed applied force: receptance */
	NORM_FLOOR,	/* the floor displacement, for base excitation alone: transmissibility */
	NORM_UNBALANCE, /* the one m e, for unbalance alone (its force grows as w^2) */
	NORM_NONE,	/* several loads: the operating deflection response, no normaliser */
};

static double sweep_reference(const struct vr_results *r, bool force, enum sweep_norm *norm, double *rp)
{
	const struct vr_case *c = r->c;
	size_t nfixed = 0, nunb = 0;
	double fmax_ = 0, umax = 0;
	for (size_t i = 0; i < c->nforces; i++) {
		const struct vr_force *f = &c->forces[i];
		if (f->order != 1 || !(f->amp > 0))
			continue;
		nunb += f->unbalance;
		nfixed += !f->unbalance;
		*(f->unbalance ? &umax : &fmax_) = f->amp;
	}
	*rp = 0;
	if (force) { /* the force into the floor: a transmissibility where elements.h defines one */
		enum vr_kind kind;
		double applied;
		enum vr_tr_why why = vr_elements_applied(c, c->omega, &kind, &applied);
		*norm = why == VR_TR_DEFINED && !nunb ? NORM_FORCE : NORM_NONE;
		return *norm == NORM_FORCE ? applied : 1;
	}
	if (nfixed + nunb != 1 || (c->base_given && nfixed + nunb)) {
		*norm = nfixed + nunb || !c->base_given ? NORM_NONE : NORM_FLOOR;
	} else {
		*norm = nunb ? NORM_UNBALANCE : NORM_FORCE;
	}
	*rp = *norm == NORM_FLOOR ? (double)c->base_power : 0;
	return *norm == NORM_FLOOR	 ? vr_case_base_peak(c)
	       : *norm == NORM_FORCE	 ? fmax_
	       : *norm == NORM_UNBALANCE ? umax
					 : 1;
}

/* The frequency response and the run-up are one kind of figure: held
 * series of a sweep on a log-amplitude axis against frequency (Hz, with a
 * lag panel below) or motor speed (rpm, with separation-margin bands).
 * This is everything that differs, computed once for height and drawing. */
struct sweep_fig {
	const struct vr_sweep *sw;
	bool speed;	      /* the run-up; else the frequency response */
	bool xlog;	      /* log frequency axis */
	enum sweep_norm norm; /* what the frequency response is per unit of */
	double xscale;	      /* rad/s to the axis unit */
	double ref, decades;  /* amplitude normaliser, decades shown below the top */
	double ref_pow;	      /* the normaliser falls as w^-ref_pow (floor velocity or acceleration given) */
	bool force;	      /* the force into the floor (quantity transmitted_force), from view */
	bool transfer;	      /* the case's frequency response functions H_kj, from view */
	struct vr_sweep view;
	size_t k, idx[VR_FIGKIT_SERIES], at[VR_FIGKIT_SERIES], style[VR_FIGKIT_SERIES];
	size_t dense; /* elastic mode groups inside the range */
	const char *xtitle, *ytitle;
	char ybuf[160]; /* ytitle with the rotations' units */
	double line_w, height;
};

/* What the magnitude axis shows: the run-up's amplitude, or the frequency
 * response in displacement, velocity or acceleration (power) per unit of
 * what drives it. */
static const char *sweep_ytitle(bool speed, enum sweep_norm norm, size_t power)
{
	static const char *const titles[4][4] = {
		[NORM_FORCE] = {"receptance |X/F| (m/N)", "mobility |V/F| (m/(N s))", "accelerance |A/F| (m/(N s²))",
				"force transmissibility |F_T/F|"},
		[NORM_FLOOR] = {"transmissibility |X/Y|", "|V/Y| (1/s)", "|A/Y| (1/s²)", "|F_T/Y| (N/m)"},
		[NORM_UNBALANCE] = {"|X| per unbalance (1/kg)", "|V| per unbalance (1/(kg s))",
				    "|A| per unbalance (1/(kg s²))", "|F_T| per unbalance (N/(kg m))"},
		[NORM_NONE] = {"amplitude |X| (m)", "velocity |V| (m/s)", "acceleration |A| (m/s²)",
			       "force into the floor |F_T| (N)"},
	};
	if (speed)
		return "amplitude (m, 0-to-peak)";
	return titles[norm][power < 4 ? power : 0];
}

/* The case's units: block on the magnitude axis: displacements,
 * velocities and accelerations per force (or as they are, and the run-up's
 * amplitude) in its units; transmissibilities and unbalance responses stay
 * as they are. */
static void display_units(const struct vr_units_shown *u, bool speed, struct sweep_fig *L)
{
	static const enum vr_dim q[3] = {VR_DIM_LENGTH, VR_DIM_VELOCITY, VR_DIM_ACCEL};
	static const char *const per[3] = {"receptance |X/F|", "mobility |V/F|", "accelerance |A/F|"},
				 *const as_is[3] = {"amplitude |X|", "velocity |V|", "acceleration |A|"};
	size_t p = L->sw->power;
	const char *num, *den;
	if (speed) {
		L->ref /= vr_units_plain(u, VR_DIM_LENGTH, &num);
		snprintf(L->ybuf, sizeof L->ybuf, "amplitude (%s, 0-to-peak)", num);
	} else if ((L->norm == NORM_FORCE || L->norm == NORM_NONE) && p < 3 && !L->force) {
		double g = vr_units_plain(u, q[p], &num), f = vr_units_plain(u, VR_DIM_FORCE, &den);
		bool force = L->norm == NORM_FORCE;
		L->ref /= force ? g / f : g;
		snprintf(L->ybuf, sizeof L->ybuf, "%s (%s%s%s)", force ? per[p] : as_is[p], num, force ? "/" : "",
			 force ? den : "");
	} else {
		return;
	}
	L->ytitle = L->ybuf;
}

static void sweep_layout(const struct vr_results *r, bool speed, struct sweep_fig *L)
{
	const struct vr_sweep *sw = speed ? r->speed : r->frf;
	*L = (struct sweep_fig){.sw = sw,
				.speed = speed,
				.xlog = !speed && r->c->frf_log,
				.xscale = (speed ? 60 : 1) / (2 * M_PI),
				.ref = 1,
				.decades = speed ? 6 : 8,
				.line_w = speed ? 1.1 : 1,
				.height = speed ? 330 : 430};
	L->k = vr_figkit_series_dofs(r, sw->keep, sw->nkeep, L->idx, L->at);
	for (size_t i = 0; i < L->k; i++)
		L->style[i] = vr_figkit_dof_style(r, L->idx[i]);
	if (!speed && sw->tf_amp) { /* the force into the floor: one series, drawn from a view of it */
		L->view = *sw;
		L->view.nkeep = 1;
		L->view.amp = sw->tf_amp;
		L->view.phase = sw->tf_lag;
		L->sw = &L->view;
		L->k = 1;
		L->at[0] = L->style[0] = 0;
		L->force = true;
	}
	const struct vr_transfer *tf = speed ? NULL : r->transfer;
	if (tf) { /* the frequency response functions the case asks for, each pair a series */
		L->view = *sw;
		L->view.nkeep = tf->nin * tf->nout;
		L->view.amp = tf->amp;
		L->view.phase = tf->lag;
		L->view.power = tf->power;
		L->sw = &L->view;
		L->k = L->view.nkeep < VR_FIGKIT_SERIES ? L->view.nkeep : VR_FIGKIT_SERIES;
		for (size_t i = 0; i < L->k; i++)
			L->at[i] = L->style[i] = i;
		L->transfer = true;
	}
	L->dense = modes_in(r->modes, sw->omega[0], sw->omega[sw->npts - 1]);
	if (!speed)
		L->ref = sweep_reference(r, L->force, &L->norm, &L->ref_pow);
	L->xtitle = speed ? "motor speed (rpm)" : "frequency (Hz)";
	L->ytitle = sweep_ytitle(speed, L->norm, sw->power);
	if (L->transfer) {
		static const char *const h[3] = {"receptance |H| (m/N)", "mobility |H| (m/(N·s))",
						 "accelerance |H| (m/(N·s²))"};
		L->norm = NORM_NONE;
		L->ref = 1;
		L->ytitle = h[tf->power];
		return; /* in SI: the pairs may join unlike kinds */
	}
	size_t rot = 0;
	for (size_t i = 0; !L->force && i < L->k; i++)
		rot += vr_case_kind(r->c, L->idx[i]) == VR_ROTATION;
	static const char *const turning[2][3] = {
		/* every series a rotation: angles per torque, or as they are */
		{"receptance |θ/T| (rad/(N·m))", "mobility |θ̇/T| (rad/(N·m·s))", "accelerance |θ̈/T| (rad/(N·m·s²))"},
		{"amplitude |θ| (rad)", "angular velocity |θ̇| (rad/s)", "angular acceleration |θ̈| (rad/s²)"}};
	bool per_torque = L->norm == NORM_FORCE, as_is = L->norm == NORM_NONE;
	if (rot && rot == L->k && (speed || ((per_torque || as_is) && sw->power < 3)))
		L->ytitle = speed ? "amplitude (rad, 0-to-peak)" : turning[as_is][sw->power];
	else if (rot) { /* the SI title is a translation's; say what a rotation's series is in */
		snprintf(L->ybuf, sizeof L->ybuf, "%s; θ in rad, torques in N·m", L->ytitle);
		L->ytitle = L->ybuf;
	}
	if (!rot && r->c->shown && r->c->shown->custom)
		display_units(r->c->shown, speed, L);
}

const char *vr_sweepfig_frf_caption(const struct vr_results *r, char *buf, size_t size)
{
	struct sweep_fig L;
	sweep_layout(r, false, &L);
	if (L.transfer)
		snprintf(buf, size, "Frequency response functions H_kj: a unit force at DOF j alone, read at DOF k");
	else if (L.force)
		snprintf(buf, size, "%s",
			 L.norm == NORM_FORCE ? "Force transmissibility against frequency"
					      : "Force into the floor against frequency");
	else if (L.norm == NORM_NONE)
		snprintf(buf, size,
			 "Operating deflection response: the case's loads, each at its amplitude, at every "
			 "frequency");
	else
		snprintf(buf, size, "%s",
			 L.norm == NORM_FLOOR	    ? "Frequency response to the floor's motion"
			 : L.norm == NORM_UNBALANCE ? "Frequency response to the unbalance"
						    : "Frequency response function of the one applied force");
	return buf;
}

double vr_sweepfig_frf_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	(void)width;
	struct sweep_fig L;
	sweep_layout(r, false, &L);
	return L.height;
}

double vr_sweepfig_speed_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	(void)width;
	struct sweep_fig L;
	sweep_layout(r, true, &L);
	return L.height;
}

/* What a sweep over speed assumes of the loads: a fixed amplitude holds
 * at every speed, an unbalance's m e w^2 grows with it. */
static const char *speed_assumption(const struct vr_results *r)
{
	size_t fixed = 0, unb = 0;
	for (size_t i = 0; i < r->c->nforces; i++)
		*(r->c->forces[i].unbalance ? &unb : &fixed) += 1;
	return fixed && unb ? "the fixed forces at their amplitude at every speed, each unbalance as m e ω²"
	       : unb	    ? "each unbalance pushing with m e ω² at speed ω"
	       : fixed	    ? "each force held at its amplitude at every speed (not an unbalance, whose force "
			      "would grow as ω²)"
			    : "the floor's motion held at its amplitude at every speed";
}

static void sweep_note(const struct vr_results *r, const struct sweep_fig *L, char *note, size_t size)
{
	const struct vr_sweep *sw = L->sw;
	const struct vr_modal *m = r->modes;
	size_t n = r->c->n;
	if (L->speed) {
		char pct[16];
		vr_format_num(pct, sizeof pct, r->c->sweep_margin * 100, 0, -3);
		const char *rest = n > L->k ? " The largest responders only; all masses are in speed-sweep.csv." : "";
		if (L->dense <= MAX_MARKERS)
			snprintf(note, size,
				 "Steady-state amplitude at each motor speed for the case's loads, %s. Shaded: the "
				 "operating speeds within %s %% of themselves of a critical speed (API 684's "
				 "separation margin); dashed: critical speeds; solid dark line: the operating speed.%s",
				 speed_assumption(r), pct, rest);
		else
			snprintf(
				note, size,
				"Steady-state amplitude at each motor speed for the case's loads, %s. Ticks along the "
				"bottom: the %zu critical speeds in the range (too dense for ±%s %% bands); solid dark "
				"line: the operating speed.%s",
				speed_assumption(r), L->dense, pct, rest);
		return;
	}
	char how[320];
	char agree[80] = "";
	if (sw->checked && sw->method != VR_SWEEP_DIRECT)
		snprintf(agree, sizeof agree, "; the exact solve at %zu of them agrees to %.1e", sw->checked,
			 sw->modal_difference);
	if (sw->method == VR_SWEEP_DIRECT)
		snprintf(how, sizeof how,
			 "Exact complex solve at %zu frequencies (modal superposition agrees to %.1e).", sw->npts,
			 sw->modal_difference);
	else
		snprintf(how, sizeof how,
			 "Modal superposition of %s%zu modes%s at %zu frequencies (residual |ZX − F|/|F| ≤ "
			 "%.1e%s).",
			 m->count < n ? "the lowest " : "all ", m->count,
			 sw->method == VR_SWEEP_DASHPOTS ? ", the dashpots added exactly" : "", sw->npts, sw->residual,
			 agree);
	snprintf(note, size, "%s %s %s; solid dark line: the operating point.%s", how,
		 L->transfer
			 ? "Each curve is one frequency response function H_kj: the response at DOF k to a unit force "
			   "at DOF j alone (the case's own loads play no part)."
		 : L->force ? (L->norm == NORM_FORCE ? "The force into the floor through every grounded spring and "
						       "damper over the applied force (one kind, one phase)."
						     : "The force into the floor through every grounded spring and "
						       "damper, as it is: the loads have no single force to divide by.")
		 : L->norm == NORM_FLOOR ? "Response per unit floor displacement."
		 : L->norm == NORM_UNBALANCE
			 ? "Response per kg m of unbalance (its force m e ω² grows with the frequency)."
		 : L->norm == NORM_NONE
			 ? "The operating deflection response: every load of the case at its own amplitude and "
			   "phase, at each frequency (several loads: no transfer function)."
			 : "Response per newton of the one applied force: the receptance from its DOF.",
		 L->dense > MAX_MARKERS ? "Ticks along the bottom: natural frequencies" : "Dashed: natural frequencies",
		 n > L->k ? " The largest responders only; all masses are in results.json and frequency-response.csv."
			  : "");
}

/* Separation-margin bands, under everything: the operating speeds whose
 * API 684 separation |N_op - N_c| / N_op from a critical speed N_c is
 * below the margin m, N_c / (1 + m) to N_c / (1 - m). */
static void margin_bands(cairo_t *cr, const struct vr_axes *a, const struct vr_modal *m, const struct vr_criticals *cs,
			 double margin)
{
	cairo_save(cr);
	cairo_rectangle(cr, a->x, a->y, a->w, a->h);
	cairo_clip(cr);
	size_t nb = cs ? cs->count : m->count;
	for (size_t kk = cs ? 0 : m->rigid; kk < nb; kk++) {
		if (cs ? cs->c[kk].order != 1 : kk > m->rigid && m->group[kk] == m->group[kk - 1])
			continue;
		const struct vr_critical *k = cs ? &cs->c[kk] : NULL;
		double nc = k ? k->speed : m->omega[kk], rpm = nc * 60 / (2 * M_PI), x0, x1, yy;
		vr_plot_map(a, rpm / (1 + margin), a->yt.lo, &x0, &yy);
		vr_plot_map(a, margin < 1 ? rpm / (1 - margin) : a->xt.hi, a->yt.lo, &x1, &yy);
		cairo_rectangle(cr, x0, a->y, x1 - x0, a->h);
		cairo_set_source_rgb(cr, 0.99, 0.93, 0.85);
		cairo_fill(cr);
	}
	cairo_restore(cr);
}

/* The lag of held series i at every point, degrees, unwrapped along the
 * sweep (a lag that passes 180° goes on to 270°, not back to −90°). */
static void unwrapped_lag(const struct vr_sweep *sw, size_t at, double *y)
{
	double turn = 0;
	for (size_t p = 0; p < sw->npts; p++) {
		double v = sw->phase[p * sw->nkeep + at] * 180 / M_PI;
		if (p && v + turn - y[p - 1] > 180)
			turn -= 360;
		else if (p && v + turn - y[p - 1] < -180)
			turn += 360;
		y[p] = v + turn;
	}
}

/* Lag ticks at multiples of 90° (or of 180°, 360°, ... on a long range)
 * around the data, which sets the limits. */
static void lag_ticks(double lo, double hi, size_t intervals, struct vr_ticks *t)
{
	double step = 90;
	intervals = intervals < 2 ? 2 : intervals;
	lo = floor(lo / 90 - 1e-9) * 90;
	hi = ceil(hi / 90 + 1e-9) * 90;
	if (hi - lo < 180)
		hi = lo + 180;
	while ((hi - lo) / step > (double)intervals)
		step *= 2;
	lo = floor(lo / step + 1e-9) * step;
	hi = ceil(hi / step - 1e-9) * step;
	t->lo = lo;
	t->hi = hi;
	t->step = step;
	t->n = 0;
	for (double v = lo; v <= hi + 1e-9 && t->n < VR_TICKS_MAX; v += step)
		t->v[t->n++] = v;
}

/* The lag in degrees of each series, unwrapped; ticks at multiples of 90°. */
static void phase_panel(cairo_t *cr, const struct vr_fonts *f, const struct sweep_fig *L, const double *x, double *y,
			double top, double W, double h, double xop)
{
	const struct vr_sweep *sw = L->sw;
	size_t np = sw->npts;
	double lo = (double)INFINITY, hi = -(double)INFINITY;
	for (size_t i = 0; i < L->k; i++) {
		unwrapped_lag(sw, L->at[i], y);
		for (size_t p = 0; p < np; p++) {
			lo = fmin(lo, y[p]);
			hi = fmax(hi, y[p]);
		}
	}
	if (!(hi >= lo))
		lo = hi = 0;
	struct vr_axes b = {.xlog = L->xlog};
	struct vr_ticks lt;
	double lh;
	vr_plot_text_size(cr, f, f->small, false, 0, "0", NULL, &lh);
	lag_ticks(lo, hi, (size_t)fmin(6, floor((h - 3 * lh) / (2.2 * lh))), &lt);
	vr_plot_axes(cr, f, 0, top, W, h, x[0], x[np - 1], lt.lo, lt.hi, false, 1, 1, true, true, L->xtitle,
		     "lag φ (°)", &b);
	b.yt = lt;
	vr_plot_frame(cr, f, &b, true, true, L->xtitle, "lag φ (°)");
	vr_figkit_marker(cr, f, &b, xop, NULL, true, 0);
	for (size_t i = 0; i < L->k; i++) {
		unwrapped_lag(sw, L->at[i], y);
		vr_series_draw(cr, &b, x, y, np, L->style[i], 1);
	}
}

/* The one series of the force into the floor. */
static void force_legend(cairo_t *cr, const struct vr_fonts *f, double y)
{
	vr_plot_style(cr, 0 | VR_SOLID, 1.3);
	cairo_move_to(cr, 0, y);
	cairo_line_to(cr, 18, y);
	cairo_stroke(cr);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	vr_plot_text(cr, f, f->small, false, 22, y, VR_LEFT, VR_MIDDLE, 0,
		     "force into the floor, through every grounded spring and damper");
}

/* The first k pairs of the frequency response functions, "H(b ← a)". */
static void transfer_legend(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, size_t k, double y)
{
	const struct vr_transfer *t = r->transfer;
	char names[VR_FIGKIT_SERIES][140];
	const char *ptr[VR_FIGKIT_SERIES];
	size_t styles[VR_FIGKIT_SERIES];
	for (size_t q = 0; q < k; q++) {
		char in[64], out[64];
		vr_format_escape(in, sizeof in, r->c->labels[t->in[q / t->nout]]);
		vr_format_escape(out, sizeof out, r->c->labels[t->out[q % t->nout]]);
		snprintf(names[q], sizeof names[q], "%s ← %s", out, in);
		ptr[q] = names[q];
		styles[q] = q;
	}
	vr_figkit_legend(cr, f, y, ptr, styles, k);
}

static void draw_sweep(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, bool speed, double W,
		       double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_modal *m = r->modes;
	struct sweep_fig L;
	sweep_layout(r, speed, &L);
	size_t np = L.sw->npts;
	double *x = malloc(np * sizeof *x), *y = malloc(np * sizeof *y);
	if (!x || !y)
		goto done;
	for (size_t p = 0; p < np; p++)
		x[p] = L.xlog ? log10(L.sw->omega[p] * L.xscale) : L.sw->omega[p] * L.xscale;
	double lo, hi, op = r->h->omega * L.xscale, xop = L.xlog ? log10(op) : op;
	char note[1200];
	sweep_note(r, &L, note, sizeof note);
	log_range(L.sw, L.at, L.k, L.ref, L.ref_pow, L.decades, &lo, &hi);
	if (L.transfer)
		transfer_legend(cr, f, r, L.k, 5);
	else if (L.force)
		force_legend(cr, f, 5);
	else
		vr_figkit_series_legend(cr, f, r, L.idx, L.k, 5);
	double top = 16, foot = vr_figkit_footnote_room(cr, f, W, note);
	double hmag = speed ? H - top - foot : (H - foot - 6 - top) * 0.62;
	struct vr_axes a = {.xlog = L.xlog, .ylog = true};
	vr_plot_axes(cr, f, 0, top, W, hmag, x[0], x[np - 1], lo, hi, true, 1, 1, true, true, speed ? L.xtitle : NULL,
		     L.ytitle, &a);
	if (speed && L.dense <= MAX_MARKERS)
		margin_bands(cr, &a, m, r->critical, r->c->sweep_margin);
	vr_plot_frame(cr, f, &a, speed, true, speed ? L.xtitle : NULL, L.ytitle);
	operating_marker(cr, f, &a, xop);
	mode_markers(cr, f, &a, m, L.xscale, L.xlog, speed);
	log_series(cr, &a, L.sw, L.at, L.style, L.k, L.ref, L.ref_pow, x, y, L.line_w);
	if (!speed)
		phase_panel(cr, f, &L, x, y, top + hmag + 8, W, H - foot - (top + hmag + 8), xop);
	vr_figkit_footnote(cr, f, W, H, note);
done:
	free(x);
	free(y);
}

void vr_sweepfig_draw_frf(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	draw_sweep(cr, r, o, false, W, H);
}

void vr_sweepfig_draw_speed(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	draw_sweep(cr, r, o, true, W, H);
}
