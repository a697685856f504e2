/*
** rig.c -- the force-controlled loading rig (see rig.h for the equations).
**
** No defaults for the geometry, the supply and the gains: they are the rig's
** (examples/yang2024_rig.lua cites Yang's Tables 5 and 12).  Defaults where
** a servo valve's data sheet has a convention: the rated flow is given at
** 70 bar across the valve (35 bar a metering edge) and the full command is
** 10 V; the tank at 0.3 MPa, a pressurised aircraft return.
*/
#include "model/rig.h"

#include <math.h>
#include <stddef.h>

/* V/N, V/(N s), V s/N and V s/m from the SI exponents of V = kg m^2 s^-3 A^-1 and N = kg m s^-2 */
static const eha_dim DIM_V_PER_N = { .m = 1, .s = -1, .A = -1 };
static const eha_dim DIM_V_PER_NS = { .m = 1, .s = -2, .A = -1 };
static const eha_dim DIM_VS_PER_N = { .m = 1, .A = -1 };
static const eha_dim DIM_VS_PER_M = { .kg = 1, .m = 1, .s = -2, .A = -1 };

static int rig_check(void *obj, eha_err *err)
{
	eha_rig *g = obj;
	if (!(g->p_supply > g->p_tank))
		return eha_err_set(err, "rig: parameter 'supply_pressure' = %g Pa is out of range (accepted: > "
		                   "tank_pressure = %g Pa)", g->p_supply, g->p_tank);
	return 0;
}

static const eha_param rig_params[] = {
	{ "area", &EHA_DIM_AREA, offsetof(eha_rig, area), 0, 0, INFINITY, EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^2",
	  "loading cylinder piston area, each side (double rod)" },
	{ "volume", &EHA_DIM_VOLUME, offsetof(eha_rig, volume), 0, 0, INFINITY, EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3",
	  "oil volume of each chamber with its line at mid-stroke" },
	{ "supply_pressure", &EHA_DIM_PRESSURE, offsetof(eha_rig, p_supply), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "the rig's supply pressure, gauge" },
	{ "tank_pressure", &EHA_DIM_PRESSURE, offsetof(eha_rig, p_tank), 3e5, 0, INFINITY, 0, "Pa",
	  "the rig's return pressure, gauge" },
	{ "rated_flow", &EHA_DIM_FLOW, offsetof(eha_rig, rated_flow), 0, 0, INFINITY, EHA_P_REQUIRED | EHA_P_LO_OPEN,
	  "m^3/s", "the rig valve's flow at full opening and rated_dp" },
	{ "rated_dp", &EHA_DIM_PRESSURE, offsetof(eha_rig, rated_dp), 7e6, 0, INFINITY, EHA_P_LO_OPEN, "Pa",
	  "the pressure drop across the valve (both edges) of rated_flow" },
	{ "time_constant", &EHA_DIM_TIME, offsetof(eha_rig, time_constant), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "s", "the rig valve spool's first-order lag" },
	{ "command_max", &EHA_DIM_VOLTAGE, offsetof(eha_rig, command_max), 10.0, 0, INFINITY, EHA_P_LO_OPEN, "V",
	  "the valve command of full opening" },
	{ "kp", &DIM_V_PER_N, offsetof(eha_rig, kp), 0, 0, INFINITY, EHA_P_REQUIRED, "V/N",
	  "force loop proportional gain (Yang Table 5 in V/kN)" },
	{ "ki", &DIM_V_PER_NS, offsetof(eha_rig, ki), 0.0, 0, INFINITY, 0, "V/(N s)",
	  "force loop integral gain (Yang Table 5 in V/(kN s))" },
	{ "kd", &DIM_VS_PER_N, offsetof(eha_rig, kd), 0.0, 0, INFINITY, 0, "V s/N",
	  "force loop derivative gain, on the measured force's rate (Yang Table 5 in V s/kN)" },
	{ "kf", &DIM_VS_PER_M, offsetof(eha_rig, kf), 0.0, 0, INFINITY, 0, "V s/m",
	  "velocity feedforward (Yang Table 5 in V per mm/s)" },
};

const eha_component_desc eha_rig_desc = {
	.name = "rig",
	.family = "rig",
	.doc = "force-controlled loading rig: a loading cylinder, its servo valve and a PID with velocity feedforward",
	.params = rig_params,
	.nparams = EHA_NPARAMS(rig_params),
	.size = sizeof(eha_rig),
	.check = rig_check,
	.ops = NULL,
};

/* sqrt keeping the sign: a reversed drop reverses the flow */
static double ssqrt(double x) { return x >= 0.0 ? sqrt(x) : -sqrt(-x); }

double eha_rig_force(const eha_rig *g, const double *rs)
{
	return g->area * (rs[EHA_RIG_P1] - rs[EHA_RIG_P2]);
}

void eha_rig_eval(const eha_rig *g, double beta, const double *rs, double x, double v, double f_ref, double f_ref_rate,
                  double *drs, eha_rig_out *out)
{
	const double A = g->area, p1 = rs[EHA_RIG_P1], p2 = rs[EHA_RIG_P2], xv = rs[EHA_RIG_XV];
	const double K = g->rated_flow / sqrt(0.5 * g->rated_dp);     /* per edge at full opening */
	double q1, q2;
	if (xv >= 0.0) {
		q1 = K * xv * ssqrt(g->p_supply - p1);
		q2 = -K * xv * ssqrt(p2 - g->p_tank);
	} else {
		q1 = K * xv * ssqrt(p1 - g->p_tank);
		q2 = -K * xv * ssqrt(g->p_supply - p2);
	}
	/* a chamber never shrinks to nothing: the rig's stroke is longer than the rod's */
	const double v1 = fmax(g->volume - A * x, 0.05 * g->volume), v2 = fmax(g->volume + A * x, 0.05 * g->volume);
	drs[EHA_RIG_P1] = beta / v1 * (q1 + A * v);
	drs[EHA_RIG_P2] = beta / v2 * (q2 - A * v);
	const double force = A * (p1 - p2);
	const double e = f_ref - force;
	const double e_rate = f_ref_rate - A * (drs[EHA_RIG_P1] - drs[EHA_RIG_P2]);
	/* the feedforward lets the chambers follow the rod: extending, chamber 1 shrinks and must give oil (x_v < 0) */
	const double u = g->kp * e + g->ki * rs[EHA_RIG_INT] + g->kd * e_rate - g->kf * v;
	const double target = fmax(-1.0, fmin(1.0, u / g->command_max));
	drs[EHA_RIG_XV] = (target - xv) / g->time_constant;
	drs[EHA_RIG_INT] = e;
	if (out) {
		out->force = force;
		out->error = e;
		out->command = u;
		out->q1 = q1;
		out->q2 = q2;
	}
}

void eha_rig_rest(const eha_rig *g, double f_ref, double *rs)
{
	const double mid = 0.5 * (g->p_supply + g->p_tank), half = 0.5 * f_ref / g->area;
	rs[EHA_RIG_P1] = mid + half;
	rs[EHA_RIG_P2] = mid - half;
	rs[EHA_RIG_XV] = 0.0;
	rs[EHA_RIG_INT] = 0.0;
}

void eha_rig_nominal(const eha_rig *g, double *nominal)
{
	nominal[EHA_RIG_P1] = nominal[EHA_RIG_P2] = g->p_supply;   /* 28 Pa on 28 MPa at rtol 1e-6 */
	nominal[EHA_RIG_XV] = 1.0;                                 /* the full opening */
	/* the integral that holds the valve's full command: u_max / ki, or 1 kN s without an integral */
	nominal[EHA_RIG_INT] = g->ki > 0.0 ? g->command_max / g->ki : 1e3;
}
