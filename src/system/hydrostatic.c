/*
** hydrostatic.c -- the EHA architectures as one ODE (see hydrostatic.h).
**
** The full state vector is
**   x, v          rod position and velocity
**   p_A, p_B      pressures of each side (chamber + dead volume + line)
**   z             LuGre bristle deflection
**   w, wd         motor speed and, for the speed lag, its rate
**   i, u          DC motor current and PWM output voltage (i: the PMSM's q current)
**   wi            PMSM speed controller integral
**   eps, eps_r    servopump displacement (fraction of D_max) and its rate state
**   xi            integral of the position error
**   dV_acc        liquid the boost accumulator took in since the start (when the
**                 circuit has one: a change, so that small flows keep their
**                 precision on a large accumulator)
** and each actuator keeps the states its components have (eha_layout).
** eval() works on the full vectors; the layout maps them to the solver's.
**
** Modes switched by roots: the end stops (as in the foundation), and, where
** a break-away force or torque is given, stick and slip of the rod and of the
** motor shaft: while stuck the velocity is held at exactly zero and the roots
** watch the driving force against the break-away force; while sliding the
** root watches the velocity, and at its zero the driving force decides
** whether the part sticks or reverses.
*/
#include "system/hydrostatic.h"

#include "model/registry.h"
#include "system/modes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { X, V, PA, PB, Z, W, WD, I, U, WI, EPS, EPSR, XI, DVACC, TOIL, RIG, NFULL = RIG + EHA_RIG_NSTATES };

static const eha_channel states[NFULL] = {
	[X] = { "x", "m", "rod position" },
	[V] = { "v", "m/s", "rod velocity" },
	[PA] = { "p_A", "Pa", "pressure of side A" },
	[PB] = { "p_B", "Pa", "pressure of side B" },
	[Z] = { "z", "m", "LuGre bristle deflection" },
	[W] = { "w", "rad/s", "motor and pump speed" },
	[WD] = { "w_rate", "rad/s^2", "rate of the speed lag (motor.lag2)" },
	[I] = { "i_motor", "A", "motor current (PMSM: q-axis current)" },
	[U] = { "u_motor", "V", "PWM output voltage (motor.dc)" },
	[WI] = { "speed_integral", "A s", "integral of the PMSM speed controller" },
	[EPS] = { "displacement", "1", "servopump displacement, fraction of its maximum" },
	[EPSR] = { "displacement_rate", "1/s", "rate state of the servopump's displacement lag" },
	[XI] = { "error_integral", "m s", "integral of the position error" },
	[DVACC] = { "dV_accumulator", "m^3", "liquid the boost accumulator took in since the start" },
	[TOIL] = { "T_oil", "K", "lumped oil temperature (thermal.lumped)" },
	[RIG] = EHA_ROD_RIG_STATES,        /* RIG .. RIG + EHA_RIG_NSTATES - 1 */
};

enum { O_XREF, O_X, O_V, O_PA, O_PB, O_DP, O_W, O_WCMD, O_UCTRL, O_QDEM, O_UMOT, O_IMOT, O_TMOT,
       O_DISP, O_DISPCMD, O_QPUMP, O_QLEAK, O_QDRAIN, O_QCHECK, O_QRELIEF, O_QSHUTTLE, O_QEXT,
       O_FFRIC, O_FLOAD, O_FEXT, O_FDAMP, O_FSTOP, O_TSHAFT, O_PHYD, O_Z, O_XI, O_GASA, O_GASB, O_PACC, O_VACC, O_TOIL, O_MU, O_RIG, NOUT = O_RIG + EHA_ROD_RIG_NCHANNELS };

static const eha_channel outputs[NOUT] = {
	[O_XREF] = EHA_ROD_CH_XREF,
	[O_X] = EHA_ROD_CH_X,
	[O_V] = EHA_ROD_CH_V,
	[O_PA] = { "p_A", "Pa", "pressure of side A (extends the rod)" },
	[O_PB] = { "p_B", "Pa", "pressure of side B" },
	[O_DP] = EHA_ROD_CH_DP,
	[O_W] = { "w", "rad/s", "motor and pump speed" },
	[O_WCMD] = { "w_cmd", "rad/s", "motor speed command after the limit" },
	[O_UCTRL] = { "u_ctrl", "m", "controller output before the output gain" },
	[O_QDEM] = { "q_demand", "m^3/s", "flow demanded by the controller" },
	[O_UMOT] = { "u_motor", "V", "motor terminal voltage (PWM output)" },
	[O_IMOT] = { "i_motor", "A", "motor current (PMSM: q-axis current)" },
	[O_TMOT] = { "T_motor", "N m", "electromagnetic torque of the motor" },
	[O_DISP] = { "displacement", "m^3/rad", "servopump displacement" },
	[O_DISPCMD] = { "displacement_cmd", "m^3/rad", "servopump displacement command after the limit" },
	[O_QPUMP] = { "q_pump", "m^3/s", "pump flow B to A after internal leakage" },
	[O_QLEAK] = { "q_leak", "m^3/s", "pump internal leakage A to B" },
	[O_QDRAIN] = { "q_drain", "m^3/s", "case drain flow, both ports" },
	[O_QCHECK] = { "q_check", "m^3/s", "make-up flow through the check valves" },
	[O_QRELIEF] = { "q_relief", "m^3/s", "flow through the relief valves (A to B positive)" },
	[O_QSHUTTLE] = { "q_shuttle", "m^3/s", "flow from the reservoir through the shuttle valve" },
	[O_QEXT] = { "q_external", "m^3/s", "external leakage of the cylinder, both chambers" },
	[O_FFRIC] = EHA_ROD_CH_FORCES,     /* O_FFRIC .. O_FSTOP */
	[O_TSHAFT] = { "T_shaft", "N m", "pump shaft torque (ideal and friction)" },
	[O_PHYD] = { "P_pump_hydraulic", "W", "pump hydraulic power dp * q_pump (EHA study eq. 9)" },
	[O_Z] = EHA_ROD_CH_Z,
	[O_XI] = EHA_ROD_CH_XI,
	[O_GASA] = { "gas_A", "1", "free gas and vapour per liquid volume of side A (cavitation, fluid.h)" },
	[O_GASB] = { "gas_B", "1", "free gas and vapour per liquid volume of side B" },
	[O_PACC] = { "p_accumulator", "Pa", "pressure of the boost accumulator (gauge)" },
	[O_VACC] = { "V_accumulator", "m^3", "liquid stored in the boost accumulator" },
	[O_TOIL] = { "T_oil", "K", "lumped oil temperature (thermal.lumped)" },
	[O_MU] = { "viscosity", "Pa s", "the oil's dynamic viscosity at T_oil (thermal.lumped)" },
	[O_RIG] = EHA_ROD_RIG_CHANNELS,    /* O_RIG .. */
};

enum { P_ELEC, P_SHAFT, P_RES, P_LOAD, P_STAGE, P_SWITCH, P_COND, P_COPPER, P_IRON, P_SLIP, P_STATOR, P_MFRIC, P_PFRIC, P_PLEAK, P_DRAIN,
       P_CLEAK, P_CEXT, P_CHECK, P_RELIEF, P_SHUTTLE, P_FRIC, P_DAMP, P_STOPD,
       P_INDUCT, P_ROTOR, P_KIN, P_HYD, P_GAS, P_BRISTLE, P_STOPK, P_ACC, NPOWER };

static const eha_power_term terms[NPOWER] = {
	[P_ELEC] = { "electrical", EHA_PW_INPUT, EHA_STAGE_DRIVE, "electrical power drawn by the motor drive" },
	[P_SHAFT] = { "shaft", EHA_PW_INPUT, EHA_STAGE_PUMP, "pump shaft power T w of a speed-source motor (EHA study eq. 8)" },
	[P_RES] = { "reservoir", EHA_PW_INPUT, EHA_STAGE_LINES, "reservoir pressure times net flow into the circuit" },
	[P_LOAD] = EHA_ROD_TERM_LOAD("rod output power F_load v (EHA study eq. 10)"),
	[P_STAGE] = { "power_stage", EHA_PW_LOSS, EHA_STAGE_DRIVE, "PWM power stage loss (1 - eta_pwm)" },
	[P_SWITCH] = { "driver_switching", EHA_PW_LOSS, EHA_STAGE_DRIVE, "PMSM driver switching loss (Yang eqs 32-33)" },
	[P_COND] = { "driver_conduction", EHA_PW_LOSS, EHA_STAGE_DRIVE, "PMSM driver conduction loss (Yang eq. 34)" },
	[P_COPPER] = { "motor_copper", EHA_PW_LOSS, EHA_STAGE_MOTOR, "winding (copper) loss R i^2 (Yang eq. 29 for the PMSM)" },
	[P_IRON] = { "motor_iron", EHA_PW_LOSS, EHA_STAGE_MOTOR, "PMSM iron loss (Yang eqs 30-31)" },
	[P_SLIP] = { "motor_slip", EHA_PW_LOSS, EHA_STAGE_MOTOR, "induction motor rotor (slip) loss M (w_syn - w)" },
	[P_STATOR] = { "motor_stator", EHA_PW_LOSS, EHA_STAGE_MOTOR, "induction motor stator, iron and stray losses (1 - eta_s)" },
	[P_MFRIC] = { "motor_friction", EHA_PW_LOSS, EHA_STAGE_MOTOR, "motor viscous and Coulomb friction" },
	[P_PFRIC] = { "pump_friction", EHA_PW_LOSS, EHA_STAGE_PUMP, "pump torque loss (friction)" },
	[P_PLEAK] = { "pump_leakage", EHA_PW_LOSS, EHA_STAGE_PUMP, "pump internal leakage: q_leak dp" },
	[P_DRAIN] = { "pump_drain", EHA_PW_LOSS, EHA_STAGE_PUMP, "case drain throttling to reservoir pressure" },
	[P_CLEAK] = { "cylinder_leakage", EHA_PW_LOSS, EHA_STAGE_CYLINDER, "cylinder internal leakage" },
	[P_CEXT] = { "cylinder_external_leakage", EHA_PW_LOSS, EHA_STAGE_CYLINDER, "cylinder external leakage to ambient" },
	[P_CHECK] = { "check_valves", EHA_PW_LOSS, EHA_STAGE_LINES, "throttling in the make-up check valves" },
	[P_RELIEF] = { "relief_valves", EHA_PW_LOSS, EHA_STAGE_LINES, "throttling in the relief valves" },
	[P_SHUTTLE] = { "shuttle_valve", EHA_PW_LOSS, EHA_STAGE_LINES, "throttling in the shuttle valve" },
	[P_FRIC] = EHA_ROD_TERM_FRICTION,
	[P_DAMP] = EHA_ROD_TERM_DAMPER,
	[P_STOPD] = EHA_ROD_TERM_END_STOP,
	[P_INDUCT] = { "inductance", EHA_PW_STORED, EHA_STAGE_MOTOR, "magnetic energy of the winding L i^2 / 2" },
	[P_ROTOR] = { "rotor_kinetic", EHA_PW_STORED, EHA_STAGE_MOTOR, "kinetic energy of motor and pump rotors" },
	[P_KIN] = EHA_ROD_TERM_KINETIC,
	[P_HYD] = { "hydraulic", EHA_PW_STORED, EHA_STAGE_CYLINDER, "compression energy of the fluid" },
	[P_GAS] = { "gas", EHA_PW_STORED, EHA_STAGE_CYLINDER, "p q of the flow that fills or empties free gas and vapour (cavitation)" },
	[P_BRISTLE] = EHA_ROD_TERM_BRISTLE,
	[P_STOPK] = EHA_ROD_TERM_END_STOP_SPRING,
	[P_ACC] = { "accumulator_gas", EHA_PW_STORED, EHA_STAGE_LINES, "energy stored in the boost accumulator's gas (gauge basis)" },
};

/* where the rod's ledger rows sit in this system's ledger */
static const eha_rod_rows rod_rows = {
	.load = P_LOAD, .friction = P_FRIC, .damper = P_DAMP, .end_stop = P_STOPD,
	.kinetic = P_KIN, .bristle = P_BRISTLE, .end_stop_spring = P_STOPK,
};

const char *eha_hyd_arch_name(eha_hyd_arch arch)
{
	static const char *const names[] = { "fpvs", "vpfs", "vpvs" };
	return names[arch];
}

static double sgn(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }
static double clamp(double v, double lim) { return v > lim ? lim : v < -lim ? -lim : v; }

/* the parameters of the pump's and the motor's kinds, which their operations
   take: the anonymous unions of hydrostatic.h, whose members all sit at the
   union's address */
static const void *pump_struct(const eha_hydrostatic *a) { return &a->pmap; }
static const void *motor_struct(const eha_hydrostatic *a) { return &a->lag2; }

static int is_servo(const eha_hydrostatic *a) { return a->pump_ops->variable; }

/* a servopump's largest displacement (only asked of a variable pump) */
static double d_max(const eha_hydrostatic *a) { return a->pump_ops->max_displacement(pump_struct(a)); }

/* the motor takes a voltage, not a speed */
static int voltage_driven(const eha_hydrostatic *a) { return a->motor_ops->input == EHA_MOTOR_VOLTAGE; }

/* rotor inertia on the motor shaft (motor and pump, Frischemeier 5.3); a
   speed source has none of its own, the pump's is in its shaft power */
static double shaft_inertia(const eha_hydrostatic *a)
{
	return a->motor_ops->inertia(motor_struct(a)) + a->j_pump;
}

/* static torque that holds the shaft (motor and pump break-away), where the
   motor has a stuck mode */
static double shaft_breakaway(const eha_hydrostatic *a)
{
	double pump = a->pump_ops->breakaway(pump_struct(a));
	return a->motor_ops->stuck_state != NULL ? a->motor_ops->breakaway(motor_struct(a)) + pump : 0.0;
}

/* full-vector helpers */
static void expand(const eha_hydrostatic *a, const double *y, double *full)
{
	eha_layout_expand(&a->layout, NFULL, y, full);
}

static void compress(const eha_hydrostatic *a, const double *full, double *y)
{
	eha_layout_compress(&a->layout, full, y);
}

/* ------------------------------------------------------------ the pump */

typedef eha_pump_point pump_state;

static void pump_eval(const eha_hydrostatic *a, double w, double dp, double eps, double dir, pump_state *p)
{
	a->pump_ops->eval(pump_struct(a), w, dp, eps, dir, a->mu, p);
}

/* the oil's dynamic viscosity at the temperature T (its table, as at the start) */
static double oil_viscosity(const eha_hydrostatic *a, double T)
{
	double nu;
	return eha_viscosity_eval(&a->viscosity, T, a->fluid.density, &nu);
}

/* speed at full (or fixed) displacement that delivers the net flow q at dp */
static double pump_speed_for(const eha_hydrostatic *a, double q, double dp)
{
	return a->pump_ops->speed_for(pump_struct(a), q, dp, a->mu);
}

/* ------------------------------------------------------------ output stage */

typedef struct drive_cmd {
	double cmd;        /* the motor's command: a speed (rad/s) or a voltage (V), motor_ops.h */
	double eps_cmd;    /* servopump displacement command, fraction of D_max */
	double q_dem;      /* flow demand (flow gain), m^3/s */
	int limited;       /* a limit is active */
} drive_cmd;

/* the motor's own command after its drive's limit; sets limited */
static void request_command(const eha_hydrostatic *a, double cmd, drive_cmd *c)
{
	c->cmd = a->motor_ops->command_limit(motor_struct(a), cmd);
	c->limited |= c->cmd != cmd;
}

/* a speed request as the motor's command (a speed, or the voltage that asks for it) */
static void request_speed(const eha_hydrostatic *a, double w_req, drive_cmd *c)
{
	request_command(a, a->motor_ops->command_for_speed(motor_struct(a), w_req), c);
}

/* a displacement request (fraction of D_max); sets limited */
static void request_displacement(drive_cmd *c, double eps)
{
	c->eps_cmd = clamp(eps, 1.0);
	c->limited |= c->eps_cmd != eps;
}

/* controller output u (m) -> drive commands, at speed w and dp */
static void output_stage(const eha_hydrostatic *a, double u, double w, double dp, drive_cmd *c)
{
	double g = a->out_gain;
	if (!is_servo(a)) {
		switch (a->out_kind) {
		case EHA_CTRL_FLOW:
			c->q_dem = g * u;
			request_speed(a, pump_speed_for(a, c->q_dem, dp), c);
			break;
		case EHA_CTRL_SPEED:
			request_speed(a, g * u, c);
			break;
		case EHA_CTRL_VOLTAGE:
			request_command(a, g * u, c);
			break;
		case EHA_CTRL_DISPLACEMENT:
			break;   /* refused by init */
		}
		return;
	}
	/* servopump: vpfs runs the motor at its constant speed; vpvs asks for the
	   speed the demand needs at full displacement, never below motor_speed */
	double w_floor = fmax(fabs(w), 1e-3 * a->motor_speed);
	if (a->out_kind == EHA_CTRL_DISPLACEMENT) {
		request_displacement(c, g * u / d_max(a));
		if (a->arch == EHA_ARCH_VPVS)
			request_speed(a, a->motor_speed, c);
		else
			c->cmd = a->motor_speed;
		return;
	}
	c->q_dem = g * u;
	double w_full = pump_speed_for(a, c->q_dem, dp);      /* speed needed at D_max */
	if (a->arch == EHA_ARCH_VPVS) {
		request_speed(a, fmax(fabs(w_full), a->motor_speed), c);
	} else
		c->cmd = a->motor_speed;
	request_displacement(c, w_full / w_floor);
}

/* ------------------------------------------------------------ the ODE */

static void hyd_tolerances(const eha_system *s, double *nominal)
{
	const eha_hydrostatic *a = (const eha_hydrostatic *)s;
	double full[NFULL];
	double stroke = a->rod.cyl.stroke;
	/* nominal sizes: times rtol (1e-6 by default) they are the absolute tolerances */
	full[X] = 0.1 * stroke;         /* 10 nm on a 0.1 m stroke at 1e-6 */
	full[V] = 1.0;                  /* m/s */
	full[PA] = full[PB] = 1e7;      /* Pa: a working pressure of 10 MPa */
	full[Z] = 1e-4;                 /* m: bristles deflect ~1e-4 m */
	full[W] = 100.0;                /* rad/s */
	full[WD] = 1e4;                 /* rad/s^2 */
	full[WI] = 10.0;                /* rad */
	full[I] = 10.0;                 /* A */
	full[U] = 10.0;                 /* V */
	full[EPS] = 0.01;               /* of D_max */
	full[EPSR] = 1.0;               /* 1/s */
	full[XI] = 1e-3 * stroke;       /* m s */
	/* the liquid 10 MPa compresses in the circuit's chambers and lines: the
	   volume precision of the pressures' nominal size */
	full[DVACC] = (2.0 * (a->rod.cyl.dead_volume + a->rod.cyl.line_volume) + a->rod.cyl.area * stroke) *
	              full[PA] / a->fluid.bulk_modulus;
	if (a->rod.has_rig)
		eha_rig_nominal(&a->rod.rig, &full[RIG]);
	full[TOIL] = 100.0;             /* K: 1e-4 K at rtol 1e-6 */
	compress(a, full, nominal);
}

/* ------------------------------------------------------------ the start */

/* every flow into sides A and B but the pump's, at the side pressures */
typedef struct circuit_flows {
	double qd_a, qd_b;       /* case drain to the reservoir */
	double qc_a, qc_b;       /* make-up check valves from the reservoir */
	double qr_ab, qr_ba;     /* cross-port relief valves */
	double qs_a, qs_b;       /* shuttle valve from the reservoir */
	double qe_a, qe_b;       /* cylinder external leakage */
	double q_cl;             /* cylinder internal leakage A to B */
	double into_a, into_b;   /* the sums */
} circuit_flows;

static double pump_drain(const eha_hydrostatic *a)
{
	return a->pump_ops->drain(pump_struct(a));
}

/* the liquid in the accumulator after it took in dv since the start */
static double acc_liquid(const eha_hydrostatic *a, double dv) { return a->acc_start + dv; }

/* the boost pressure: the reservoir's, or the accumulator's at the liquid it holds (dv: its state) */
static double boost_pressure(const eha_hydrostatic *a, double dv)
{
	return a->has_accumulator ? eha_accumulator_pressure(&a->acc, a->fluid.ambient, acc_liquid(a, dv), NULL)
	                          : a->res.pressure;
}

/* the circuit's flows at the side pressures and the boost pressure pr */
static void circuit_eval(const eha_hydrostatic *a, double pa, double pb, double pr, circuit_flows *f)
{
	const double drain = pump_drain(a), dp = pa - pb;
	f->qd_a = drain * (pa - pr);
	f->qd_b = drain * (pb - pr);
	f->qc_a = a->has_check ? eha_check_flow(&a->check, pr - pa) : 0.0;
	f->qc_b = a->has_check ? eha_check_flow(&a->check, pr - pb) : 0.0;
	f->qr_ab = a->has_relief ? eha_relief_flow(&a->relief, dp) : 0.0;
	f->qr_ba = a->has_relief ? eha_relief_flow(&a->relief, -dp) : 0.0;
	f->qs_a = f->qs_b = 0.0;
	if (a->has_shuttle)
		eha_shuttle_flows(&a->shuttle, pa, pb, pr, &f->qs_a, &f->qs_b);
	f->qe_a = a->rod.cyl.external_leakage * pa;
	f->qe_b = a->rod.cyl.external_leakage * pb;
	f->q_cl = a->rod.cyl.leakage * dp;
	f->into_a = -f->qd_a + f->qc_a + f->qs_a - f->qr_ab + f->qr_ba - f->q_cl - f->qe_a;
	f->into_b = -f->qd_b + f->qc_b + f->qs_b + f->qr_ab - f->qr_ba + f->q_cl - f->qe_b;
}

/*
** Side pressures that carry the force f_net (A_A p_A - A_B p_B = f_net)
** with the low side at p_low.
*/
static void carry(const eha_hydrostatic *a, double f_net, double p_low, double *pa, double *pb)
{
	double AA = a->rod.cyl.area, AB = a->rod.cyl.area_b;
	*pb = p_low;
	*pa = (f_net + AB * p_low) / AA;
	if (*pa < p_low) {
		*pa = p_low;
		*pb = (AA * p_low - f_net) / AB;
	}
}

/*
** The low-side pressure of the closed circuit in steady state: the
** reservoir (boost) pressure, unless flow leaves the circuit (case drain,
** external leakage, a single-rod cylinder's area difference while moving):
** then the make-up valves must pass it, and the low side sits below the
** reservoir by what they need.  Bisection on the circuit's net inflow,
** which rises as the low side falls (the make-up valves open).
*/
static double low_side(const eha_hydrostatic *a, double f_net, double v, double pr)
{
	const double dAv = (a->rod.cyl.area - a->rod.cyl.area_b) * v;
	double pa, pb;
	circuit_flows cf;
	carry(a, f_net, pr, &pa, &pb);
	circuit_eval(a, pa, pb, pr, &cf);
	double net = cf.into_a + cf.into_b - dAv;
	if (net >= 0.0 || !(a->has_check || a->has_shuttle))
		return pr;      /* nothing to make up, or no way to: the reservoir's pressure */
	double lo = -a->fluid.ambient + a->fluid.vapour, hi = pr;
	for (int it = 0; it < 200 && hi - lo > 1e-9 * (fabs(pr) + 1.0); it++) {
		double mid = 0.5 * (lo + hi);
		carry(a, f_net, mid, &pa, &pb);
		circuit_eval(a, pa, pb, pr, &cf);
		if (cf.into_a + cf.into_b - dAv < 0.0)
			hi = mid;
		else
			lo = mid;
	}
	return 0.5 * (lo + hi);
}

/* the motor torque that turns the pump at w with dp across it (displacement eps) */
static double pump_torque_at(const eha_hydrostatic *a, double w, double dp, double eps, pump_state *ps)
{
	pump_eval(a, w, dp, eps, sgn(w), ps);
	return ps->t_ideal + ps->t_fric;
}

/* the pump as the motor's shaft load at a pressure (motor_ops.h steady_speed) */
typedef struct shaft_load { const eha_hydrostatic *a; double dp, eps; } shaft_load;

static double shaft_load_torque(void *ctx, double w)
{
	const shaft_load *l = ctx;
	pump_state ps;
	return pump_torque_at(l->a, w, l->dp, l->eps, &ps);
}

/* the motor's steady speed under its command cmd (after the limit), carrying the pump at dp; w a first guess */
static int steady_speed(const eha_hydrostatic *a, double cmd, double dp, double eps, double *w, eha_err *err)
{
	shaft_load l = { a, dp, eps };
	return a->motor_ops->steady_speed(motor_struct(a), cmd, shaft_load_torque, &l, w, err);
}

/*
** The ideal open-loop command for the rod velocity v: the pump's flow
** D w = A v of the side it feeds (A_A extending, A_B retracting), at full
** displacement for a fixed pump (the motor's steady command for that
** speed under the pump's ideal torque D dp, dp = f/A: a speed command, or a
** voltage with the winding's drop) or at the motor's speed for a servopump
** (its displacement command).  No leakage is made up: a loss-free pump
** delivers its displacement whatever the pressure.
*/
static int hyd_velocity_command(const eha_system *s, double v, double f, double *cmd, eha_err *err)
{
	const eha_hydrostatic *a = (const eha_hydrostatic *)s;
	(void)f;
	const double q = (v >= 0.0 ? a->rod.cyl.area : a->rod.cyl.area_b) * v;
	if (is_servo(a)) {
		if (!(a->motor_speed > 0.0))
			return eha_err_set(err, "%s: the servopump's motor has no running speed", a->cls.architecture);
		*cmd = q / a->motor_speed;
		return 0;
	}
	if (a->motor_ops->input == EHA_MOTOR_FIXED)
		return eha_err_set(err, "%s: the motor runs at its own speed: open loop it takes no command",
		                   a->cls.architecture);
	pump_state ps;
	pump_eval(a, 1.0, 0.0, 1.0, 1.0, &ps);
	if (!(ps.D > 0.0))
		return eha_err_set(err, "%s: the pump has no displacement", a->cls.architecture);
	/* the motor's own steady command for that speed under the pump's
	   ideal torque D dp (a voltage motor's winding drop included) */
	const double w = q / ps.D, dp = (v >= 0.0 ? f / a->rod.cyl.area : -f / a->rod.cyl.area_b);
	double ms[EHA_MS_COUNT] = { 0 }, w_req;
	eha_err why;
	if (a->motor_ops->hold(motor_struct(a), w, ps.D * dp, ms, cmd, &w_req, &why) < 0)
		return eha_err_set(err, "%s: the motor cannot drive %g mm/s against %g N: %s", a->cls.architecture, v * 1e3,
		                   f, why.msg);
	return 0;
}

/*
** The state a run starts in: the real steady state of the circuit under the
** initial load.  Closed loop, the rod rests at the command with the side
** pressures carrying the load (the low side at the boost pressure, see
** low_side), the pump turning just fast enough to feed the leakage, the
** motor carrying the pump's torque, and the position controller's integral
** (or, for a P law, its error) asking exactly for that; open loop, the rod
** moves steadily at the speed the drive's initial command gives.  When the
** load needs a pressure the relief valves or the motor cannot hold, the run
** is refused with the reason.
*/
static int hyd_initial(eha_system *s, double *y, eha_err *err)
{
	eha_hydrostatic *a = (eha_hydrostatic *)s;
	const char *arch = a->cls.architecture;
	double full[NFULL] = { 0 };
	double xref, f_ext;
	if (eha_system_rest(s, a->rod.cyl.x_min, a->rod.cyl.x_max, &xref, &f_ext, err) < 0)
		return -1;
	const int servo = is_servo(a), closed = !s->open_loop, fixed_speed = a->motor_ops->input == EHA_MOTOR_FIXED;
	const double AA = a->rod.cyl.area, m = a->rod.load.mass;
	double x0 = xref, v = 0.0, z = 0.0, pa = 0.0, pb = 0.0, w = 0.0, eps = servo ? 0.0 : 1.0;
	double cmd0 = s->open_loop ? eha_system_command(s, s->command_fn ? 0.0 : -INFINITY) : 0.0;
	const double pr = boost_pressure(a, 0.0);    /* the accumulator at its filling pressure */
	/* a P law rests short of the command, where the load (a spring) may be
	   another: the state again at the new position until it stays put */
	for (int pass = 0; pass < 8; pass++) {
		double x_prev = x0;
		f_ext = eha_system_load(s, 0.0, x0, 0.0);
		double f_net = f_ext + eha_load_force(&a->rod.load, x0, 0.0);
		double u0 = 0.0;         /* the position controller's output that holds this state */
		double w_req = 0.0;      /* the speed the controller must ask for */
		double m_cmd = 0.0;      /* the motor's command that holds it (a speed or a voltage) */
		pump_state ps;
		for (int it = 0; it < 60; it++) {
			/* the rod in this mode at v, and the force its pressures must carry */
			a->rod.mode = a->rod.hybrid ? (int)sgn(v) : 0;
			a->rod.stop = 0;
			/* a friction law with a state (LuGre's bristles) in steady sliding at v */
			z = v != 0.0 ? a->rod.friction_ops->sliding_state(eha_rod_friction_law(&a->rod), v) : 0.0;
			f_ext = eha_system_load(s, 0.0, x0, v);
			if (s->fn_failed)
				return eha_err_set(err, "%s: the load function failed at t = 0 s", arch);
			double p_low = low_side(a, f_net, v, pr);
			carry(a, f_net, p_low, &pa, &pb);
			eha_rod_forces rf;
			eha_rod_eval(&a->rod, x0, v, z, pa, pb, f_ext, &rf);
			f_net -= m * rf.acc;        /* what the pressures must carry for zero acceleration */
			double dp = pa - pb;
			circuit_flows cf;
			circuit_eval(a, pa, pb, pr, &cf);
			double q_need = AA * v - cf.into_a;   /* the pump's net flow into A */
			if (closed) {
				/* at rest: the speed (or displacement) that feeds the leakage */
				if (!servo)
					w = pump_speed_for(a, q_need, dp);
				else {
					w = a->motor_speed;
					if (fixed_speed && it > 0 && steady_speed(a, 0.0, dp, eps, &w, err) < 0)
						return -1;
					double w_full = pump_speed_for(a, q_need, dp);
					if (a->arch == EHA_ARCH_VPVS)
						w = fmax(fabs(w_full), a->motor_speed);
					eps = w_full / w;
					if (!(fabs(eps) <= 1.0))
						return eha_err_set(err, "%s: no equilibrium under the initial load of %g N: the servopump "
						                   "at full displacement cannot feed its leakage (it would need %g of "
						                   "D_max)", arch, f_ext, eps);
				}
			} else {
				/* the drive's own input: a speed, a voltage or a displacement */
				if (servo) {
					eps = fmax(-1.0, fmin(1.0, cmd0 / d_max(a)));
					w = a->motor_speed;
					if (fixed_speed && steady_speed(a, 0.0, dp, eps, &w, err) < 0)
						return -1;
				} else if (steady_speed(a, a->motor_ops->command_limit(motor_struct(a), cmd0), dp, 1.0, &w, err) < 0)
					return -1;
				pump_eval(a, w, dp, eps, sgn(w), &ps);
				v = (ps.q + cf.into_a) / AA;   /* continuity of side A at constant pressure */
			}
		}
		if (a->has_relief && (eha_relief_flow(&a->relief, pa - pb) > 0.0 || eha_relief_flow(&a->relief, pb - pa) > 0.0))
			return eha_err_set(err, "%s: no equilibrium under the initial load of %g N: it needs %g MPa across the "
			                   "cylinder, above the relief valves' opening of %g MPa", arch, f_ext, fabs(pa - pb) * 1e-6,
			                   a->relief.p_open * 1e-6);
		const double dp = pa - pb;
		double T = pump_torque_at(a, w, dp, eps, &ps);
		full[V] = v;
		full[Z] = z;
		full[PA] = pa;
		full[PB] = pb;
		full[W] = w;
		full[EPS] = eps;

		/* the motor carrying the pump at w */
		eha_err why;
		if (a->motor_ops->hold(motor_struct(a), w, T, &full[WD], &m_cmd, &w_req, &why) < 0)
			return eha_err_set(err, "%s: no equilibrium under the initial load of %g N: %s", arch, f_ext, why.msg);
		eha_rod_reset(&a->rod);
		a->rod.mode = a->rod.hybrid ? (int)sgn(v) : 0;
		a->shaft = a->shaft_hybrid ? (int)sgn(w) : 0;
		if (a->shaft_hybrid && a->shaft == 0)   /* stuck shaft: the states that balance the pressure */
			a->motor_ops->stuck_state(motor_struct(a), ps.t_ideal, &full[WD]);

		/* the position controller's output that asks for this drive state */
		if (closed && !s->sample_fn) {
			double g = a->out_gain;
			if (!servo) {
				switch (a->out_kind) {
				case EHA_CTRL_FLOW: {
					pump_state pq;
					pump_eval(a, w_req, dp, 1.0, sgn(w_req), &pq);
					u0 = pq.q / g;
					break;
				}
				case EHA_CTRL_SPEED: u0 = w_req / g; break;
				case EHA_CTRL_VOLTAGE: u0 = m_cmd / g; break;
				case EHA_CTRL_DISPLACEMENT: break;
				}
			} else if (a->out_kind == EHA_CTRL_DISPLACEMENT)
				u0 = eps * d_max(a) / g;
			else {
				pump_state pq;    /* output_stage: eps = speed_for(q_dem at D_max) / w */
				double w_full = eps * fmax(fabs(w), 1e-3 * a->motor_speed);
				pump_eval(a, w_full, dp, 1.0, sgn(w_full), &pq);
				u0 = pq.q / g;
			}
			if (!isfinite(u0))
				u0 = 0.0;
			const eha_pid *c = &a->ctrl;
			if (c->output_max > 0.0 && fabs(u0) > c->output_max)
				return eha_err_set(err, "%s: no equilibrium under the initial load of %g N: holding it needs a controller "
				                   "output of %g m, beyond its output_max of %g m", arch, f_ext, u0, c->output_max);
			if (c->ki > 0.0)
				full[XI] = u0 / c->ki;
			else if (c->kp > 0.0 && u0 != 0.0) {
				/* a P law holds with an error: the rod rests short of the command */
				double e = u0 / c->kp;
				e += e > 0.0 ? c->deadband : -c->deadband;
				x0 = xref - e;
				if (!(x0 >= a->rod.cyl.x_min && x0 <= a->rod.cyl.x_max))
					return eha_err_set(err, "%s: no equilibrium under the initial load of %g N: the P controller would "
					                   "hold the rod at %g m, outside the stroke", arch, f_ext, x0);
			}
		}
		if (fabs(x0 - x_prev) <= 1e-12 * (a->rod.cyl.stroke + fabs(x0)))
			break;
	}
	full[X] = x0;
	full[DVACC] = 0.0;
	full[TOIL] = a->has_thermal ? a->thermal.temperature : 0.0;
	if (a->rod.has_rig)            /* the rig at rest holding its command, the load the state above carries */
		eha_rig_rest(&a->rod.rig, eha_system_load(s, 0.0, x0, full[V]), &full[RIG]);
	s->u_hold = 0.0;
	compress(a, full, y);
	if (eha_system_sample(s, 0.0, y, 1) < 0)
		return eha_err_set(err, "%s: the controller function failed at t = 0 s", arch);
	return 0;
}

static int hyd_eval(eha_system *s, double t, const double *y, double *ydot, double *out, double *pw)
{
	eha_hydrostatic *a = (eha_hydrostatic *)s;
	double Y[NFULL], D_[NFULL] = { 0 };
	expand(a, y, Y);
	if (a->has_thermal)            /* the viscosity the pump's losses see follows the oil's temperature */
		a->mu = oil_viscosity(a, Y[TOIL]);
	const double x = Y[X], v = Y[V], pa = Y[PA], pb = Y[PB], w = Y[W];
	const double AA = a->rod.cyl.area, AB = a->rod.cyl.area_b, beta = a->fluid.bulk_modulus;
	const double pr = boost_pressure(a, Y[DVACC]);
	const double dp = pa - pb;

	/* controller and output stage */
	drive_cmd dc = { .cmd = 0.0, .eps_cmd = 0.0, .q_dem = NAN, .limited = 0 };
	double cmd = eha_system_command(s, t);
	double xref = NAN, e = 0.0, u = NAN;
	if (s->open_loop) {
		/* the command is the drive's own input */
		if (is_servo(a)) {
			request_displacement(&dc, cmd / d_max(a));
			if (a->arch == EHA_ARCH_VPVS)
				request_speed(a, a->motor_speed, &dc);
			else
				dc.cmd = a->motor_speed;
		} else
			dc.cmd = a->motor_ops->command_limit(motor_struct(a), cmd);
	} else {
		xref = cmd;
		e = xref - x;
		double u_lim = eha_system_control(s, &a->ctrl, t, e, Y[XI], v, &u, &dc.limited);
		output_stage(a, u_lim, w, dp, &dc);
	}
	int windup = a->ctrl.anti_windup > 0.5 && dc.limited && e * u > 0.0;

	/* the servopump's displacement (its lag is the pump's operation) */
	double eps = is_servo(a) ? Y[EPS] : 1.0;
	if (is_servo(a))
		a->pump_ops->displacement_rates(pump_struct(a), eps, Y[EPSR], dc.eps_cmd, &D_[EPS], &D_[EPSR]);

	/* the pump at this speed and pressure */
	double dir = a->shaft_hybrid ? (double)a->shaft : sgn(w);
	pump_state ps;
	pump_eval(a, w, dp, eps, dir, &ps);
	double t_pump = ps.t_ideal + ps.t_fric;

	/* the motor */
	eha_motor_in mi = { .w = w, .cmd = dc.cmd, .t_load = t_pump, .j_load = a->j_pump,
	                    .dir = dir, .stuck = a->shaft_hybrid && a->shaft == 0 };
	eha_motor_out mo = { 0 };
	a->motor_ops->eval(motor_struct(a), &Y[WD], &mi, &D_[WD], &mo);
	if (mo.limited && e * u > 0.0)
		windup = a->ctrl.anti_windup > 0.5;
	const double t_motor = mo.t_motor, wdot = mo.wdot;
	D_[W] = wdot;

	/* flows (m^3/s) */
	circuit_flows cf;
	circuit_eval(a, pa, pb, pr, &cf);
	const double qd_a = cf.qd_a, qd_b = cf.qd_b, qc_a = cf.qc_a, qc_b = cf.qc_b, qr_ab = cf.qr_ab, qr_ba = cf.qr_ba;
	const double qs_a = cf.qs_a, qs_b = cf.qs_b, qe_a = cf.qe_a, qe_b = cf.qe_b, q_cl = cf.q_cl;
	double q_a = ps.q + cf.into_a;
	double q_b = -ps.q + cf.into_b;

	double va, vb;
	eha_cylinder_volumes(&a->rod.cyl, x, &va, &vb);
	if (!(va > 0.0 && vb > 0.0))
		return 1;   /* a trial step far through an end stop: let CVODE retry smaller */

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
	/* the volume equations with the cavitation compliance (fluid.h); a
	   trial state below the vapour pressure is refused */
	if (out == NULL && pw == NULL) {
		if (eha_fluid_below_vapour(&a->fluid, pa) || eha_fluid_below_vapour(&a->fluid, pb)) {
			snprintf(s->refused, sizeof s->refused, "side %s below the vapour pressure (%.4g MPa absolute) at t = %.9g s",
			         eha_fluid_below_vapour(&a->fluid, pa) ? "A" : "B",
			         ((eha_fluid_below_vapour(&a->fluid, pa) ? pa : pb) + a->fluid.ambient) * 1e-6, t);
			return 1;
		}
		s->refused[0] = '\0';
	}
	double gas_a, gas_b;
	double ca = eha_fluid_gas_compliance(&a->fluid, pa, &gas_a), cb = eha_fluid_gas_compliance(&a->fluid, pb, &gas_b);
	D_[PA] = (q_a - AA * v) / (va * (1.0 / beta + ca));
	D_[PB] = (q_b + AB * v) / (vb * (1.0 / beta + cb));
	D_[Z] = rf.zd;
	D_[XI] = windup ? 0.0 : eha_pid_error(&a->ctrl, e);
	/* the accumulator takes what the make-up valves do not draw and the drain returns */
	const double q_boost = qc_a + qc_b + qs_a + qs_b - qd_a - qd_b;     /* from the boost source into the circuit */
	D_[DVACC] = a->has_accumulator ? -q_boost : 0.0;

	/* the power terms: for the ledger, and with a lumped oil temperature for its heat */
	double pwf[NPOWER] = { 0 };
	if (pw != NULL || a->has_thermal) {
		eha_rod_power rp;
		eha_rod_power_terms(&a->rod, v, Y[Z], &rf, &rp);
		eha_rod_power_rows(&rp, &rod_rows, pwf);
		pwf[P_ELEC] = mo.pw[EHA_MT_ELECTRICAL];
		pwf[P_SHAFT] = mo.pw[EHA_MT_SHAFT];   /* a speed source also accelerates the pump's rotor */
		pwf[P_RES] = pr * q_boost;
		pwf[P_ACC] = pr * D_[DVACC];      /* dE/dt = p q into the gas (accumulator.h (5)) */
		pwf[P_STAGE] = mo.pw[EHA_MT_STAGE];
		pwf[P_SWITCH] = mo.pw[EHA_MT_SWITCH];
		pwf[P_COND] = mo.pw[EHA_MT_COND];
		pwf[P_COPPER] = mo.pw[EHA_MT_COPPER];
		pwf[P_IRON] = mo.pw[EHA_MT_IRON];
		pwf[P_SLIP] = mo.pw[EHA_MT_SLIP];
		pwf[P_STATOR] = mo.pw[EHA_MT_STATOR];
		pwf[P_MFRIC] = mo.pw[EHA_MT_FRICTION];
		pwf[P_PFRIC] = ps.t_fric * w;
		pwf[P_PLEAK] = ps.q_leak * dp;
		pwf[P_DRAIN] = qd_a * (pa - pr) + qd_b * (pb - pr);
		pwf[P_CLEAK] = q_cl * dp;
		pwf[P_CEXT] = qe_a * pa + qe_b * pb;
		pwf[P_CHECK] = qc_a * (pr - pa) + qc_b * (pr - pb);
		pwf[P_RELIEF] = (qr_ab - qr_ba) * dp;
		pwf[P_SHUTTLE] = qs_a * (pr - pa) + qs_b * (pr - pb);
		pwf[P_INDUCT] = mo.pw[EHA_MT_INDUCTANCE];
		pwf[P_ROTOR] = shaft_inertia(a) * w * wdot;
		pwf[P_HYD] = pa * va / beta * D_[PA] + pb * vb / beta * D_[PB];
		pwf[P_GAS] = pa * va * ca * D_[PA] + pb * vb * cb * D_[PB];
	}
	if (a->has_thermal) {
		double loss = 0.0;         /* every watt the ledger loses heats the oil */
		for (int k = 0; k < NPOWER; k++)
			if (terms[k].kind == EHA_PW_LOSS)
				loss += pwf[k];
		D_[TOIL] = eha_thermal_lumped_rate(&a->thermal, Y[TOIL], loss);
	}
	compress(a, D_, ydot);
	if (pw != NULL)
		for (int k = 0; k < a->layout.npower; k++)
			pw[k] = pwf[a->layout.pw[k]];
	if (out != NULL) {
		double full[NOUT];
		full[O_XREF] = xref;
		full[O_X] = x;
		full[O_V] = v;
		full[O_PA] = pa;
		full[O_PB] = pb;
		full[O_DP] = dp;
		full[O_W] = w;
		full[O_WCMD] = dc.cmd;
		full[O_UCTRL] = u;
		full[O_QDEM] = dc.q_dem;
		full[O_UMOT] = Y[U];
		full[O_IMOT] = Y[I];
		full[O_TMOT] = t_motor;
		full[O_DISP] = ps.D;
		full[O_DISPCMD] = is_servo(a) ? dc.eps_cmd * d_max(a) : 0.0;
		full[O_QPUMP] = ps.q;
		full[O_QLEAK] = ps.q_leak;
		full[O_QDRAIN] = qd_a + qd_b;
		full[O_QCHECK] = qc_a + qc_b;
		full[O_QRELIEF] = qr_ab - qr_ba;
		full[O_QSHUTTLE] = qs_a + qs_b;
		full[O_QEXT] = qe_a + qe_b;
		eha_rod_force_outputs(&rf, f_ext, &full[O_FFRIC]);
		full[O_TSHAFT] = t_pump;
		full[O_PHYD] = dp * ps.q;
		full[O_Z] = Y[Z];
		full[O_XI] = Y[XI];
		full[O_GASA] = gas_a;
		full[O_GASB] = gas_b;
		full[O_PACC] = pr;
		full[O_VACC] = acc_liquid(a, Y[DVACC]);
		full[O_TOIL] = Y[TOIL];
		full[O_MU] = a->mu;
		eha_rod_rig_outputs(&ro, &full[O_RIG]);
		for (int k = 0; k < a->layout.noutputs; k++)
			out[k] = full[a->layout.out[k]];
	}
	return 0;
}

/* the force that drives the rod and the torque that drives the shaft, at rest */
static void driving(eha_hydrostatic *a, double t, const double *Y, double *f_rest, double *t_rest)
{
	double x = Y[X], pa = Y[PA], pb = Y[PB];
	*f_rest = eha_rod_drive_at_rest(&a->rod, x, pa, pb, eha_rod_external(&a->rod, &a->base, t, x, 0.0, &Y[RIG]));
	*t_rest = 0.0;
	if (a->shaft_hybrid) {
		pump_state ps;
		pump_eval(a, 0.0, pa - pb, is_servo(a) ? Y[EPS] : 1.0, 0.0, &ps);
		*t_rest = a->motor_ops->rest_torque(motor_struct(a), &Y[WD]) - ps.t_ideal;
	}
}

/* the rod's roots (end stops, stick/slip), then the shaft's: while stuck the
   driving torque -+ break-away torque, while turning the speed */
static int hyd_roots(eha_system *s, double t, const double *y, double *g)
{
	eha_hydrostatic *a = (eha_hydrostatic *)s;
	double Y[NFULL], f_rest = 0.0, t_rest = 0.0;
	expand(a, y, Y);
	if (a->rod.hybrid || a->shaft_hybrid)
		driving(a, t, Y, &f_rest, &t_rest);
	eha_rod_roots(&a->rod, Y[X], Y[V], f_rest, g);
	if (a->shaft_hybrid)
		eha_stick_roots(a->shaft, t_rest, Y[W], shaft_breakaway(a), &g[a->root_shaft]);
	if (a->has_accumulator)
		g[a->root_acc] = acc_liquid(a, Y[DVACC]);      /* the accumulator runs dry */
	return 0;
}

static int hyd_event(eha_system *s, double t, double *y, const int *dir)
{
	eha_hydrostatic *a = (eha_hydrostatic *)s;
	/* dir NULL: a stop time (a break of a signal, or a sample of a discrete
	   controller); the modes are checked at every event all the same */
	if (dir == NULL && eha_system_sample(s, t, y, 0) < 0)
		return -1;
	double Y[NFULL], f_rest = 0.0, t_rest = 0.0;
	expand(a, y, Y);
	/* an empty accumulator cannot make up the circuit's losses: the low side
	   would fall to the vapour pressure, which a design must not rely on */
	if (a->has_accumulator && dir != NULL && dir[a->root_acc] < 0) {
		snprintf(s->stop_reason, sizeof s->stop_reason, "the boost accumulator ran dry (it held %.4g cm^3 at %.4g MPa "
		         "at the start)", 1e6 * a->acc_start, a->acc.pressure * 1e-6);
		return -1;
	}
	if (a->rod.hybrid || a->shaft_hybrid)
		driving(a, t, Y, &f_rest, &t_rest);
	eha_rod_event(&a->rod, dir, f_rest, &Y[V]);
	/* the shaft as the rod: at rest when stuck or at its speed's zero */
	if (a->shaft_hybrid && (a->shaft == 0 || (dir != NULL && dir[a->root_shaft] != 0))) {
		Y[W] = 0.0;
		a->shaft = eha_stick_next(a->shaft, t_rest, shaft_breakaway(a));
	}
	compress(a, Y, y);
	return 0;
}

static void hyd_stored_energy(const eha_system *s, const double *y, double *E)
{
	const eha_hydrostatic *a = (const eha_hydrostatic *)s;
	double Y[NFULL], full[NPOWER];
	expand(a, y, Y);
	for (int i = 0; i < NPOWER; i++)
		full[i] = NAN;
	eha_rod_stored(&a->rod, Y[X], Y[V], Y[Z], &full[P_KIN], &full[P_BRISTLE], &full[P_STOPK]);
	full[P_ROTOR] = 0.5 * shaft_inertia(a) * Y[W] * Y[W];
	full[P_INDUCT] = a->motor_ops->stored ? a->motor_ops->stored(motor_struct(a), &Y[WD]) : 0.0;
	full[P_ACC] = a->has_accumulator ? eha_accumulator_energy(&a->acc, a->fluid.ambient, acc_liquid(a, Y[DVACC])) : 0.0;
	for (int k = 0; k < a->layout.npower; k++)
		E[k] = full[a->layout.pw[k]];
}

static const void *hyd_component(const eha_system *s, const char *slot, const eha_component_desc **kind)
{
	const eha_hydrostatic *a = (const eha_hydrostatic *)s;
	if (strcmp(slot, "motor") == 0) {
		*kind = a->motor_kind;
		return motor_struct(a);
	}
	if (strcmp(slot, "pump") == 0) {
		*kind = a->pump_kind;
		return pump_struct(a);
	}
	if (strcmp(slot, "cylinder") == 0) {
		*kind = &eha_cylinder_desc;
		return &a->rod.cyl;
	}
	if (strcmp(slot, "load") == 0) {
		*kind = &eha_load_desc;
		return &a->rod.load;
	}
	if (strcmp(slot, "fluid") == 0) {
		*kind = &eha_fluid_desc;
		return &a->fluid;
	}
	if (strcmp(slot, "viscosity") == 0) {      /* the fluid's second table (its `more`) */
		*kind = &eha_viscosity_desc;
		return &a->viscosity;
	}
	if (strcmp(slot, "accumulator") == 0 && a->has_accumulator) {
		*kind = &eha_accumulator_desc;
		return &a->acc;
	}
	if (strcmp(slot, "thermal") == 0 && a->has_thermal) {
		*kind = &eha_thermal_lumped_desc;
		return &a->thermal;
	}
	if (strcmp(slot, "rig") == 0 && a->rod.has_rig) {
		*kind = &eha_rig_desc;
		return &a->rod.rig;
	}
	*kind = NULL;
	return NULL;
}

/*
** The modes at y in words (system.h): the rod's (modes.h), the motor
** shaft's, the valves', cavitation and the drive's limits.  With hold the
** shaft keeps its direction, so that its Coulomb torque is a constant (a
** stuck one stays stuck, or with SLIDING turns +; one without a stuck mode
** at rest takes +).
*/
static int hyd_modes(eha_system *s, const double *y, int hold, char *buf, size_t n)
{
	eha_hydrostatic *a = (eha_hydrostatic *)s;
	double Y[NFULL];
	expand(a, y, Y);
	const double w = Y[W], pa = Y[PA], pb = Y[PB], dp = pa - pb, pr = boost_pressure(a, Y[DVACC]);
	eha_modes_text t;
	eha_modes_init(&t, buf, n);
	eha_rod_modes(&a->rod, Y[V], hold, &t);
	const int slide = (hold & EHA_HOLD_SLIDING) != 0;
	if (a->shaft_hybrid && a->shaft == 0) {
		if (slide)
			a->shaft = 1;
		eha_modes_add(&t, "motor shaft: stuck (break-away %g N m)%s", shaft_breakaway(a), slide ?
		              ", taken as turning +: its Coulomb torque a constant" : ": w does not move in this model");
	} else {
		int dir = a->shaft_hybrid ? a->shaft : (int)sgn(w);
		if (dir != 0)
			eha_modes_add(&t, "motor shaft: turning %c (w = %.4g rad/s)", dir > 0 ? '+' : '-', w);
		else
			eha_modes_add(&t, "motor shaft: at rest, no stuck mode%s", hold ? " (taken as turning +)" : "");
		if (hold && !a->shaft_hybrid) {       /* the friction's sign held: the model's sgn(w) no longer switches */
			a->shaft_hybrid = 1;
			a->shaft = dir != 0 ? dir : 1;
		}
	}
	/* a valve within 10 Pa (a linearisation's pressure step) of opening: its
	   flow has a corner there, of which a central difference takes the mean */
	static const char *const valve_state[] = { "closed", "open", "at its opening pressure (a linear model takes "
	                                           "the mean of its closed and open slopes)" };
	if (a->has_relief) {
		double d = fabs(dp) - a->relief.p_open;
		eha_modes_add(&t, "relief valves: %s%s", fabs(d) <= 10.0 ? valve_state[2] : valve_state[d > 0.0],
		              d > -10.0 ? (dp > 0.0 ? " (A to B)" : " (B to A)") : "");
	}
	if (a->has_check) {
		double da = pr - pa - a->check.p_crack, db = pr - pb - a->check.p_crack;
		eha_modes_add(&t, "check valves: A %s, B %s", fabs(da) <= 10.0 ? valve_state[2] : valve_state[da > 0.0],
		              fabs(db) <= 10.0 ? valve_state[2] : valve_state[db > 0.0]);
	}
	if (a->has_shuttle)
		eha_modes_add(&t, "shuttle valve: side %c to the reservoir", dp > 0.0 ? 'B' : 'A');
	double ga, gb;
	eha_fluid_gas_compliance(&a->fluid, pa, &ga);
	eha_fluid_gas_compliance(&a->fluid, pb, &gb);
	if (ga > 0.0 || gb > 0.0)
		eha_modes_add(&t, "cavitation: free gas %.3g (A), %.3g (B) of the liquid", ga, gb);
	else
		eha_modes_add(&t, "cavitation: none");
	/* the drive's limits (the controller's output_max, the motor's command
	   limit, the displacement's +-1), where the linear model has no gain */
	drive_cmd dc = { .limited = 0 };
	if (!s->open_loop && !s->sample_fn) {
		double u, e = eha_system_command(s, 0.0) - Y[X];
		double u_lim = eha_system_control(s, &a->ctrl, 0.0, e, Y[XI], Y[V], &u, &dc.limited);
		output_stage(a, u_lim, w, dp, &dc);
		eha_pid_modes(&a->ctrl, e, hold, &t);
	}
	if (is_servo(a) && fabs(Y[EPS]) >= 1.0)
		dc.limited = 1;
	eha_modes_add(&t, "drive limits: %s", dc.limited ? "reached (no gain through them)" : "not reached");
	return t.len;
}

/* ------------------------------------------------------------ assembly */

static int check_combination(eha_hydrostatic *a, eha_err *err)
{
	const char *arch = eha_hyd_arch_name(a->arch);
	int servo = is_servo(a);
	if (a->arch == EHA_ARCH_FPVS && servo)
		return eha_err_set(err, "%s: a servopump (pump.servo) needs architecture \"vpfs\" or \"vpvs\"", arch);
	if (a->arch != EHA_ARCH_FPVS && !servo)
		return eha_err_set(err, "%s: this architecture varies the displacement: it needs pump.servo", arch);
	const eha_motor_ops *mo = a->motor_ops;
	const char *motor = a->motor_kind->name;
	if (!servo && mo->input == EHA_MOTOR_FIXED)
		return eha_err_set(err, "%s: %s runs at a fixed speed; with a fixed pump use architecture \"vpfs\" "
		                   "and pump.servo", arch, motor);
	if (a->arch == EHA_ARCH_VPVS && mo->input == EHA_MOTOR_FIXED)
		return eha_err_set(err, "%s: %s cannot vary its speed; use \"vpfs\", or a speed-controlled "
		                   "motor (motor.lag2, motor.pmsm)", arch, motor);
	if (mo->input == EHA_MOTOR_FIXED && !(a->motor_speed > 0.0))
		a->motor_speed = mo->base_speed(motor_struct(a));   /* the speed the displacement command is scaled with */
	if (servo && mo->input == EHA_MOTOR_VOLTAGE)
		return eha_err_set(err, "%s: a voltage-driven motor (%s) under a servopump needs a speed controller; use "
		                   "motor.lag2 (a speed-controlled motor) or drive it from fpvs", arch, motor);
	if (servo && !(a->motor_speed > 0.0))
		return eha_err_set(err, "%s: 'motor_speed' (the %s motor speed, rad/s) is required and must be > 0",
		                   arch, a->arch == EHA_ARCH_VPFS ? "constant" : "least");
	if (servo && mo->input == EHA_MOTOR_SPEED && a->motor_speed > mo->speed_max(motor_struct(a)))
		return eha_err_set(err, "%s: 'motor_speed' = %g rad/s is above the motor's speed limit = %g rad/s (%s)",
		                   arch, a->motor_speed, mo->speed_max(motor_struct(a)), motor);
	a->out_kind = eha_pid_output(&a->ctrl, &a->out_gain);
	const char *gain = eha_ctrl_output_name(a->out_kind);
	if (a->out_kind == EHA_CTRL_VOLTAGE && !voltage_driven(a))
		return eha_err_set(err, "%s: control.%s needs a DC motor (motor.dc); this motor takes a speed", arch, gain);
	if (a->out_kind == EHA_CTRL_DISPLACEMENT && !servo)
		return eha_err_set(err, "%s: control.%s needs a servopump (pump.servo)", arch, gain);
	if (a->out_kind == EHA_CTRL_SPEED && servo)
		return eha_err_set(err, "%s: control.%s cannot drive a servopump; use flow_gain or displacement_gain", arch, gain);
	if (a->rod.load.mass <= 0.0)
		return eha_err_set(err, "%s: the moved mass must be > 0 kg", arch);
	if (a->pump_ops->needs_viscosity) {
		double T = a->viscosity.temperature, nu;
		if (eha_viscosity_check_temperature(&a->viscosity, T, err) < 0)
			return -1;
		a->mu = eha_viscosity_eval(&a->viscosity, T, a->fluid.density, &nu);
		if (!(a->mu > 0.0))
			return eha_err_set(err, "%s: no viscosity at %g K for the gear pump", arch, T);
	}
	if (a->has_thermal) {          /* the lumped oil temperature starts at the fluid's, in its environment */
		if (isnan(a->thermal.temperature))
			a->thermal.temperature = a->viscosity.temperature;
		if (isnan(a->thermal.ambient))
			a->thermal.ambient = a->thermal.temperature;
		if (eha_viscosity_check_temperature(&a->viscosity, a->thermal.temperature, err) < 0)
			return -1;
		a->mu = oil_viscosity(a, a->thermal.temperature);
	}
	return 0;
}

int eha_hydrostatic_init(eha_hydrostatic *a, eha_err *err)
{
	const char *arch = eha_hyd_arch_name(a->arch);
	a->pump_ops = eha_kind_ops(a->pump_kind, "pump");
	a->motor_ops = eha_kind_ops(a->motor_kind, "motor");
	if (a->pump_ops == NULL)
		return eha_err_set(err, "%s: the pump is not a pump kind (%s)", arch, a->pump_kind ? a->pump_kind->name : "none");
	if (a->motor_ops == NULL)
		return eha_err_set(err, "%s: the motor is not a motor kind (%s)", arch, a->motor_kind ? a->motor_kind->name : "none");
	if (check_combination(a, err) < 0)
		return -1;
	a->j_pump = a->pump_ops->inertia(pump_struct(a));
	const eha_motor_ops *mo = a->motor_ops;
	int servo = is_servo(a);
	eha_rod_setup(&a->rod);
	a->shaft_hybrid = shaft_breakaway(a) > 0.0;
	int nroots = eha_rod_nroots(&a->rod);
	a->root_shaft = a->shaft_hybrid ? nroots : -1;
	nroots += a->shaft_hybrid ? 2 : 0;
	a->root_acc = a->has_accumulator ? nroots++ : -1;
	a->acc_start = a->has_accumulator ? eha_accumulator_start_volume(&a->acc, a->fluid.ambient) : 0.0;

	int keep_s[NFULL] = { [X] = 1, [V] = 1, [PA] = 1, [PB] = 1, [W] = 1 };
	keep_s[Z] = a->rod.friction_ops->has_state;
	for (int k = 0; k < EHA_MS_COUNT; k++)       /* the motor's states: WD, I, U, WI */
		keep_s[WD + k] = (mo->states & EHA_MS_BIT(k)) != 0;
	keep_s[EPS] = keep_s[EPSR] = servo;
	keep_s[XI] = a->ctrl.ki > 0.0;
	keep_s[DVACC] = a->has_accumulator;
	for (int k = 0; k < EHA_RIG_NSTATES; k++)
		keep_s[RIG + k] = a->rod.has_rig;
	keep_s[TOIL] = a->has_thermal;

	int keep_o[NOUT];
	for (int i = 0; i < NOUT; i++)
		keep_o[i] = 1;
	keep_o[O_WCMD] = mo->input == EHA_MOTOR_SPEED;
	keep_o[O_UMOT] = keep_s[U];
	keep_o[O_IMOT] = keep_s[I];
	keep_o[O_TMOT] = !mo->speed_source;
	keep_o[O_DISP] = keep_o[O_DISPCMD] = servo;
	keep_o[O_QDEM] = a->out_kind == EHA_CTRL_FLOW;
	keep_o[O_QSHUTTLE] = a->has_shuttle;
	keep_o[O_QEXT] = a->rod.cyl.external_leakage > 0.0;
	keep_o[O_FDAMP] = a->rod.has_damper;
	keep_o[O_Z] = keep_s[Z];
	keep_o[O_XI] = keep_s[XI];
	keep_o[O_PACC] = keep_o[O_VACC] = a->has_accumulator;
	for (int k = 0; k < EHA_ROD_RIG_NCHANNELS; k++)
		keep_o[O_RIG + k] = a->rod.has_rig;
	keep_o[O_TOIL] = keep_o[O_MU] = a->has_thermal;

	int keep_p[NPOWER];
	for (int i = 0; i < NPOWER; i++)
		keep_p[i] = 1;
	/* the motor's terms: the ledger row of each of motor_ops.h's */
	static const int motor_term[EHA_MT_COUNT] = {
		[EHA_MT_ELECTRICAL] = P_ELEC, [EHA_MT_SHAFT] = P_SHAFT, [EHA_MT_STAGE] = P_STAGE,
		[EHA_MT_SWITCH] = P_SWITCH, [EHA_MT_COND] = P_COND, [EHA_MT_COPPER] = P_COPPER, [EHA_MT_IRON] = P_IRON,
		[EHA_MT_SLIP] = P_SLIP, [EHA_MT_STATOR] = P_STATOR, [EHA_MT_FRICTION] = P_MFRIC,
		[EHA_MT_INDUCTANCE] = P_INDUCT,
	};
	for (int k = 0; k < EHA_MT_COUNT; k++)
		keep_p[motor_term[k]] = (mo->terms & EHA_MT_BIT(k)) != 0;
	keep_p[P_ROTOR] = shaft_inertia(a) > 0.0;
	keep_p[P_CEXT] = a->rod.cyl.external_leakage > 0.0;
	keep_p[P_SHUTTLE] = a->has_shuttle;
	keep_p[P_DAMP] = a->rod.has_damper;
	keep_p[P_BRISTLE] = keep_s[Z];
	/* the boost source: a reservoir's pressure is an input, an accumulator's gas a store */
	keep_p[P_RES] = !a->has_accumulator;
	keep_p[P_ACC] = a->has_accumulator;

	memset(&a->cls, 0, sizeof a->cls);
	a->cls.architecture = eha_hyd_arch_name(a->arch);
	a->cls.nroots = nroots;
	a->cls.tolerances = hyd_tolerances;
	a->cls.initial = hyd_initial;
	a->cls.eval = hyd_eval;
	a->cls.roots = hyd_roots;
	a->cls.event = hyd_event;
	a->cls.stored_energy = hyd_stored_energy;
	a->cls.component = hyd_component;
	a->cls.size = sizeof *a;
	a->cls.modes = hyd_modes;
	a->cls.velocity_command = hyd_velocity_command;
	eha_layout_build(&a->layout, &a->cls, NFULL, states, keep_s, NOUT, outputs, keep_o, NPOWER, terms, keep_p);
	a->cls.out_position = eha_hydrostatic_output(a, "x");
	a->cls.out_command = eha_hydrostatic_output(a, "x_ref");
	a->base.cls = &a->cls;
	return 0;
}

int eha_hydrostatic_output(const eha_hydrostatic *a, const char *name)
{
	return eha_layout_output(&a->layout, name);
}
