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
**  - supply.pump: efficiency 1 and leakage 0, an ideal pump unless stated
**    (the position servo example's pump has only its leakage); k_cs = k_cf =
**    1e-8 (m^3/s)/Pa at p_rating = 7 MPa (the ISO 10770-1 rating drop of
**    servo valves, 70 bar): the open valve's own gradient 5e-9 (m^3/s)/Pa
**    is 30 L/min per bar, a direct-operated relief valve of several hundred
**    L/min with an override of about 10 % of its setting at full flow; with
**    them the benchmark (a 20 MPa valve passing 7.94 L/s) stands at
**    the 21.85 MPa, which its test checks.  No lag unless
**    time_constant is given (the issue's: 1 ms).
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

/* flow into the pressure line from the outlet at ps to its far end at pp;
   without a line, what the consumers at the outlet draw */
static double line_flow(const eha_supply_env *env, double ps, double pp, double q_out)
{
	return env->line ? eha_line_flow(env->line, env->nu, env->rho, ps - pp) : q_out;
}

static double no_volume(const void *supply) { return 0.0; }
static int no_relief_state(const void *supply, double *nominal) { *nominal = 0.0; return 0; }
static int no_leak(const void *supply) { return 0; }

/* constant: an ideal source, its pressure whatever the flow */

static double constant_nominal(const void *supply)
{
	return ((const eha_supply_constant *)supply)->pressure;
}

static void constant_eval(const void *supply, const eha_supply_env *env, double ps_state, double xr, double pp,
                          double q_out, eha_supply_point *o)
{
	const eha_supply_constant *s = supply;
	memset(o, 0, sizeof *o);
	o->ps = env->p_res + s->pressure;
	o->q_line = line_flow(env, o->ps, pp, q_out);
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
	&eha_supply_constant_desc, 0, 0, constant_nominal, no_volume, constant_eval, constant_initial, constant_rest,
	no_relief_state, no_leak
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

/* without a volume the characteristic is in series with the line (a
   direct connection is refused for it: cva.c) */
static void compensated_eval(const void *supply, const eha_supply_env *env, double ps_state, double xr, double pp,
                             double q_out, eha_supply_point *o)
{
	const eha_supply_compensated *s = supply;
	const double pr = env->p_res;
	memset(o, 0, sizeof *o);
	if (!isnan(s->volume)) {
		o->ps = ps_state;
		o->q_line = line_flow(env, o->ps, pp, q_out);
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
		if (env->line == NULL)
			return env->p_res + eha_supply_compensated_pressure(s, fmin(q, s->q_max));
		compensated_on_line(s, env, pp, &ps);
		return ps;
	}
	return env->p_res + eha_supply_compensated_pressure(s, fmin(q, s->q_max));
}

const eha_supply_ops eha_supply_compensated_ops = {
	&eha_supply_compensated_desc, 1, 0, compensated_nominal, compensated_volume, compensated_eval,
	compensated_initial, compensated_rest, no_relief_state, no_leak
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

static void relief_eval(const void *supply, const eha_supply_env *env, double ps_state, double xr, double pp,
                        double q_out, eha_supply_point *o)
{
	const eha_supply_relief *s = supply;
	const double pr = env->p_res;
	memset(o, 0, sizeof *o);
	o->ps = ps_state;
	o->q_line = line_flow(env, o->ps, pp, q_out);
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
	&eha_supply_relief_desc, 1, 1, relief_nominal, relief_volume, relief_eval, relief_initial, relief_rest,
	no_relief_state, no_leak
};

/* pump: the fixed pump with leakage and the dynamic relief valve (supply.h) */

/* C_s and C_f of the spool's balance, from the gradients at the rating drop */
static void pump_relief_coeffs(const eha_supply_pump *s, double *cs, double *cf)
{
	double r = sqrt(s->p_rating);
	*cs = r / s->k_cs;
	*cf = isnan(s->k_cf) ? 0.0 : 1.0 / (s->k_cf * r);
}

double eha_supply_pump_opening(const eha_supply_pump *s, double dp)
{
	double cs, cf;
	pump_relief_coeffs(s, &cs, &cf);
	return dp > s->p_open ? (dp - s->p_open) / (cs + cf * dp) : 0.0;
}

double eha_supply_pump_relief_flow(double K, double dp)
{
	/* a poppet seated against a reverse drop passes nothing back */
	return dp > 0.0 ? K * sqrt(dp) : 0.0;
}

double eha_supply_pump_steady(const eha_supply_pump *s, double q_out)
{
	/* r(dp) = D w - C_l dp - q_out - K_s(dp) sqrt(dp) falls strictly above
	   p_open: bracket the root and bisect (64 halvings: to the last bit) */
	const double qd = eha_supply_pump_displaced(s);
	double lo = s->p_open, hi = 2.0 * s->p_open;
	if (qd - s->leakage * lo - q_out <= 0.0)
		return s->p_open;
	for (int k = 0; k < 200 && qd - s->leakage * hi - q_out - eha_supply_pump_relief_flow(eha_supply_pump_opening(s, hi), hi) > 0.0; k++)
		hi *= 2.0;
	for (int k = 0; k < 64; k++) {
		double mid = 0.5 * (lo + hi);
		double r = qd - s->leakage * mid - q_out - eha_supply_pump_relief_flow(eha_supply_pump_opening(s, mid), mid);
		if (r > 0.0)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

static const eha_param pump_supply_params[] = {
	{ "displacement", &EHA_DIM_DISPLACEMENT, offsetof(eha_supply_pump, displacement), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/rad", "displacement D of the fixed pump (position servo example: 25e-5 m^3/rev)" },
	{ "speed", &EHA_DIM_FREQ, offsetof(eha_supply_pump, speed), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "drive speed w (position servo example: 200 rad/s)" },
	{ "leakage", &EHA_DIM_LEAK, offsetof(eha_supply_pump, leakage), 0.0, 0, INFINITY,
	  0, "m^3/(Pa s)", "pump leakage coefficient: q_leak = leakage dp back to the reservoir (position servo example: 1e-12)" },
	{ "efficiency", &EHA_DIM_NONE, offsetof(eha_supply_pump, efficiency), 1.0, 0, 1,
	  EHA_P_LO_OPEN, "", "hydromechanical efficiency: shaft torque D dp / efficiency (1: ideal)" },
	{ "volume", &EHA_DIM_VOLUME, offsetof(eha_supply_pump, volume), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3", "supply volume between pump, relief valve and consumers" },
	{ "p_open", &EHA_DIM_PRESSURE, offsetof(eha_supply_pump, p_open), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "relief cracking pressure above the reservoir" },
	{ "time_constant", &EHA_DIM_TIME, offsetof(eha_supply_pump, time_constant), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "s", "relief spool lag: its opening becomes a state (default: none, static; position servo example: 1 ms)" },
	{ "k_cs", &EHA_DIM_LEAK, offsetof(eha_supply_pump, k_cs), 1e-8, 0, INFINITY,
	  EHA_P_LO_OPEN, "m^3/(Pa s)", "relief pressure-flow gradient at p_rating, spring alone" },
	{ "k_cf", &EHA_DIM_LEAK, offsetof(eha_supply_pump, k_cf), 1e-8, 0, INFINITY,
	  EHA_P_LO_OPEN, "m^3/(Pa s)", "relief pressure-flow gradient at p_rating, flow force alone" },
	{ "p_rating", &EHA_DIM_PRESSURE, offsetof(eha_supply_pump, p_rating), 7e6, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "pressure drop at which k_cs and k_cf are stated (70 bar, ISO 10770-1)" },
	{ "p_initial", &EHA_DIM_PRESSURE, offsetof(eha_supply_pump, p_initial), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "Pa", "initial supply pressure above the reservoir (default: the steady pressure with no demand)" },
};

const eha_component_desc eha_supply_pump_desc = {
	.name = "supply.pump",
	.family = "supply",
	.doc = "fixed pump with leakage into a supply volume, held by a relief valve with a spool lag and an orifice law",
	.params = pump_supply_params,
	.nparams = EHA_NPARAMS(pump_supply_params),
	.size = sizeof(eha_supply_pump),
	.check = NULL,
	.ops = &eha_supply_pump_ops,
};

static double pump_nominal(const void *supply)
{
	return ((const eha_supply_pump *)supply)->p_open;
}

static double pump_volume(const void *supply)
{
	return ((const eha_supply_pump *)supply)->volume;
}

static void pump_eval(const void *supply, const eha_supply_env *env, double ps_state, double xr, double pp,
                      double q_out, eha_supply_point *o)
{
	const eha_supply_pump *s = supply;
	const double pr = env->p_res, dp = ps_state - pr, qd = eha_supply_pump_displaced(s);
	memset(o, 0, sizeof *o);
	o->ps = ps_state;
	o->q_line = line_flow(env, o->ps, pp, q_out);
	o->q_leak = s->leakage * dp;
	o->q_pump = qd - o->q_leak;
	o->relief_target = eha_supply_pump_opening(s, dp);
	double K = isnan(s->time_constant) ? o->relief_target : xr;
	if (!isnan(s->time_constant))
		o->drelief = (o->relief_target - xr) / s->time_constant;
	o->q_relief = eha_supply_pump_relief_flow(K, dp);
	o->p_in = qd * dp / s->efficiency;
	o->loss_leak = dp * o->q_leak;
	o->loss_pump = o->p_in - dp * qd;
	o->loss_relief = dp * o->q_relief;
	o->dps = eha_supply_volume_dpdt(env->beta, env->volume, o->q_pump, o->q_relief, o->q_line);
}

static double pump_rest(const void *supply, const eha_supply_env *env, double q, double pp)
{
	const eha_supply_pump *s = supply;
	return env->p_res + (isnan(s->p_initial) ? eha_supply_pump_steady(s, q) : s->p_initial);
}

static double pump_initial(const void *supply, const eha_supply_env *env)
{
	return pump_rest(supply, env, 0.0, NAN);
}

/* the opening's scale: what passes the displaced flow at the cracking pressure */
static int pump_relief_state(const void *supply, double *nominal)
{
	const eha_supply_pump *s = supply;
	*nominal = eha_supply_pump_displaced(s) / sqrt(s->p_open);
	return !isnan(s->time_constant);
}

static int pump_leaks(const void *supply)
{
	return ((const eha_supply_pump *)supply)->leakage > 0.0;
}

const eha_supply_ops eha_supply_pump_ops = {
	&eha_supply_pump_desc, 1, 1, pump_nominal, pump_volume, pump_eval, pump_initial, pump_rest,
	pump_relief_state, pump_leaks
};
