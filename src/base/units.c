/* units — quantities, their SI units and names, values with units read by
 * udunits2, and the display units; see units.h. */
#include "units.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <udunits2.h>

#include "format.h"

/* udunits2's unit parser is a yacc parser with global state, and its error
 * handler is process-wide: one lock serialises every call into it (the
 * parameter study reads cases on two threads).  It is the only global
 * here, and it guards a library's, not ours. */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

struct vr_units {
	ut_system *sys;
	ut_unit *si[VR_DIM_COUNT]; /* each dim's SI unit, parsed once */
};

/* name, SI unit as udunits2 reads it, SI unit as printed */
static const struct {
	const char *name, *ut, *print;
} dims[VR_DIM_COUNT] = {
	[VR_DIM_NONE] = {"a pure number", "1", ""},
	[VR_DIM_LENGTH] = {"a length", "m", "m"},
	[VR_DIM_ANGLE] = {"an angle", "rad", "rad"},
	[VR_DIM_MASS] = {"a mass", "kg", "kg"},
	[VR_DIM_INERTIA] = {"a moment of inertia", "kg m2", "kg·m²"},
	[VR_DIM_FORCE] = {"a force", "N", "N"},
	[VR_DIM_TORQUE] = {"a torque", "N m", "N·m"},
	[VR_DIM_STIFFNESS] = {"a stiffness", "N/m", "N/m"},
	[VR_DIM_RSTIFFNESS] = {"a rotational stiffness", "N m/rad", "N·m/rad"},
	[VR_DIM_DAMPING] = {"a damping coefficient", "N s/m", "N s/m"},
	[VR_DIM_RDAMPING] = {"a rotational damping coefficient", "N m s/rad", "N·m·s/rad"},
	[VR_DIM_VELOCITY] = {"a velocity", "m/s", "m/s"},
	[VR_DIM_AVELOCITY] = {"an angular velocity", "rad/s", "rad/s"},
	[VR_DIM_ACCEL] = {"an acceleration", "m/s2", "m/s²"},
	[VR_DIM_AACCEL] = {"an angular acceleration", "rad/s2", "rad/s²"},
	[VR_DIM_TIME] = {"a time", "s", "s"},
	[VR_DIM_FREQUENCY] = {"a frequency", "rad/s", "rad/s"},
	[VR_DIM_UNBALANCE] = {"an unbalance", "kg m", "kg m"},
	[VR_DIM_MCOUPLE] = {"a mass coupling", "kg m/rad", "kg·m/rad"},
	[VR_DIM_KCOUPLE] = {"a stiffness coupling", "N/rad", "N/rad"},
	[VR_DIM_CCOUPLE] = {"a damping coupling", "N s/rad", "N·s/rad"},
};

/* The order in which a given unit is named: radians are dimensionless in
 * udunits2, so a torque is also a rotational stiffness; the first is the
 * usual reading. */
static const enum vr_dim naming[] = {
	VR_DIM_LENGTH,	  VR_DIM_MASS,	    VR_DIM_INERTIA,  VR_DIM_FORCE, VR_DIM_TORQUE,
	VR_DIM_STIFFNESS, VR_DIM_DAMPING,   VR_DIM_VELOCITY, VR_DIM_ACCEL, VR_DIM_TIME,
	VR_DIM_FREQUENCY, VR_DIM_UNBALANCE, VR_DIM_CCOUPLE,
};

enum vr_dim vr_units_of_kind(enum vr_dim dim, enum vr_kind k)
{
	if (k != VR_ROTATION)
		return dim;
	switch (dim) {
	case VR_DIM_LENGTH:
		return VR_DIM_ANGLE;
	case VR_DIM_MASS:
		return VR_DIM_INERTIA;
	case VR_DIM_FORCE:
		return VR_DIM_TORQUE;
	case VR_DIM_STIFFNESS:
		return VR_DIM_RSTIFFNESS;
	case VR_DIM_DAMPING:
		return VR_DIM_RDAMPING;
	case VR_DIM_VELOCITY:
		return VR_DIM_AVELOCITY;
	case VR_DIM_ACCEL:
		return VR_DIM_AACCEL;
	default:
		return dim;
	}
}

enum vr_dim vr_units_matrix_dim(enum vr_dim base, enum vr_kind a, enum vr_kind b)
{
	if (a == b)
		return vr_units_of_kind(base, a);
	return base == VR_DIM_MASS ? VR_DIM_MCOUPLE : base == VR_DIM_STIFFNESS ? VR_DIM_KCOUPLE : VR_DIM_CCOUPLE;
}

const char *vr_units_name(enum vr_dim dim)
{
	return dims[dim].name;
}

const char *vr_units_si(enum vr_dim dim)
{
	return dims[dim].print;
}

void vr_units_shown_si(struct vr_units_shown *u)
{
	memset(u, 0, sizeof *u);
	for (int d = 0; d < VR_DIM_COUNT; d++) {
		u->dim[d].prefixed = d == VR_DIM_LENGTH || d == VR_DIM_ANGLE;
		u->dim[d].scale = 1;
		snprintf(u->dim[d].symbol, sizeof u->dim[d].symbol, "%s", dims[d].print);
	}
}

/* A unit written into a caller's buffer that was too small ends at a
 * whole character, never inside one (a cut "·" is no UTF-8, and Pango
 * drops the text around it). */
static void whole_utf8(char *s)
{
	size_t i = strlen(s);
	while (i > 0 && ((unsigned char)s[i - 1] & 0xc0) == 0x80)
		i--;				     /* back over continuation bytes to the last lead byte */
	if (i > 0 && !vr_format_utf8_len(s + i - 1)) /* its character is cut short */
		s[i - 1] = 0;
}

double vr_units_pick(const struct vr_units_shown *u, enum vr_dim dim, double maxabs, char *unit, size_t size)
{
	bool prefixed = u ? u->dim[dim].prefixed : dim == VR_DIM_LENGTH || dim == VR_DIM_ANGLE;
	const char *symbol = u ? u->dim[dim].symbol : dims[dim].print;
	if (!prefixed) {
		snprintf(unit, size, "%s", symbol);
		whole_utf8(unit);
		return u ? u->dim[dim].scale : 1;
	}
	const char *p;
	double k = vr_format_si(maxabs, &p);
	snprintf(unit, size, "%s%s", p, symbol);
	whole_utf8(unit);
	return k;
}

double vr_units_plain(const struct vr_units_shown *u, enum vr_dim dim, const char **symbol)
{
	bool fixed = u && !u->dim[dim].prefixed;
	*symbol = fixed ? u->dim[dim].symbol : dims[dim].print;
	return fixed ? u->dim[dim].scale : 1;
}

static bool one_dim(const enum vr_dim *d, size_t k)
{
	for (size_t i = 1; i < k; i++)
		if (d[i] != d[0])
			return false;
	return true;
}

double vr_units_pick_mixed(const struct vr_units_shown *u, const enum vr_dim *dims_, size_t k, double maxabs,
			   char *unit, size_t size)
{
	if (one_dim(dims_, k))
		return vr_units_pick(u, k ? dims_[0] : VR_DIM_LENGTH, maxabs, unit, size);
	const char *p;
	double sc = vr_format_si(maxabs, &p);
	size_t len = 0;
	unit[0] = 0;
	for (size_t i = 0; i < k; i++) {
		bool seen = false;
		for (size_t q = 0; q < i; q++)
			seen |= dims_[q] == dims_[i];
		if (!seen && len < size)
			len += (size_t)snprintf(unit + len, size - len, "%s%s%s", len ? ", " : "", p,
						dims[dims_[i]].print);
	}
	whole_utf8(unit);
	return sc;
}

void vr_units_member(const struct vr_units_shown *u, const enum vr_dim *dims_, size_t k, enum vr_dim d, double maxabs,
		     char *unit, size_t size)
{
	if (one_dim(dims_, k)) {
		vr_units_pick(u, d, maxabs, unit, size);
		return;
	}
	const char *p;
	vr_format_si(maxabs, &p);
	snprintf(unit, size, "%s%s", p, dims[d].print);
	whole_utf8(unit);
}

void vr_units_text(const struct vr_units_shown *u, enum vr_dim dim, double v, int sig, char *buf, size_t size)
{
	char unit[VR_UNIT_NAME + 8], n[48];
	double sc = vr_units_pick(u, dim, fabs(v), unit, sizeof unit);
	vr_format_num(n, sizeof n, v * sc, 0, sig);
	snprintf(buf, size, "%s %s", n, unit); /* a no-break space: a number never ends a line without its unit */
}

void vr_units_free(struct vr_units *u)
{
	if (!u)
		return;
	pthread_mutex_lock(&lock);
	for (int d = 0; d < VR_DIM_COUNT; d++)
		ut_free(u->si[d]);
	ut_free_system(u->sys);
	pthread_mutex_unlock(&lock);
	free(u);
}

/* Called with the lock held. */
static enum vr_units_why open_system(struct vr_units **out)
{
	if (*out)
		return VR_UNITS_OK;
	struct vr_units *u = calloc(1, sizeof *u);
	if (!u)
		return VR_UNITS_NOMEM;
	ut_set_error_message_handler(ut_ignore); /* its messages go to stderr; ours say what went wrong */
	if (!(u->sys = ut_read_xml(NULL))) {
		free(u);
		return VR_UNITS_NODB;
	}
	for (int d = 0; d < VR_DIM_COUNT; d++)
		if (!(u->si[d] = ut_parse(u->sys, dims[d].ut, UT_UTF8))) {
			for (int e = 0; e < d; e++)
				ut_free(u->si[e]);
			ut_free_system(u->sys);
			free(u);
			return VR_UNITS_NODB;
		}
	*out = u;
	return VR_UNITS_OK;
}

/* What a unit is built of, walked with udunits2's visitor: whether any
 * basic unit is in it (a bare number, "3000/9.81", is the dimensionless
 * one scaled), and whether the radian is among them (rpm and rad/s count
 * radians, Hz and 1/s cycles). */
struct makeup {
	const ut_unit *radian;
	bool any, radians;
};

static ut_status visit_basic(const ut_unit *unit, void *arg)
{
	struct makeup *m = arg;
	m->any = true;
	m->radians |= ut_compare(unit, m->radian) == 0;
	return UT_SUCCESS;
}

static ut_status visit_product(const ut_unit *unit, int count, const ut_unit *const *basic, const int *powers,
			       void *arg)
{
	(void)unit;
	for (int i = 0; i < count; i++)
		if (powers[i])
			visit_basic(basic[i], arg);
	return UT_SUCCESS;
}

static ut_status visit_galilean(const ut_unit *unit, double scale, const ut_unit *under, double offset, void *arg);

static ut_status visit_timestamp(const ut_unit *unit, const ut_unit *time, double origin, void *arg)
{
	(void)unit, (void)time, (void)origin;
	((struct makeup *)arg)->any = true;
	return UT_SUCCESS;
}

static ut_status visit_log(const ut_unit *unit, double base, const ut_unit *reference, void *arg)
{
	(void)unit, (void)base, (void)reference;
	((struct makeup *)arg)->any = true;
	return UT_SUCCESS;
}

static const ut_visitor makeup_visitor = {
	.visit_basic = visit_basic,
	.visit_product = visit_product,
	.visit_galilean = visit_galilean,
	.visit_timestamp = visit_timestamp,
	.visit_logarithmic = visit_log,
};

static ut_status visit_galilean(const ut_unit *unit, double scale, const ut_unit *under, double offset, void *arg)
{
	(void)unit, (void)scale, (void)offset;
	return ut_accept_visitor(under, &makeup_visitor, arg);
}

static struct makeup makeup_of(const struct vr_units *u, const ut_unit *p)
{
	struct makeup m = {.radian = u->si[VR_DIM_ANGLE]};
	if (ut_accept_visitor(p, &makeup_visitor, &m) != UT_SUCCESS)
		m.any = true; /* not walked: taken as a unit, as the safer reading */
	return m;
}

/* The SI value of one p, converted to dim; lock held. */
static enum vr_units_why convert(struct vr_units *u, const ut_unit *p, enum vr_dim dim, double *out, const char **given,
				 bool *bare)
{
	*given = NULL;
	struct makeup mk = makeup_of(u, p);
	if ((*bare = !mk.any))
		dim = VR_DIM_NONE; /* a bare expression: a number, as bare numbers are */
	if (!ut_are_convertible(p, u->si[dim])) {
		for (size_t i = 0; i < sizeof naming / sizeof naming[0] && !*given; i++)
			if (ut_are_convertible(p, u->si[naming[i]]))
				*given = dims[naming[i]].name;
		return VR_UNITS_DIMENSION;
	}
	cv_converter *cv = ut_get_converter((ut_unit *)p, u->si[dim]);
	if (!cv)
		return VR_UNITS_DIMENSION;
	double v = cv_convert_double(cv, 1.0), zero = cv_convert_double(cv, 0.0);
	cv_free(cv);
	if (!isfinite(v)) /* before the offset: an infinite scale makes 0 x inf = NaN at zero */
		return VR_UNITS_NOT_FINITE;
	if (zero != 0)
		return VR_UNITS_OFFSET;
	if (dim == VR_DIM_FREQUENCY && !*bare && !mk.radians)
		v *= 2 * M_PI; /* Hz and 1/s count cycles */
	if (!isfinite(v))
		return VR_UNITS_NOT_FINITE;
	*out = v;
	return VR_UNITS_OK;
}

/* A power in text beyond +-99 ("m^4294967296", "s-1000"): udunits2 reads
 * an exponent into an int and wraps, so "kg m^4294967296" would be a mass.
 * A power is the digits after '^', or after a letter (its sign between). */
static bool power_too_large(const char *text)
{
	char *unit;
	strtod(text, &unit); /* the number's own exponent ("1e300") is not a power */
	text = unit;
	for (const char *p = text; *p; p++) {
		if (!(*p >= '0' && *p <= '9'))
			continue;
		const char *q = p;
		while (q > text && (q[-1] == '-' || q[-1] == '+'))
			q--;
		bool power =
			q > text && (q[-1] == '^' || (q[-1] >= 'A' && q[-1] <= 'Z') || (q[-1] >= 'a' && q[-1] <= 'z'));
		size_t len = strspn(p, "0123456789");
		if (power && (len > 2 && strspn(p, "0") < len - 2))
			return true;
		p += len - 1;
	}
	return false;
}

/* "0 N s/m": udunits2 refuses to scale a unit by zero, so a zero is read
 * as the unit alone, then taken as zero of it. */
static const char *zero_of(const char *text)
{
	char *end;
	double v = strtod(text, &end);
	return end != text && v == 0 && (*end == ' ' || *end == '\t') && end[strspn(end, " \t")] ? end : NULL;
}

enum vr_units_why vr_units_value(struct vr_units **u, const char *text, enum vr_dim dim, double *out,
				 const char **given, bool *bare)
{
	*given = NULL;
	if (power_too_large(text))
		return VR_UNITS_POWER;
	const char *unit = zero_of(text);
	pthread_mutex_lock(&lock);
	enum vr_units_why w = open_system(u);
	ut_unit *p = NULL;
	if (!w && !(p = ut_parse((*u)->sys, unit ? unit + strspn(unit, " \t") : text, UT_UTF8)))
		w = VR_UNITS_SYNTAX;
	if (!w)
		w = convert(*u, p, dim, out, given, bare);
	if (!w && unit)
		*out = 0;
	ut_free(p);
	pthread_mutex_unlock(&lock);
	return w;
}

enum vr_units_why vr_units_display(struct vr_units **u, const char *name, enum vr_dim dim, struct vr_show *show,
				   const char **given)
{
	double per = 0;
	bool bare;
	enum vr_units_why w = vr_units_value(u, name, dim, &per, given, &bare);
	if (w)
		return w;
	if (bare || !(per > 0))
		return VR_UNITS_SYNTAX;
	show->prefixed = false;
	show->scale = 1 / per; /* one display unit is per SI units */
	snprintf(show->symbol, sizeof show->symbol, "%s", name);
	return VR_UNITS_OK;
}
