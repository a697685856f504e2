/*
** supply.c -- reservoir and hydraulic supply parameter tables and laws
** (see supply.h).
**
** Chosen values, and why:
**  - efficiency 0.85, volumetric_efficiency 0.95: Yang 2024 section 4.3
**    sets the EDP to 85 % overall (about 90 % mechanical, 95 % volumetric;
**    the Vickers PV3-240 it cites spans 80-90 %).  The same 0.85 serves the
**    fixed pump of supply.relief (same pump technology, no better figure).
**  - dp_droop 5 % of p_set: an aircraft EDP of a 3000 psi system holds about
**    2850 psi at rated flow and 3000 psi at zero flow; the droop of a
**    pressure compensator is of that order.
**  - relief q_nom = pump_flow: the relief of a fixed-pump supply must pass
**    the whole pump flow when nothing is drawn; p_override 10 % of p_open,
**    the default of valve.relief (a direct-operated relief valve).
**  - standby_power 0: Yang counts no drag at zero flow beyond the leakage.
*/
#include "model/supply.h"

#include <math.h>
#include <string.h>

#include "model/supply_ops.h"

static const eha_param reservoir_params[] = {
	{ "pressure", &EHA_DIM_PRESSURE, offsetof(eha_reservoir, pressure), 0, 0, INFINITY,
	  EHA_P_REQUIRED, "Pa", "reservoir (boost) pressure, gauge" },
};

const eha_component_desc eha_reservoir_desc = {
	.name = "reservoir",
	.family = "reservoir",
	.doc = "pressurised reservoir (boost pressure) of a closed circuit",
	.params = reservoir_params,
	.nparams = EHA_NPARAMS(reservoir_params),
	.size = sizeof(eha_reservoir),
	.check = NULL,
};

/* ------------------------------------------------------------ constant */

static const eha_param constant_params[] = {
	{ "pressure", &EHA_DIM_PRESSURE, offsetof(eha_supply_constant, pressure), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "supply pressure above the reservoir (Yang section 2.1: 28 MPa)" },
};

const eha_component_desc eha_supply_constant_desc = {
	.name = "supply.constant",
	.family = "supply",
	.doc = "hydraulic supply at a constant pressure",
	.params = constant_params,
	.nparams = EHA_NPARAMS(constant_params),
	.size = sizeof(eha_supply_constant),
	.check = NULL,
	.ops = &eha_supply_constant_ops,
};

double eha_supply_constant_power(const eha_supply_constant *s, double q)
{
	return s->pressure * q;
}

/* --------------------------------------------------------- compensated */

static int compensated_check(void *obj, eha_err *err)
{
	eha_supply_compensated *s = obj;
	if (isnan(s->dp_droop))
		s->dp_droop = 0.05 * s->p_set;
	if (!(s->dp_droop < s->p_set))
		return eha_err_set(err, "supply.compensated: parameter 'dp_droop' = %g Pa is out of range (accepted: "
		                   "> 0 .. < p_set = %g Pa: the pump must reach full flow above zero pressure)",
		                   s->dp_droop, s->p_set);
	if (s->efficiency > s->volumetric_efficiency)
		return eha_err_set(err, "supply.compensated: parameter 'efficiency' = %g is out of range (accepted: <= "
		                   "volumetric_efficiency = %g: the overall efficiency includes the volumetric one)",
		                   s->efficiency, s->volumetric_efficiency);
	return 0;
}

static const eha_param compensated_params[] = {
	{ "p_set", &EHA_DIM_PRESSURE, offsetof(eha_supply_compensated, p_set), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "compensator setting: pressure at zero flow (dead head)" },
	{ "q_max", &EHA_DIM_FLOW, offsetof(eha_supply_compensated, q_max), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/s", "full-flow delivery (maximum displacement at the drive speed)" },
	{ "dp_droop", &EHA_DIM_PRESSURE, offsetof(eha_supply_compensated, dp_droop), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "Pa", "pressure fall from zero to full flow (default 5 % of p_set)" },
	{ "efficiency", &EHA_DIM_NONE, offsetof(eha_supply_compensated, efficiency), 0.85, 0, 1,
	  EHA_P_LO_OPEN, "", "overall efficiency at full flow (Yang section 4.3: 0.85)" },
	{ "volumetric_efficiency", &EHA_DIM_NONE, offsetof(eha_supply_compensated, volumetric_efficiency), 0.95, 0, 1,
	  EHA_P_LO_OPEN, "", "volumetric efficiency at full flow; sets the leakage (Yang section 4.3: 0.95)" },
	{ "standby_power", &EHA_DIM_POWER, offsetof(eha_supply_compensated, standby_power), 0.0, 0, INFINITY,
	  0, "W", "constant drag at any flow (churning, drive)" },
	{ "volume", &EHA_DIM_VOLUME, offsetof(eha_supply_compensated, volume), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^3", "supply volume: the pressure becomes a state (default: static characteristic)" },
};

const eha_component_desc eha_supply_compensated_desc = {
	.name = "supply.compensated",
	.family = "supply",
	.doc = "pressure-compensated pump supply with an accumulator volume",
	.params = compensated_params,
	.nparams = EHA_NPARAMS(compensated_params),
	.size = sizeof(eha_supply_compensated),
	.check = compensated_check,
	.ops = &eha_supply_compensated_ops,
};

double eha_supply_compensated_flow(const eha_supply_compensated *s, double p)
{
	if (p >= s->p_set)
		return 0.0;
	if (p <= s->p_set - s->dp_droop)
		return s->q_max;
	return s->q_max * (s->p_set - p) / s->dp_droop;
}

double eha_supply_compensated_pressure(const eha_supply_compensated *s, double q)
{
	if (q <= 0.0)
		return s->p_set;
	if (q > s->q_max)
		return NAN;
	return s->p_set - s->dp_droop * q / s->q_max;
}

double eha_supply_compensated_leak(const eha_supply_compensated *s, double p)
{
	if (!(p > 0.0))
		return 0.0;
	double p_ff = s->p_set - s->dp_droop;
	return s->q_max * (1.0 / s->volumetric_efficiency - 1.0) * p / p_ff;
}

double eha_supply_compensated_input_power(const eha_supply_compensated *s, double p, double q, double *loss)
{
	double eta_hm = s->efficiency / s->volumetric_efficiency;
	double pin = p * (q + eha_supply_compensated_leak(s, p)) / eta_hm + s->standby_power;
	if (loss)
		*loss = pin - p * q;
	return pin;
}

/* -------------------------------------------------------------- relief */

static int relief_supply_check(void *obj, eha_err *err)
{
	eha_supply_relief *s = obj;
	if (isnan(s->relief.q_nom))
		s->relief.q_nom = s->pump_flow;
	if (isnan(s->relief.p_override))
		s->relief.p_override = 0.1 * s->relief.p_open;
	(void)err;
	return 0;
}

static const eha_param relief_supply_params[] = {
	{ "pump_flow", &EHA_DIM_FLOW, offsetof(eha_supply_relief, pump_flow), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/s", "delivered flow of the fixed pump" },
	{ "volume", &EHA_DIM_VOLUME, offsetof(eha_supply_relief, volume), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3", "supply volume between pump, relief valve and consumers" },
	{ "p_open", &EHA_DIM_PRESSURE, offsetof(eha_supply_relief, relief.p_open), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "relief opening pressure" },
	{ "q_nom", &EHA_DIM_FLOW, offsetof(eha_supply_relief, relief.q_nom), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^3/s", "relief nominal flow (default: pump_flow)" },
	{ "p_override", &EHA_DIM_PRESSURE, offsetof(eha_supply_relief, relief.p_override), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "Pa", "relief pressure rise above p_open at q_nom (default 10 % of p_open)" },
	{ "efficiency", &EHA_DIM_NONE, offsetof(eha_supply_relief, efficiency), 0.85, 0, 1,
	  EHA_P_LO_OPEN, "", "overall pump efficiency (Yang section 4.3: 0.85)" },
	{ "p_initial", &EHA_DIM_PRESSURE, offsetof(eha_supply_relief, p_initial), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "Pa", "initial supply pressure (default: the relief's steady pressure with no demand)" },
};

const eha_component_desc eha_supply_relief_desc = {
	.name = "supply.relief",
	.family = "supply",
	.doc = "fixed pump supply held by a relief valve",
	.params = relief_supply_params,
	.nparams = EHA_NPARAMS(relief_supply_params),
	.size = sizeof(eha_supply_relief),
	.check = relief_supply_check,
	.ops = &eha_supply_relief_ops,
};

double eha_supply_relief_dpdt(const eha_supply_relief *s, double beta, double p, double q_out)
{
	return eha_supply_volume_dpdt(beta, s->volume, s->pump_flow, eha_supply_relief_flow(s, p), q_out);
}

double eha_supply_relief_steady(const eha_supply_relief *s, double q_out)
{
	double excess = s->pump_flow - q_out;
	if (excess < 0.0)
		return NAN;         /* the consumers take more than the pump gives: no steady state */
	if (excess == 0.0)
		return s->relief.p_open;
	return s->relief.p_open + s->relief.p_override * excess / s->relief.q_nom;
}

double eha_supply_relief_p0(const eha_supply_relief *s)
{
	return isnan(s->p_initial) ? eha_supply_relief_steady(s, 0.0) : s->p_initial;
}

double eha_supply_relief_input_power(const eha_supply_relief *s, double p, double *relief_loss)
{
	if (relief_loss)
		*relief_loss = p * eha_supply_relief_flow(s, p);
	return p * s->pump_flow / s->efficiency;
}

/* ---------------------------------------------------------- operations */

/* flow into the pressure line from the outlet at ps to its far end at pp */
static double line_flow(const eha_supply_env *env, double ps, double pp)
{
	return eha_line_flow(env->line, env->nu, env->rho, ps - pp);
}

static double no_volume(const void *supply) { return 0.0; }

/* constant: an ideal source, its pressure whatever the flow */

static double constant_nominal(const void *supply)
{
	return ((const eha_supply_constant *)supply)->pressure;
}

static void constant_eval(const void *supply, const eha_supply_env *env, double ps_state, double pp, eha_supply_point *o)
{
	const eha_supply_constant *s = supply;
	memset(o, 0, sizeof *o);
	o->ps = env->p_res + s->pressure;
	o->q_line = line_flow(env, o->ps, pp);
	o->q_pump = o->q_line;
	o->p_in = eha_supply_constant_power(s, o->q_line);
}

static double constant_initial(const void *supply, const eha_supply_env *env)
{
	return env->p_res + ((const eha_supply_constant *)supply)->pressure;
}

static double constant_rest(const void *supply, const eha_supply_env *env, double q, double pp)
{
	return constant_initial(supply, env);
}

const eha_supply_ops eha_supply_constant_ops = {
	&eha_supply_constant_desc, 0, 0, constant_nominal, no_volume, constant_eval, constant_initial, constant_rest
};

/* compensated: the characteristic, with `volume` through a pressure state */

static double compensated_nominal(const void *supply)
{
	return ((const eha_supply_compensated *)supply)->p_set;
}

static double compensated_volume(const void *supply)
{
	const eha_supply_compensated *s = supply;
	return isnan(s->volume) ? 0.0 : s->volume;
}

/*
** The compensated pump without a volume, on its static characteristic
** p(q) in series with the pressure line: the q where
**     p_res + p_set - dp_droop q / q_max - dp_line(q) = p_P
** (the left side falls strictly with q).  At q <= 0 the compensator holds
** p_set; a demand beyond q_max saturates the pump at q_max and the outlet
** pressure falls to what the consumer lets it have.  Returns q, *ps the
** outlet pressure.  Safeguarded Newton, no allocation.
*/
static double compensated_on_line(const eha_supply_compensated *s, const eha_supply_env *env, double pp, double *ps)
{
	const eha_line *line = env->line;
	double pr = env->p_res, head = pr + s->p_set - pp, qm = s->q_max, droop = s->dp_droop;
	if (head <= 0.0) {
		*ps = pr + s->p_set;
		return eha_line_flow(line, env->nu, env->rho, head);
	}
	double dp_qm = eha_line_dp(line, env->nu, env->rho, qm, NULL);
	if (dp_qm + droop <= head) {
		*ps = pp + dp_qm;
		return qm;
	}
	double lo = 0.0, hi = fmin(qm, head * qm / droop), slope;
	eha_line_dp(line, env->nu, env->rho, 0.0, &slope);
	double x = fmin(hi, head / (slope + droop / qm));
	for (int it = 0; it < 100; it++) {
		double g, f = eha_line_dp(line, env->nu, env->rho, x, &g) + droop * x / qm - head;
		if (f == 0.0)
			break;
		if (f > 0.0)
			hi = x;
		else
			lo = x;
		double xn = x - f / (g + droop / qm);
		if (!(xn > lo && xn < hi))
			xn = 0.5 * (lo + hi);
		if (fabs(xn - x) <= 1e-14 * xn || hi - lo <= 1e-14 * hi) {
			x = xn;
			break;
		}
		x = xn;
	}
	*ps = pr + s->p_set - droop * x / qm;
	return x;
}

static void compensated_eval(const void *supply, const eha_supply_env *env, double ps_state, double pp, eha_supply_point *o)
{
	const eha_supply_compensated *s = supply;
	const double pr = env->p_res;
	memset(o, 0, sizeof *o);
	if (!isnan(s->volume)) {
		o->ps = ps_state;
		o->q_line = line_flow(env, o->ps, pp);
		o->q_pump = eha_supply_compensated_flow(s, o->ps - pr);
		o->dps = eha_supply_volume_dpdt(env->beta, env->volume, o->q_pump, 0.0, o->q_line);
	} else {
		o->q_line = compensated_on_line(s, env, pp, &o->ps);
		o->q_pump = o->q_line;
	}
	o->p_in = eha_supply_compensated_input_power(s, o->ps - pr, o->q_pump, &o->loss_pump);
}

static double compensated_initial(const void *supply, const eha_supply_env *env)
{
	return env->p_res + eha_supply_compensated_pressure(supply, 0.0);
}

/* with a volume on the characteristic at the demand q; without, in series with the line */
static double compensated_rest(const void *supply, const eha_supply_env *env, double q, double pp)
{
	const eha_supply_compensated *s = supply;
	if (isnan(s->volume)) {
		double ps;
		compensated_on_line(s, env, pp, &ps);
		return ps;
	}
	return env->p_res + eha_supply_compensated_pressure(s, fmin(q, s->q_max));
}

const eha_supply_ops eha_supply_compensated_ops = {
	&eha_supply_compensated_desc, 1, 0, compensated_nominal, compensated_volume, compensated_eval,
	compensated_initial, compensated_rest
};

/* relief: the fixed pump into the supply volume, always a pressure state */

static double relief_nominal(const void *supply)
{
	return ((const eha_supply_relief *)supply)->relief.p_open;
}

static double relief_volume(const void *supply)
{
	return ((const eha_supply_relief *)supply)->volume;
}

static void relief_eval(const void *supply, const eha_supply_env *env, double ps_state, double pp, eha_supply_point *o)
{
	const eha_supply_relief *s = supply;
	const double pr = env->p_res;
	memset(o, 0, sizeof *o);
	o->ps = ps_state;
	o->q_line = line_flow(env, o->ps, pp);
	o->q_pump = s->pump_flow;
	o->q_relief = eha_supply_relief_flow(s, o->ps - pr);
	o->p_in = eha_supply_relief_input_power(s, o->ps - pr, &o->loss_relief);
	o->loss_pump = o->p_in - (o->ps - pr) * o->q_pump;
	o->dps = eha_supply_volume_dpdt(env->beta, env->volume, o->q_pump, o->q_relief, o->q_line);
}

/* p_initial when given, else the relief's steady pressure at the demand q
   (at its opening pressure when the consumers take more than the pump gives) */
static double relief_rest(const void *supply, const eha_supply_env *env, double q, double pp)
{
	const eha_supply_relief *s = supply;
	if (!isnan(s->p_initial))
		return env->p_res + s->p_initial;
	double p = eha_supply_relief_steady(s, q);
	return env->p_res + (isnan(p) ? s->relief.p_open : p);
}

static double relief_initial(const void *supply, const eha_supply_env *env)
{
	return relief_rest(supply, env, 0.0, NAN);
}

const eha_supply_ops eha_supply_relief_ops = {
	&eha_supply_relief_desc, 1, 1, relief_nominal, relief_volume, relief_eval, relief_initial, relief_rest
};
