/*
** motor_dc.c -- the DC motor's parameter table (see motor_dc.h).
*/
#include "model/motor_dc.h"
#include "model/motor_ops.h"

#include <math.h>
#include <stdio.h>

static int dc_check(void *obj, eha_err *err)
{
	eha_motor_dc *m = obj;
	if (isnan(m->breakaway))
		m->breakaway = m->friction;
	if (m->breakaway < m->friction)
		return eha_err_set(err, "motor.dc: 'breakaway' = %g N m must be >= 'friction' = %g N m "
		                   "(the static torque cannot be below the sliding one)", m->breakaway, m->friction);
	return 0;
}

static const eha_param dc_params[] = {
	{ "k_m", &EHA_DIM_FLUX, offsetof(eha_motor_dc, k_m), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "N m/A", "torque constant, also the back-EMF constant in V s/rad" },
	{ "resistance", &EHA_DIM_RESISTANCE, offsetof(eha_motor_dc, resistance), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Ohm", "winding resistance" },
	{ "inductance", &EHA_DIM_INDUCTANCE, offsetof(eha_motor_dc, inductance), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "H", "winding inductance" },
	{ "inertia", &EHA_DIM_INERTIA, offsetof(eha_motor_dc, inertia), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "kg m^2", "rotor inertia" },
	{ "viscous", &EHA_DIM_ROT_DAMPING, offsetof(eha_motor_dc, viscous), 0.0, 0, INFINITY,
	  0, "N m s", "viscous friction coefficient d_DC" },
	{ "friction", &EHA_DIM_TORQUE, offsetof(eha_motor_dc, friction), 0.0, 0, INFINITY,
	  0, "N m", "Coulomb friction torque M_DC,fric" },
	{ "breakaway", &EHA_DIM_TORQUE, offsetof(eha_motor_dc, breakaway), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "N m", "static (break-away) torque (default: friction)" },
	{ "t_pwm", &EHA_DIM_TIME, offsetof(eha_motor_dc, t_pwm), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "s", "time constant of the PWM stage as a first-order lag" },
	{ "u_max", &EHA_DIM_VOLTAGE, offsetof(eha_motor_dc, u_max), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "V", "voltage limit of the PWM stage" },
	{ "i_max", &EHA_DIM_CURRENT, offsetof(eha_motor_dc, i_max), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "A", "current limit of the drive (default: none)" },
	/* Frischemeier names eta_PWM but gives no value; 0.97 is typical of a
	   MOSFET/IGBT PWM stage of a few kW at rated load */
	{ "eta_pwm", &EHA_DIM_NONE, offsetof(eha_motor_dc, eta_pwm), 0.97, 0, 1,
	  EHA_P_LO_OPEN, "", "efficiency of the PWM stage" },
};

const eha_component_desc eha_motor_dc_desc = {
	.name = "motor.dc",
	.family = "motor",
	.doc = "brushless DC motor with PWM power stage and current limit (Frischemeier 5.3)",
	.params = dc_params,
	.nparams = EHA_NPARAMS(dc_params),
	.size = sizeof(eha_motor_dc),
	.check = dc_check,
	.ops = &eha_motor_dc_ops,
};

/* ------------------------------------------------------------ operations */

#define RPM (60.0 / (2.0 * 3.14159265358979323846))

static double dc_sgn(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }
static double dc_inertia(const void *m) { return ((const eha_motor_dc *)m)->inertia; }
static double dc_breakaway(const void *m) { return ((const eha_motor_dc *)m)->breakaway; }
/* the DC motor takes a voltage: the back-EMF of the wanted speed */
static double dc_command_for_speed(const void *m, double w) { return ((const eha_motor_dc *)m)->k_m * w; }
static double dc_command_limit(const void *m, double u) { return eha_motor_dc_limit(m, u); }
static double dc_no_load_speed(const void *mv)
{
	const eha_motor_dc *m = mv;
	return m->u_max / m->k_m;
}

/* the winding, the PWM lag (with the drive's current limit) and the shaft */
static void dc_eval(const void *mv, const double *ms, const eha_motor_in *in, double *dms, eha_motor_out *out)
{
	const eha_motor_dc *m = mv;
	double i = ms[EHA_MS_CURRENT], uv = ms[EHA_MS_VOLTAGE], w = in->w;
	double u_lim = eha_motor_dc_current_limit(m, in->cmd, w);
	out->limited = u_lim != in->cmd;
	dms[EHA_MS_VOLTAGE] = (u_lim - uv) / m->t_pwm;
	dms[EHA_MS_CURRENT] = eha_motor_dc_current_rate(m, uv, i, w);
	out->t_motor = m->k_m * i;
	double t_mfric = m->viscous * w + m->friction * in->dir;
	if (in->stuck) {
		out->wdot = 0.0;             /* stuck: w is exactly 0 */
		t_mfric = 0.0;
	} else
		out->wdot = (out->t_motor - in->t_load - t_mfric) / (m->inertia + in->j_load);
	double p_elec = eha_motor_dc_input(m, uv * i);
	out->pw[EHA_MT_ELECTRICAL] = p_elec;
	out->pw[EHA_MT_STAGE] = p_elec - uv * i;
	out->pw[EHA_MT_COPPER] = m->resistance * i * i;
	out->pw[EHA_MT_INDUCTANCE] = m->inductance * i * dms[EHA_MS_CURRENT];
	out->pw[EHA_MT_FRICTION] = t_mfric * w;
}

static int dc_hold(const void *mv, double w, double t_load, double *ms, double *cmd, double *w_req, eha_err *err)
{
	const eha_motor_dc *m = mv;
	double Tm = t_load + m->viscous * w + m->friction * dc_sgn(w);
	ms[EHA_MS_CURRENT] = Tm / m->k_m;
	double u = m->resistance * ms[EHA_MS_CURRENT] + m->k_m * w;
	ms[EHA_MS_VOLTAGE] = u;
	if (m->i_max > 0.0 && fabs(ms[EHA_MS_CURRENT]) > m->i_max)
		return eha_err_set(err, "the motor must carry %g N m, above its %g N m (k_m i_max)", Tm, m->k_m * m->i_max);
	*cmd = u;
	*w_req = u / m->k_m;      /* command_for_speed: the back-EMF of the wanted speed */
	return 0;
}

/* at rest the current balances the pump's torque */
static void dc_stuck_state(const void *mv, double t_hold, double *ms)
{
	ms[EHA_MS_CURRENT] = t_hold / ((const eha_motor_dc *)mv)->k_m;
}

static double dc_rest_torque(const void *mv, const double *ms)
{
	return ((const eha_motor_dc *)mv)->k_m * ms[EHA_MS_CURRENT];
}

static double dc_stored(const void *mv, const double *ms)
{
	const eha_motor_dc *m = mv;
	return 0.5 * m->inductance * ms[EHA_MS_CURRENT] * ms[EHA_MS_CURRENT];
}

/* the stationary winding equation at terminal voltage u, fixed point in w */
static int dc_steady_speed(const void *mv, double u, eha_shaft_load_fn load, void *ctx, double *w_out, eha_err *err)
{
	const eha_motor_dc *m = mv;
	double w = u / m->k_m;
	for (int it = 0; it < 50; it++) {
		double T = load(ctx, w) + m->viscous * w + m->friction * dc_sgn(w);
		w = (u - m->resistance * T / m->k_m) / m->k_m;
	}
	*w_out = w;
	return 0;
}

/* the voltage limit line at speed w: k_m (u - k_m w) / R for terminal voltage u */
static double dc_voltage_torque(const eha_motor_dc *m, double u, double w)
{
	return m->k_m * (u - m->k_m * w) / m->resistance;
}

/* peak torque +-k_m i_max and the voltage limit lines at +-u_max */
static int dc_torque_range(const void *mv, double w, double *lo, double *hi)
{
	const eha_motor_dc *m = mv;
	double tmax = isnan(m->i_max) ? INFINITY : m->k_m * m->i_max;
	*hi = fmin(tmax, dc_voltage_torque(m, m->u_max, w));
	*lo = fmax(-tmax, dc_voltage_torque(m, -m->u_max, w));
	if (*lo > *hi) {
		/* beyond the no-load speed: no torque range; the nearest one */
		*lo = *hi = w > 0.0 ? *hi : *lo;
		return 1;
	}
	return 0;
}

/* at standstill the voltage allows k_m u_max / R; the drive's current limit is usually lower */
static double dc_peak_torque(const void *mv)
{
	const eha_motor_dc *m = mv;
	double tv = m->k_m * m->u_max / m->resistance;
	return isnan(m->i_max) ? tv : fmin(tv, m->k_m * m->i_max);
}

static const char *dc_describe(const void *mv, char *buf, size_t n)
{
	const eha_motor_dc *m = mv;
	if (isnan(m->i_max))
		snprintf(buf, n, "motor.dc: voltage limit %g V (no current limit), no-load %.0f rpm",
		         m->u_max, dc_no_load_speed(m) * RPM);
	else
		snprintf(buf, n, "motor.dc: peak %.3g N m (k_m i_max), voltage limit %g V, no-load %.0f rpm",
		         m->k_m * m->i_max, m->u_max, dc_no_load_speed(m) * RPM);
	return buf;
}

const eha_motor_ops eha_motor_dc_ops = {
	.input = EHA_MOTOR_VOLTAGE,
	.speed_source = 0,
	.states = EHA_MS_BIT(EHA_MS_CURRENT) | EHA_MS_BIT(EHA_MS_VOLTAGE),
	.terms = EHA_MT_BIT(EHA_MT_ELECTRICAL) | EHA_MT_BIT(EHA_MT_STAGE) | EHA_MT_BIT(EHA_MT_COPPER) |
	         EHA_MT_BIT(EHA_MT_FRICTION) | EHA_MT_BIT(EHA_MT_INDUCTANCE),
	.inertia = dc_inertia,
	.breakaway = dc_breakaway,
	.command_for_speed = dc_command_for_speed,
	.command_limit = dc_command_limit,
	.base_speed = dc_no_load_speed,
	.eval = dc_eval,
	.hold = dc_hold,
	.stuck_state = dc_stuck_state,
	.rest_torque = dc_rest_torque,
	.stored = dc_stored,
	.steady_speed = dc_steady_speed,
	.torque_range = dc_torque_range,
	.peak_torque = dc_peak_torque,
	.speed_max = dc_no_load_speed,
	.describe = dc_describe,
};
