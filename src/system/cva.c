/*
** cva.c -- the valve-controlled actuator as one ODE (see cva.h).
**
** The full state vector is
**   x, v          rod position and velocity
**   p_A, p_B      chamber pressures (chamber + dead volume + valve passages)
**   p_P, p_T      valve port P and port T node pressures
**   p_S           supply outlet pressure (supply.relief, supply.pump;
**                 supply.compensated with a volume)
**   K_r           relief valve opening (supply.pump with a spool lag)
**   x_v, x_vd     spool position and, for a second-order spool, its rate
**   z             LuGre bristle deflection
**   xi            integral of the position error
** and each actuator keeps the states its components have (eha_layout):
** without a pressure line p_P is p_S (or the constant supply's pressure),
** without a return line p_T is the reservoir's.
**
** Flows, each computed once and used by the node equations and the ledger:
**   q_line   = eha_line_flow(p_S - p_P)       pressure line, supply -> P (none: q_P)
**   q_return = eha_line_flow(p_T - p_res)     return line, T -> reservoir (none: q_T)
**   valve    q_P, q_T, q_A, q_B per model (servovalve.h), edge losses
**   cylinder q_cl = C_ip (p_A - p_B), q_e = C_ep p
**   dp_P/dt = beta/V_P (q_line - q_P),  dp_T/dt = beta/V_T (q_T - q_return)
**   dp_S/dt = beta/V_S (q_pump - q_relief - q_line)
**   dK_r/dt = (K_s(p_S) - K_r) / tau              supply.pump's relief lag
**
** Why the line flow is the inverse of the loss law rather than a state: the
** lines of Yang's rig (10 m of 10 and 16 mm tube) have a flow time constant
** rho l / (A R) of well under a millisecond at the resistance their losses
** give, far below anything the actuator does; a resistive line between two
** capacitive nodes is the lumping that keeps the loss law exact (Yang eqs
** 1-10 are steady-flow laws).
**
** Energy: every flow carries p q (gauge) across each boundary, so
**   supply + reservoir = load + losses + d/dt(kinetic + compression + springs)
** holds term by term: the valve's edge losses sum to p_P q_P - p_T q_T -
** p_A q_A - p_B q_B, each line's to (p_in - p_out) q, and each node's p q_in
** is p V/beta dp/dt plus the piston work p A v the rod accounts.
*/
#include "system/cva.h"

#include "model/registry.h"
#include "system/modes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { X, V, PA, PB, PP, PT, PS, XR, XV, XVD, Z, XI, RIG, NFULL = RIG + EHA_RIG_NSTATES };

static const eha_channel states[NFULL] = {
	[X] = { "x", "m", "rod position" },
	[V] = { "v", "m/s", "rod velocity" },
	[PA] = { "p_A", "Pa", "pressure of chamber A" },
	[PB] = { "p_B", "Pa", "pressure of chamber B" },
	[PP] = { "p_P", "Pa", "pressure at the servo valve's port P" },
	[PT] = { "p_T", "Pa", "pressure at the servo valve's port T" },
	[PS] = { "p_S", "Pa", "supply pressure (a supply with a volume)" },
	[XR] = { "relief_opening", "m^3/(s Pa^0.5)", "supply relief valve opening, its flow per sqrt(Pa) (a relief with a lag)" },
	[XV] = { "x_spool", "m", "spool position" },
	[XVD] = { "x_spool_rate", "m/s", "spool velocity (second-order spool)" },
	[Z] = { "z", "m", "LuGre bristle deflection" },
	[XI] = { "error_integral", "m s", "integral of the position error" },
	[RIG] = EHA_ROD_RIG_STATES,        /* RIG .. RIG + EHA_RIG_NSTATES - 1 */
};

enum { O_XREF, O_X, O_V, O_PA, O_PB, O_DP, O_PS, O_PP, O_PT, O_UCTRL, O_QDEM, O_UVALVE, O_XSPOOL,
       O_XSPOOLCMD, O_QLINE, O_QRETURN, O_QPUMP, O_QRELIEF, O_QPLEAK, O_XR, O_QVA, O_QVB, O_QVLEAK, O_QCLEAK, O_QEXT,
       O_FFRIC, O_FLOAD, O_FEXT, O_FDAMP, O_FSTOP, O_PYANG, O_Z, O_XI, O_GASA, O_GASB, O_GASP, O_GAST, O_GASS, O_RIG,
       NOUT = O_RIG + EHA_ROD_RIG_NCHANNELS };

static const eha_channel outputs[NOUT] = {
	[O_XREF] = EHA_ROD_CH_XREF,
	[O_X] = EHA_ROD_CH_X,
	[O_V] = EHA_ROD_CH_V,
	[O_PA] = { "p_A", "Pa", "pressure of chamber A (extends the rod)" },
	[O_PB] = { "p_B", "Pa", "pressure of chamber B" },
	[O_DP] = EHA_ROD_CH_DP,
	[O_PS] = { "p_S", "Pa", "supply outlet pressure (reservoir + pump pressure rise)" },
	[O_PP] = { "p_P", "Pa", "servo valve port P pressure (Yang's P_s)" },
	[O_PT] = { "p_T", "Pa", "servo valve port T pressure (Yang's P_t)" },
	[O_UCTRL] = { "u_ctrl", "m", "controller output before the output gain" },
	[O_QDEM] = { "q_demand", "m^3/s", "flow demanded by the controller (flow_gain)" },
	[O_UVALVE] = { "u_valve", "V", "servo valve command" },
	[O_XSPOOL] = { "x_spool", "m", "spool position the flow law uses" },
	[O_XSPOOLCMD] = { "x_spool_cmd", "m", "spool target K_v u after the stroke limit (Yang eq 19)" },
	[O_QLINE] = { "q_line", "m^3/s", "pressure line flow, supply to port P" },
	[O_QRETURN] = { "q_return", "m^3/s", "return line flow, port T to the reservoir" },
	[O_QPUMP] = { "q_pump", "m^3/s", "flow delivered by the supply pump" },
	[O_QRELIEF] = { "q_relief", "m^3/s", "flow through the supply relief valve" },
	[O_QPLEAK] = { "q_pump_leak", "m^3/s", "supply pump leakage back to the reservoir (supply.pump)" },
	[O_XR] = { "relief_opening", "m^3/(s Pa^0.5)", "supply relief valve opening q_relief / sqrt(dp) (supply.pump)" },
	[O_QVA] = { "q_valve_A", "m^3/s", "valve flow into port A (Yang's q_L when > 0)" },
	[O_QVB] = { "q_valve_B", "m^3/s", "valve flow into port B" },
	[O_QVLEAK] = { "q_valve_leak", "m^3/s", "clearance leakage part of the flow from port P" },
	[O_QCLEAK] = { "q_cyl_leak", "m^3/s", "cylinder internal leakage A to B" },
	[O_QEXT] = { "q_external", "m^3/s", "external leakage of the cylinder, both chambers" },
	[O_FFRIC] = EHA_ROD_CH_FORCES,     /* O_FFRIC .. O_FSTOP */
	[O_PYANG] = { "P_valve_yang", "W", "valve throttling loss as Yang eq 11 prints it, (P_s - P_t - |p_L|) |q_A|" },
	[O_Z] = EHA_ROD_CH_Z,
	[O_XI] = EHA_ROD_CH_XI,
	[O_GASA] = { "gas_A", "1", "free gas and vapour per liquid volume of chamber A (cavitation, fluid.h)" },
	[O_GASB] = { "gas_B", "1", "free gas and vapour per liquid volume of chamber B" },
	[O_GASP] = { "gas_P", "1", "free gas and vapour per liquid volume at valve port P" },
	[O_GAST] = { "gas_T", "1", "free gas and vapour per liquid volume at valve port T" },
	[O_GASS] = { "gas_S", "1", "free gas and vapour per liquid volume of the supply volume" },
	[O_RIG] = EHA_ROD_RIG_CHANNELS,    /* O_RIG .. */
};

enum { P_SUP, P_RES, P_LOAD, P_PUMP, P_PLEAK, P_RELIEF, P_PLINE, P_RLINE, P_THROT, P_VLEAK, P_CLEAK, P_CEXT,
       P_FRIC, P_DAMP, P_STOPD, P_KIN, P_HYD, P_GAS, P_BRISTLE, P_STOPK, NPOWER };

static const eha_power_term terms[NPOWER] = {
	[P_SUP] = { "supply", EHA_PW_INPUT, EHA_STAGE_LINES, "supply input: p q of a constant-pressure source, the pump shaft power otherwise" },
	[P_RES] = { "reservoir", EHA_PW_INPUT, EHA_STAGE_LINES, "reservoir pressure times the net flow drawn from it" },
	[P_LOAD] = EHA_ROD_TERM_LOAD("rod output power F_load v"),
	[P_PUMP] = { "supply_pump", EHA_PW_LOSS, EHA_STAGE_LINES, "supply pump loss: shaft power minus dp q_pump (efficiency, leakage)" },
	[P_PLEAK] = { "supply_pump_leakage", EHA_PW_LOSS, EHA_STAGE_LINES, "supply pump leakage dp q_leak (supply.pump)" },
	[P_RELIEF] = { "supply_relief", EHA_PW_LOSS, EHA_STAGE_LINES, "throttling in the supply relief valve" },
	[P_PLINE] = { "pressure_line", EHA_PW_LOSS, EHA_STAGE_LINES, "pressure line loss (Yang eq 8)" },
	[P_RLINE] = { "return_line", EHA_PW_LOSS, EHA_STAGE_LINES, "return line loss (Yang eq 9)" },
	[P_THROT] = { "valve_throttling", EHA_PW_LOSS, EHA_STAGE_LINES, "servo valve throttling, the four edges summed (Yang eq 11)" },
	[P_VLEAK] = { "valve_leakage", EHA_PW_LOSS, EHA_STAGE_LINES, "servo valve clearance leakage P to T" },
	[P_CLEAK] = { "cylinder_leakage", EHA_PW_LOSS, EHA_STAGE_CYLINDER, "cylinder internal leakage (Yang eq 13)" },
	[P_CEXT] = { "cylinder_external_leakage", EHA_PW_LOSS, EHA_STAGE_CYLINDER, "cylinder external leakage to ambient" },
	[P_FRIC] = EHA_ROD_TERM_FRICTION,
	[P_DAMP] = EHA_ROD_TERM_DAMPER,
	[P_STOPD] = EHA_ROD_TERM_END_STOP,
	[P_KIN] = EHA_ROD_TERM_KINETIC,
	[P_HYD] = { "hydraulic", EHA_PW_STORED, EHA_STAGE_CYLINDER, "compression energy of the fluid, every pressure node" },
	[P_GAS] = { "gas", EHA_PW_STORED, EHA_STAGE_CYLINDER, "p q of the flow that fills or empties free gas and vapour (cavitation)" },
	[P_BRISTLE] = EHA_ROD_TERM_BRISTLE,
	[P_STOPK] = EHA_ROD_TERM_END_STOP_SPRING,
};

/* where the rod's ledger rows sit in this system's ledger */
static const eha_rod_rows rod_rows = {
	.load = P_LOAD, .friction = P_FRIC, .damper = P_DAMP, .end_stop = P_STOPD,
	.kinetic = P_KIN, .bristle = P_BRISTLE, .end_stop_spring = P_STOPK,
};

/* the structs their operations take: every member of a union sits at its address */
static const void *supply_struct(const eha_cva *a) { return &a->sup_const; }
static const void *valve_struct(const eha_cva *a) { return &a->sv_lin; }

static const eha_spool *spool_of(const eha_cva *a)
{
	return a->valve_ops->spool(valve_struct(a));
}

static int has_supply_state(const eha_cva *a) { return a->vol_s > 0.0; }

/* full-vector helpers */
static void expand(const eha_cva *a, const double *y, double *full)
{
	eha_layout_expand(&a->layout, NFULL, y, full);
}

static void compress(const eha_cva *a, const double *full, double *y)
{
	eha_layout_compress(&a->layout, full, y);
}

static double pline_dp(const eha_cva *a, double q)
{
	return a->direct_p ? 0.0 : eha_line_dp(&a->pressure_line, a->nu, a->fluid.density, q, NULL);
}

static double rline_dp(const eha_cva *a, double q)
{
	return a->direct_t ? 0.0 : eha_line_dp(&a->return_line, a->nu, a->fluid.density, q, NULL);
}

/* ------------------------------------------------------------ the supply */

/* what surrounds the supply: the pressure line, the oil, the reservoir, V_S */
static void supply_env(const eha_cva *a, eha_supply_env *env)
{
	env->line = a->direct_p ? NULL : &a->pressure_line;
	env->nu = a->nu;
	env->rho = a->fluid.density;
	env->beta = a->fluid.bulk_modulus;
	env->p_res = a->res.pressure;
	env->volume = a->vol_s;
}

/* pp: port P at the line's end; without a line the consumers draw q_out at the outlet */
static void supply_eval(const eha_cva *a, double ps_state, double xr, double pp, double q_out, eha_supply_point *o)
{
	eha_supply_env env;
	supply_env(a, &env);
	a->supply_ops->eval(supply_struct(a), &env, ps_state, xr, pp, q_out, o);
}

/* the supply's outlet pressure: its state, or a constant supply's own (a
   direct connection to a static characteristic is refused at init) */
static double supply_outlet(const eha_cva *a, double ps_state)
{
	if (has_supply_state(a))
		return ps_state;
	eha_supply_env env;
	supply_env(a, &env);
	return a->supply_ops->initial(supply_struct(a), &env);
}

/* the port pressures the valve sees: the node states, or the supply's outlet
   and the reservoir where a line is absent */
static double port_p(const eha_cva *a, const double *Y)
{
	return a->direct_p ? supply_outlet(a, Y[PS]) : Y[PP];
}

static double port_t(const eha_cva *a, const double *Y)
{
	return a->direct_t ? a->res.pressure : Y[PT];
}

/* ------------------------------------------------------------ the valve */

static void valve_eval(const eha_cva *a, double xv, double pp, double pt, double pa, double pb, eha_servovalve_flows *f)
{
	a->valve_ops->flows(valve_struct(a), a->fluid.density, xv, pp, pt, pa, pb, f);
}

/* controller output u (m) -> valve command (V); sets *limited when the spool
   target is at its stroke */
static double valve_command(const eha_cva *a, double u, double *q_dem, int *limited)
{
	const eha_spool *sp = spool_of(a);
	double uv;
	if (a->out_kind == EHA_CTRL_FLOW) {
		*q_dem = a->out_gain * u;
		uv = *q_dem / (a->kq0 * sp->command_gain);
	} else
		uv = a->out_gain * u;
	*limited |= fabs(sp->command_gain * uv) > sp->stroke;
	return uv;
}

/* ------------------------------------------------------------ the ODE */

static void cva_tolerances(const eha_system *s, double *nominal)
{
	const eha_cva *a = (const eha_cva *)s;
	double full[NFULL];
	double stroke = a->rod.cyl.stroke, xs = spool_of(a)->stroke;
	/* nominal sizes: times rtol (1e-6 by default) they are the absolute tolerances */
	full[X] = 0.1 * stroke;         /* 12 nm on Yang's 120 mm stroke at 1e-6 */
	full[V] = 1.0;                  /* m/s */
	/*
	** The chambers at the width of the cavitation band p_rel - p_vap (100 kPa
	** by default; fluid.h): a chamber that cavitates changes its stiffness a
	** thousandfold within it, and its gas collapses over a few kPa.  On 1e7 Pa
	** (1 kPa of absolute error at rtol 1e-4) a loose step missed the
	** collapse of the benchmark's chamber A (examples/position_servo.lua) and
	** ran it to the floor with as much vapour as 120 chambers; on the band a
	** looser tolerance only costs accuracy.  Above the band the relative
	** part rules: a chamber at 14 MPa is held to rtol 14 MPa either way.
	*/
	full[PA] = full[PB] = fmin(1e7, a->fluid.gas_release - a->fluid.vapour);
	full[PP] = full[PT] = full[PS] = 1e7;   /* Pa: 10 Pa at 1e-6, < 1e-6 of a 28 MPa supply */
	a->supply_ops->relief_state(supply_struct(a), &full[XR]);   /* its flow at the cracking pressure */
	full[XV] = 0.1 * xs;            /* of the spool stroke */
	full[XVD] = 100.0 * xs;         /* 1/s times the stroke */
	full[Z] = 1e-4;                 /* m: bristles deflect ~1e-4 m */
	full[XI] = 1e-3 * stroke;       /* m s */
	if (a->rod.has_rig)
		eha_rig_nominal(&a->rod.rig, &full[RIG]);
	compress(a, full, nominal);
}

/*
** The ideal open-loop command for the rod velocity v against the force f:
** the spool opening that passes q = A v (A_A extending, A_B retracting) at
** the no-load flow gain K_q0 reduced by the load pressure, q = K_q0 x_v
** sqrt(1 - p_L / p_n) with p_L = f / A against the motion (Yang eq 16's
** orifice law; doc/papers.md), the valve's command for x_v.  No leakage is
** made up.
*/
static int cva_velocity_command(const eha_system *s, double v, double f, double *cmd, eha_err *err)
{
	const eha_cva *a = (const eha_cva *)s;
	const double area = v >= 0.0 ? a->rod.cyl.area : a->rod.cyl.area_b;
	const double p_load = (v >= 0.0 ? f : -f) / area;
	if (!(a->kq0 > 0.0) || !(a->p_nominal > 0.0))
		return eha_err_set(err, "cva: the servo valve has no flow gain at the supply pressure");
	if (!(p_load < a->p_nominal))
		return eha_err_set(err, "cva: the load of %g N needs %g MPa, at or above the supply's %g MPa: no opening "
		                   "moves the rod against it", f, p_load * 1e-6, a->p_nominal * 1e-6);
	const eha_spool *sp = spool_of(a);
	double xv = area * v / (a->kq0 * sqrt(1.0 - p_load / a->p_nominal));
	*cmd = xv / sp->command_gain;
	return 0;
}

/*
** A stated start (base.has_start_p, act:run{ start = { pressure = ... } }):
** no equilibrium, a circuit switched on.  Every pressure node at start_p,
** the rod at rest at full[X], the spool centred and still, the relief at
** the opening start_p asks for (closed below its cracking pressure), the
** controller's integral at zero.  full[] holds the position; the rest is
** filled here and compressed into y.
*/
static int start_stated(eha_cva *a, double *full, double *y, eha_err *err)
{
	eha_system *s = &a->base;
	const double p = s->start_p, floor = a->fluid.vapour - a->fluid.ambient;
	if (!(p > floor) || !isfinite(p))
		return eha_err_set(err, "%s: start pressure %g Pa is out of range (accepted: above the vapour pressure, "
		                   "> %g Pa gauge)", a->cls.architecture, p, floor);
	full[V] = full[XV] = full[XVD] = full[Z] = full[XI] = 0.0;
	full[PA] = full[PB] = full[PP] = full[PT] = full[PS] = p;
	eha_supply_point ss;
	supply_eval(a, p, 0.0, p, 0.0, &ss);
	full[XR] = ss.relief_target;
	double f_ext = eha_system_load(s, 0.0, full[X], 0.0);
	if (s->fn_failed)
		return eha_err_set(err, "%s: the load function failed at t = 0 s", a->cls.architecture);
	if (a->rod.has_rig)
		eha_rig_rest(&a->rod.rig, f_ext, &full[RIG]);
	eha_rod_reset(&a->rod);
	s->u_hold = 0.0;
	compress(a, full, y);
	if (eha_system_sample(s, 0.0, y, 1) < 0)
		return eha_err_set(err, "%s: the controller function failed at t = 0 s", a->cls.architecture);
	return 0;
}

static int cva_initial(eha_system *s, double *y, eha_err *err)
{
	eha_cva *a = (eha_cva *)s;
	const char *arch = a->cls.architecture;
	double full[NFULL] = { 0 };
	if (!s->open_loop && isnan(a->out_gain))
		return eha_err_set(err, "%s: closed loop needs a control output gain: 'voltage_gain' (valve command V per m) "
		                   "or 'flow_gain' (m^2/s)", arch);
	double x0, f_ext;
	if (eha_system_rest(s, a->rod.cyl.x_min, a->rod.cyl.x_max, &x0, &f_ext, err) < 0)
		return -1;
	full[X] = x0;
	if (s->has_start_p)
		return start_stated(a, full, y, err);
	/*
	** At rest under the load: the chambers carry it, and the spool sits just
	** off centre so that the valve feeds the cylinder's leakage exactly
	** (a critical-centre valve holds a loaded rod with an offset that grows
	** with its leakage).  For given port pressures, Newton on the spool
	** position x_v and p_A (p_B from the force balance) zeroes the net flow
	** into both chambers; around it a few fixed-point steps on (p_S, p_P,
	** p_T) find the node pressures with the lines' drops (tiny: the map
	** contracts at once).
	*/
	const double pr = a->res.pressure, AA = a->rod.cyl.area, AB = a->rod.cyl.area_b;
	const double f_net = f_ext + eha_load_force(&a->rod.load, x0, 0.0);
	const eha_spool *sp = spool_of(a);
	eha_supply_env env;
	supply_env(a, &env);
	double ps = a->supply_ops->initial(supply_struct(a), &env), pp = ps, pt = pr, pa, pb, xv = 0.0;
	eha_rod_rest_pressures(&a->rod, x0, f_ext, 0.5 * (pp + pt), &pa, &pb);
	for (int it = 0; it < 30; it++) {
		eha_servovalve_flows vf;
		for (int k = 0; k < 40; k++) {
			/* residuals: the net inflow of each chamber at rest */
			double r[2] = { 0.0, 0.0 }, J[2][2];
			const double h[2] = { 1e-6 * sp->stroke, 1e-6 * (fabs(pp - pt) + 1e5) };
			for (int c = -1; c < 2; c++) {
				double xx = xv + (c == 0 ? h[0] : 0.0), pxa = pa + (c == 1 ? h[1] : 0.0);
				double pxb = (AA * pxa - f_net) / AB;
				valve_eval(a, xx, pp, pt, pxa, pxb, &vf);
				double q_cl = a->rod.cyl.leakage * (pxa - pxb), ext = a->rod.cyl.external_leakage;
				double ra = vf.q_a - q_cl - ext * pxa, rb = vf.q_b + q_cl - ext * pxb;
				if (c < 0) {
					r[0] = ra;
					r[1] = rb;
				} else {
					J[0][c] = (ra - r[0]) / h[c];
					J[1][c] = (rb - r[1]) / h[c];
				}
			}
			double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
			if (!(fabs(det) > 0.0) || !isfinite(det))
				break;
			double dx = (r[0] * J[1][1] - r[1] * J[0][1]) / det;
			double dpa = (J[0][0] * r[1] - J[1][0] * r[0]) / det;
			xv -= dx;
			pa -= dpa;
			xv = fmax(-sp->stroke, fmin(sp->stroke, xv));
			pb = (AA * pa - f_net) / AB;
			if (fabs(dx) < 1e-12 * sp->stroke && fabs(dpa) < 1e-9 * (fabs(pp) + 1e5))
				break;
		}
		valve_eval(a, xv, pp, pt, pa, pb, &vf);
		ps = a->supply_ops->rest(supply_struct(a), &env, vf.q_p, pp);
		pp = ps - pline_dp(a, vf.q_p);   /* = ps without a line */
		pt = pr + rline_dp(a, vf.q_t);
	}
	/* a chamber the valve would have to hold below the vapour pressure, or
	   beyond its ports: a load the valve cannot hold at rest */
	double floor = a->fluid.vapour - a->fluid.ambient;
	if (!(pa > floor && pb > floor) || !isfinite(pa) || fabs(xv) >= sp->stroke)
		return eha_err_set(err, "%s: no equilibrium under the initial load of %g N: it needs %g MPa across the "
		                   "cylinder, more than the valve's ports (%g and %g MPa) can hold", arch, f_ext,
		                   fabs(f_net / AA) * 1e-6, pp * 1e-6, pt * 1e-6);
	/* the spool at rest at x_v, commanded there (open loop: where the
	   valve's own command puts it) */
	double uv = xv / sp->command_gain;
	full[XV] = s->open_loop ? eha_spool_target(sp, eha_system_command(s, s->command_fn ? 0.0 : -INFINITY)) : xv;
	full[XVD] = 0.0;
	if (!s->open_loop && !s->sample_fn) {
		/* the position controller's output that commands it (valve_command inverted) */
		double u0 = a->out_kind == EHA_CTRL_FLOW ? uv * a->kq0 * sp->command_gain / a->out_gain : uv / a->out_gain;
		const eha_pid *c = &a->ctrl;
		if (c->ki > 0.0)
			full[XI] = u0 / c->ki;
		else if (c->kp > 0.0 && u0 != 0.0) {
			double e = u0 / c->kp;
			e += e > 0.0 ? c->deadband : -c->deadband;
			full[X] = x0 - e;   /* a P law holds the rod short of the command */
		}
	}
	full[PA] = pa;
	full[PB] = pb;
	full[PP] = pp;
	full[PT] = pt;
	full[PS] = ps;
	eha_supply_point ss;             /* a lagging relief at the opening its rest pressure asks for */
	supply_eval(a, ps, 0.0, pp, 0.0, &ss);
	full[XR] = ss.relief_target;
	if (a->rod.has_rig)            /* the rig at rest holding its command, the load the chambers carry */
		eha_rig_rest(&a->rod.rig, f_ext, &full[RIG]);
	eha_rod_reset(&a->rod);
	s->u_hold = 0.0;
	compress(a, full, y);
	if (eha_system_sample(s, 0.0, y, 1) < 0)
		return eha_err_set(err, "%s: the controller function failed at t = 0 s", arch);
	return 0;
}

static int cva_eval(eha_system *s, double t, const double *y, double *ydot, double *out, double *pw)
{
	eha_cva *a = (eha_cva *)s;
	double Y[NFULL], D_[NFULL] = { 0 };
	expand(a, y, Y);
	const double x = Y[X], v = Y[V], pa = Y[PA], pb = Y[PB], pp = port_p(a, Y), pt = port_t(a, Y);
	const double AA = a->rod.cyl.area, AB = a->rod.cyl.area_b, beta = a->fluid.bulk_modulus, pr = a->res.pressure;
	const double dp = pa - pb;
	const eha_spool *sp = spool_of(a);

	/* controller and output stage */
	double cmd = eha_system_command(s, t);
	if (s->fn_failed)
		return -1;
	double xref = NAN, e = 0.0, u = NAN, q_dem = NAN, uv;
	int limited = 0;
	if (s->open_loop) {
		uv = cmd;                               /* the command is the valve's own input, V */
	} else {
		xref = cmd;
		e = xref - x;
		double u_lim = eha_system_control(s, &a->ctrl, t, e, Y[XI], v, &u, &limited);
		uv = valve_command(a, u_lim, &q_dem, &limited);
	}
	int windup = a->ctrl.anti_windup > 0.5 && limited && e * u > 0.0;

	/* the spool */
	if (eha_spool_order(sp) > 0)
		eha_spool_rhs(sp, uv, &Y[XV], &D_[XV]);
	double xv = eha_spool_position(sp, uv, &Y[XV]);

	/* flows (m^3/s) */
	eha_servovalve_flows vf;
	valve_eval(a, xv, pp, pt, pa, pb, &vf);
	eha_supply_point ss;
	supply_eval(a, Y[PS], Y[XR], pp, vf.q_p, &ss);
	double q_ret = a->direct_t ? vf.q_t : eha_line_flow(&a->return_line, a->nu, a->fluid.density, pt - pr);
	double qe_a = a->rod.cyl.external_leakage * pa, qe_b = a->rod.cyl.external_leakage * pb;
	double q_cl = a->rod.cyl.leakage * dp;
	double q_a = vf.q_a - q_cl - qe_a;
	double q_b = vf.q_b + q_cl - qe_b;

	double va, vb;
	eha_cylinder_volumes(&a->rod.cyl, x, &va, &vb);
	if (!(va > 0.0 && vb > 0.0))
		return 1;   /* a trial step far through an end stop: let CVODE retry smaller */
	if (!isfinite(ss.q_line) || !isfinite(q_ret))
		return 1;

	/* forces (N) */
	double f_ext = eha_rod_external(&a->rod, s, t, x, v, &Y[RIG]);
	eha_rig_out ro = { 0 };
	if (a->rod.has_rig)
		eha_rod_rig_rates(&a->rod, s, beta, t, x, v, &Y[RIG], &D_[RIG], &ro);
	if (s->fn_failed)
		return -1;
	eha_rod_forces rf;
	eha_rod_eval(&a->rod, x, v, Y[Z], pa, pb, f_ext, &rf);

	D_[X] = rf.xdot;
	D_[V] = rf.acc;
	/* the volume equations with the cavitation compliance (fluid.h):
	   V (1/beta + C) dp/dt = net inflow at every node */
	double gas[5], comp[5];
	const double pnode[5] = { pa, pb, pp, pt, ss.ps };
	if (out == NULL && pw == NULL) {    /* a trial state below the vapour pressure is refused (fluid.h) */
		static const char *const node_name[5] = { "chamber A", "chamber B", "port P", "port T", "the supply" };
		for (int k = 0; k < 5; k++)
			if (eha_fluid_below_vapour(&a->fluid, pnode[k])) {
				snprintf(s->refused, sizeof s->refused, "%s below the vapour pressure (%.4g MPa absolute) at t = %.9g s",
				         node_name[k], (pnode[k] + a->fluid.ambient) * 1e-6, t);
				return 1;
			}
		s->refused[0] = '\0';
	}
	for (int k = 0; k < 5; k++)
		comp[k] = eha_fluid_gas_compliance(&a->fluid, pnode[k], &gas[k]);
	D_[PA] = (q_a - AA * v) / (va * (1.0 / beta + comp[0]));
	D_[PB] = (q_b + AB * v) / (vb * (1.0 / beta + comp[1]));
	if (!a->direct_p)
		D_[PP] = (ss.q_line - vf.q_p) / (a->vol_p * (1.0 / beta + comp[2]));
	if (!a->direct_t)
		D_[PT] = (vf.q_t - q_ret) / (a->vol_t * (1.0 / beta + comp[3]));
	D_[PS] = ss.dps / (1.0 + beta * comp[4]);     /* ss.dps = beta/V_S (net inflow) */
	D_[XR] = ss.drelief;
	D_[Z] = rf.zd;
	D_[XI] = windup ? 0.0 : eha_pid_error(&a->ctrl, e);
	compress(a, D_, ydot);
	if (out == NULL && pw == NULL)
		return 0;

	if (pw != NULL) {
		double full[NPOWER] = { 0 };
		eha_rod_power rp;
		eha_rod_power_terms(&a->rod, v, Y[Z], &rf, &rp);
		eha_rod_power_rows(&rp, &rod_rows, full);
		full[P_SUP] = ss.p_in;
		full[P_RES] = pr * (ss.q_pump - ss.q_relief - q_ret);
		full[P_PUMP] = ss.loss_pump;
		full[P_PLEAK] = ss.loss_leak;
		full[P_RELIEF] = ss.loss_relief;
		full[P_PLINE] = (ss.ps - pp) * ss.q_line;
		full[P_RLINE] = (pt - pr) * q_ret;
		full[P_THROT] = vf.loss_throttle;
		full[P_VLEAK] = vf.loss_leak;
		full[P_CLEAK] = q_cl * dp;
		full[P_CEXT] = qe_a * pa + qe_b * pb;
		double vs = has_supply_state(a) ? a->vol_s : 0.0;
		full[P_HYD] = (pa * va * D_[PA] + pb * vb * D_[PB] + pp * a->vol_p * D_[PP] + pt * a->vol_t * D_[PT] +
		               ss.ps * vs * D_[PS]) / beta;
		full[P_GAS] = pa * va * comp[0] * D_[PA] + pb * vb * comp[1] * D_[PB] + pp * a->vol_p * comp[2] * D_[PP] +
		              pt * a->vol_t * comp[3] * D_[PT] + ss.ps * vs * comp[4] * D_[PS];
		for (int k = 0; k < a->layout.npower; k++)
			pw[k] = full[a->layout.pw[k]];
	}
	if (out != NULL) {
		double full[NOUT];
		full[O_XREF] = xref;
		full[O_X] = x;
		full[O_V] = v;
		full[O_PA] = pa;
		full[O_PB] = pb;
		full[O_DP] = dp;
		full[O_PS] = ss.ps;
		full[O_PP] = pp;
		full[O_PT] = pt;
		full[O_UCTRL] = u;
		full[O_QDEM] = q_dem;
		full[O_UVALVE] = uv;
		full[O_XSPOOL] = xv;
		full[O_XSPOOLCMD] = eha_spool_target(sp, uv);
		full[O_QLINE] = ss.q_line;
		full[O_QRETURN] = q_ret;
		full[O_QPUMP] = ss.q_pump;
		full[O_QRELIEF] = ss.q_relief;
		full[O_QPLEAK] = ss.q_leak;
		full[O_XR] = Y[XR];
		full[O_QVA] = vf.q_a;
		full[O_QVB] = vf.q_b;
		full[O_QVLEAK] = vf.q_leak;
		full[O_QCLEAK] = q_cl;
		full[O_QEXT] = qe_a + qe_b;
		eha_rod_force_outputs(&rf, f_ext, &full[O_FFRIC]);
		full[O_PYANG] = eha_servovalve_yang_loss(pp, pt, pa, pb, vf.q_a);
		full[O_Z] = Y[Z];
		full[O_XI] = Y[XI];
		full[O_GASA] = gas[0];
		full[O_GASB] = gas[1];
		full[O_GASP] = gas[2];
		full[O_GAST] = gas[3];
		full[O_GASS] = has_supply_state(a) ? gas[4] : 0.0;
		eha_rod_rig_outputs(&ro, &full[O_RIG]);
		for (int k = 0; k < a->layout.noutputs; k++)
			out[k] = full[a->layout.out[k]];
	}
	return 0;
}

static double drive_at_rest(eha_cva *a, double t, const double *Y)
{
	double x = Y[X];
	return eha_rod_drive_at_rest(&a->rod, x, Y[PA], Y[PB], eha_rod_external(&a->rod, &a->base, t, x, 0.0, &Y[RIG]));
}

static int cva_roots(eha_system *s, double t, const double *y, double *g)
{
	eha_cva *a = (eha_cva *)s;
	double Y[NFULL];
	expand(a, y, Y);
	double f_rest = a->rod.hybrid ? drive_at_rest(a, t, Y) : 0.0;
	eha_rod_roots(&a->rod, Y[X], Y[V], f_rest, g);
	return 0;
}

static int cva_event(eha_system *s, double t, double *y, const int *dir)
{
	eha_cva *a = (eha_cva *)s;
	/* dir NULL: a stop time (a break of a signal, or a sample of a discrete
	   controller); the rod's mode is checked at every event all the same */
	if (dir == NULL && eha_system_sample(s, t, y, 0) < 0)
		return -1;
	double Y[NFULL];
	expand(a, y, Y);
	double f_rest = a->rod.hybrid ? drive_at_rest(a, t, Y) : 0.0;
	eha_rod_event(&a->rod, dir, f_rest, &Y[V]);
	compress(a, Y, y);
	return 0;
}

/* the parts by slot (system.h): the supply and the valve of their kinds, the cylinder, the lines */
static const void *cva_component(const eha_system *s, const char *slot, const eha_component_desc **kind)
{
	const eha_cva *a = (const eha_cva *)s;
	const struct { const char *slot; const eha_component_desc *kind; const void *obj; } parts[] = {
		{ "supply", a->supply_kind, supply_struct(a) },
		{ "valve", a->valve_kind, valve_struct(a) },
		{ "cylinder", &eha_cylinder_desc, &a->rod.cyl },
		{ "load", &eha_load_desc, &a->rod.load },
		{ "fluid", &eha_fluid_desc, &a->fluid },
		{ "viscosity", &eha_viscosity_desc, &a->viscosity },
		{ "pressure_line", a->direct_p ? NULL : &eha_line_desc, &a->pressure_line },
		{ "return_line", a->direct_t ? NULL : &eha_line_desc, &a->return_line },
		{ "rig", a->rod.has_rig ? &eha_rig_desc : NULL, &a->rod.rig },
	};
	for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
		if (strcmp(parts[i].slot, slot) == 0) {
			*kind = parts[i].kind;
			return parts[i].kind ? parts[i].obj : NULL;    /* an optional part it has not */
		}
	*kind = NULL;
	return NULL;
}

static void cva_stored_energy(const eha_system *s, const double *y, double *E)
{
	const eha_cva *a = (const eha_cva *)s;
	double Y[NFULL], full[NPOWER];
	expand(a, y, Y);
	for (int i = 0; i < NPOWER; i++)
		full[i] = NAN;      /* hydraulic: the integral of its rate (system.h) */
	eha_rod_stored(&a->rod, Y[X], Y[V], Y[Z], &full[P_KIN], &full[P_BRISTLE], &full[P_STOPK]);
	for (int k = 0; k < a->layout.npower; k++)
		E[k] = full[a->layout.pw[k]];
}

/*
** The modes at y in words (system.h): the rod's (modes.h), the supply's
** relief valve, the spool at its stroke, cavitation at the five nodes and
** the controller's limits.
*/
static int cva_modes(eha_system *s, const double *y, int hold, char *buf, size_t n)
{
	eha_cva *a = (eha_cva *)s;
	double Y[NFULL];
	expand(a, y, Y);
	const eha_spool *sp = spool_of(a);
	eha_modes_text t;
	eha_modes_init(&t, buf, n);
	eha_rod_modes(&a->rod, Y[V], hold, &t);
	eha_supply_point ss;
	supply_eval(a, Y[PS], Y[XR], port_p(a, Y), 0.0, &ss);
	if (a->supply_ops->has_relief)
		eha_modes_add(&t, "supply relief valve: %s", ss.q_relief > 0.0 ? "open" : "closed");
	double q_dem, u = NAN, uv = eha_system_command(s, 0.0);
	int limited = 0;
	if (!s->open_loop) {
		double e = uv - Y[X];
		double u_lim = s->sample_fn ? s->u_hold : eha_system_control(s, &a->ctrl, 0.0, e, Y[XI], Y[V], &u, &limited);
		uv = valve_command(a, u_lim, &q_dem, &limited);
		if (!s->sample_fn)
			eha_pid_modes(&a->ctrl, e, hold, &t);
	}
	double xv = eha_spool_position(sp, uv, &Y[XV]);
	eha_modes_add(&t, "spool: %s", fabs(xv) >= sp->stroke ? "at its stroke (no gain through it)" : "within its stroke");
	const double pnode[5] = { Y[PA], Y[PB], port_p(a, Y), port_t(a, Y), ss.ps };
	const char *const node[5] = { "A", "B", "P", "T", "S" };
	char gas[160] = "";
	size_t k = 0;
	for (int i = 0; i < 5; i++) {
		double phi;
		eha_fluid_gas_compliance(&a->fluid, pnode[i], &phi);
		if (phi > 0.0 && k < sizeof gas)
			k += (size_t)snprintf(gas + k, sizeof gas - k, "%s%.3g (%s)", k ? ", " : "", phi, node[i]);
	}
	if (k)
		eha_modes_add(&t, "cavitation: free gas %s of the liquid", gas);
	else
		eha_modes_add(&t, "cavitation: none");
	eha_modes_add(&t, "controller limits: %s", limited ? "reached (no gain through them)" : "not reached");
	return t.len;
}

/* ------------------------------------------------------------ assembly */

/*
** Each component against its own parameter table and checks (the ranges and
** the rules within one component live there, model/param.h), named by its
** slot; then what only the assembly can check.
*/
static int check_part(const char *slot, const eha_component_desc *d, void *obj, eha_err *err)
{
	eha_err e;
	if (eha_params_check(d, obj, &e) == 0)
		return 0;
	return eha_err_set(err, "cva: %s: %s", slot, e.msg);
}

static int check_combination(eha_cva *a, eha_err *err)
{
	if (check_part("reservoir", &eha_reservoir_desc, &a->res, err) < 0 ||
	    check_part("fluid", &eha_fluid_desc, &a->fluid, err) < 0 ||
	    (!a->direct_p && check_part("pressure_line", &eha_line_desc, &a->pressure_line, err) < 0) ||
	    (!a->direct_t && check_part("return_line", &eha_line_desc, &a->return_line, err) < 0))
		return -1;
	/* the supply's and the valve's own checks on the struct their union holds, then the valve's
	   needs of the assembly */
	if (a->supply_ops == NULL)
		return eha_err_set(err, "cva: parameter 'supply' is required: supply.constant, supply.compensated, supply.relief "
		                   "or supply.pump");
	if (check_part("supply (pressures above the reservoir's)", a->supply_ops->desc, &a->sup_const, err) < 0)
		return -1;
	/* a pump on a static characteristic has no pressure of its own at port P:
	   p(q) of the pump and q(p) of the valve would be an algebraic loop */
	if (a->direct_p && a->supply_ops->has_pump && !(a->supply_ops->volume(supply_struct(a)) > 0.0))
		return eha_err_set(err, "cva: pressure_line = false joins port P to the supply's outlet; %s needs a 'volume' "
		                   "there (its static characteristic and the valve's flow would form an algebraic loop), "
		                   "or give a pressure line", a->supply_kind->name);
	a->p_nominal = a->supply_ops->nominal(supply_struct(a));
	if (a->valve_ops == NULL)
		return eha_err_set(err, "cva: parameter 'valve' is required: servovalve.linear or servovalve.orifice");
	if (check_part("valve", a->valve_ops->desc, &a->sv_lin, err) < 0)
		return -1;
	eha_err e;
	if (a->valve_ops->check(valve_struct(a), a->rod.cyl.area, a->rod.cyl.area_b, a->fluid.density, &e) < 0)
		return eha_err_set(err, "cva: %s", e.msg);
	a->kq0 = a->valve_ops->flow_gain(valve_struct(a), a->fluid.density, a->p_nominal);
	if (eha_viscosity_check_temperature(&a->viscosity, a->viscosity.temperature, err) < 0)
		return -1;
	eha_viscosity_eval(&a->viscosity, a->viscosity.temperature, a->fluid.density, &a->nu);
	if (!(a->nu > 0.0) || !isfinite(a->nu))
		return eha_err_set(err, "cva: the kinematic viscosity at %g K is %g m^2/s (accepted: > 0)", a->viscosity.temperature, a->nu);
	if (!(a->port_volume >= 0.0) || !isfinite(a->port_volume))
		return eha_err_set(err, "cva: parameter 'port_volume' = %g m^3 is out of range (accepted: >= 0 m^3)", a->port_volume);
	a->out_kind = eha_pid_output(&a->ctrl, &a->out_gain);
	if (a->out_kind == EHA_CTRL_SPEED || a->out_kind == EHA_CTRL_DISPLACEMENT)
		return eha_err_set(err, "cva: control.%s has no meaning for a servo valve; use voltage_gain (valve command V per m) "
		                   "or flow_gain (m^2/s)", eha_ctrl_output_name(a->out_kind));
	if (!isnan(a->out_gain) && !(a->out_gain > 0.0 && isfinite(a->out_gain)))
		return eha_err_set(err, "cva: control.%s = %g is out of range (accepted: > 0)", eha_ctrl_output_name(a->out_kind),
		                   a->out_gain);
	if (!(a->rod.load.mass > 0.0))
		return eha_err_set(err, "cva: the moved mass must be > 0 kg");
	if (!(a->rod.cyl.area > 0.0 && a->rod.cyl.area_b > 0.0))
		return eha_err_set(err, "cva: cylinder parameters 'area' = %g m^2 and 'area_b' = %g m^2 must be > 0",
		                   a->rod.cyl.area, a->rod.cyl.area_b);
	return 0;
}

int eha_cva_init(eha_cva *a, eha_err *err)
{
	a->supply_ops = eha_kind_ops(a->supply_kind, "supply");
	a->valve_ops = eha_kind_ops(a->valve_kind, "servovalve");
	if (check_combination(a, err) < 0)
		return -1;
	/* the port nodes: each line's volume split between its ends (pi-section) */
	a->vol_p = a->direct_p ? 0.0 : a->port_volume + 0.5 * eha_line_volume(&a->pressure_line);
	a->vol_t = a->direct_t ? 0.0 : a->port_volume + 0.5 * eha_line_volume(&a->return_line);
	/* a supply volume takes the supply's half of the pressure line, or port
	   P's passage when there is no line (port T's joins the reservoir) */
	double v_supply = a->supply_ops->volume(supply_struct(a));
	double v_join = a->direct_p ? a->port_volume : 0.5 * eha_line_volume(&a->pressure_line);
	a->vol_s = v_supply > 0.0 ? v_supply + v_join : 0.0;
	eha_rod_setup(&a->rod);
	int order = eha_spool_order(spool_of(a));
	int pump = a->supply_ops->has_pump, relief = a->supply_ops->has_relief;

	int keep_s[NFULL] = { [X] = 1, [V] = 1, [PA] = 1, [PB] = 1 };
	double xr_nominal;
	keep_s[PP] = !a->direct_p;
	keep_s[PT] = !a->direct_t;
	keep_s[PS] = has_supply_state(a);
	keep_s[XR] = a->supply_ops->relief_state(supply_struct(a), &xr_nominal);
	keep_s[XV] = order >= 1;
	keep_s[XVD] = order >= 2;
	keep_s[Z] = a->rod.friction_ops->has_state;
	keep_s[XI] = a->ctrl.ki > 0.0;
	for (int k = 0; k < EHA_RIG_NSTATES; k++)
		keep_s[RIG + k] = a->rod.has_rig;

	int keep_o[NOUT];
	for (int i = 0; i < NOUT; i++)
		keep_o[i] = 1;
	keep_o[O_QDEM] = a->out_kind == EHA_CTRL_FLOW && !isnan(a->out_gain);
	keep_o[O_QPUMP] = pump;
	keep_o[O_QRELIEF] = relief;
	keep_o[O_QPLEAK] = a->supply_ops->leaks(supply_struct(a));
	keep_o[O_XR] = keep_s[XR];
	keep_o[O_QEXT] = a->rod.cyl.external_leakage > 0.0;
	keep_o[O_FDAMP] = a->rod.has_damper;
	keep_o[O_Z] = keep_s[Z];
	keep_o[O_XI] = keep_s[XI];
	keep_o[O_GASS] = has_supply_state(a);
	for (int k = 0; k < EHA_ROD_RIG_NCHANNELS; k++)
		keep_o[O_RIG + k] = a->rod.has_rig;

	int keep_p[NPOWER];
	for (int i = 0; i < NPOWER; i++)
		keep_p[i] = 1;
	keep_p[P_PUMP] = pump;
	keep_p[P_RELIEF] = relief;
	keep_p[P_PLEAK] = a->supply_ops->leaks(supply_struct(a));
	keep_p[P_PLINE] = !a->direct_p;
	keep_p[P_RLINE] = !a->direct_t;
	keep_p[P_CEXT] = a->rod.cyl.external_leakage > 0.0;
	keep_p[P_DAMP] = a->rod.has_damper;
	keep_p[P_BRISTLE] = keep_s[Z];

	memset(&a->cls, 0, sizeof a->cls);
	a->cls.architecture = "cva";
	a->cls.stab_lim_det = 1;   /* the hydraulic mode of the valve-controlled cylinder (ode.h) */
	a->cls.nroots = eha_rod_nroots(&a->rod);
	a->cls.tolerances = cva_tolerances;
	a->cls.initial = cva_initial;
	a->cls.eval = cva_eval;
	a->cls.roots = cva_roots;
	a->cls.event = cva_event;
	a->cls.stored_energy = cva_stored_energy;
	a->cls.component = cva_component;
	a->cls.size = sizeof *a;
	a->cls.modes = cva_modes;
	a->cls.velocity_command = cva_velocity_command;
	eha_layout_build(&a->layout, &a->cls, NFULL, states, keep_s, NOUT, outputs, keep_o, NPOWER, terms, keep_p);
	a->cls.out_position = eha_cva_output(a, "x");
	a->cls.out_command = eha_cva_output(a, "x_ref");
	a->base.cls = &a->cls;
	return 0;
}

int eha_cva_output(const eha_cva *a, const char *name)
{
	return eha_layout_output(&a->layout, name);
}
