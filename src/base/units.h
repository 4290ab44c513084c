/* units — the physical quantities a case deals in: what each is called and
 * its SI unit, values written with a unit (read and converted by udunits2;
 * nothing here parses a unit by hand), and the units a report prints in.
 *
 * Every number inside vibreport is SI.  A case-file value may carry a unit
 * ("1 kip s2/in", "2e5 N/m", "3000/9.81 kg"); it must have the dimension the
 * key and its DOF's kind ask for, and is converted once, when read.  The
 * display units (the case's units: block) are resolved once, into a scale
 * and a symbol per quantity, so drawing never calls udunits2.  The unit
 * database is loaded on first use only: a case of bare numbers never pays
 * for reading it.
 */
#ifndef VR_UNITS_H
#define VR_UNITS_H

#include <stdbool.h>
#include <stddef.h>

/* What a value measures.  A rotation's quantities are listed with their
 * translational twins (vr_units_of_kind maps one to the other); the three
 * couplings are matrix entries between a translation and a rotation. */
enum vr_dim {
	VR_DIM_NONE, /* a pure number */
	VR_DIM_LENGTH,
	VR_DIM_ANGLE,
	VR_DIM_MASS,
	VR_DIM_INERTIA,
	VR_DIM_FORCE,
	VR_DIM_TORQUE,
	VR_DIM_STIFFNESS,
	VR_DIM_RSTIFFNESS,
	VR_DIM_DAMPING,
	VR_DIM_RDAMPING,
	VR_DIM_VELOCITY,
	VR_DIM_AVELOCITY,
	VR_DIM_ACCEL,
	VR_DIM_AACCEL,
	VR_DIM_TIME,
	VR_DIM_FREQUENCY, /* an angular frequency or speed, rad/s; Hz counts cycles */
	VR_DIM_UNBALANCE, /* m e, kg m */
	VR_DIM_MCOUPLE,	  /* mass matrix, translation-rotation: kg m */
	VR_DIM_KCOUPLE,	  /* stiffness, translation-rotation: N/rad */
	VR_DIM_CCOUPLE,	  /* damping, translation-rotation: N s/rad */
	VR_DIM_COUNT
};

/* A DOF's kind: what its coordinate measures. */
enum vr_kind { VR_TRANSLATION, VR_ROTATION };

/* The quantity of a translation's dim at a DOF of kind k (a rotation's
 * length is an angle, its mass an inertia, ...); dims without a twin are
 * returned as given. */
enum vr_dim vr_units_of_kind(enum vr_dim dim, enum vr_kind k);

/* A matrix entry's dim between DOFs of kinds a and b, for base = mass,
 * stiffness or damping. */
enum vr_dim vr_units_matrix_dim(enum vr_dim base, enum vr_kind a, enum vr_kind b);

/* "a stiffness", and its SI symbol as printed ("N/m"; "kg·m²"). */
const char *vr_units_name(enum vr_dim dim);
const char *vr_units_si(enum vr_dim dim);

/* How one quantity is printed: SI with a prefix chosen by magnitude
 * (prefixed), or a fixed unit of the case's units: block. */
#define VR_UNIT_NAME 200 /* bytes of a display unit's name, its terminator included */

struct vr_show {
	bool prefixed;
	double scale;		   /* printed number = SI value * scale (not prefixed) */
	char symbol[VR_UNIT_NAME]; /* as printed, never cut: longer names are refused or stay SI */
};

/* The display units of every dim; SI with prefixes for lengths and
 * angles, plain SI for the rest, unless the case says otherwise. */
struct vr_units_shown {
	struct vr_show dim[VR_DIM_COUNT];
	bool custom; /* a units: block changed something */
};
void vr_units_shown_si(struct vr_units_shown *u);

/* The multiplier and unit text for values of dim up to maxabs (SI):
 * "µm" and 1e6, or "in" and 39.37; unit gets at most size bytes.  u NULL:
 * SI. */
double vr_units_pick(const struct vr_units_shown *u, enum vr_dim dim, double maxabs, char *unit, size_t size);

/* dim's unit without an SI prefix, for products and quotients of units
 * (a receptance, a derivative, a mass-normalised shape): the case's unit
 * and its scale (display units per SI unit), or the SI unit and 1 where
 * the default would prefix it (u NULL: SI). */
double vr_units_plain(const struct vr_units_shown *u, enum vr_dim dim, const char **symbol);

/* The same for k values of different dims sharing one scale (an axis, a
 * column): one dim as above; mixed ones (lengths and angles) in SI with
 * one prefix, every symbol named: "mm, mrad". */
double vr_units_pick_mixed(const struct vr_units_shown *u, const enum vr_dim *dims, size_t k, double maxabs, char *unit,
			   size_t size);

/* The unit of values of dim d among them, on that shared scale: "mm" or
 * "mrad". */
void vr_units_member(const struct vr_units_shown *u, const enum vr_dim *dims, size_t k, enum vr_dim d, double maxabs,
		     char *unit, size_t size);

/* One value with its unit, sig significant digits: "12.35 µm", "0.02354 in". */
void vr_units_text(const struct vr_units_shown *u, enum vr_dim dim, double v, int sig, char *buf, size_t size);

/* The unit system: created on first use, freed by its owner. */
struct vr_units;
void vr_units_free(struct vr_units *u);

/* Why a text did not give a value (the number's reader words it). */
enum vr_units_why {
	VR_UNITS_OK,
	VR_UNITS_NODB, /* the udunits2 database could not be read */
	VR_UNITS_NOMEM,
	VR_UNITS_SYNTAX,     /* not a unit expression udunits2 knows */
	VR_UNITS_DIMENSION,  /* a unit of another quantity: *given names it */
	VR_UNITS_OFFSET,     /* an affine unit such as degC */
	VR_UNITS_NOT_FINITE, /* the converted value overflows */
	VR_UNITS_POWER,	     /* a power beyond +-99, which udunits2 would wrap */
};

/* text as a value of dim in SI, into *out: a number times a unit
 * expression ("2e5 N/m"), or a bare expression ("3000/9.81"; *bare is then
 * true and *out the number, which the key's own unit measures).  On
 * VR_UNITS_DIMENSION *given is the name of what the text measures, or
 * NULL when it is none of the known ones.  *u is created if NULL. */
enum vr_units_why vr_units_value(struct vr_units **u, const char *text, enum vr_dim dim, double *out,
				 const char **given, bool *bare);

/* The display unit name for dim (any udunits2 name of that dimension)
 * into *show. */
enum vr_units_why vr_units_display(struct vr_units **u, const char *name, enum vr_dim dim, struct vr_show *show,
				   const char **given);

#endif
