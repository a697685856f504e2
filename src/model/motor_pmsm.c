/*
** motor_pmsm.c -- the PMSM with its vector-controlled drive (see
** motor_pmsm.h): parameter table, current range under the voltage limit,
** speed PI and current lag, and Yang 2024's loss models (eqs 29-35).
*/
#include "model/motor_pmsm.h"
#include "model/motor_ops.h"

#include <math.h>
#include <stdio.h>

#define PI 3.14159265358979323846
#define PHASES 3.0   /* n_p (Yang Table 2); eq. (45)'s factor 1.5 is n_p/2 */

/* SI dimensions units.h does not name */
static const eha_dim DIM_SPECIFIC_POWER = { 2, 0, -3, 0, 0 };   /* W/kg = m^2 s^-3 */
static const eha_dim DIM_FLUX_DENSITY = { 0, 1, -2, -1, 0 };    /* T = kg s^-2 A^-1 */
static const eha_dim DIM_CURRENT_PER_SPEED = { 0, 0, 1, 1, 0 }; /* A/(rad/s) = A s */

/*
** Flux linkage from Yang Table 2's C_fm = 31.1 read as V/krpm line-line rms
** (see motor_pmsm.h): phase peak = 31.1 sqrt(2/3) V per 104.72 rad/s, divided
** by p = 4: 0.0606214 Wb.
*/
#define PSI_YANG (31.1 * 0.81649658092772603 / (4.0 * 1000.0 * 2.0 * PI / 60.0))

/* the nominal torque of Yang Table 11, used for the default current limit */
#define T_NOMINAL 10.0

static const eha_param pmsm_params[] = {
	/* Yang Table 2 (rho = 4; the text before eq. 31: "four pairs of poles") */
	{ "pole_pairs", &EHA_DIM_NONE, offsetof(eha_motor_pmsm, pole_pairs), 4, 1, 64,
	  EHA_P_REQUIRED | EHA_P_INTEGER, "", "pole pairs p, an integer (Yang Table 2)" },
	{ "resistance", &EHA_DIM_RESISTANCE, offsetof(eha_motor_pmsm, resistance), 0.53, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Ohm", "winding (AC) resistance R_m per phase (Yang Table 2)" },
	/* Yang Table 2 prints 2.9 H; read 2.9 mH (doc/papers.md) */
	{ "inductance_d", &EHA_DIM_INDUCTANCE, offsetof(eha_motor_pmsm, l_d), 2.9e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "H", "d-axis inductance L_d (Yang Table 2, 2.9 mH)" },
	{ "inductance_q", &EHA_DIM_INDUCTANCE, offsetof(eha_motor_pmsm, l_q), 2.9e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "H", "q-axis inductance L_q (Yang Table 2, 2.9 mH)" },
	/* derived from C_fm = 31.1 V/krpm line-line rms; the printed 0.01235 Wb
	   and K_m = 0.868 N m/A are inconsistent with it (motor_pmsm.h) */
	{ "flux_linkage", &EHA_DIM_FLUX, offsetof(eha_motor_pmsm, psi_f), PSI_YANG, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Wb", "permanent-magnet flux linkage psi_f (phase peak; K_t = 1.5 p psi_f)" },
	{ "inertia", &EHA_DIM_INERTIA, offsetof(eha_motor_pmsm, inertia), 0.00033, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "kg m^2", "inertia J of motor and pump shaft (Yang Table 2)" },
	{ "bus_voltage", &EHA_DIM_VOLTAGE, offsetof(eha_motor_pmsm, u_dc), 323.3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "V", "DC bus voltage of the drive (Yang Table 2, u_m)" },
	{ "iq_per_irms", &EHA_DIM_NONE, offsetof(eha_motor_pmsm, iq_per_irms), 1.4142135623730951, 1, 2,
	  0, "", "i_q over the rms phase current I_p in eqs 29, 34: sqrt(2) amplitude-invariant (Yang after eq. 29)" },
	{ "i_max", &EHA_DIM_CURRENT, offsetof(eha_motor_pmsm, i_max), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "A", "q current limit (default: 10 N m of Yang Table 11 / K_t)" },
	/*
	** Yang gives no drive gains (its Table 5 is the position loop).  Chosen
	** for a speed loop of w_n = 2 pi 50 Hz, zeta = 0.7 on J = 0.00033 kg m^2
	** and K_t = 0.3637 N m/A, one decade below the current loop:
	** kp = 2 zeta w_n J / K_t = 0.399, ki = w_n^2 J / K_t = 89.5 (rounded).
	*/
	{ "speed_kp", &DIM_CURRENT_PER_SPEED, offsetof(eha_motor_pmsm, speed_kp), 0.40, 0, INFINITY,
	  EHA_P_LO_OPEN, "A s/rad", "speed PI proportional gain (q current per rad/s of speed error)" },
	{ "speed_ki", &EHA_DIM_CURRENT, offsetof(eha_motor_pmsm, speed_ki), 90.0, 0, INFINITY,
	  0, "A/rad", "speed PI integral gain (q current per rad of integrated speed error)" },
	/*
	** Or the speed loop designed for a bandwidth w_b, the way drive makers
	** state it: kp = J w_b / K_t (the open loop crosses 0 dB at w_b) and
	** ki = kp w_b / 4 (the PI zero two octaves below, a well-damped loop);
	** then speed_kp and speed_ki are derived and their values ignored.
	*/
	{ "speed_bandwidth", &EHA_DIM_FREQ, offsetof(eha_motor_pmsm, speed_bandwidth), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s",
	  "speed-loop bandwidth: when given, speed_kp = J w_b / K_t and speed_ki = speed_kp w_b / 4" },
	/* 500 Hz current-loop bandwidth, 1/20 of the 10 kHz PWM (Table 2 f_d),
	   the usual ratio for a sampled current loop: 1/(2 pi 500 Hz) = 0.32 ms */
	{ "current_tau", &EHA_DIM_TIME, offsetof(eha_motor_pmsm, current_tau), 3.2e-4, 0, INFINITY,
	  EHA_P_LO_OPEN, "s", "time constant of the closed current loop as a first-order lag" },
	{ "voltage_limit", &EHA_DIM_NONE, offsetof(eha_motor_pmsm, voltage_limit), 1, 0, 1,
	  0, "", "1: the q current is also limited to what the bus voltage can drive; 0: only checked" },
	/* Yang Table 2 and eq. (30); 20WTG1500 laminations */
	{ "iron_mass", &EHA_DIM_MASS, offsetof(eha_motor_pmsm, iron_mass), 2.24, 0, INFINITY,
	  EHA_P_REQUIRED, "kg", "effective mass G_F of the core laminations (Yang Table 2)" },
	{ "iron_coeff", &EHA_DIM_NONE, offsetof(eha_motor_pmsm, iron_coeff), 0.519, 0, INFINITY,
	  0, "", "empirical iron loss coefficient K_a (Yang Table 2)" },
	{ "iron_p10", &DIM_SPECIFIC_POWER, offsetof(eha_motor_pmsm, iron_p10), 1.059, 0, INFINITY,
	  0, "W/kg", "specific iron loss p_1.0/50 at 1 T, 50 Hz (Yang Table 2, 20WTG1500)" },
	/*
	** Not given by Yang.  1.5 T: with surface magnets and i_d = 0 the stator
	** flux is the magnets' and does not change with load; silicon-steel
	** stators are designed near the knee of the B-H curve, teeth at
	** 1.5-1.8 T and yoke at 1.2-1.5 T, so 1.5 T is a mass-weighted middle.
	** It gives 41 W at 6000 rpm (400 Hz), 0.7 % of the 6 kW rating.
	*/
	{ "flux_density", &DIM_FLUX_DENSITY, offsetof(eha_motor_pmsm, flux_density), 1.5, 0, 2.5,
	  0, "T", "flux density amplitude B in the laminations (eq. 30)" },
	{ "switches", &EHA_DIM_NONE, offsetof(eha_motor_pmsm, switches), 6, 2, 24,
	  EHA_P_INTEGER, "", "number of power switches n_s, even (Yang Table 2: 6, a three-phase bridge)" },
	{ "switching_frequency", &EHA_DIM_FREQ, offsetof(eha_motor_pmsm, f_switch), 1e4, 0, INFINITY,
	  0, "Hz", "PWM frequency f_d (Yang Table 2: 10 kHz)" },
	/*
	** Not given by Yang.  0.5 mJ per switch and PWM period (E_on + E_off):
	** the order of a 600 V IGBT of the 30-50 A class switching 15-25 A at
	** about 300 V (datasheets give 0.4-1 mJ there) -- the drive is IGBT
	** (V_ce, V_diode), rated 10 kW (Table 11) on 323 V.  Eq. (33) applies it
	** at every period whatever the current, so a value at a typical rather
	** than the peak current; 6 x 0.5 mJ x 10 kHz = 30 W.
	*/
	{ "switch_energy", &EHA_DIM_ENERGY, offsetof(eha_motor_pmsm, e_switch), 0.5e-3, 0, INFINITY,
	  0, "J", "switching energy E_onoff (on + off) of one switch per PWM period (eq. 33)" },
	{ "switch_energy_current", &EHA_DIM_CURRENT, offsetof(eha_motor_pmsm, e_switch_current), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "A",
	  "current at which switch_energy holds; when given it scales with I_norm (default: constant, eq. 33)" },
	{ "v_ce", &EHA_DIM_VOLTAGE, offsetof(eha_motor_pmsm, v_ce), 1.8, 0, INFINITY,
	  0, "V", "collector-emitter forward drop V_ce (Yang Table 2)" },
	{ "v_diode", &EHA_DIM_VOLTAGE, offsetof(eha_motor_pmsm, v_diode), 1.3, 0, INFINITY,
	  0, "V", "freewheeling diode forward drop V_diode (Yang Table 2)" },
	{ "r_on", &EHA_DIM_RESISTANCE, offsetof(eha_motor_pmsm, r_on), 0.0, 0, INFINITY,
	  0, "Ohm", "resistive conduction drop per switch (MOSFET stages; Yang's IGBT drive: 0)" },
};

static int pmsm_check(void *obj, eha_err *err)
{
	eha_motor_pmsm *m = obj;
	if (m->pole_pairs != floor(m->pole_pairs))
		return eha_err_set(err, "motor.pmsm: parameter 'pole_pairs' = %g must be an integer (1 .. 64)", m->pole_pairs);
	if (m->switches != 2.0 * floor(m->switches / 2.0))
		return eha_err_set(err, "motor.pmsm: parameter 'switches' = %g must be an even integer (2 .. 24): "
		                   "the switches come in legs of two", m->switches);
	if (m->voltage_limit != 0.0 && m->voltage_limit != 1.0)
		return eha_err_set(err, "motor.pmsm: parameter 'voltage_limit' = %g must be 0 or 1", m->voltage_limit);
	m->kt = eha_pmsm_kt(m);
	m->i_lim = isnan(m->i_max) ? T_NOMINAL / m->kt : m->i_max;
	if (!isnan(m->speed_bandwidth)) {
		m->speed_kp = m->inertia * m->speed_bandwidth / m->kt;
		m->speed_ki = m->speed_kp * m->speed_bandwidth / 4.0;
	}
	return 0;
}

const eha_component_desc eha_motor_pmsm_desc = {
	.name = "motor.pmsm",
	.family = "motor",
	.doc = "PMSM with vector control: speed PI, current lag, copper, iron and driver losses (Yang 2024)",
	.params = pmsm_params,
	.nparams = EHA_NPARAMS(pmsm_params),
	.size = sizeof(eha_motor_pmsm),
	.check = pmsm_check,
	.ops = &eha_motor_pmsm_ops,
};

/* ------------------------------------------------------------ control */

int eha_pmsm_iq_range(const eha_motor_pmsm *m, double w, double *lo, double *hi)
{
	double il = m->i_lim;
	*lo = -il;
	*hi = il;
	if (m->voltage_limit == 0.0)
		return 0;
	/* |v|^2 = (R i + we psi)^2 + (we Lq i)^2 <= V^2: a i^2 + b i + c <= 0 */
	double we = m->pole_pairs * w, V = eha_pmsm_voltage_max(m);
	double R = m->resistance, e = we * m->psi_f, x = we * m->l_q;
	double a = R * R + x * x, b = 2.0 * R * e, c = e * e - V * V;
	double disc = b * b - 4.0 * a * c;
	if (disc < 0.0) {
		double i0 = -b / (2.0 * a);
		i0 = i0 > il ? il : i0 < -il ? -il : i0;
		*lo = *hi = i0;
		return 1;
	}
	double sq = sqrt(disc);
	/* the root pair without cancellation: q = -(b + sign(b) sq)/2 */
	double q = -0.5 * (b + (b >= 0.0 ? sq : -sq));
	double r1 = q / a, r2 = q != 0.0 ? c / q : -r1;
	if (r1 > r2) {
		double t = r1;
		r1 = r2;
		r2 = t;
	}
	if (r1 > *lo)
		*lo = r1;
	if (r2 < *hi)
		*hi = r2;
	if (*lo > *hi) {
		/* every current that meets the voltage lies beyond the current limit */
		*lo = *hi = r2 < -il ? -il : il;
		return 1;
	}
	return 0;
}

double eha_pmsm_iq_ref(const eha_motor_pmsm *m, double w_ref, double w, double z)
{
	double lo, hi;
	double u = m->speed_kp * (w_ref - w) + m->speed_ki * z;
	eha_pmsm_iq_range(m, w, &lo, &hi);
	return u > hi ? hi : u < lo ? lo : u;
}

double eha_pmsm_pi_rate(const eha_motor_pmsm *m, double w_ref, double w, double z)
{
	double e = w_ref - w;
	double u = m->speed_kp * e + m->speed_ki * z;
	return e + (eha_pmsm_iq_ref(m, w_ref, w, z) - u) / m->speed_kp;
}

double eha_pmsm_control(const eha_motor_pmsm *m, double w_ref, double w, double z, double iq,
                        double *dz, double *diq)
{
	double e = w_ref - w;
	double u = m->speed_kp * e + m->speed_ki * z;
	double ref = eha_pmsm_iq_ref(m, w_ref, w, z);
	if (dz)
		*dz = e + (ref - u) / m->speed_kp;
	if (diq)
		*diq = eha_pmsm_iq_rate(m, ref, iq);
	return ref;
}

/* ------------------------------------------------------------ losses */

void eha_pmsm_losses(const eha_motor_pmsm *m, double w, double iq,
                     double *copper, double *iron, double *switching, double *conduction)
{
	double ip = fabs(iq) / m->iq_per_irms;                  /* rms phase current I_p */
	double inorm = 2.0 * sqrt(2.0) / PI * ip;               /* eq. (34) */
	if (copper)
		*copper = PHASES * ip * ip * m->resistance;         /* eq. (29) */
	if (iron) {
		double f = m->pole_pairs * fabs(w) / (2.0 * PI);    /* electrical frequency, eq. (31) */
		*iron = m->iron_mass * m->iron_coeff * m->iron_p10 * m->flux_density * m->flux_density *
		        pow(f / 50.0, 1.3);                         /* eq. (30) */
	}
	if (switching) {
		double e = m->e_switch;
		if (!isnan(m->e_switch_current))
			e *= inorm / m->e_switch_current;
		*switching = m->switches * e * m->f_switch;         /* eq. (33) */
	}
	if (conduction) {
		double vnorm = 0.5 * (m->v_ce + m->v_diode);
		*conduction = 0.5 * m->switches * (vnorm * inorm + m->r_on * ip * ip);   /* eq. (34) */
	}
}

double eha_pmsm_input_power(const eha_motor_pmsm *m, double w, double iq)
{
	double cu, fe, sw, on;
	eha_pmsm_losses(m, w, iq, &cu, &fe, &sw, &on);
	return eha_pmsm_torque(m, 0.0, iq) * w + cu + fe + sw + on;
}

int eha_pmsm_check_point(const eha_motor_pmsm *m, double w, double t, eha_err *err)
{
	double iq = t / m->kt;
	double rpm = w * 60.0 / (2.0 * PI);
	if (fabs(iq) > m->i_lim * (1.0 + 1e-12))
		return eha_err_set(err, "motor.pmsm: %g N m needs i_q = %g A, above the current limit i_max = %g A "
		                   "(%g N m)", t, iq, m->i_lim, m->i_lim * m->kt);
	double v = eha_pmsm_voltage(m, w, iq, 0.0), vmax = eha_pmsm_voltage_max(m);
	if (v > vmax)
		return eha_err_set(err, "motor.pmsm: %g N m at %g rad/s (%g rpm) needs a phase voltage of %g V amplitude, "
		                   "more than the bus gives (u_dc/sqrt(3) = %g V at %g V)", t, w, rpm, v, vmax, m->u_dc);
	return 0;
}

/* ------------------------------------------------------------ operations */

#define RPM (60.0 / (2.0 * PI))

static double pm_inertia(const void *m) { return ((const eha_motor_pmsm *)m)->inertia; }
static double pm_zero(const void *m) { return 0.0; }
static double pm_same(const void *m, double w) { return w; }
/* the drive cannot turn faster than the bus voltage allows: a command
   above it only winds up the position controller's integral */
static double pm_command_limit(const void *mv, double w)
{
	double lim = eha_pmsm_no_load_speed(mv);
	return w > lim ? lim : w < -lim ? -lim : w;
}
static double pm_no_load_speed(const void *mv) { return eha_pmsm_no_load_speed(mv); }

/* speed PI and current lag of the vector control (i_d = 0), Yang eqs 29-35 */
static void pm_eval(const void *mv, const double *ms, const eha_motor_in *in, double *dms, eha_motor_out *out)
{
	const eha_motor_pmsm *m = mv;
	double iq = ms[EHA_MS_CURRENT], w = in->w;
	double p_copper, p_iron, p_switch, p_cond;
	eha_pmsm_control(m, in->cmd, w, ms[EHA_MS_INTEGRAL], iq, &dms[EHA_MS_INTEGRAL], &dms[EHA_MS_CURRENT]);
	out->t_motor = eha_pmsm_torque(m, 0.0, iq);
	out->wdot = (out->t_motor - in->t_load) / (m->inertia + in->j_load);
	eha_pmsm_losses(m, w, iq, &p_copper, &p_iron, &p_switch, &p_cond);
	out->pw[EHA_MT_ELECTRICAL] = out->t_motor * w + p_copper + p_iron + p_switch + p_cond;
	out->pw[EHA_MT_COPPER] = p_copper;
	out->pw[EHA_MT_IRON] = p_iron;
	out->pw[EHA_MT_SWITCH] = p_switch;
	out->pw[EHA_MT_COND] = p_cond;
}

/* the q current that carries the load, and the speed PI's integral that asks for it */
static int pm_hold(const void *mv, double w, double t_load, double *ms, double *cmd, double *w_req, eha_err *err)
{
	const eha_motor_pmsm *m = mv;
	ms[EHA_MS_CURRENT] = t_load / m->kt;
	double lo, hi, iq = ms[EHA_MS_CURRENT];
	eha_pmsm_iq_range(m, w, &lo, &hi);
	if (iq > hi || iq < lo)
		return eha_err_set(err, "the motor must carry %g N m, above the %g N m its current limit allows at %g rad/s",
		                   t_load, m->kt * (iq > 0 ? hi : -lo), w);
	/* the speed PI: its integral gives that current at zero speed error */
	if (m->speed_ki > 0.0) {
		ms[EHA_MS_INTEGRAL] = iq / m->speed_ki;
		*w_req = w;
	} else
		*w_req = w + iq / m->speed_kp;
	*cmd = *w_req;
	return 0;
}

static double pm_rest_torque(const void *m, const double *ms) { return 0.0; }

static int pm_steady_speed(const void *m, double cmd, eha_shaft_load_fn load, void *ctx, double *w, eha_err *err)
{
	*w = cmd;
	return 0;
}

/* 1.5 p psi_f times the q current range at w, within the steady-state
   voltage limit even when the drive's `voltage_limit` is 0: the machine
   cannot pass the bus voltage either way */
static int pm_torque_range(const void *mv, double w, double *lo, double *hi)
{
	eha_motor_pmsm m = *(const eha_motor_pmsm *)mv;
	double ilo, ihi;
	m.voltage_limit = 1.0;
	int rc = eha_pmsm_iq_range(&m, w, &ilo, &ihi);
	double kt = eha_pmsm_kt(&m);
	*lo = kt * ilo;
	*hi = kt * ihi;
	return rc;
}

static double pm_peak_torque(const void *mv)
{
	const eha_motor_pmsm *m = mv;
	return eha_pmsm_kt(m) * m->i_lim;
}

static const char *pm_describe(const void *mv, char *buf, size_t n)
{
	const eha_motor_pmsm *m = mv;
	snprintf(buf, n, "motor.pmsm: peak %.3g N m (1.5 p psi_f i_max), voltage u_dc/sqrt(3) = %.0f V, no-load %.0f rpm",
	         pm_peak_torque(m), eha_pmsm_voltage_max(m), eha_pmsm_no_load_speed(m) * RPM);
	return buf;
}

const eha_motor_ops eha_motor_pmsm_ops = {
	.input = EHA_MOTOR_SPEED,
	.speed_source = 0,
	.states = EHA_MS_BIT(EHA_MS_CURRENT) | EHA_MS_BIT(EHA_MS_INTEGRAL),
	.terms = EHA_MT_BIT(EHA_MT_ELECTRICAL) | EHA_MT_BIT(EHA_MT_COPPER) | EHA_MT_BIT(EHA_MT_IRON) |
	         EHA_MT_BIT(EHA_MT_SWITCH) | EHA_MT_BIT(EHA_MT_COND),
	.inertia = pm_inertia,
	.breakaway = pm_zero,
	.command_for_speed = pm_same,
	.command_limit = pm_command_limit,
	.base_speed = pm_no_load_speed,
	.eval = pm_eval,
	.hold = pm_hold,
	.stuck_state = NULL,
	.rest_torque = pm_rest_torque,
	.stored = NULL,
	.steady_speed = pm_steady_speed,
	.torque_range = pm_torque_range,
	.peak_torque = pm_peak_torque,
	.speed_max = pm_no_load_speed,
	.describe = pm_describe,
};
