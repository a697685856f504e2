/*
** accumulator.c -- the gas-charged accumulator's parameter table and laws
** (see accumulator.h for the equations and their derivation).
**
** Chosen values, and why:
**  - polytropic_index 1.4: the ratio of specific heats of nitrogen, a
**    diatomic gas (7/5).  The nitrogen of a bladder accumulator exchanges
**    heat with its shell with a thermal time constant of the order of
**    seconds; an EHA step or a load cycle compresses it much faster than
**    that, so the compression is close to adiabatic.  A slow process (a
**    leak filling it over minutes, a long hold) is closer to isothermal,
**    n = 1.  Accepted 1 .. 1.67: from isothermal to 5/3, the adiabatic
**    index of a monatomic ideal gas, the largest of any ideal gas.
**  - no defaults for precharge_pressure, gas_volume and pressure: they size
**    the accumulator and its operating point; no source ehalab uses gives
**    them, and no value would be right for more than one design.
** Ambient pressure is not a parameter: the fluid owns it (`ambient`) and
** every function takes it as p_amb.
*/
#include "model/accumulator.h"

#include <math.h>

static int accumulator_check(void *obj, eha_err *err)
{
	eha_accumulator *a = obj;
	if (!(a->pressure >= a->precharge_pressure))
		return eha_err_set(err, "accumulator: parameter 'pressure' = %g Pa is out of range (accepted: >= "
		                   "precharge_pressure = %g Pa: liquid is stored only above the precharge)",
		                   a->pressure, a->precharge_pressure);
	return 0;
}

static const eha_param accumulator_params[] = {
	{ "precharge_pressure", &EHA_DIM_PRESSURE, offsetof(eha_accumulator, precharge_pressure), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "nitrogen precharge with no liquid in the accumulator, gauge" },
	{ "gas_volume", &EHA_DIM_VOLUME, offsetof(eha_accumulator, gas_volume), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3", "gas volume at precharge: the accumulator's nominal size" },
	{ "polytropic_index", &EHA_DIM_NONE, offsetof(eha_accumulator, polytropic_index), 1.4, 1.0, 1.67,
	  0, "", "polytropic index n of p V^n = const (1.4: adiabatic nitrogen; 1: isothermal)" },
	{ "pressure", &EHA_DIM_PRESSURE, offsetof(eha_accumulator, pressure), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "filling pressure at the start of a run, gauge (at least precharge_pressure)" },
};

const eha_component_desc eha_accumulator_desc = {
	.name = "accumulator",
	.family = "accumulator",
	.doc = "gas-charged accumulator (polytropic nitrogen) as the boost source of a closed circuit",
	.params = accumulator_params,
	.nparams = EHA_NPARAMS(accumulator_params),
	.size = sizeof(eha_accumulator),
	.check = accumulator_check,
	.ops = NULL,
};

/* the largest liquid volume the gas floor allows, m^3 */
static double v_max(const eha_accumulator *a)
{
	return a->gas_volume * (1.0 - EHA_ACCUMULATOR_GAS_FLOOR);
}

double eha_accumulator_volume(const eha_accumulator *a, double p_amb, double p)
{
	if (!(p > a->precharge_pressure))
		return 0.0;
	double P0 = a->precharge_pressure + p_amb, P = p + p_amb;
	/* V0 (1 - (P0/P)^(1/n)) = -V0 expm1(ln(P0/P)/n): no cancellation just above p0 */
	return -a->gas_volume * expm1(log(P0 / P) / a->polytropic_index);
}

double eha_accumulator_pressure(const eha_accumulator *a, double p_amb, double v_liquid,
                                eha_accumulator_state *state)
{
	eha_accumulator_state s = EHA_ACCUMULATOR_CHARGED;
	double p;
	if (v_liquid <= 0.0) {
		s = EHA_ACCUMULATOR_EMPTY;
		p = a->precharge_pressure;
	} else {
		double V0 = a->gas_volume, vmax = v_max(a);
		if (v_liquid > vmax) {
			s = EHA_ACCUMULATOR_FULL;
			v_liquid = vmax;
		}
		double P0 = a->precharge_pressure + p_amb;
		p = P0 * pow(V0 / (V0 - v_liquid), a->polytropic_index) - p_amb;
	}
	if (state)
		*state = s;
	return p;
}

double eha_accumulator_compliance(const eha_accumulator *a, double p_amb, double p)
{
	if (p < a->precharge_pressure)
		return 0.0;
	double n = a->polytropic_index, P0 = a->precharge_pressure + p_amb, P = p + p_amb;
	double vg = a->gas_volume * pow(P0 / P, 1.0 / n);
	return vg / (n * P);
}

/* G(v): the integral of (P - p_a) from the empty state to v (accumulator.h (6), (7)) */
static double energy_from_empty(const eha_accumulator *a, double p_amb, double v)
{
	if (v <= 0.0)
		return a->precharge_pressure * v;
	double vmax = v_max(a), extra = 0.0;
	if (v > vmax) {
		extra = eha_accumulator_pressure(a, p_amb, vmax, NULL) * (v - vmax);
		v = vmax;
	}
	double V0 = a->gas_volume, n = a->polytropic_index, P0 = a->precharge_pressure + p_amb;
	double x = -log1p(-v / V0);              /* ln(V0 / V_g) >= 0 */
	double gas = n == 1.0 ? P0 * V0 * x : P0 * V0 * expm1((n - 1.0) * x) / (n - 1.0);
	return gas - p_amb * v + extra;
}

double eha_accumulator_energy(const eha_accumulator *a, double p_amb, double v_liquid)
{
	return energy_from_empty(a, p_amb, v_liquid)
	     - energy_from_empty(a, p_amb, eha_accumulator_start_volume(a, p_amb));
}

double eha_accumulator_start_volume(const eha_accumulator *a, double p_amb)
{
	return eha_accumulator_volume(a, p_amb, a->pressure);
}
