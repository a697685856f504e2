/*
** units.h -- physical quantities written as text ("28 MPa", "2.1 mL/rev",
** "6000 rpm") turned into SI numbers with a dimension.  Everything inside
** ehalab is SI; this is the only place where units are spelt.
**
** Grammar: a number (C strtod syntax, always with a '.' whatever the
** locale) then optional whitespace then a unit
** expression; a bare number is SI.  A unit expression is factors joined by
** '*', '.', a middle dot or whitespace, with at most one '/' after which
** everything is in the denominator (or one parenthesised group:
** "m^5/(N*s)").  A factor is a unit symbol with an optional integer exponent:
** m2, m^2, s^-1, s-1, cm³.  Angles are dimensionless (rad = 1, rev = 2 pi,
** deg = pi/180).  degC / °C are accepted only as the whole unit of the text.
*/
#ifndef EHA_UNITS_H
#define EHA_UNITS_H

#include <stddef.h>

#include "core/err.h"

/* exponents of the SI base units */
typedef struct eha_dim {
	signed char m, kg, s, A, K;
} eha_dim;

extern const eha_dim EHA_DIM_NONE, EHA_DIM_LENGTH, EHA_DIM_AREA, EHA_DIM_VOLUME,
	EHA_DIM_MASS, EHA_DIM_TIME,
	EHA_DIM_FREQ,		/* 1/s, also rad/s */
	EHA_DIM_VELOCITY, EHA_DIM_ACCEL, EHA_DIM_FORCE, EHA_DIM_PRESSURE,
	EHA_DIM_FLOW,		/* m^3/s */
	EHA_DIM_POWER, EHA_DIM_ENERGY,
	EHA_DIM_TORQUE,		/* N m, same as energy */
	EHA_DIM_STIFFNESS,	/* N/m */
	EHA_DIM_DAMPING,	/* N s/m */
	EHA_DIM_LEAK,		/* m^3/(s Pa) = m^5/(N s) */
	EHA_DIM_DISPLACEMENT,	/* m^3 per rad = m^3 */
	EHA_DIM_DENSITY,
	EHA_DIM_VISCOSITY_DYN,	/* Pa s */
	EHA_DIM_VISCOSITY_KIN,	/* m^2/s */
	EHA_DIM_VOLTAGE, EHA_DIM_CURRENT, EHA_DIM_RESISTANCE, EHA_DIM_INDUCTANCE,
	EHA_DIM_FLUX,		/* Wb = V s = N m/A (torque and back-EMF constants) */
	EHA_DIM_TEMPERATURE,
	EHA_DIM_INERTIA,	/* kg m^2 */
	EHA_DIM_ROT_DAMPING,	/* N m s */
	EHA_DIM_FLOW_GAIN;	/* m^2/s: flow per metre of error */

typedef struct eha_quantity {
	double value;	/* in SI */
	eha_dim dim;
	int has_hz;	/* the unit contained Hz (callers may refuse it for rad/s) */
	int has_angle;	/* the unit contained an angle: rad, rev, deg or rpm */
	int bare;	/* a number without a unit: SI in whatever dimension is expected */
} eha_quantity;

/* Parse text into q.  0 on success, -1 with a message in err. */
int eha_units_parse(const char *text, eha_quantity *q, eha_err *err);

/*
** Parse and check the dimension.  A bare number ("50") is SI, like a Lua
** number: it is taken in the expected dimension.  On a mismatch the message says what was
** given and what is expected, e.g. "'5 m' is a length (m), expected a
** pressure (Pa)".  The caller prefixes the parameter name.
*/
int eha_units_convert(const char *text, eha_dim expected, double *si, eha_err *err);

int eha_dim_eq(eha_dim a, eha_dim b);

/* SI expression of d: a named unit for the common dimensions ("Pa", "N",
   "m^3/s", "m^3/(Pa s)"), else base units ("kg m^2/(s^2 A)"); "1" for none. */
void eha_dim_format(eha_dim d, char *buf, size_t n);

/* "pressure", "length", "energy or torque", ... or NULL when unnamed. */
const char *eha_dim_name(eha_dim d);

#endif
