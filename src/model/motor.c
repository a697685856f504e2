/*
** motor.c -- motor parameter tables.
*/
#include "model/motor.h"
#include "model/motor_ops.h"

#include <math.h>
#include <stdio.h>

static const eha_param lag2_params[] = {
	{ "wn", &EHA_DIM_FREQ, offsetof(eha_motor_lag2, wn), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "natural frequency of the speed response" },
	{ "zeta", &EHA_DIM_NONE, offsetof(eha_motor_lag2, zeta), 1.0, 0, INFINITY,
	  EHA_P_LO_OPEN, "", "damping ratio of the speed response" },
	{ "speed_max", &EHA_DIM_FREQ, offsetof(eha_motor_lag2, speed_max), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "speed limit (the command is clamped to +-speed_max)" },
};

const eha_component_desc eha_motor_lag2_desc = {
	.name = "motor.lag2",
	.family = "motor",
	.doc = "speed-controlled motor as a 2nd-order lag from commanded to actual speed (a speed source)",
	.params = lag2_params,
	.nparams = EHA_NPARAMS(lag2_params),
	.size = sizeof(eha_motor_lag2),
	.check = NULL,
	.ops = &eha_motor_lag2_ops,
};

/* ------------------------------------------------------------ operations */

#define RPM (60.0 / (2.0 * 3.14159265358979323846))

static double lag2_zero(const void *m) { return 0.0; }
static double lag2_same(const void *m, double w) { return w; }
static double lag2_command_limit(const void *m, double w) { return eha_motor_lag2_limit(m, w); }
static double lag2_speed_max(const void *m) { return ((const eha_motor_lag2 *)m)->speed_max; }

/* a speed source: the lag from command to speed; the pump's torque and the
   rotor's acceleration come through the shaft */
static void lag2_eval(const void *mv, const double *ms, const eha_motor_in *in, double *dms, eha_motor_out *out)
{
	const eha_motor_lag2 *m = mv;
	out->wdot = ms[EHA_MS_RATE];
	dms[EHA_MS_RATE] = eha_motor_lag2_accel(m, in->w, ms[EHA_MS_RATE], in->cmd);
	out->t_motor = 0.0;
	out->pw[EHA_MT_SHAFT] = (in->t_load + in->j_load * out->wdot) * in->w;
}

static int lag2_hold(const void *m, double w, double t_load, double *ms, double *cmd, double *w_req, eha_err *err)
{
	*cmd = *w_req = w;
	return 0;
}

static double lag2_rest_torque(const void *m, const double *ms) { return 0.0; }

static int lag2_steady_speed(const void *m, double cmd, eha_shaft_load_fn load, void *ctx, double *w, eha_err *err)
{
	*w = cmd;
	return 0;
}

static int lag2_torque_range(const void *mv, double w, double *lo, double *hi)
{
	const eha_motor_lag2 *m = mv;
	*lo = -INFINITY;
	*hi = INFINITY;
	if (fabs(w) > m->speed_max) {
		*lo = *hi = NAN;
		return 1;
	}
	return 0;
}

static double lag2_peak_torque(const void *m) { return NAN; }

static const char *lag2_describe(const void *mv, char *buf, size_t n)
{
	snprintf(buf, n, "motor.lag2: speed source, speed limit %.0f rpm (torque as the pump demands)",
	         ((const eha_motor_lag2 *)mv)->speed_max * RPM);
	return buf;
}

const eha_motor_ops eha_motor_lag2_ops = {
	.input = EHA_MOTOR_SPEED,
	.speed_source = 1,
	.states = EHA_MS_BIT(EHA_MS_RATE),
	.terms = EHA_MT_BIT(EHA_MT_SHAFT),
	.inertia = lag2_zero,
	.breakaway = lag2_zero,
	.command_for_speed = lag2_same,
	.command_limit = lag2_command_limit,
	.base_speed = lag2_speed_max,
	.eval = lag2_eval,
	.hold = lag2_hold,
	.stuck_state = NULL,
	.rest_torque = lag2_rest_torque,
	.stored = NULL,
	.steady_speed = lag2_steady_speed,
	.torque_range = lag2_torque_range,
	.peak_torque = lag2_peak_torque,
	.speed_max = lag2_speed_max,
	.describe = lag2_describe,
};
