/*
** pump.c -- the map-based fixed-displacement pump (see pump.h).
*/
#include "model/pump.h"
#include "model/pump_ops.h"

#include <math.h>
#include <stdio.h>

static const eha_param map_params[] = {
	{ "displacement", &EHA_DIM_DISPLACEMENT, offsetof(eha_pump_map, displacement), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/rad", "geometric displacement (\"9.94 cm3/rev\")" },
	{ "drain", &EHA_DIM_LEAK, offsetof(eha_pump_map, drain), 0.0, 0, INFINITY,
	  0, "m^3/(Pa s)", "case drain coefficient, each port to the case at reservoir pressure" },
};

const eha_component_desc eha_pump_map_desc = {
	.name = "pump.map",
	.family = "pump",
	.doc = "fixed-displacement pump from measured flow and torque maps",
	.params = map_params,
	.nparams = EHA_NPARAMS(map_params),
	.size = sizeof(eha_pump_map),
	.check = NULL,
	.ops = &eha_pump_map_ops,
};

static double sgn(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }

static int check_axis_start(const char *what, const double *x, double *floor_out, eha_err *err)
{
	if (x[0] < 0.0)
		return eha_err_set(err, "pump.map: %s axis starts at %g: the maps cover the first quadrant only (>= 0)", what, x[0]);
	if (floor_out)
		*floor_out = x[0] > 0.0 ? x[0] : x[1];
	return 0;
}

int eha_pump_map_check_tables(eha_pump_map *p, eha_err *err)
{
	const eha_table2 *f = &p->flow, *t = &p->torque;
	if (f->z == NULL || t->z == NULL)
		return eha_err_set(err, "pump.map: 'flow_map' and 'torque_map' are required");
	if (eha_table_check_axis("pump.map flow_map speed", f->x, f->nx, err) < 0 ||
	    eha_table_check_axis("pump.map flow_map pressure", f->y, f->ny, err) < 0 ||
	    eha_table_check_axis("pump.map torque_map speed", t->x, t->nx, err) < 0 ||
	    eha_table_check_axis("pump.map torque_map pressure", t->y, t->ny, err) < 0)
		return -1;
	if (check_axis_start("flow_map speed", f->x, NULL, err) < 0 ||
	    check_axis_start("flow_map pressure", f->y, &p->dp_floor, err) < 0 ||
	    check_axis_start("torque_map speed", t->x, NULL, err) < 0 ||
	    check_axis_start("torque_map pressure", t->y, NULL, err) < 0)
		return -1;
	double D = p->displacement;
	for (int i = 0; i < f->nx; i++)
		for (int j = 0; j < f->ny; j++) {
			double q = f->z[i * f->ny + j], ideal = D * f->x[i];
			if (!isfinite(q))
				return eha_err_set(err, "pump.map: flow_map[%d][%d] is not a finite number", i + 1, j + 1);
			/* a pump cannot deliver more than it displaces under pressure */
			if (f->y[j] > 0 && q > ideal * (1 + 1e-9) + 1e-15)
				return eha_err_set(err, "pump.map: flow_map at %g rad/s, %g Pa is %g m^3/s, more than D*w = %g m^3/s",
				                   f->x[i], f->y[j], q, ideal);
			if (i > 0 && !(q > f->z[(i - 1) * f->ny + j]))
				return eha_err_set(err, "pump.map: flow_map must increase with speed (at %g rad/s, %g Pa)", f->x[i], f->y[j]);
		}
	for (int i = 0; i < t->nx; i++)
		for (int j = 0; j < t->ny; j++) {
			double T = t->z[i * t->ny + j];
			if (!isfinite(T))
				return eha_err_set(err, "pump.map: torque_map[%d][%d] is not a finite number", i + 1, j + 1);
			if (T < D * t->y[j] * (1 - 1e-9))
				return eha_err_set(err, "pump.map: torque_map at %g rad/s, %g Pa is %g N m, less than the ideal D*dp = %g N m",
				                   t->x[i], t->y[j], T, D * t->y[j]);
		}
	if (p->speed.z != NULL) {
		const eha_table2 *s = &p->speed;
		if (eha_table_check_axis("pump.map speed_map flow", s->x, s->nx, err) < 0 ||
		    eha_table_check_axis("pump.map speed_map pressure", s->y, s->ny, err) < 0 ||
		    check_axis_start("speed_map flow", s->x, NULL, err) < 0 ||
		    check_axis_start("speed_map pressure", s->y, NULL, err) < 0)
			return -1;
		for (int k = 0; k < s->nx * s->ny; k++)
			if (!isfinite(s->z[k]))
				return eha_err_set(err, "pump.map: speed_map value %d is not a finite number", k + 1);
	}
	return 0;
}

int eha_pump_map_speed_rows(const eha_pump_map *p)
{
	return p->flow.nx < 8 ? 8 : p->flow.nx;
}

/*
** The speed map the controller needs, inverted from the flow map column by
** column (flow increases with speed at every pressure, checked above).  The
** flow axis runs from 0 to the largest flow of the map at zero pressure.
*/
void eha_pump_map_derive_speed(eha_pump_map *p, double *q_axis, double *z)
{
	const eha_table2 *f = &p->flow;
	int rows = eha_pump_map_speed_rows(p), ny = f->ny;
	double qmax = f->z[(f->nx - 1) * ny + 0];
	double col[512];
	int nx = f->nx > 512 ? 512 : f->nx;
	for (int r = 0; r < rows; r++)
		q_axis[r] = qmax * r / (rows - 1);
	for (int j = 0; j < ny; j++) {
		for (int i = 0; i < nx; i++)
			col[i] = f->z[i * ny + j];
		eha_table1 t = { nx, f->x, col };
		for (int r = 0; r < rows; r++) {
			int ok = 1;
			z[r * ny + j] = eha_table1_inverse(&t, q_axis[r], &ok);
		}
	}
	p->speed = (eha_table2){ rows, ny, q_axis, f->y, z };
}

double eha_pump_map_leak_coeff(const eha_pump_map *p, double aw, double adp)
{
	double dp = adp > p->dp_floor ? adp : p->dp_floor;
	double k = (p->displacement * aw - eha_table2_eval(&p->flow, aw, dp)) / dp;
	return k > 0.0 ? k : 0.0;
}

double eha_pump_map_flow(const eha_pump_map *p, double w, double dp, double *q_leak)
{
	double ql = eha_pump_map_leak_coeff(p, fabs(w), fabs(dp)) * dp;
	if (q_leak)
		*q_leak = ql;
	return p->displacement * w - ql;
}

double eha_pump_map_torque(const eha_pump_map *p, double w, double dp, double *t_loss)
{
	double adp = fabs(dp);
	double loss = eha_table2_eval(&p->torque, fabs(w), adp) - p->displacement * adp;
	if (loss < 0.0)
		loss = 0.0;
	if (t_loss)
		*t_loss = loss;
	return p->displacement * dp + sgn(w) * loss;
}

double eha_pump_map_speed_for(const eha_pump_map *p, double q, double dp)
{
	double adp = fabs(dp);
	double w0 = eha_table2_eval(&p->speed, 0.0, adp);   /* speed that only covers leakage */
	return sgn(q) * (eha_table2_eval(&p->speed, fabs(q), adp) - w0) + sgn(dp) * w0;
}

/* ------------------------------------------------------------ linear, servo */

#define LINEAR_COMMON \
	{ "leak_speed", &EHA_DIM_NONE, offsetof(eha_pump_linear, leak_speed), 0.0, 0, 1, \
	  EHA_P_HI_OPEN, "", "speed-related leakage K_Lin as a fraction of D w (Frischemeier eq. 10)" }, \
	{ "leak_pressure", &EHA_DIM_LEAK, offsetof(eha_pump_linear, leak_pressure), 0.0, 0, INFINITY, \
	  0, "m^3/(Pa s)", "pressure-related leakage K_Lp (Frischemeier eq. 10)" }, \
	{ "drain", &EHA_DIM_LEAK, offsetof(eha_pump_linear, drain), 0.0, 0, INFINITY, \
	  0, "m^3/(Pa s)", "case drain coefficient, each port to the case at reservoir pressure" }, \
	{ "inertia", &EHA_DIM_INERTIA, offsetof(eha_pump_linear, inertia), 0.0, 0, INFINITY, \
	  0, "kg m^2", "rotor inertia J_P, added to the motor's" }, \
	{ "viscous", &EHA_DIM_ROT_DAMPING, offsetof(eha_pump_linear, viscous), 0.0, 0, INFINITY, \
	  0, "N m s", "viscous friction torque coefficient d_P" }, \
	{ "friction", &EHA_DIM_TORQUE, offsetof(eha_pump_linear, friction), 0.0, 0, INFINITY, \
	  0, "N m", "Coulomb friction torque M_P,fric" }, \
	/* 1 bar: small against working pressures (100-300 bar), large against \
	   the solver's pressure tolerance, so the reversal is resolved smoothly */ \
	{ "dp_smooth", &EHA_DIM_PRESSURE, offsetof(eha_pump_linear, dp_smooth), 1e5, 0, INFINITY, \
	  EHA_P_LO_OPEN, "Pa", "pressure over which the speed-related leakage reverses (numerical)" }

static const eha_param linear_params[] = {
	{ "displacement", &EHA_DIM_DISPLACEMENT, offsetof(eha_pump_linear, displacement), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/rad", "geometric displacement (\"2.1 cm3/rev\")" },
	LINEAR_COMMON,
};

const eha_component_desc eha_pump_linear_desc = {
	.name = "pump.linear",
	.family = "pump",
	.doc = "fixed-displacement pump with linear leakage and friction",
	.params = linear_params,
	.nparams = EHA_NPARAMS(linear_params),
	.size = sizeof(eha_pump_linear),
	.check = NULL,
	.ops = &eha_pump_linear_ops,
};

static const eha_param servo_params[] = {
	{ "displacement", &EHA_DIM_DISPLACEMENT, offsetof(eha_pump_linear, displacement), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/rad", "largest displacement D_max (the limit +-D_max)" },
	{ "stroke_time", &EHA_DIM_TIME, offsetof(eha_pump_linear, stroke_time), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "s", "rate limit: time from zero to full displacement" },
	{ "wn", &EHA_DIM_FREQ, offsetof(eha_pump_linear, wn), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "natural frequency of the displacement PT2 (w_stell)" },
	/* Frischemeier gives no value; 0.7 is the usual tuning of a P-controlled
	   position loop with a lag (4.6 % overshoot) */
	{ "zeta", &EHA_DIM_NONE, offsetof(eha_pump_linear, zeta), 0.7, 0, INFINITY,
	  EHA_P_LO_OPEN, "", "damping ratio of the displacement PT2 (zeta_stell)" },
	LINEAR_COMMON,
};

const eha_component_desc eha_pump_servo_desc = {
	.name = "pump.servo",
	.family = "pump",
	.doc = "variable-displacement servopump with a rate-limited displacement lag",
	.params = servo_params,
	.nparams = EHA_NPARAMS(servo_params),
	.size = sizeof(eha_pump_linear),
	.check = NULL,
	.ops = &eha_pump_servo_ops,
};

/* ------------------------------------------------------------ operations */

static void map_eval(const void *pump, double w, double dp, double eps, double dir, double mu, eha_pump_point *p)
{
	const eha_pump_map *m = pump;
	double t_loss;
	(void)eps, (void)dir, (void)mu;
	p->D = m->displacement;
	p->q = eha_pump_map_flow(m, w, dp, &p->q_leak);
	double t = eha_pump_map_torque(m, w, dp, &t_loss);
	p->t_ideal = p->D * dp;
	p->t_fric = t - p->t_ideal;
}

static double map_speed_for(const void *pump, double q, double dp, double mu)
{
	(void)mu;
	return eha_pump_map_speed_for(pump, q, dp);
}

static double no_inertia(const void *pump) { (void)pump; return 0.0; }
static double map_drain(const void *pump) { return ((const eha_pump_map *)pump)->drain; }
static double no_breakaway(const void *pump) { (void)pump; return 0.0; }

const eha_pump_ops eha_pump_map_ops = {
	"pump.map", 0, 0, map_eval, map_speed_for, no_inertia, map_drain, no_breakaway, NULL, NULL
};

/* linear and servo: D_max times eps (1 for the fixed pump) */
static void linear_eval_d(const eha_pump_linear *l, double D, double w, double dp, double dir, eha_pump_point *p)
{
	p->D = D;
	p->q = eha_pump_linear_flow(l, D, w, dp, &p->q_leak);
	p->t_ideal = eha_pump_linear_torque(l, D, w, dp, dir, &p->t_fric);
}

static void linear_eval(const void *pump, double w, double dp, double eps, double dir, double mu, eha_pump_point *p)
{
	const eha_pump_linear *l = pump;
	(void)eps, (void)mu;
	linear_eval_d(l, l->displacement, w, dp, dir, p);
}

static void servo_eval(const void *pump, double w, double dp, double eps, double dir, double mu, eha_pump_point *p)
{
	const eha_pump_linear *l = pump;
	(void)mu;
	linear_eval_d(l, eps * l->displacement, w, dp, dir, p);
}

static double linear_speed_for(const void *pump, double q, double dp, double mu)
{
	const eha_pump_linear *l = pump;
	(void)mu;
	return eha_pump_linear_speed_for(l, l->displacement, q, dp);
}

static double linear_inertia(const void *pump) { return ((const eha_pump_linear *)pump)->inertia; }
static double linear_drain(const void *pump) { return ((const eha_pump_linear *)pump)->drain; }
static double linear_breakaway(const void *pump) { return ((const eha_pump_linear *)pump)->friction; }

/* the servopump's largest displacement */
static double servo_max_displacement(const void *pump) { return ((const eha_pump_linear *)pump)->displacement; }

/* its displacement: a rate-limited PT2 with stops at +-1 (pump.h) */
static void servo_rates(const void *pump, double eps, double r, double eps_cmd, double *deps, double *dr)
{
	const eha_pump_linear *p = pump;
	double wn = p->wn, rate_max = 1.0 / p->stroke_time;
	double epsd = r > rate_max ? rate_max : r < -rate_max ? -rate_max : r;
	if ((eps >= 1.0 && epsd > 0.0) || (eps <= -1.0 && epsd < 0.0))
		epsd = 0.0;
	*deps = epsd;
	*dr = wn * wn * (eps_cmd - eps) - 2.0 * p->zeta * wn * r;
}

const eha_pump_ops eha_pump_linear_ops = {
	"pump.linear", 0, 0, linear_eval, linear_speed_for, linear_inertia, linear_drain, linear_breakaway, NULL, NULL
};
const eha_pump_ops eha_pump_servo_ops = {
	"pump.servo", 1, 0, servo_eval, linear_speed_for, linear_inertia, linear_drain, linear_breakaway,
	servo_max_displacement, servo_rates
};
