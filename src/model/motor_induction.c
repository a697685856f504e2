/*
** motor_induction.c -- the induction motor on its stationary curve (see
** motor_induction.h): parameter table, Kloss formula or normalised curve,
** power split and the stable steady-state speed.
*/
#include "model/motor_induction.h"
#include "model/motor_ops.h"

#include <math.h>
#include <stdio.h>

#define PI 3.14159265358979323846

/* ------------------------------------------------------------ parameters */

static const eha_param induction_params[] = {
	{ "sync_speed", &EHA_DIM_FREQ, offsetof(eha_motor_induction, sync_speed), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s",
	  "synchronous speed w_syn (default: 2 pi supply_frequency / pole_pairs)" },
	{ "supply_frequency", &EHA_DIM_FREQ, offsetof(eha_motor_induction, supply_frequency), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "Hz", "network frequency f_net (\"400 Hz\"), with pole_pairs" },
	{ "pole_pairs", &EHA_DIM_NONE, offsetof(eha_motor_induction, pole_pairs), 0, 1, 64,
	  EHA_P_OPTIONAL | EHA_P_INTEGER, "", "pole pairs p, an integer: n_syn = f_net/p (Frischemeier 3.1)" },
	{ "breakdown_torque", &EHA_DIM_TORQUE, offsetof(eha_motor_induction, breakdown_torque), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "N m", "break-down (Kipp) torque M_k, the peak of the stationary curve" },
	/* no default: it is motor-specific (Frischemeier's example series have
	   s_k around 0.3, small aircraft 400 Hz motors often less) */
	{ "breakdown_slip", &EHA_DIM_NONE, offsetof(eha_motor_induction, breakdown_slip), 0, 0, 1,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN | EHA_P_HI_OPEN, "", "break-down slip s_k of the Kloss formula" },
	{ "inertia", &EHA_DIM_INERTIA, offsetof(eha_motor_induction, inertia), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "kg m^2", "rotor inertia J_AC (the pump's is added by the system)" },
	/* 0.90: a motor of a few kW at rated load has an overall efficiency of
	   about 85-88 %; of its 12-15 % loss roughly a fifth is rotor copper loss
	   (the slip loss modelled separately, s ~ 3 %), the rest -- stator copper,
	   iron, stray load, friction and windage -- is about 9-10 % of the input,
	   i.e. P_ag/P_el ~ 0.90.  Frischemeier gives no value. */
	{ "stator_efficiency", &EHA_DIM_NONE, offsetof(eha_motor_induction, stator_efficiency), 0.90, 0, 1,
	  EHA_P_LO_OPEN, "", "air-gap power / electrical input when motoring (stator, iron, stray losses lumped)" },
};

static int induction_check(void *obj, eha_err *err)
{
	eha_motor_induction *m = obj;
	double w_f = NAN;
	if (!isnan(m->supply_frequency)) {
		if (isnan(m->pole_pairs))
			return eha_err_set(err, "motor.induction: 'supply_frequency' = %g Hz needs 'pole_pairs' "
			                   "(w_syn = 2 pi f / p)", m->supply_frequency);
		w_f = 2.0 * PI * m->supply_frequency / m->pole_pairs;
	}
	if (!isnan(m->pole_pairs) && m->pole_pairs != floor(m->pole_pairs))
		return eha_err_set(err, "motor.induction: parameter 'pole_pairs' = %g must be an integer (1 .. 64)",
		                   m->pole_pairs);
	if (isnan(m->sync_speed) && isnan(w_f))
		return eha_err_set(err, "motor.induction: give 'sync_speed' (rad/s) or 'supply_frequency' (Hz) "
		                   "with 'pole_pairs'");
	if (!isnan(m->sync_speed) && !isnan(w_f) && fabs(m->sync_speed - w_f) > 1e-6 * w_f)
		return eha_err_set(err, "motor.induction: 'sync_speed' = %g rad/s disagrees with 'supply_frequency' = %g Hz "
		                   "and 'pole_pairs' = %g (2 pi f / p = %g rad/s); give one or make them agree",
		                   m->sync_speed, m->supply_frequency, m->pole_pairs, w_f);
	m->w_syn = isnan(m->sync_speed) ? w_f : m->sync_speed;
	if (m->curve.n > 0)
		return eha_induction_check_curve(m, err);
	return 0;
}

const eha_component_desc eha_motor_induction_desc = {
	.name = "motor.induction",
	.family = "motor",
	.doc = "fixed-speed induction motor on its stationary torque curve (Kloss or given)",
	.params = induction_params,
	.nparams = EHA_NPARAMS(induction_params),
	.size = sizeof(eha_motor_induction),
	.check = induction_check,
	.ops = &eha_motor_induction_ops,
};

int eha_induction_check_curve(eha_motor_induction *m, eha_err *err)
{
	const eha_table1 *c = &m->curve;
	if (c->x == NULL || c->y == NULL)
		return eha_err_set(err, "motor.induction: 'curve' has no data");
	if (eha_table1_check("motor.induction curve", c, err) < 0)
		return -1;
	int n = c->n;
	if (fabs(c->x[n - 1] - 1.0) > 1e-9)
		return eha_err_set(err, "motor.induction: curve must end at n/n_syn = 1 (synchronous speed), "
		                   "its last point is at %g", c->x[n - 1]);
	if (fabs(c->y[n - 1]) > 1e-9)
		return eha_err_set(err, "motor.induction: curve must be M/M_k = 0 at n/n_syn = 1, it is %g there "
		                   "(friction belongs to the load)", c->y[n - 1]);
	int ipk = 0;
	for (int i = 0; i < n; i++) {
		if (c->y[i] < 0.0)
			return eha_err_set(err, "motor.induction: curve point %d (n/n_syn = %g) has M/M_k = %g < 0: "
			                   "below synchronous speed the motor drives", i + 1, c->x[i], c->y[i]);
		if (c->y[i] > c->y[ipk])
			ipk = i;
	}
	/* normalised to the break-down torque: a peak far from 1 is a curve in
	   N m or one normalised to something else */
	if (c->y[ipk] < 0.9 || c->y[ipk] > 1.1)
		return eha_err_set(err, "motor.induction: curve peak M/M_k = %g at n/n_syn = %g; a curve normalised to "
		                   "the break-down torque peaks at 1 (accepted: 0.9 .. 1.1)", c->y[ipk], c->x[ipk]);
	m->curve_peak_x = c->x[ipk];
	m->curve_peak_y = c->y[ipk];
	return 0;
}

/* ------------------------------------------------------------ torque */

/* M/M_k at x = w/w_syn from the curve, continued point-symmetrically about (1, 0) */
static double curve_eval(const eha_motor_induction *m, double x)
{
	return x <= 1.0 ? eha_table1_eval(&m->curve, x) : -eha_table1_eval(&m->curve, 2.0 - x);
}

double eha_induction_torque(const eha_motor_induction *m, double w)
{
	if (m->curve.n > 0)
		return m->breakdown_torque * curve_eval(m, w / m->w_syn);
	double s = 1.0 - w / m->w_syn, sk = m->breakdown_slip;
	return 2.0 * m->breakdown_torque * s * sk / (s * s + sk * sk);
}

double eha_induction_breakdown_torque(const eha_motor_induction *m)
{
	return m->curve.n > 0 ? m->breakdown_torque * m->curve_peak_y : m->breakdown_torque;
}

double eha_induction_breakdown_speed(const eha_motor_induction *m)
{
	return m->curve.n > 0 ? m->w_syn * m->curve_peak_x : m->w_syn * (1.0 - m->breakdown_slip);
}

int eha_induction_beyond_breakdown(const eha_motor_induction *m, double w)
{
	double s = 1.0 - w / m->w_syn;
	double sk = m->curve.n > 0 ? 1.0 - m->curve_peak_x : m->breakdown_slip;
	return fabs(s) > sk;
}

/* ------------------------------------------------------------ power */

double eha_induction_power(const eha_motor_induction *m, double w, double *p_el, double *p_slip, double *p_stator)
{
	double M = eha_induction_torque(m, w);
	double pag = M * m->w_syn;
	double pel = pag >= 0.0 ? pag / m->stator_efficiency : pag * m->stator_efficiency;
	if (p_el)
		*p_el = pel;
	if (p_slip)
		*p_slip = M * (m->w_syn - w);
	if (p_stator)
		*p_stator = pel - pag;
	return M;
}

double eha_induction_slip_loss(const eha_motor_induction *m, double w)
{
	double ps;
	eha_induction_power(m, w, NULL, &ps, NULL);
	return ps;
}

double eha_induction_input_power(const eha_motor_induction *m, double w)
{
	double pe;
	eha_induction_power(m, w, &pe, NULL, NULL);
	return pe;
}

/* ------------------------------------------------------------ steady state */

int eha_induction_check_load(const eha_motor_induction *m, double t_load, eha_err *err)
{
	double mk = eha_induction_breakdown_torque(m);
	if (!isfinite(t_load))
		return eha_err_set(err, "motor.induction: load torque %g N m is not a finite number", t_load);
	if (fabs(t_load) > mk)
		return eha_err_set(err, "motor.induction: load torque %g N m exceeds the break-down torque %g N m "
		                   "(no stable speed: the motor %s)", t_load, mk,
		                   t_load > 0 ? "stalls" : "runs away as a generator");
	return 0;
}

/* x = w/w_syn on the stable branch where the curve gives M/M_k = a (0 <= a <= peak) */
static double curve_stable_x(const eha_motor_induction *m, double a)
{
	const eha_table1 *c = &m->curve;
	/* from synchronous speed down to the peak: the first crossing is the
	   stable one (the one nearest n_syn, where dM/dn < 0) */
	for (int i = c->n - 2; i >= 0 && c->x[i + 1] > m->curve_peak_x; i--) {
		double y0 = c->y[i], y1 = c->y[i + 1];
		double lo = y0 < y1 ? y0 : y1, hi = y0 < y1 ? y1 : y0;
		if (a < lo || a > hi)
			continue;
		if (y1 == y0)
			return c->x[i + 1];
		return c->x[i] + (a - y0) * (c->x[i + 1] - c->x[i]) / (y1 - y0);
	}
	return m->curve_peak_x;   /* a == peak exactly */
}

int eha_induction_steady_speed(const eha_motor_induction *m, double t_load, double *w, eha_err *err)
{
	if (eha_induction_check_load(m, t_load, err) < 0)
		return -1;
	if (m->curve.n > 0) {
		double x = curve_stable_x(m, fabs(t_load) / m->breakdown_torque);
		*w = m->w_syn * (t_load >= 0.0 ? x : 2.0 - x);
		return 0;
	}
	double a = t_load / m->breakdown_torque;
	double s = m->breakdown_slip * a / (1.0 + sqrt(1.0 - a * a));
	*w = m->w_syn * (1.0 - s);
	return 0;
}

/* ------------------------------------------------------------ operations */

#define RPM (60.0 / (2.0 * PI))

static double im_inertia(const void *m) { return ((const eha_motor_induction *)m)->inertia; }
static double im_zero(const void *m) { return 0.0; }
static double im_same(const void *m, double v) { return v; }
static double im_w_syn(const void *m) { return ((const eha_motor_induction *)m)->w_syn; }

/* on its stationary curve, friction included (Frischemeier 5.4) */
static void im_eval(const void *mv, const double *ms, const eha_motor_in *in, double *dms, eha_motor_out *out)
{
	const eha_motor_induction *m = mv;
	double p_elec, p_slip, p_stator;
	out->t_motor = eha_induction_power(m, in->w, &p_elec, &p_slip, &p_stator);
	out->wdot = (out->t_motor - in->t_load) / (m->inertia + in->j_load);
	out->pw[EHA_MT_ELECTRICAL] = p_elec;
	out->pw[EHA_MT_SLIP] = p_slip;
	out->pw[EHA_MT_STATOR] = p_stator;
}

/* no states: its speed is where its curve meets the load (steady_speed) */
static int im_hold(const void *m, double w, double t_load, double *ms, double *cmd, double *w_req, eha_err *err)
{
	*cmd = *w_req = 0.0;
	return 0;
}

static double im_rest_torque(const void *m, const double *ms) { return 0.0; }

/* the load taken at the first guess (the system iterates) */
static int im_steady_speed(const void *mv, double cmd, eha_shaft_load_fn load, void *ctx, double *w, eha_err *err)
{
	return eha_induction_steady_speed(mv, load(ctx, *w), w, err);
}

/* no envelope: the stationary curve M(w) */
static int im_torque_range(const void *mv, double w, double *lo, double *hi)
{
	*lo = *hi = eha_induction_torque(mv, w);
	return 0;
}

static double im_peak_torque(const void *mv) { return eha_induction_breakdown_torque(mv); }

static const char *im_describe(const void *mv, char *buf, size_t n)
{
	const eha_motor_induction *m = mv;
	snprintf(buf, n, "motor.induction: %s curve, M_k = %.3g N m at %.0f rpm, n_syn %.0f rpm",
	         m->curve.n > 0 ? "stationary" : "Kloss", eha_induction_breakdown_torque(m),
	         eha_induction_breakdown_speed(m) * RPM, m->w_syn * RPM);
	return buf;
}

const eha_motor_ops eha_motor_induction_ops = {
	.input = EHA_MOTOR_FIXED,
	.speed_source = 0,
	.states = 0,
	.terms = EHA_MT_BIT(EHA_MT_ELECTRICAL) | EHA_MT_BIT(EHA_MT_SLIP) | EHA_MT_BIT(EHA_MT_STATOR),
	.inertia = im_inertia,
	.breakaway = im_zero,
	.command_for_speed = im_same,
	.command_limit = im_same,
	.base_speed = im_w_syn,
	.eval = im_eval,
	.hold = im_hold,
	.stuck_state = NULL,
	.rest_torque = im_rest_torque,
	.stored = NULL,
	.steady_speed = im_steady_speed,
	.torque_range = im_torque_range,
	.peak_torque = im_peak_torque,
	.speed_max = im_w_syn,
	.describe = im_describe,
};
