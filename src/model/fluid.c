/*
** fluid.c -- fluid parameters and the viscosity-temperature model.
**
** "fluid" defaults: the EHA study's Table 3 bulk modulus (1.3e9 Pa,
** effective value with entrained air and hose compliance) and 850 kg/m^3, a
** typical density of aviation mineral oil (MIL-PRF-5606).
**
** "fluid.viscosity": default table Yang 2024 Table 22 (its ref. [49]).  The
** ratio of its two columns is 840 kg/m^3 within 0.8 % (Yang's density,
** Table 1), so the columns agree with each other and both are kept as
** printed.
**
** Interpolation: ln(viscosity) linear in T.  Mineral-oil viscosity falls
** roughly exponentially with temperature (Reynolds' law mu = mu0 exp(-a (T -
** T0)), locally), so between two points log-linear interpolation is exact for
** that law, monotone, and hits every table point.  Linear interpolation of
** mu itself would overestimate badly on the cold end (between -55 and -40
** degC the midpoint would be 0.845 instead of about 0.67 Pa s).  At 30 degC
** log-linear gives 17.70 mm^2/s; the ASTM D341 (Walther) fit through the
** 20 and 40 degC points gives 17.48 mm^2/s: 1.2 % apart, well inside the
** spread between oil batches.
**
** Default temperature 40 degC: the reference temperature at which Yang
** Table 1 quotes the oil (13.928 mm^2/s @ 40 degC) and at which Table 2's
** 0.012 N s/m^2 (rounded 0.0117) holds.
*/
#include "model/fluid.h"

#include <math.h>
#include <stdio.h>

static const eha_param fluid_params[] = {
	{ "bulk_modulus", &EHA_DIM_PRESSURE, offsetof(eha_fluid, bulk_modulus), 1.3e9, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "effective bulk modulus" },
	{ "density", &EHA_DIM_DENSITY, offsetof(eha_fluid, density), 850.0, 0, INFINITY,
	  EHA_P_LO_OPEN, "kg/m^3", "density" },
	/* standard sea-level atmosphere */
	{ "ambient_pressure", &EHA_DIM_PRESSURE, offsetof(eha_fluid, ambient), 101325.0, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "absolute pressure the gauge pressures are measured from" },
	/* mineral (MIL-PRF-5606/83282) and phosphate-ester aircraft fluids have
	   vapour pressures of order 0.1-1 kPa at 40 degC: 1 kPa, the upper end;
	   the floor's place, not the results, depends on it */
	{ "vapour_pressure", &EHA_DIM_PRESSURE, offsetof(eha_fluid, vapour), 1000.0, 0, INFINITY,
	  0, "Pa", "absolute vapour pressure: no volume falls to it (cavitation floor)" },
	/* oil saturated with air at the ambient pressure releases it below that */
	{ "gas_release_pressure", &EHA_DIM_PRESSURE, offsetof(eha_fluid, gas_release), 101325.0, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "absolute pressure below which dissolved air comes out of solution" },
	/* the Bunsen coefficient of air in mineral oil is about 0.09; within a
	   transient of milliseconds to seconds only part of it is released:
	   0.01, a ninth of it */
	{ "gas_fraction", &EHA_DIM_NONE, offsetof(eha_fluid, gas_fraction), 0.01, 0, 1,
	  EHA_P_LO_OPEN, "", "free gas per liquid volume released on the way to the vapour pressure" },
};

static int fluid_check(void *obj, eha_err *err)
{
	const eha_fluid *f = obj;
	if (!(f->vapour < f->gas_release))
		return eha_err_set(err, "fluid: 'vapour_pressure' = %g Pa must be below 'gas_release_pressure' = %g Pa "
		                   "(both absolute)", f->vapour, f->gas_release);
	return 0;
}

const eha_component_desc eha_fluid_desc = {
	.name = "fluid",
	.family = "fluid",
	.doc = "hydraulic oil: bulk modulus, density, viscosity at temperature, cavitation and gas release",
	.params = fluid_params,
	.nparams = EHA_NPARAMS(fluid_params),
	.size = sizeof(eha_fluid),
	.check = fluid_check,
	.more = &eha_viscosity_desc,
};

/* ------------------------------------------------------ Yang Table 22 */

#define C2K(c) ((c) + 273.15)   /* the same sum the units parser forms for "x degC" */

const double eha_yang_t22_temp[EHA_YANG_T22_N] = {
	C2K(-55.0), C2K(-40.0), C2K(-20.0), C2K(0.0), C2K(20.0),
	C2K(40.0), C2K(60.0), C2K(80.0), C2K(100.0), C2K(135.0),
};
/* Table 22, column 2: kinematic viscosity, mm^2/s -> m^2/s */
const double eha_yang_t22_kin[EHA_YANG_T22_N] = {
	1621.993e-6, 390.924e-6, 111.064e-6, 42.734e-6, 22.482e-6,
	13.928e-6, 9.683e-6, 7.088e-6, 5.579e-6, 4.027e-6,
};
/* Table 22, column 3: dynamic viscosity, N s/m^2 = Pa s */
const double eha_yang_t22_dyn[EHA_YANG_T22_N] = {
	1.362, 0.328, 0.0933, 0.0359, 0.0189,
	0.0117, 0.0081, 0.0060, 0.0047, 0.0034,
};

static const eha_param visc_params[] = {
	{ "temperature", &EHA_DIM_TEMPERATURE, offsetof(eha_viscosity, temperature), C2K(40.0), 0, INFINITY,
	  EHA_P_LO_OPEN, "K", "oil temperature of the run (\"40 degC\"); must lie inside the viscosity table" },
	{ "viscosity", &EHA_DIM_VISCOSITY_DYN, offsetof(eha_viscosity, viscosity), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "Pa s", "constant dynamic viscosity instead of the table" },
	{ "kinematic_viscosity", &EHA_DIM_VISCOSITY_KIN, offsetof(eha_viscosity, kinematic), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^2/s", "constant kinematic viscosity instead of the table (\"13.928 cSt\")" },
};

static int visc_check(void *obj, eha_err *err);

const eha_component_desc eha_viscosity_desc = {
	.name = "fluid.viscosity",
	.params = visc_params,
	.nparams = EHA_NPARAMS(visc_params),
	.size = sizeof(eha_viscosity),
	.check = visc_check,
};

void eha_viscosity_init(eha_viscosity *v)
{
	eha_params_defaults(&eha_viscosity_desc, v);
	v->table = (eha_table1){ 0, NULL, NULL };
}

static int has_constant(const eha_viscosity *v)
{
	return !isnan(v->viscosity) || !isnan(v->kinematic);
}

/* the temperature axis in use and its length */
static const double *axis(const eha_viscosity *v, int *n)
{
	if (v->table.n > 0) {
		*n = v->table.n;
		return v->table.x;
	}
	*n = EHA_YANG_T22_N;
	return eha_yang_t22_temp;
}

void eha_viscosity_range(const eha_viscosity *v, double *t_lo, double *t_hi)
{
	if (has_constant(v)) {
		*t_lo = -INFINITY;
		*t_hi = INFINITY;
		return;
	}
	int n;
	const double *x = axis(v, &n);
	*t_lo = x[0];
	*t_hi = x[n - 1];
}

int eha_viscosity_check_temperature(const eha_viscosity *v, double T, eha_err *err)
{
	double lo, hi;
	if (!isfinite(T))
		return eha_err_set(err, "fluid: parameter 'temperature' = %g must be a finite number (in K)", T);
	eha_viscosity_range(v, &lo, &hi);
	if (T >= lo && T <= hi)
		return 0;
	return eha_err_set(err, "fluid: parameter 'temperature' = %g degC (%g K) is outside the viscosity %s "
	                   "(accepted: %g .. %g degC = %g .. %g K); extend the table or give a constant viscosity",
	                   T - 273.15, T, v->table.n > 0 ? "table given" : "table (Yang 2024 Table 22)",
	                   lo - 273.15, hi - 273.15, lo, hi);
}

static int visc_check(void *obj, eha_err *err)
{
	eha_viscosity *v = obj;
	if (!isnan(v->viscosity) && !isnan(v->kinematic))
		return eha_err_set(err, "fluid: give 'viscosity' (dynamic) or 'kinematic_viscosity', not both");
	if (v->table.n != 0) {
		if (has_constant(v))
			return eha_err_set(err, "fluid: give a constant viscosity or a table, not both");
		if (eha_table1_check("fluid viscosity_table", &v->table, err) < 0)
			return -1;
		if (!(v->table.x[0] > 0.0))
			return eha_err_set(err, "fluid: table temperature %g K is not above absolute zero "
			                   "(the table is in K: \"40 degC\" = 313.15 K)", v->table.x[0]);
		for (int i = 0; i < v->table.n; i++)
			if (!(v->table.y[i] > 0.0))
				return eha_err_set(err, "fluid: table viscosity at %g K is %g Pa s, must be > 0 Pa s",
				                   v->table.x[i], v->table.y[i]);
	}
	return eha_viscosity_check_temperature(v, v->temperature, err);
}

/* ln-linear interpolation of y over x at t (x[0] <= t <= x[n-1]) */
static double loglin(const double *x, const double *y, int n, double t)
{
	int lo = 0, hi = n - 1;
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (x[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	double s = (t - x[lo]) / (x[hi] - x[lo]);
	if (s <= 0.0)
		return y[lo];
	if (s >= 1.0)
		return y[hi];
	return exp((1.0 - s) * log(y[lo]) + s * log(y[hi]));
}

double eha_viscosity_eval(const eha_viscosity *v, double T, double density, double *nu)
{
	double mu, kin;
	if (!isnan(v->viscosity)) {
		mu = v->viscosity;
		kin = mu / density;
	} else if (!isnan(v->kinematic)) {
		kin = v->kinematic;
		mu = kin * density;
	} else {
		int n;
		const double *x = axis(v, &n);
		if (!(T >= x[0] && T <= x[n - 1])) {
			mu = kin = NAN;
		} else if (v->table.n > 0) {
			mu = loglin(x, v->table.y, n, T);
			kin = mu / density;
		} else {
			mu = loglin(x, eha_yang_t22_dyn, n, T);
			kin = loglin(x, eha_yang_t22_kin, n, T);
		}
	}
	if (nu)
		*nu = kin;
	return mu;
}
