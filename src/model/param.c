/*
** param.c -- defaults, lookup, range checks and suggestions over the
** parameter descriptor tables of param.h.
*/
#include "model/param.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void eha_params_defaults(const eha_component_desc *d, void *obj)
{
	for (int i = 0; i < d->nparams; i++) {
		const eha_param *p = &d->params[i];
		*eha_param_ptr(obj, p) = (p->flags & (EHA_P_REQUIRED | EHA_P_OPTIONAL)) ? NAN : p->def;
	}
}

const eha_param *eha_param_find(const eha_component_desc *d, const char *name)
{
	for (int i = 0; i < d->nparams; i++)
		if (strcmp(d->params[i].name, name) == 0)
			return &d->params[i];
	return NULL;
}

const char *eha_param_suggest(const eha_component_desc *d, const char *name)
{
	eha_suggest s;
	eha_suggest_init(&s, name);
	for (int i = 0; i < d->nparams; i++)
		eha_suggest_add(&s, d->params[i].name);
	const char *best = eha_suggest_best(&s);
	const eha_param *p = best ? eha_param_find(d, best) : NULL;
	return p ? p->name : NULL;        /* the descriptor's own string, not the copy */
}

void eha_param_range_text(const eha_param *p, char *buf, size_t n)
{
	const char *u = p->unit && p->unit[0] ? p->unit : "";
	const char *sp = u[0] ? " " : "";
	if (isinf(p->lo) && isinf(p->hi))
		snprintf(buf, n, "any finite value");
	else if (isinf(p->hi))
		snprintf(buf, n, "%s %g%s%s", (p->flags & EHA_P_LO_OPEN) ? ">" : ">=", p->lo, sp, u);
	else if (isinf(p->lo))
		snprintf(buf, n, "%s %g%s%s", (p->flags & EHA_P_HI_OPEN) ? "<" : "<=", p->hi, sp, u);
	else if (!(p->flags & (EHA_P_LO_OPEN | EHA_P_HI_OPEN)))
		snprintf(buf, n, "%g .. %g%s%s", p->lo, p->hi, sp, u);
	else   /* an open end: spelt out, "0 .. 1" would read as closed */
		snprintf(buf, n, "%s %g and %s %g%s%s", (p->flags & EHA_P_LO_OPEN) ? ">" : ">=", p->lo,
		         (p->flags & EHA_P_HI_OPEN) ? "<" : "<=", p->hi, sp, u);
}

int eha_param_check_value(const eha_component_desc *d, const eha_param *p, double v, eha_err *err)
{
	char range[96];
	const char *u = p->unit && p->unit[0] ? p->unit : "";
	if (!isfinite(v))
		return eha_err_set(err, "%s: parameter '%s' = %g must be a finite number (%s%s%s)",
		                   d->name, p->name, v, u[0] ? "in " : "", u, u[0] ? "" : "dimensionless");
	/* below DBL_MIN a double has lost precision: 5e-324 is an underflow or a
	   typo, never a physical value, and would divide to inf in the model */
	if (fpclassify(v) == FP_SUBNORMAL)
		return eha_err_set(err, "%s: parameter '%s' = %g%s%s is subnormal (below 2.2e-308): no physical value; "
		                   "check the number and its unit", d->name, p->name, v, u[0] ? " " : "", u);
	if ((p->flags & EHA_P_INTEGER) && v != floor(v)) {
		eha_param_range_text(p, range, sizeof range);
		return eha_err_set(err, "%s: parameter '%s' = %.17g must be an integer (a count; accepted: %s)",
		                   d->name, p->name, v, range);
	}
	int lo_ok = (p->flags & EHA_P_LO_OPEN) ? v > p->lo : v >= p->lo;
	int hi_ok = (p->flags & EHA_P_HI_OPEN) ? v < p->hi : v <= p->hi;
	if (lo_ok && hi_ok)
		return 0;
	eha_param_range_text(p, range, sizeof range);
	return eha_err_set(err, "%s: parameter '%s' = %g%s%s is out of range (accepted: %s)",
	                   d->name, p->name, v, u[0] ? " " : "", u, range);
}

int eha_params_check(const eha_component_desc *d, void *obj, eha_err *err)
{
	for (int i = 0; i < d->nparams; i++) {
		const eha_param *p = &d->params[i];
		double v = *eha_param_ptr(obj, p);
		if (isnan(v) && (p->flags & EHA_P_OPTIONAL))
			continue;
		if (isnan(v) && (p->flags & EHA_P_REQUIRED))
			return eha_err_set(err, "%s: parameter '%s' is required (%s%s)", d->name, p->name,
			                   p->unit && p->unit[0] ? "in " : "", p->unit && p->unit[0] ? p->unit : "dimensionless");
		if (eha_param_check_value(d, p, v, err) < 0)
			return -1;
	}
	return d->check ? d->check(obj, err) : 0;
}

/* ------------------------------------------------------------ plausibility */

/*
** Generic plausible magnitudes by dimension, for every parameter without a
** row of its own below.  They are wide -- several decades around anything an
** actuator, its test rig or a lab model has -- so that they flag only values
** that no engineering unit slip short of a typo makes (1e-300, 1e300), never
** a small or large but real design.  Zero is left to the accepted range (it
** means "none": no leakage, no spring).
*/
static const struct {
	const eha_dim *dim;
	double lo, hi;
	const char *why;
} generic[] = {
	{ &EHA_DIM_LENGTH, 1e-9, 1e4, "from a nanometre gap to a 10 km line" },
	{ &EHA_DIM_AREA, 1e-14, 1e2, "from a micrometre orifice to a 100 m^2 piston" },
	{ &EHA_DIM_VOLUME, 1e-15, 1e3, "from a sub-mm^3 pocket or a displacement per radian to a 1000 m^3 tank" },
	{ &EHA_DIM_MASS, 1e-6, 1e7, "from a milligram spool to a 10 000 t test mass" },
	{ &EHA_DIM_TIME, 1e-10, 1e7, "from a switching transient to about a hundred days" },
	{ &EHA_DIM_FREQ, 1e-6, 1e8, "up to switching frequencies and motor speeds far beyond any machine" },
	{ &EHA_DIM_VELOCITY, 1e-10, 1e3, "below the speed of sound in oil, some 1400 m/s" },
	{ &EHA_DIM_ACCEL, 1e-9, 1e7, "up to a million g" },
	{ &EHA_DIM_FORCE, 1e-6, 1e9, "up to a million kN, beyond any press" },
	{ &EHA_DIM_PRESSURE, 1e-3, 1e12, "from a millipascal to beyond the modulus of steel (2e11 Pa)" },
	{ &EHA_DIM_FLOW, 1e-15, 10, "up to 10 m^3/s, a river's flow" },
	{ &EHA_DIM_POWER, 1e-9, 1e9, "up to a gigawatt" },
	{ &EHA_DIM_ENERGY, 1e-12, 1e10, "torques and energies up to 10 GJ" },
	{ &EHA_DIM_STIFFNESS, 1e-6, 1e13, "beyond a steel bar's axial stiffness" },
	{ &EHA_DIM_DAMPING, 1e-9, 1e10, "viscous coefficients of any hydraulic or structural damper" },
	{ &EHA_DIM_LEAK, 1e-25, 1e-4, "leakage coefficients, a sealed gap to an open port" },
	{ &EHA_DIM_DENSITY, 1e-3, 3e4, "from a rarefied gas to beyond osmium (22 590 kg/m^3)" },
	{ &EHA_DIM_VISCOSITY_DYN, 1e-7, 1e4, "from a gas to a bitumen" },
	{ &EHA_DIM_VISCOSITY_KIN, 1e-12, 1e3, "kinematic viscosities and flow gains" },
	{ &EHA_DIM_VOLTAGE, 1e-9, 1e6, "up to a megavolt" },
	{ &EHA_DIM_CURRENT, 1e-9, 1e6, "up to a megaampere" },
	{ &EHA_DIM_RESISTANCE, 1e-9, 1e9, "any winding, switch or shunt" },
	{ &EHA_DIM_INDUCTANCE, 1e-12, 1e3, "any winding" },
	{ &EHA_DIM_FLUX, 1e-9, 1e3, "motor constants and flux linkages" },
	{ &EHA_DIM_TEMPERATURE, 1, 1e4, "kelvin: above absolute zero, below a plasma" },
	{ &EHA_DIM_INERTIA, 1e-12, 1e6, "from a micro-motor's rotor to a flywheel" },
	{ &EHA_DIM_ROT_DAMPING, 1e-12, 1e6, "rotary viscous coefficients" },
	{ &EHA_DIM_NONE, 1e-15, 1e15, "dimensionless numbers: gains, ratios, counts" },
};

/*
** Parameters with a range of their own: the ones whose physics bounds them
** much more tightly than their dimension does, and where a unit slip (MPa
** for GPa, mm for m, g/cm^3 read as kg/m^3) still lands inside the generic
** range.  kind matches a component name or its prefix before '.' or ' '
** ("fluid" is also the fluid's viscosity part).
*/
static const struct {
	const char *kind, *param;
	double lo, hi;
	const char *why;
} rows[] = {
	{ "fluid", "bulk_modulus", 1e8, 3e9,
	  "hydraulic fluids: some 0.1 GPa with entrained air to 2.5 GPa for water and stiff oils" },
	{ "fluid", "density", 500, 2500, "hydraulic liquids: mineral and synthetic oils, esters, water glycols, 800 .. 1100 kg/m^3" },
	{ "fluid", "temperature", 180, 600, "oil temperatures: -90 degC to beyond the flash point of any hydraulic fluid" },
	{ "fluid", "viscosity", 1e-5, 100, "dynamic viscosities of hydraulic liquids, hot and thin to cold and waxy" },
	{ "fluid", "kinematic_viscosity", 1e-8, 0.1, "0.01 .. 100 000 cSt" },
	{ "fluid", "ambient_pressure", 1e2, 1e7, "atmospheres from 1 hPa (stratosphere) to a pressurised case" },
	{ "cylinder", "stroke", 1e-4, 100, "0.1 mm to 100 m: any hydraulic ram" },
	{ "cylinder", "area", 1e-8, 10, "a 0.1 mm bore to a 3.5 m press ram" },
	{ "cylinder", "area_b", 1e-8, 10, "a 0.1 mm bore to a 3.5 m press ram" },
	{ "load", "mass", 1e-4, 1e7, "from a 0.1 g test mass to a 10 000 t press" },
};
#define NROWS ((int)(sizeof rows / sizeof rows[0]))
#define NGENERIC ((int)(sizeof generic / sizeof generic[0]))

static int kind_matches(const char *name, const char *kind)
{
	size_t n = strlen(kind);
	return strncmp(name, kind, n) == 0 && (name[n] == '\0' || name[n] == '.' || name[n] == ' ');
}

int eha_param_plausible(const eha_component_desc *d, const eha_param *p, eha_plausible *out)
{
	for (int i = 0; i < NROWS; i++)
		if (strcmp(rows[i].param, p->name) == 0 && kind_matches(d->name, rows[i].kind)) {
			*out = (eha_plausible){ rows[i].lo, rows[i].hi, 0, rows[i].why };
			return 1;
		}
	for (int i = 0; i < NGENERIC; i++)
		if (eha_dim_eq(*generic[i].dim, *p->dim)) {
			*out = (eha_plausible){ generic[i].lo, generic[i].hi, 1, generic[i].why };
			return 1;
		}
	/* an unnamed dimension (V/N, rad/(s m), ...): no generic scale to judge by */
	*out = (eha_plausible){ 1e-30, 1e30, 1, "any value a double holds with precision to spare" };
	return 1;
}

int eha_param_implausible(const eha_component_desc *d, const eha_param *p, double v, char *msg, size_t n)
{
	eha_plausible r;
	if (isnan(v) || !eha_param_plausible(d, p, &r))
		return 0;
	double a = r.magnitude ? fabs(v) : v;
	if ((r.magnitude && v == 0.0) || (a >= r.lo && a <= r.hi))
		return 0;
	const char *u = p->unit && p->unit[0] ? p->unit : "";
	snprintf(msg, n, "%s: parameter '%s' = %g%s%s is outside the plausible range %s%g .. %g%s%s (%s); "
	         "check the number and its unit", d->name, p->name, v, u[0] ? " " : "", u,
	         r.magnitude ? "|value| " : "", r.lo, r.hi, u[0] ? " " : "", u, r.why);
	return 1;
}

int eha_plausible_rows(const char **kind, const char **param, int i)
{
	if (i < 0 || i >= NROWS)
		return 0;
	*kind = rows[i].kind;
	*param = rows[i].param;
	return 1;
}
