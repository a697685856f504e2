/*
** controller.c -- controller parameter tables (see controller.h).
*/
#include "model/controller.h"

#include <math.h>

static const eha_dim DIM_VOLTAGE_GAIN = { 1, 1, -3, -1, 0 };    /* V/m = kg m s^-3 A^-1 */
static const eha_dim DIM_SPEED_GAIN = { -1, 0, -1, 0, 0 };      /* rad/(s m) */

static const char *const output_names[] = { "flow_gain", "speed_gain", "voltage_gain", "displacement_gain" };

const char *eha_ctrl_output_name(eha_ctrl_output o)
{
	return output_names[o];
}

eha_ctrl_output eha_pid_output(const eha_pid *c, double *gain)
{
	const double g[4] = { c->flow_gain, c->speed_gain, c->voltage_gain, c->displacement_gain };
	for (int i = 0; i < 4; i++)
		if (!isnan(g[i])) {
			*gain = g[i];
			return (eha_ctrl_output)i;
		}
	*gain = NAN;
	return EHA_CTRL_FLOW;
}

static int pid_check(void *obj, eha_err *err)
{
	eha_pid *c = obj;
	const double g[4] = { c->flow_gain, c->speed_gain, c->voltage_gain, c->displacement_gain };
	int n = 0;
	for (int i = 0; i < 4; i++)
		n += !isnan(g[i]);
	if (n != 1)
		return eha_err_set(err, "control: give exactly one output gain (flow_gain, speed_gain, voltage_gain or "
		                   "displacement_gain); %d given", n);
	return 0;
}

#define GAINS \
	{ "flow_gain", &EHA_DIM_FLOW_GAIN, offsetof(eha_pid, flow_gain), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^2/s", "output as a flow demand per metre (EHA study Fig. 4)" }, \
	{ "speed_gain", &DIM_SPEED_GAIN, offsetof(eha_pid, speed_gain), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/(s m)", "output as a motor speed command per metre" }, \
	{ "voltage_gain", &DIM_VOLTAGE_GAIN, offsetof(eha_pid, voltage_gain), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "V/m", "output as a motor voltage per metre (K_DC, Frischemeier 5.3)" }, \
	{ "displacement_gain", &EHA_DIM_AREA, offsetof(eha_pid, displacement_gain), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^3/(rad m)", "output as a servopump displacement per metre (K_Vg, Frischemeier 5.2)" }

#define COMMON \
	{ "kp", &EHA_DIM_NONE, offsetof(eha_pid, kp), 0, 0, INFINITY, \
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "", "proportional gain" }, \
	{ "deadband", &EHA_DIM_LENGTH, offsetof(eha_pid, deadband), 0.0, 0, INFINITY, \
	  0, "m", "position errors within +-deadband count as zero (e.g. the sensor resolution)" }, \
	{ "feedforward", &EHA_DIM_TIME, offsetof(eha_pid, feedforward), 0.0, 0, INFINITY, \
	  0, "s", "command-velocity feedforward k_ff: adds k_ff dx_ref/dt" }, \
	{ "output_max", &EHA_DIM_LENGTH, offsetof(eha_pid, output_max), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m", "limit of |u| before the output gain (default: none)" }, \
	GAINS

#define INTEGRAL \
	{ "ki", &EHA_DIM_FREQ, offsetof(eha_pid, ki), 0.0, 0, INFINITY, \
	  0, "1/s", "integral gain" }, \
	{ "anti_windup", &EHA_DIM_NONE, offsetof(eha_pid, anti_windup), 1.0, 0, 1, \
	  0, "", "1 (true): hold the integral while the output is limited; 0 (false): a plain integral, never held" }

static const eha_param p_params[] = { COMMON };
static const eha_param pi_params[] = { COMMON, INTEGRAL };
static const eha_param pid_params[] = {
	COMMON, INTEGRAL,
	{ "kd", &EHA_DIM_TIME, offsetof(eha_pid, kd), 0.0, 0, INFINITY,
	  0, "s", "derivative gain (on dx_ref/dt - v)" },
};
static const eha_param lua_params[] = {
	{ "sample_rate", &EHA_DIM_FREQ, offsetof(eha_pid, sample_rate), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Hz", "rate at which the Lua function is called (zero-order hold between)" },
	GAINS,
};

const eha_component_desc eha_p_desc = {
	.name = "control.p",
	.family = "control",
	.doc = "proportional position controller, one output gain (flow, speed, voltage or displacement)",
	.params = p_params,
	.nparams = EHA_NPARAMS(p_params),
	.size = sizeof(eha_pid),
	.check = pid_check,
};
const eha_component_desc eha_pi_desc = {
	.name = "control.pi",
	.family = "control",
	.doc = "PI position controller with anti-windup and output limit",
	.params = pi_params,
	.nparams = EHA_NPARAMS(pi_params),
	.size = sizeof(eha_pid),
	.check = pid_check,
};
const eha_component_desc eha_pid_desc = {
	.name = "control.pid",
	.family = "control",
	.doc = "PID position controller with filtered derivative",
	.params = pid_params,
	.nparams = EHA_NPARAMS(pid_params),
	.size = sizeof(eha_pid),
	.check = pid_check,
};
const eha_component_desc eha_ctrl_lua_desc = {
	.name = "control.lua",
	.family = "control",
	.doc = "a discrete position control law written in Lua, called at its sample rate",
	.params = lua_params,
	.nparams = EHA_NPARAMS(lua_params),
	.size = sizeof(eha_pid),
	.check = pid_check,
};
