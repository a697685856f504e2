/*
** fpvs.c -- the fixed-pump variable-speed EHA as one ODE (see fpvs.h).
**
** States: rod position x and velocity v, line pressures p_A and p_B (each
** side: cylinder chamber + dead volume + line), LuGre bristle deflection z,
** motor speed w and its rate, and the integral of the position error.
**
** Sign conventions: positive pump speed moves fluid from B to A, which
** extends the rod (x grows); dp = p_A - p_B; a positive load force opposes
** extension.  Pressures are gauge.
*/
#include "system/fpvs.h"

#include <math.h>

enum { X = EHA_FPVS_X, V = EHA_FPVS_V, PA = EHA_FPVS_PA, PB = EHA_FPVS_PB, Z = EHA_FPVS_Z,
       W = EHA_FPVS_W, WD = EHA_FPVS_WD, XI = EHA_FPVS_XI, NSTATES = EHA_FPVS_NSTATES };

enum { O_XREF, O_X, O_V, O_PA, O_PB, O_DP, O_W, O_WCMD, O_QDEM, O_QPUMP, O_QLEAK, O_QDRAIN,
       O_QCHECK, O_QRELIEF, O_FFRIC, O_FLOAD, O_FSTOP, O_TSHAFT, O_PHYD, O_Z, O_XI, NOUT };

static const eha_channel fpvs_outputs[NOUT] = {
	[O_XREF] = { "x_ref", "m", "position command" },
	[O_X] = { "x", "m", "rod position (0 at mid-stroke)" },
	[O_V] = { "v", "m/s", "rod velocity" },
	[O_PA] = { "p_A", "Pa", "pressure of side A (extends the rod)" },
	[O_PB] = { "p_B", "Pa", "pressure of side B" },
	[O_DP] = { "dp", "Pa", "load pressure p_A - p_B" },
	[O_W] = { "w", "rad/s", "motor and pump speed" },
	[O_WCMD] = { "w_cmd", "rad/s", "speed command after the limit" },
	[O_QDEM] = { "q_demand", "m^3/s", "flow demanded by the controller" },
	[O_QPUMP] = { "q_pump", "m^3/s", "pump flow B to A after internal leakage" },
	[O_QLEAK] = { "q_leak", "m^3/s", "pump internal leakage A to B" },
	[O_QDRAIN] = { "q_drain", "m^3/s", "case drain flow, both ports" },
	[O_QCHECK] = { "q_check", "m^3/s", "make-up flow through the check valves" },
	[O_QRELIEF] = { "q_relief", "m^3/s", "flow through the relief valves (A to B positive)" },
	[O_FFRIC] = { "F_friction", "N", "cylinder friction force" },
	[O_FLOAD] = { "F_load", "N", "load force (spring, damper, external)" },
	[O_FSTOP] = { "F_stop", "N", "end stop force" },
	[O_TSHAFT] = { "T_shaft", "N m", "pump shaft torque (torque map)" },
	[O_PHYD] = { "P_pump_hydraulic", "W", "pump hydraulic power dp * q_pump (EHA study eq. 9)" },
	[O_Z] = { "z", "m", "LuGre bristle deflection" },
	[O_XI] = { "error_integral", "m s", "integral of the position error" },
};

enum { P_SHAFT, P_RES, P_LOAD, P_PFRIC, P_PLEAK, P_DRAIN, P_CLEAK, P_CHECK, P_RELIEF, P_FRIC,
       P_STOPD, P_KIN, P_HYD, P_BRISTLE, P_STOPK, NPOWER };

static const eha_power_term fpvs_power[NPOWER] = {
	[P_SHAFT] = { "shaft", EHA_PW_INPUT, "pump shaft power T w (EHA study eq. 8)" },
	[P_RES] = { "reservoir", EHA_PW_INPUT, "reservoir pressure times net flow into the circuit" },
	[P_LOAD] = { "load", EHA_PW_OUTPUT, "rod output power F_load v (EHA study eq. 10)" },
	[P_PFRIC] = { "pump_friction", EHA_PW_LOSS, "pump torque loss: T w - D w dp" },
	[P_PLEAK] = { "pump_leakage", EHA_PW_LOSS, "pump internal leakage: q_leak dp" },
	[P_DRAIN] = { "pump_drain", EHA_PW_LOSS, "case drain throttling to reservoir pressure" },
	[P_CLEAK] = { "cylinder_leakage", EHA_PW_LOSS, "cylinder internal leakage" },
	[P_CHECK] = { "check_valves", EHA_PW_LOSS, "throttling in the make-up check valves" },
	[P_RELIEF] = { "relief_valves", EHA_PW_LOSS, "throttling in the relief valves" },
	[P_FRIC] = { "friction", EHA_PW_LOSS, "cylinder friction dissipation" },
	[P_STOPD] = { "end_stop", EHA_PW_LOSS, "end stop damping" },
	[P_KIN] = { "kinetic", EHA_PW_STORED, "kinetic energy of the moved mass" },
	[P_HYD] = { "hydraulic", EHA_PW_STORED, "compression energy of the fluid" },
	[P_BRISTLE] = { "bristle", EHA_PW_STORED, "LuGre bristle spring energy" },
	[P_STOPK] = { "end_stop_spring", EHA_PW_STORED, "end stop contact spring energy" },
};

static void fpvs_tolerances(const eha_system *s, double *atol)
{
	const eha_fpvs *a = (const eha_fpvs *)s;
	double stroke = a->cyl.stroke;
	atol[X] = 1e-7 * stroke;        /* 10 nm on a 0.1 m stroke */
	atol[V] = 1e-6;                 /* m/s */
	atol[PA] = atol[PB] = 10.0;     /* Pa: 1e-6 of the working pressure */
	atol[Z] = 1e-10;                /* m: bristles deflect ~1e-4 m */
	atol[W] = 1e-4;                 /* rad/s */
	atol[WD] = 1e-2;                /* rad/s^2 */
	atol[XI] = 1e-9 * stroke;       /* m s */
}

static int fpvs_initial(eha_system *s, double *y, eha_err *err)
{
	eha_fpvs *a = (eha_fpvs *)s;
	double x0 = eha_signal_eval(&s->command, -INFINITY);
	if (!(x0 >= a->cyl.x_min && x0 <= a->cyl.x_max))
		return eha_err_set(err, "fpvs: initial position %g m is outside the stroke [%g, %g] m",
		                   x0, a->cyl.x_min, a->cyl.x_max);
	for (int i = 0; i < NSTATES; i++)
		y[i] = 0.0;
	y[X] = x0;
	/* at rest: the pressure difference carries the load, the mean is the reservoir's */
	double dp = eha_load_force(&a->load, x0, 0.0) / a->cyl.area;
	y[PA] = a->res.pressure + 0.5 * dp;
	y[PB] = a->res.pressure - 0.5 * dp;
	a->stop = 0;
	return 0;
}

static int fpvs_eval(eha_system *s, double t, const double *y, double *ydot, double *out, double *pw)
{
	eha_fpvs *a = (eha_fpvs *)s;
	const double x = y[X], v = y[V], pa = y[PA], pb = y[PB], z = y[Z], w = y[W], wd = y[WD];
	const double A = a->cyl.area, beta = a->fluid.bulk_modulus, pr = a->res.pressure;
	const double dp = pa - pb;

	/* controller: error -> PI -> flow demand -> inverse speed map -> limit */
	double xref = eha_signal_eval(&s->command, t);
	double e = xref - x;
	double q_dem = a->ctrl.flow_gain * (a->ctrl.kp * e + a->ctrl.ki * y[XI]);
	double w_req = eha_pump_map_speed_for(&a->pump, q_dem, dp);
	double w_cmd = eha_motor_lag2_limit(&a->motor, w_req);
	int windup = a->ctrl.anti_windup > 0.5 && w_cmd != w_req && e * w_req > 0.0;

	/* flows (m^3/s) */
	double q_leak, q_pump = eha_pump_map_flow(&a->pump, w, dp, &q_leak);
	double qd_a = a->pump.drain * (pa - pr), qd_b = a->pump.drain * (pb - pr);
	double qc_a = a->has_check ? eha_check_flow(&a->check, pr - pa) : 0.0;
	double qc_b = a->has_check ? eha_check_flow(&a->check, pr - pb) : 0.0;
	double qr_ab = a->has_relief ? eha_relief_flow(&a->relief, dp) : 0.0;
	double qr_ba = a->has_relief ? eha_relief_flow(&a->relief, -dp) : 0.0;
	double q_cl = a->cyl.leakage * dp;
	double q_a = q_pump - qd_a + qc_a - qr_ab + qr_ba - q_cl;
	double q_b = -q_pump - qd_b + qc_b + qr_ab - qr_ba + q_cl;

	double va, vb;
	eha_cylinder_volumes(&a->cyl, x, &va, &vb);
	if (!(va > 0.0 && vb > 0.0))
		return 1;   /* a trial step far through an end stop: let CVODE retry smaller */

	/* forces (N) */
	double zd = 0.0, f_fric = a->has_friction ? eha_lugre_eval(&a->fric, v, z, &zd) : 0.0;
	double f_load = eha_load_force(&a->load, x, v);
	double f_stop = eha_cylinder_stop_force(&a->cyl, a->stop, x, v);
	double acc = (A * dp - f_fric - f_load - f_stop) / a->load.mass;

	ydot[X] = v;
	ydot[V] = acc;
	ydot[PA] = beta / va * (q_a - A * v);
	ydot[PB] = beta / vb * (q_b + A * v);
	ydot[Z] = zd;
	ydot[W] = wd;
	ydot[WD] = eha_motor_lag2_accel(&a->motor, w, wd, w_cmd);
	ydot[XI] = windup ? 0.0 : e;

	if (out == NULL && pw == NULL)
		return 0;
	double t_loss, torque = eha_pump_map_torque(&a->pump, w, dp, &t_loss);
	if (pw != NULL) {
		double s0z = a->has_friction ? eha_lugre_sigma0(&a->fric, z) * z : 0.0;
		pw[P_SHAFT] = torque * w;
		pw[P_RES] = pr * (qc_a + qc_b - qd_a - qd_b);
		pw[P_LOAD] = f_load * v;
		pw[P_PFRIC] = t_loss * fabs(w);
		pw[P_PLEAK] = q_leak * dp;
		pw[P_DRAIN] = qd_a * (pa - pr) + qd_b * (pb - pr);
		pw[P_CLEAK] = q_cl * dp;
		pw[P_CHECK] = qc_a * (pr - pa) + qc_b * (pr - pb);
		pw[P_RELIEF] = (qr_ab - qr_ba) * dp;
		pw[P_FRIC] = f_fric * v - s0z * zd;
		pw[P_STOPD] = a->stop ? a->cyl.stop_damping * v * v : 0.0;
		pw[P_KIN] = a->load.mass * v * acc;
		pw[P_HYD] = pa * va / beta * ydot[PA] + pb * vb / beta * ydot[PB];
		pw[P_BRISTLE] = s0z * zd;
		pw[P_STOPK] = a->stop ? (f_stop - a->cyl.stop_damping * v) * v : 0.0;
	}
	if (out != NULL) {
		out[O_XREF] = xref;
		out[O_X] = x;
		out[O_V] = v;
		out[O_PA] = pa;
		out[O_PB] = pb;
		out[O_DP] = dp;
		out[O_W] = w;
		out[O_WCMD] = w_cmd;
		out[O_QDEM] = q_dem;
		out[O_QPUMP] = q_pump;
		out[O_QLEAK] = q_leak;
		out[O_QDRAIN] = qd_a + qd_b;
		out[O_QCHECK] = qc_a + qc_b;
		out[O_QRELIEF] = qr_ab - qr_ba;
		out[O_FFRIC] = f_fric;
		out[O_FLOAD] = f_load;
		out[O_FSTOP] = f_stop;
		out[O_TSHAFT] = torque;
		out[O_PHYD] = dp * q_pump;
		out[O_Z] = z;
		out[O_XI] = y[XI];
	}
	return 0;
}

/* end stop contact: g0 crosses zero at x_max, g1 at x_min, in either mode */
static int fpvs_roots(eha_system *s, double t, const double *y, double *g)
{
	const eha_fpvs *a = (const eha_fpvs *)s;
	(void)t;
	g[0] = y[X] - a->cyl.x_max;
	g[1] = y[X] - a->cyl.x_min;
	return 0;
}

static int fpvs_event(eha_system *s, double t, double *y, const int *dir)
{
	eha_fpvs *a = (eha_fpvs *)s;
	(void)t;
	(void)y;
	if (dir == NULL)
		return 0;           /* a step in the command: nothing to switch */
	if (dir[0] != 0)
		a->stop = dir[0] > 0 ? 1 : 0;
	if (dir[1] != 0)
		a->stop = dir[1] < 0 ? -1 : 0;
	return 0;
}

static void fpvs_stored_energy(const eha_system *s, const double *y, double *E)
{
	const eha_fpvs *a = (const eha_fpvs *)s;
	for (int i = 0; i < NPOWER; i++)
		E[i] = NAN;
	E[P_KIN] = 0.5 * a->load.mass * y[V] * y[V];
	E[P_BRISTLE] = a->has_friction ? eha_lugre_energy(&a->fric, y[Z]) : 0.0;
	double d = a->stop > 0 ? y[X] - a->cyl.x_max : a->stop < 0 ? y[X] - a->cyl.x_min : 0.0;
	E[P_STOPK] = 0.5 * a->cyl.stop_stiffness * d * d;
}

const eha_system_class eha_fpvs_class = {
	.architecture = "fpvs",
	.nstates = NSTATES,
	.nroots = 2,
	.noutputs = NOUT,
	.npower = NPOWER,
	.outputs = fpvs_outputs,
	.power = fpvs_power,
	.out_position = O_X,
	.out_command = O_XREF,
	.tolerances = fpvs_tolerances,
	.initial = fpvs_initial,
	.eval = fpvs_eval,
	.roots = fpvs_roots,
	.event = fpvs_event,
	.stored_energy = fpvs_stored_energy,
};
