/* text — the report's words: placeholders, conclusions, validation and
 * errata, measures and provenance; see text.h. */
#include "text.h"

#include <cairo.h>
#include <glib.h>
#include <lapacke.h>
#include <math.h>
#include <pango/pango.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <yaml.h>

#include "critical.h"
#include "format.h"
#include "placeholders.h"
#include "refnote.h"
#include "tables.h"
#include "words.h"

/* A section's text that does not fit its block, said rather than cut. */
static enum vr_status too_long(const char *file, size_t line, size_t col, size_t size, struct vr_diag *d)
{
	return vr_fail(d, VR_E_DATA, file, line, col,
		       "the text, its placeholders filled in and its markup escaped, is over %zu bytes (expected a "
		       "shorter text: split it into several paragraphs)",
		       size - 1);
}

enum vr_status vr_text_expand(const char *text, const struct vr_results *r, char *buf, size_t size, const char *file,
			      size_t line, size_t col, struct vr_diag *d)
{
	size_t o = 0;
	for (const char *p = text; *p;) {
		if (p[0] == '$' && p[1] == '{') {
			const char *e = strchr(p, '}');
			char key[64], val[8192];
			if (!e || (size_t)(e - p - 2) >= sizeof key)
				return vr_fail(d, VR_E_DATA, file, line, col,
					       "unterminated placeholder in '%.40s' (expected ${name})", p);
			memcpy(key, p + 2, (size_t)(e - p - 2));
			key[e - p - 2] = 0;
			const struct vr_placeholder *ph = vr_placeholders_find(key);
			if (ph && !r->h && ph->forced)
				return vr_fail(d, VR_E_DATA, file, line, col,
					       "placeholder '${%s}' needs an excitation, and the case has none "
					       "(expected the section to say when: excited)",
					       key);
			if (!ph) {
				char names[512];
				vr_placeholders_names(names, sizeof names);
				return vr_fail(d, VR_E_DATA, file, line, col,
					       "unknown placeholder '${%s}' (expected one of %s)", key, names);
			}
			ph->text(r, val, sizeof val);
			size_t l = strlen(val);
			if (l + 1 >= sizeof val || o + l + 1 >= size)
				return too_long(file, line, col, size, d);
			memcpy(buf + o, val, l);
			o += l;
			p = e + 1;
		} else {
			/* the template's own text is markup-safe only for & < > */
			char one[8], c1[5] = {0};
			size_t n = vr_format_utf8_len(p); /* a whole character: its bytes alone are not UTF-8 */
			memcpy(c1, p, n ? n : 1);
			vr_format_escape(one, sizeof one, c1);
			size_t l = strlen(one);
			if (o + l + 1 >= size)
				return too_long(file, line, col, size, d);
			memcpy(buf + o, one, l);
			o += l;
			p += n ? n : 1;
		}
	}
	buf[o] = 0;
	return VR_OK;
}

/* How the case states its speed, in its own terms: a machine's rpm, or a
 * frequency for a structure driven at one. */
static const char *speed_words(struct vr_arena *a, const struct vr_results *r)
{
	char b[64];
	vr_words_speed(r, b, sizeof b);
	return vr_doc_str(a, "%s", b);
}

static bool undamped(const struct vr_results *r)
{
	for (size_t k = 0; k < r->modes->count; k++)
		if (r->c->zeta[k < r->c->n ? k : r->c->n - 1] > 0)
			return false;
	return !r->model->physical_damping;
}

void vr_text_front(struct vr_doc *d, const struct vr_results *r, const struct vr_report_opts *o,
		   const struct vr_fonts *f)
{
	const struct vr_case *c = r->c;
	const struct vr_front *fr = &c->front;
	struct vr_arena *a = &d->a;
	vr_doc_text(d, vr_doc_esc(a, c->title), f->title, true, 0);
	if (c->description)
		vr_doc_text(d, vr_doc_esc(a, c->description), f->body, false, 6);
	if (c->source)
		vr_doc_text(d, vr_doc_str(a, "<b>Source:</b> %s", vr_doc_esc(a, c->source)), f->small, false, 4);
	/* what the work is and for whom, then who did it, which issue, when */
	const char *keys[] = {"Project", "Client", "Prepared by", "Checked by", "Revision", "Date"};
	char date[16];
	vr_text_report_date(r, o, date, sizeof date);
	const char *vals[] = {fr->project, fr->client, fr->author, fr->checker, fr->revision, date};
	char *lines[2] = {"", ""};
	for (size_t i = 0; i < 6; i++)
		if (vals[i]) {
			char **l = &lines[i >= 2];
			*l = vr_doc_str(a, "%s%s<b>%s:</b> %s", *l ? *l : "", *l && **l ? "  ·  " : "", keys[i],
					vr_doc_esc(a, vals[i]));
		}
	if (lines[0] && *lines[0])
		vr_doc_text(d, lines[0], f->small, false, 6);
	if (lines[1])
		vr_doc_text(d, lines[1], f->small, false, lines[0] && *lines[0] ? 2 : 6);
	vr_doc_text(d,
		    vr_doc_str(a, "Case file %s · %zu degree%s of freedom · vibreport %s", vr_doc_esc(a, c->path), c->n,
			       c->n == 1 ? "" : "s", o->version),
		    f->small, false, 3);
	vr_text_summary(d, r, f);
}

/* What a reader who stops after the title must know: the lowest natural
 * frequency, where the operating point sits, the largest vibration, and
 * how the source's values compare. */
static char *lowest_words(struct vr_arena *a, const struct vr_modal *m)
{
	return vr_doc_str(
		a, "%s Hz%s", vr_doc_num(a, m->omega[m->rigid < m->count ? m->rigid : 0] / (2 * M_PI), 5),
		m->rigid ? vr_doc_str(a, " (besides %zu rigid-body mode%s)", m->rigid, m->rigid > 1 ? "s" : "") : "");
}

/* A modal analysis: the modes are the whole answer. */
static char *modal_summary(struct vr_arena *a, const struct vr_results *r)
{
	const struct vr_modal *m = r->modes;
	return vr_doc_str(a,
			  "<b>Summary.</b> A modal analysis: the case gives no excitation, so the report shows the "
			  "natural frequencies and modes%s. The lowest natural frequency is %s; the %s%zu "
			  "modes solved reach %s Hz.",
			  r->transient ? " and the free vibration from the case's initial state" : " only",
			  lowest_words(a, m), m->count < m->n ? "lowest " : "", m->count,
			  vr_doc_num(a, m->omega[m->count - 1] / (2 * M_PI), 5));
}

static char *forced_summary(struct vr_arena *a, const struct vr_results *r)
{
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	size_t near = vr_words_nearest_mode(r);
	double margin = vr_critical_separation(r->h->omega, r->modes->omega[near]) * 100;
	char amp[64], name[400];
	size_t big = vr_results_largest(r);
	vr_words_length(r, big, amp, sizeof amp, r->peak ? r->peak[big] : h->amp[big]);
	vr_figkit_dof_name(r, big, name, sizeof name);
	return vr_doc_str(a,
			  "<b>Summary.</b> The lowest natural frequency is %s. Driven at %s, the nearest mode lies "
			  "%s %% of that speed %s it (mode %zu, %s Hz)%s; the largest steady vibration is %s "
			  "(0-to-peak) at %s.",
			  lowest_words(a, m), speed_words(a, r), vr_doc_num(a, fabs(margin), 4),
			  margin >= 0 ? "below" : "above", near + 1, vr_doc_num(a, m->omega[near] / (2 * M_PI), 5),
			  fabs(margin) <= VR_NEAR_RESONANCE * 100 ? ", <b>near resonance</b>"
			  : fabs(margin) < 20			  ? ", inside the customary 20 % margin"
								  : "",
			  amp, name);
}

void vr_text_summary(struct vr_doc *d, const struct vr_results *r, const struct vr_fonts *f)
{
	struct vr_arena *a = &d->a;
	char *s = r->h ? forced_summary(a, r) : modal_summary(a, r);
	if (r->ref && s) {
		const struct vr_ref_result *rr = r->ref;
		s = vr_doc_str(a, "%s Of the %zu values compared with the source, %zu agree%s.", s, rr->nrows,
			       rr->count[VR_REF_OK],
			       rr->count[VR_REF_MISMATCH] ? vr_doc_str(a, " and %zu differ (see the validation)",
								       rr->count[VR_REF_MISMATCH])
							  : "");
	}
	const struct vr_measure *best = NULL; /* the first that section 6's rule recommends */
	for (size_t i = 0; r->measures && !best && i < r->measures->nmeas; i++)
		best = vr_measure_accepted(&r->measures->meas[i]) ? &r->measures->meas[i] : NULL;
	if (best && s) /* the what-ifs solve the running speed's forcing */
		s = vr_doc_str(a, "%s The most effective change tried, %s, lowers the %svibration at %s by %s %%.", s,
			       vr_doc_esc(a, best->what), r->peak ? "running-speed (1×) " : "",
			       vr_doc_esc(a, r->c->labels[r->measures->target]),
			       vr_doc_num(a, -best->target_change * 100, 2));
	vr_doc_text(d, s, f->body, false, 10);
}

/* The DOF a mode moves most (its largest |phi|). */
static size_t dominant(const struct vr_modal *m, size_t k)
{
	size_t best = 0;
	for (size_t j = 1; j < m->n; j++)
		if (fabs(m->phi[k * m->n + j]) > fabs(m->phi[k * m->n + best]))
			best = j;
	return best;
}

/* What the free vibration shows: the largest peak, and when the slowest
 * mass has decayed below 5 % of its peak. */
static void free_conclusion(struct vr_doc *d, const struct vr_results *r, const struct vr_fonts *f)
{
	const struct vr_transient *tr = r->transient;
	size_t big = 0, slow = 0;
	for (size_t j = 1; j < tr->n; j++) {
		big = tr->peak[j] > tr->peak[big] ? j : big;
		slow = tr->settle[j] > tr->settle[slow] ? j : slow;
	}
	char pk[64], nb[400], ns[400];
	vr_words_length(r, big, pk, sizeof pk, tr->peak[big]);
	vr_figkit_dof_name(r, big, nb, sizeof nb);
	vr_figkit_dof_name(r, slow, ns, sizeof ns);
	bool done = tr->settle[slow] < tr->duration * 0.999;
	vr_doc_text(d,
		    vr_doc_str(&d->a, "• From the initial state the largest peak is %s at %s; %s.", pk, nb,
			       done ? vr_doc_str(&d->a, "every mass is below 5 %% of its peak after %s s, %s the last",
						 vr_doc_num(&d->a, tr->settle[slow], 3), ns)
				    : vr_doc_str(&d->a, "%s is still above 5 %% of its peak after %s s", ns,
						 vr_doc_num(&d->a, tr->duration, 3))),
		    f->body, false, 3);
}

/* A modal analysis concludes on the modes: where the lowest ones sit and
 * what they move, what is unrestrained, and what an excitation would add. */
static void modal_conclusions(struct vr_doc *d, const struct vr_results *r, const struct vr_fonts *f)
{
	const struct vr_modal *m = r->modes;
	struct vr_arena *a = &d->a;
	char *s = "• ";
	for (size_t k = m->rigid, said = 0; k < m->count && said < 3; k++, said++) {
		char name[400];
		vr_figkit_dof_name(r, dominant(m, k), name, sizeof name);
		s = vr_doc_str(a, "%s%sode %zu at %s Hz moves %s most", s, said ? "; m" : "M", k + 1,
			       vr_doc_num(a, m->omega[k] / (2 * M_PI), 5), name);
	}
	vr_doc_text(d, vr_doc_str(a, "%s.", s), f->body, false, 4);
	if (m->rigid)
		vr_doc_text(d,
			    vr_doc_str(a,
				       "• %zu rigid-body mode%s: the model is free to move as a whole%s, so a "
				       "static load has no unique answer.",
				       m->rigid, m->rigid > 1 ? "s" : "", m->rigid > 1 ? " in that many ways" : ""),
			    f->body, false, 3);
	if (r->cmodes && r->cmodes->count) {
		const struct vr_cmodes *cm = r->cmodes;
		double lo = cm->m[0].zeta, hi = lo;
		for (size_t i = 1; i < cm->count; i++) {
			lo = fmin(lo, cm->m[i].zeta);
			hi = fmax(hi, cm->m[i].zeta);
		}
		vr_doc_text(d,
			    vr_doc_str(a,
				       "• With the dashpots the damped modes have ζ from %s to %s%s (complex_modes "
				       "in results.json).",
				       vr_doc_num(a, lo, 3), vr_doc_num(a, hi, 3),
				       cm->noverdamped ? vr_doc_str(a, "; %zu root%s overdamped", cm->noverdamped,
								    cm->noverdamped > 1 ? "s are" : " is")
						       : ""),
			    f->body, false, 3);
	}
	if (r->transient)
		free_conclusion(d, r, f);
	vr_doc_text(d,
		    "• The case gives no excitation: an excitation: block (forces, an unbalance or base motion) "
		    "adds the steady-state response, the frequency response and the run-up.",
		    f->body, false, 3);
}

/* Conclusions written from the numbers, as the paper's are. */
void vr_text_conclusions(struct vr_doc *d, const struct vr_results *r, const struct vr_fonts *f)
{
	if (!r->h) {
		modal_conclusions(d, r, f);
		return;
	}
	const struct vr_case *c = r->c;
	const struct vr_harmonic *h = r->h;
	const struct vr_modal *m = r->modes;
	size_t order[3], top = vr_response_largest(h, 3, order), nm = m->count;
	char a0[64], buf[2000], name[400];
	vr_words_length(r, order[0], a0, sizeof a0, h->amp[order[0]]);
	vr_figkit_dof_name(r, order[0], name, sizeof name);
	int o = snprintf(buf, sizeof buf, "• The largest vibration is at %s: %s (0-to-peak)", name, a0);
	if (!(h->amp[order[0]] > 0)) /* no share of a zero to give */
		o = snprintf(buf, sizeof buf, "• Nothing vibrates at the operating point: the loads there are zero");
	for (size_t i = 1; i < top && h->amp[order[0]] > 0; i++) {
		char ai[64], ni[400];
		vr_words_length(r, order[i], ai, sizeof ai, h->amp[order[i]]);
		vr_figkit_dof_name(r, order[i], ni, sizeof ni);
		o += snprintf(
			buf + o, sizeof buf - (size_t)o, "%s %s (%s, %s of the largest)",
			i == 1 ? "; next come" : " and", ni, ai,
			vr_doc_str(&d->a, "%s %%", vr_doc_num(&d->a, h->amp[order[i]] / h->amp[order[0]] * 100, 2)));
	}
	snprintf(buf + o, sizeof buf - (size_t)o, ".");
	vr_doc_text(d, buf, f->body, false, 4);

	size_t near = vr_words_nearest_mode(r), below = 0;
	for (size_t k = m->rigid; k < nm; k++)
		below += m->omega[k] < h->omega;
	double margin = vr_critical_separation(r->h->omega, r->modes->omega[near]) * 100;
	snprintf(
		buf, sizeof buf,
		"• The nearest natural frequency, %s rad/s of mode %zu, lies %s %% of the forcing frequency "
		"%s rad/s (%s) %s it. %s",
		vr_doc_num(&d->a, m->omega[near], 6), near + 1, vr_doc_num(&d->a, fabs(margin), 4),
		vr_doc_num(&d->a, h->omega, -5), speed_words(&d->a, r), margin >= 0 ? "below" : "above",
		below == nm - m->rigid && nm < c->n
			? vr_doc_str(&d->a,
				     "The machine runs above all %zu modes solved (analysis.modes): more are needed to "
				     "tell which lie above it.",
				     nm)
		: below == nm - m->rigid ? "The machine runs above all its natural frequencies: every resonance is "
					   "passed during run-up and coast-down."
		: below == 0		 ? "The machine runs below all its natural frequencies."
			     : vr_doc_str(&d->a, "%zu of the %zu elastic modes%s lie below the operating speed.", below,
					  nm - m->rigid, nm < c->n ? " solved" : ""));
	vr_doc_text(d, buf, f->body, false, 3);
	if (fabs(margin) <= VR_NEAR_RESONANCE * 100)
		vr_doc_text(d,
			    vr_doc_str(&d->a,
				       "• <b>Warning: near resonance.</b> The forcing is within %s %% of mode %zu: the "
				       "amplitudes are limited %s and react strongly to any change of speed, "
				       "stiffness or damping.",
				       vr_doc_num(&d->a, fabs(margin), 2), near + 1,
				       undamped(r) ? "only by that distance (the model has no damping)"
						   : "by damping alone"),
			    f->body, false, 3);
	else if (fabs(margin) < 20)
		vr_doc_text(
			d,
			vr_doc_str(
				&d->a,
				"• The separation margin is below the customary 20 %%: moving the operating speed or "
				"retuning mode %zu lowers the risk of resonant amplification.",
				near + 1),
			f->body, false, 3);
	double md = h->modal_difference;
	snprintf(buf, sizeof buf, "• %s and the exact complex solve %s%s.",
		 c->source ? "The source's modal superposition" : "Modal superposition",
		 md < 1e-6   ? vr_doc_str(&d->a, "agree to round-off (%s relative)", vr_doc_num(&d->a, md, 2))
		 : md < 0.01 ? vr_doc_str(&d->a, "agree to %s (relative)", vr_doc_num(&d->a, md, 2))
			     : vr_doc_str(&d->a, "differ by %s %%", vr_doc_num(&d->a, md * 100, 2)),
		 r->model->physical_damping
			 ? "; the dampers make the damping non-proportional, so the exact solve is reported"
			 : ", as they must for proportional damping");
	vr_doc_text(d, buf, f->body, false, 3);
}

void vr_text_report_date(const struct vr_results *r, const struct vr_report_opts *o, char *buf, size_t size)
{
	if (r->c->front.date) {
		snprintf(buf, size, "%s", r->c->front.date);
		return;
	}
	time_t t = (time_t)o->when;
	struct tm tm;
	if (!gmtime_r(&t, &tm) || !strftime(buf, size, "%Y-%m-%d", &tm))
		snprintf(buf, size, "1970-01-01");
}

void vr_text_pdf_date(const struct vr_results *r, const struct vr_report_opts *o, char *buf, size_t size)
{
	time_t t = (time_t)o->when;
	struct tm tm;
	if (o->reproducible && gmtime_r(&t, &tm) && strftime(buf, size, "%Y-%m-%dT%H:%M:%SZ", &tm))
		return;
	char day[16];
	vr_text_report_date(r, o, day, sizeof day);
	snprintf(buf, size, "%sT00:00:00Z", day);
}

void vr_text_provenance(struct vr_doc *d, const struct vr_results *r, const struct vr_report_opts *o,
			const struct vr_fonts *f)
{
	int maj = 0, min = 0, pat = 0;
	LAPACKE_ilaver(&maj, &min, &pat);
	char date[64] = "";
	time_t t = (time_t)o->when;
	struct tm tm;
	if (o->reproducible && gmtime_r(&t, &tm))
		strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", &tm);
	char p[1200];
	snprintf(p, sizeof p,
		 "Case file: %s\nSHA-256: %s\nProgram: vibreport %s\nLibraries: cairo %s, Pango %s, "
		 "libyaml %s, LAPACK %d.%d.%d\nLinear algebra: %s%s%s",
		 vr_doc_esc(&d->a, r->c->path), d->sha, o->version, cairo_version_string(), pango_version_string(),
		 yaml_get_version_string(), maj, min, pat, o->blas, date[0] ? "\nDate (SOURCE_DATE_EPOCH): " : "",
		 date);
	vr_doc_text(d, p, f->small, false, 4);
	if (o->nwarnings) { /* what the run warned about belongs with the report, not only on a terminal */
		char *w = vr_doc_str(&d->a, "Warnings of this run:");
		for (size_t i = 0; i < o->nwarnings && w; i++)
			w = vr_doc_str(&d->a, "%s\n• %s", w, vr_doc_esc(&d->a, o->warnings[i].msg));
		if (w)
			vr_doc_text(d, w, f->small, false, 4);
	}
}

/* "Precautionary measures": the best few changes in plain words. */
void vr_text_measures(struct vr_doc *d, const struct vr_results *r, const char *heading, const struct vr_fonts *f)
{
	const struct vr_measures *ms = r->measures;
	if (!ms)
		return;
	const struct vr_case *c = r->c;
	vr_doc_heading(d, heading, f->heading);
	char base[64];
	vr_words_length(r, ms->target, base, sizeof base, r->h->amp[ms->target]);
	vr_doc_text(d,
		    vr_doc_str(&d->a,
			       "The steady-state amplitude at %s is %s. Of the changes tried (%s spring halved and "
			       "doubled, %s damper doubled or added, the speed ±10 %%, and a tuned absorber), these "
			       "lower it most without making another mass worse by more than 20 %%:",
			       vr_doc_esc(&d->a, c->labels[ms->target]), base,
			       ms->springs_tried < ms->springs_total
				       ? vr_doc_str(&d->a, "each of the %zu most sensitive", ms->springs_tried)
				       : "every",
			       ms->springs_tried < ms->springs_total ? "their" : "every"),
		    f->body, false, 5);
	d->b[d->nb - 1].keep_next = true;
	size_t said = 0;
	bool fixed = false; /* a fixed-amplitude force at the running speed: a speed what-if holds it */
	for (size_t i = 0; i < c->nforces; i++)
		fixed |= !c->forces[i].unbalance && c->forces[i].order == 1;
	for (size_t i = 0; i < ms->nmeas && said < 4; i++) {
		const struct vr_measure *me = &ms->meas[i];
		if (!vr_measure_accepted(me))
			continue;
		char len[64];
		vr_words_length(r, ms->target, len, sizeof len, me->amp[ms->target]);
		char extra[2 * VR_UNIT_NAME + 200] = "";
		if (me->absorber_amp > 0) {
			char la[64];
			bool frahm = me->kind == VR_MEASURE_FRAHM;
			vr_words_length(r, ms->target, la, sizeof la, me->absorber_amp);
			double kv = frahm ? ms->frahm_k : ms->tva_k, cv = frahm ? ms->frahm_c : ms->tva_c;
			char ku[VR_UNIT_NAME + 8], cu[VR_UNIT_NAME + 8];
			double ks = vr_units_pick(c->shown, vr_case_dim(c, ms->target, VR_DIM_STIFFNESS), kv, ku,
						  sizeof ku),
			       cs = vr_units_pick(c->shown, vr_case_dim(c, ms->target, VR_DIM_DAMPING), cv, cu,
						  sizeof cu);
			snprintf(extra, sizeof extra,
				 " The absorber (k = %s %s, c = %s %s) itself moves %s: its mounting must take that.",
				 vr_doc_num(&d->a, kv * ks, 3), ku, vr_doc_num(&d->a, cv * cs, 3), cu, la);
		}
		vr_doc_text(
			d,
			vr_doc_str(&d->a, "%zu. %s%s: %s%s.%s", ++said, vr_doc_esc(&d->a, me->what),
				   me->kind == VR_MEASURE_SPEED && fixed ? " (the forces held at their amplitude)" : "",
				   me->amp[ms->target] == 0
					   ? "the target is at rest: its vibration is cancelled"
					   : vr_doc_str(&d->a, "the amplitude falls to %s (%s %%)", len,
							vr_doc_num(&d->a, me->target_change * 100, 3)),
				   me->worst_other > 0.005 ? vr_doc_str(&d->a, "; %s rises by %s %%",
									vr_doc_esc(&d->a, c->names[me->worst_dof]),
									vr_doc_num(&d->a, me->worst_other * 100, 2))
							   : "",
				   extra),
			f->body, false, 3);
	}
	if (!said)
		vr_doc_text(d, "None of the changes tried lowers it by more than 1 % without harm elsewhere.", f->body,
			    false, 3);
	if (ms->nsens) {
		const struct vr_sensitivity *sv = &ms->sens[0];
		vr_doc_text(d,
			    vr_doc_str(&d->a,
				       "The amplitude is most sensitive to the %s: 1 %% more of it changes the "
				       "amplitude by %s %%.",
				       vr_doc_esc(&d->a, sv->name), vr_doc_num(&d->a, sv->normalized, 2)),
			    f->body, false, 3);
	}
}

/* The modes of every row from i on that a printed phase of the same
 * quantity got wrong: "modes 1–6" when they run consecutively, else their
 * items. */
static void phase_rows(const struct vr_ref_result *rr, size_t i, char *modes, size_t size)
{
	const struct vr_ref_row *v = &rr->rows[i];
	size_t first = SIZE_MAX, last = 0, count = 0;
	bool run = true;
	modes[0] = 0;
	for (size_t j = i; j < rr->nrows; j++) {
		const struct vr_ref_row *u = &rr->rows[j];
		if (!(u->why & VR_WHY_PHASE) || u->quantity != v->quantity)
			continue;
		snprintf(modes + strlen(modes), size - strlen(modes), "%s%s", modes[0] ? ", " : "", u->item);
		if (!u->has_mode || (count && u->mode != last + 1))
			run = false;
		if (!count)
			first = u->mode;
		last = u->mode;
		count++;
	}
	if (run && count > 1)
		snprintf(modes, size, "modes %zu–%zu", first + 1, last + 1);
}

/* How the errata word the reading of a printed phase. */
static const char *phase_how(enum vr_phase_way w)
{
	switch (w) {
	case VR_PHASE_DEGREES_BRANCH:
	case VR_PHASE_DEGREES_BRANCH_LEAD:
		return "in degrees on the principal branch (atan instead of atan2)";
	case VR_PHASE_DEGREES:
	case VR_PHASE_DEGREES_LEAD:
		return "in degrees";
	default:
		return "on another branch or sign";
	}
}

/* A quantity as words for a table: natural_frequency -> natural frequency. */
static char *quantity_words(struct vr_arena *a, enum vr_quantity q)
{
	char *s = vr_doc_str(a, "%s", vr_quantity_name(q));
	for (char *p = s; p && *p; p++)
		*p = *p == '_' ? ' ' : *p;
	return s;
}

/* Significant digits of v as its shortest round-trip form writes it
 * (41.8694 -> 6): a computed value confirming it shows at least as many. */
static int sig_digits(double v)
{
	char b[40];
	vr_format_shortest(b, v);
	int n = 0, lead = 1;
	for (const char *p = b; *p && *p != 'e' && *p != 'E'; p++)
		if (*p >= '0' && *p <= '9') {
			lead &= *p == '0';
			n += !lead;
		}
	return n;
}

bool vr_text_erratum(const struct vr_case *c, const struct vr_ref_result *rr, size_t i, char *out, size_t size)
{
	const struct vr_ref_row *v = &rr->rows[i];
	const char *q = vr_quantity_name(v->quantity);
	char e[48], cv[48], re[48], note[1024], en[1100], item[200], modes[400];
	vr_format_num(e, sizeof e, v->expected, 0, -5);
	vr_format_num(cv, sizeof cv, v->computed, 0, 5);
	vr_format_num(re, sizeof re, v->rel_error, 0, 2);
	vr_refnote(c, v, note, sizeof note);
	vr_format_escape(en, sizeof en, note);
	vr_format_escape(item, sizeof item, v->item);
	if (v->why & VR_WHY_PHASE) {
		for (size_t j = 0; j < i; j++) /* said once, for every row of this quantity */
			if ((rr->rows[j].why & VR_WHY_PHASE) && rr->rows[j].quantity == v->quantity)
				return false;
		char m[400];
		phase_rows(rr, i, m, sizeof m);
		vr_format_escape(modes, sizeof modes, m);
		snprintf(out, size,
			 "• The printed %s values (%s) are the lags %s, not radians in [0, π] as the formula "
			 "φ = atan2(2ζr, 1 − r²) gives; taken literally as radians they put the response out of phase. "
			 "See notes.",
			 v->quantity == VR_Q_MODAL_PHASE ? "modal phase" : "phase", modes, phase_how(v->way));
	} else if ((v->why & (VR_WHY_MISPRINT | VR_WHY_SPRING_SUM)) ||
		   ((v->why & VR_WHY_ENTRY_MISPRINT) && v->status == VR_REF_MISMATCH)) {
		snprintf(out, size, "• %s, %s: %s.", q, item, en);
	} else if (v->status == VR_REF_MISMATCH) {
		snprintf(out, size, "• %s, %s: printed %s, computed %s (relative error %s)%s%s.", q, item, e, cv, re,
			 note[0] ? "; " : "", en);
	} else if (v->why & VR_WHY_ENTRY_MISPRINT) {
		const char *reading = strstr(note, "reading");
		char rd[1100];
		vr_format_escape(rd, sizeof rd, reading ? reading : note);
		snprintf(out, size, "• %s, %s: within tolerance, but %s.", q, item, rd);
	} else if (v->why & VR_WHY_CONTRADICTS) {
		snprintf(out, size,
			 "• %s, %s: the printed sign contradicts the printed mode shape (value ok up to sign).", q,
			 item);
	} else {
		return false;
	}
	return true;
}

/* "Validation against the source": the comparison table, its notes, and the
 * errata in plain words.  Nothing when the case gives no reference. */
/* The errata the comparison found, in plain words. */
static void errata(struct vr_doc *d, const struct vr_results *r, const struct vr_fonts *f)
{
	const struct vr_ref_result *rr = r->ref;
	vr_doc_text(d, "<b>Errata found in the source</b>", f->body, false, 10);
	d->b[d->nb - 1].keep_next = true;
	size_t found = 0;
	for (size_t i = 0; i < rr->nrows; i++) {
		char buf[2000];
		if (vr_text_erratum(r->c, rr, i, buf, sizeof buf)) {
			vr_doc_text(d, buf, f->body, false, 3);
			found++;
		}
	}
	if (!found)
		vr_doc_text(d, "None: every comparable value agrees within its tolerance.", f->body, false, 3);
}

void vr_text_validation(struct vr_doc *d, const struct vr_results *r, const char *heading, const struct vr_fonts *f,
			double cw, cairo_t *cr)
{
	const struct vr_ref_result *rr = r->ref;
	if (!rr)
		return;
	vr_doc_heading(d, heading, f->heading);
	const struct vr_reference *ref = &r->c->ref;
	vr_doc_text(d,
		    vr_doc_str(&d->a,
			       "Every value the case file quotes from %s is compared with the computed one (relative "
			       "tolerance %s unless a value carries its own). Mode shapes and modal quantities are "
			       "compared up to each mode's sign; inside a degenerate group single values are not "
			       "comparable, and basis-independent invariants are compared instead. Result: "
			       "<b>%zu ok, %zu mismatch, %zu not comparable</b>.",
			       ref->source ? vr_doc_esc(&d->a, ref->source) : "the source",
			       vr_doc_num(&d->a, ref->tolerance, -3), rr->count[VR_REF_OK], rr->count[VR_REF_MISMATCH],
			       rr->count[VR_REF_NOT_COMPARABLE]),
		    f->body, false, 5);
	struct vr_table *t = vr_doc_table_new(&d->a, rr->nrows + 1, 6);
	if (!t)
		return;
	const char *hd[] = {"quantity", "item", "printed", "computed", "rel. error", "status"};
	vr_doc_table_header(t, hd);
	t->align[1] = t->align[5] = VR_LEFT;
	/* notes numbered in order of first use; a repeated note keeps its number */
	size_t *num_of = vr_doc_alloc(&d->a, rr->nrows * sizeof *num_of), nnote = 0;
	char **note = vr_doc_alloc(&d->a, rr->nrows * sizeof *note);
	if (!num_of || !note)
		return;
	for (size_t i = 0; i < rr->nrows; i++) {
		char buf[1024];
		vr_refnote(r->c, &rr->rows[i], buf, sizeof buf);
		note[i] = vr_doc_str(&d->a, "%s", buf);
	}
	for (size_t i = 0; i < rr->nrows; i++) {
		if (!note[i][0])
			continue;
		for (size_t j = 0; j < i && !num_of[i]; j++)
			if (num_of[j] && !strcmp(note[j], note[i]))
				num_of[i] = num_of[j];
		if (!num_of[i])
			num_of[i] = ++nnote;
	}
	for (size_t i = 0; i < rr->nrows; i++) {
		const struct vr_ref_row *v = &rr->rows[i];
		CELL(t, i + 1, 0) = quantity_words(&d->a, v->quantity);
		CELL(t, i + 1, 1) = vr_doc_esc(&d->a, v->item);
		int dig = sig_digits(v->expected);
		dig = dig < 9 ? dig : 9;
		CELL(t, i + 1, 2) = vr_doc_num(&d->a, v->expected, v->src ? -(dig > 1 ? dig : 1) : 5); /* as printed */
		CELL(t, i + 1, 3) = vr_doc_num(&d->a, v->computed, dig > 5 ? dig : 5);
		CELL(t, i + 1, 4) = v->status == VR_REF_NOT_COMPARABLE ? "—" : vr_doc_num(&d->a, v->rel_error, 2);
		const char *st = v->status == VR_REF_OK		? "ok"
				 : v->status == VR_REF_MISMATCH ? "<b>mismatch</b>"
								: "not comparable";
		CELL(t, i + 1, 5) = num_of[i] ? vr_doc_str(&d->a, "%s [%zu]", st, num_of[i]) : (char *)st;
	}
	t->title = "Comparison with the source";
	struct vr_block *b = vr_doc_add(d);
	if (!b)
		return;
	b->kind = B_TABLE;
	b->tab = t;
	b->caption = vr_doc_str(&d->a, "Table %d. Comparison with the source", ++d->ntab);
	b->before = 8;
	vr_doc_measure_table(cr, f, t, cw);
	for (size_t k = 1, i = 0; k <= nnote; k++) {
		while (num_of[i] != k)
			i++;
		vr_doc_text(d, vr_doc_str(&d->a, "[%zu] %s", k, vr_doc_esc(&d->a, note[i])), f->small, false, 1.5);
	}
	errata(d, r, f);
}
