/* refnote — words for the comparison's reasons; see refnote.h. */
#include "refnote.h"

#include <stdio.h>
#include <string.h>

#include "format.h"

const char *vr_refnote_phase_way(enum vr_phase_way way)
{
	static const char *const how[VR_PHASE_WAYS] = {
		[VR_PHASE_DEGREES] = "in degrees",
		[VR_PHASE_BRANCH] = "on the principal branch (atan instead of atan2)",
		[VR_PHASE_DEGREES_BRANCH] = "in degrees on the principal branch (atan instead of atan2)",
		[VR_PHASE_LEAD] = "with the sign of a lead instead of a lag",
		[VR_PHASE_DEGREES_LEAD] = "in degrees, with the sign of a lead",
		[VR_PHASE_DEGREES_BRANCH_LEAD] = "in degrees on the principal branch, with the sign of a lead",
	};
	return (size_t)way < VR_PHASE_WAYS ? how[way] : "?";
}

static const char *pow10_sup(int k)
{
	static const char *const up[] = {"", "", "²", "³"}, *const down[] = {"", "⁻¹", "⁻²", "⁻³"};
	return k > 0 && k <= 3 ? up[k] : k < 0 && k >= -3 ? down[-k] : "";
}

/* A group row: what its invariant is, or the entry that would make it agree. */
static void group_note(const struct vr_ref_row *w, char *buf, size_t size)
{
	if (w->why & VR_WHY_ENTRY_MISPRINT) {
		char a[48], b[48], ev[48];
		vr_format_num(a, sizeof a, w->entry_value, 0, -4);
		vr_format_num(b, sizeof b, w->corrected, 0, -4);
		vr_format_num(ev, sizeof ev, w->entry_error, 0, 2);
		snprintf(buf, size,
			 "group invariant%s; reading the printed %s (mode %zu) as %s makes it agree to %s: a likely "
			 "decimal misprint",
			 w->status == VR_REF_OK ? " agrees" : " does not agree", a, w->entry_mode + 1, b, ev);
	} else if (w->quantity == VR_Q_MODE_SHAPE) {
		snprintf(buf, size, "group invariant: independent of the basis");
	} else {
		snprintf(buf, size, "group invariant: independent of the basis chosen inside the degenerate group");
	}
}

/* Our own explanation of a single printed value; a misprint says it all. */
static void value_note(const struct vr_case *c, const struct vr_ref_row *w, char *buf, size_t size)
{
	char a[48], b[48], pct[48];
	buf[0] = 0;
	if (w->why & VR_WHY_MISPRINT) {
		vr_format_num(a, sizeof a, w->expected, 0, -4);
		vr_format_num(b, sizeof b, w->corrected, 0, -4);
		snprintf(buf, size, "printed %s is 10%s× the computed value: a decimal misprint of %s", a,
			 pow10_sup(w->exponent), b);
	} else if (w->why & VR_WHY_PHASE) {
		vr_format_num(a, sizeof a, w->expected, 0, -5);
		vr_format_num(b, sizeof b, w->converted, 0, 4);
		vr_format_num(pct, sizeof pct, w->off * 100, 0, 2);
		bool rad = w->way == VR_PHASE_BRANCH || w->way == VR_PHASE_LEAD;
		snprintf(buf, size, "printed %s is the computed lag, %s%s, %s (%s %% off)", a, b, rad ? " rad" : "°",
			 vr_refnote_phase_way(w->way), pct);
	} else if (w->why & VR_WHY_SPRING_SUM) {
		vr_format_num(a, sizeof a, w->spring_all, 0, -4);
		vr_format_num(b, sizeof b, w->spring_own, 0, -4);
		snprintf(buf, size,
			 "the printed value %s N/m is the sum of all %zu springs; the springs attached to %s sum to %s "
			 "N/m",
			 a, c->nsprings, c->names[w->row], b);
	} else if (w->why & VR_WHY_DEGENERATE) {
		snprintf(buf, size,
			 "not comparable (degenerate modes %zu–%zu): single values depend on the basis; the group "
			 "invariant is compared instead",
			 w->first + 1, w->last + 1);
	} else if (w->quantity == VR_Q_MODE_SHAPE && (w->why & VR_WHY_SIGN)) {
		snprintf(buf, size, "compared up to the sign of mode %zu (the source's mode is −1 × ours)",
			 w->mode + 1);
	} else if (w->why & (VR_WHY_SIGN | VR_WHY_CONTRADICTS)) {
		int len = 0;
		if (w->why & VR_WHY_SIGN)
			len = snprintf(buf, size, "compared up to the sign of mode %zu", w->mode + 1);
		if ((w->why & VR_WHY_CONTRADICTS) && len >= 0 && (size_t)len < size)
			snprintf(
				buf + len, size - (size_t)len,
				"%sits printed sign contradicts the printed mode shape (XᵀF with the printed X has the "
				"opposite sign)",
				len ? "; " : "");
	}
}

/* The length snprintf gave (n) of what it put in s, cut back when it
 * truncated so that no UTF-8 character is split. */
static size_t fit(char *s, int n, size_t size)
{
	if (n < 0 || size == 0) {
		if (size)
			s[0] = 0;
		return 0;
	}
	if ((size_t)n < size)
		return (size_t)n;
	size_t len = size - 1, i = len;
	while (i > 0 && ((unsigned char)s[i - 1] & 0xC0) == 0x80)
		i--;
	if (i > 0) {
		unsigned char lead = (unsigned char)s[i - 1];
		size_t need = lead < 0x80 ? 1 : lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : 2;
		if (i - 1 + need > len)
			len = i - 1;
	}
	s[len] = 0;
	return len;
}

size_t vr_refnote(const struct vr_case *c, const struct vr_ref_row *w, char *buf, size_t size)
{
	char mine[400];
	if (w->group)
		group_note(w, mine, sizeof mine);
	else
		value_note(c, w, mine, sizeof mine);
	/* the case's own note comes first, ours after it */
	if (w->src && w->src->note)
		return fit(buf, snprintf(buf, size, "%s%s%s", w->src->note, mine[0] ? "; " : "", mine), size);
	return fit(buf, snprintf(buf, size, "%s", mine), size);
}
