/*
** pump_gear.c -- the gear pump of Yang 2024 eqs 21-28 (see pump_gear.h):
** parameter table with the geometry of Yang Table 2, leakage and friction
** laws in all four quadrants, efficiencies and the loss breakdown.
*/
#include "model/pump_gear.h"
#include "model/pump_ops.h"

#include <math.h>

#define PI 3.14159265358979323846

static const eha_param gear_params[] = {
	/* Yang Table 2 / Table 11: 2.1 mL/r; 2 pi B m^2 (Z + 1) = 2.11 mL/rev
	   from the tooth geometry below agrees */
	{ "displacement", &EHA_DIM_DISPLACEMENT, offsetof(eha_pump_gear, displacement), 2.1e-6 / (2.0 * PI), 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/rad", "geometric displacement D_p (Yang Table 2: \"2.1 mL/rev\")" },
	{ "width", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, width), 7e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "gear (tooth) width B (Yang Table 2)" },
	{ "module", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, module), 2e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "module m; pitch radius R = m Z / 2 (Yang Table 2)" },
	{ "teeth", &EHA_DIM_NONE, offsetof(eha_pump_gear, teeth), 11, 6, 100,
	  EHA_P_REQUIRED | EHA_P_INTEGER, "", "number of teeth Z, an integer (Yang Table 2)" },
	{ "r_addendum", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, r_addendum), 13e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "addendum (tip) circle radius R_a (Yang Table 2; = R + m)" },
	{ "r_dedendum", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, r_dedendum), 8.5e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "dedendum (root) circle radius R_f (Yang Table 2; = R - 1.25 m)" },
	{ "r_shaft", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, r_shaft), 7e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "gear shaft radius R_z (Yang Table 2)" },
	{ "tip_thickness", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, tip_thickness), 0.64e-3, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "addendum (tooth tip) thickness S_e (Yang Table 2)" },
	{ "teeth_sealing", &EHA_DIM_NONE, offsetof(eha_pump_gear, teeth_sealing), 2, 1, 100,
	  EHA_P_INTEGER, "", "teeth Z_0 in the transition zone, sealing the radial gap, an integer (Yang Table 2)" },
	{ "theta_h", &EHA_DIM_NONE, offsetof(eha_pump_gear, theta_h), PI / 11.0, 0, 2.0 * PI,
	  EHA_P_LO_OPEN | EHA_P_HI_OPEN, "rad", "wrap angle of the high-pressure zone (Yang Table 2: pi/11)" },
	{ "theta_b", &EHA_DIM_NONE, offsetof(eha_pump_gear, theta_b), 2.0 * PI / 11.0, 0, 2.0 * PI,
	  EHA_P_LO_OPEN | EHA_P_HI_OPEN, "rad", "wrap angle of the transition zone (Yang Table 2: 2 pi/11)" },
	/*
	** The gaps are not given by Yang.  15 um each: a 28 MPa gear pump needs
	** pressure-balanced bushings, which run end-face films of 10-20 um, and
	** after run-in the tips clear the housing by 10-30 um; 15 um for both
	** gives eta_v = 93 % at 28 MPa and 6000 rpm with mu = 0.012 Pa s (Table 2),
	** inside the 90-95 % of good high-pressure gear pumps at rated pressure
	** (20 um would give 83 %, 10 um 98 %: the cube makes the gaps the
	** decisive unknowns of the pump's losses).
	*/
	{ "gap_axial", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, gap_axial), 15e-6, 0, 0.5e-3,
	  EHA_P_LO_OPEN, "m", "end-face (axial) gap delta_1 between gear and side plate (not in Yang: chosen)" },
	{ "gap_radial", &EHA_DIM_LENGTH, offsetof(eha_pump_gear, gap_radial), 15e-6, 0, 0.5e-3,
	  EHA_P_LO_OPEN, "m", "radial gap delta_2 between tooth tips and housing (not in Yang: chosen)" },
	/* no "density": the w^2 term of eq. 21 takes the fluid's, which the
	   system copies into the struct (one density per actuator) */
	/* Yang's J (Table 2) already holds motor and pump shaft */
	{ "inertia", &EHA_DIM_INERTIA, offsetof(eha_pump_gear, inertia), 0.0, 0, INFINITY,
	  0, "kg m^2", "rotor inertia added to the motor's (0: Yang's J includes the pump)" },
	/* 1 bar: small against working pressures (50-280 bar), large against the
	   solver's pressure tolerance (as dp_smooth of pump.linear) */
	{ "dp_reg", &EHA_DIM_PRESSURE, offsetof(eha_pump_gear, dp_reg), 1e5, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "pressure over which the speed-driven leakage turns with dp (numerical)" },
	/* 1 rad/s (10 rpm): well below any working speed, and the Coulomb-like
	   torque of eq. 25 (0.04 N m at 28 MPa) then adds little stiffness */
	{ "w_reg", &EHA_DIM_FREQ, offsetof(eha_pump_gear, w_reg), 1.0, 0, INFINITY,
	  EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "speed over which the pressure-driven tip friction turns with w (numerical)" },
};

static int gear_check(void *obj, eha_err *err)
{
	eha_pump_gear *p = obj;
	if (p->teeth != floor(p->teeth))
		return eha_err_set(err, "pump.gear: parameter 'teeth' = %g must be an integer (6 .. 100)", p->teeth);
	if (p->teeth_sealing != floor(p->teeth_sealing) || p->teeth_sealing >= p->teeth)
		return eha_err_set(err, "pump.gear: parameter 'teeth_sealing' = %g must be an integer below 'teeth' = %g",
		                   p->teeth_sealing, p->teeth);
	if (!(p->r_dedendum > p->r_shaft))
		return eha_err_set(err, "pump.gear: 'r_dedendum' = %g m must be > 'r_shaft' = %g m "
		                   "(the end-face gap is the annulus R_z .. R_f, eq. 21 needs ln(R_f/R_z) > 0)",
		                   p->r_dedendum, p->r_shaft);
	if (!(p->r_addendum > p->r_dedendum))
		return eha_err_set(err, "pump.gear: 'r_addendum' = %g m must be > 'r_dedendum' = %g m",
		                   p->r_addendum, p->r_dedendum);
	double R = eha_gear_pitch_radius(p);
	if (!(R > p->r_dedendum && R < p->r_addendum))
		return eha_err_set(err, "pump.gear: the pitch radius m Z / 2 = %g m ('module' = %g m, 'teeth' = %g) must lie "
		                   "between 'r_dedendum' = %g m and 'r_addendum' = %g m",
		                   R, p->module, p->teeth, p->r_dedendum, p->r_addendum);
	if (!(p->tip_thickness < PI * p->module))
		return eha_err_set(err, "pump.gear: 'tip_thickness' = %g m must be < the circular pitch pi m = %g m",
		                   p->tip_thickness, PI * p->module);
	/* a displacement far from the teeth's means they belong to different pumps */
	double Dg = eha_gear_geometric_displacement(p);
	if (p->displacement < 0.7 * Dg || p->displacement > 1.3 * Dg)
		return eha_err_set(err, "pump.gear: 'displacement' = %g m^3/rad (%g mL/rev) disagrees with the tooth geometry, "
		                   "2 pi B (R_a^2 - R^2) = %g mL/rev (accepted: 0.7 .. 1.3 times that); give the geometry of this pump",
		                   p->displacement, p->displacement * 2.0 * PI * 1e6, Dg * 2.0 * PI * 1e6);
	return 0;
}

const eha_component_desc eha_pump_gear_desc = {
	.name = "pump.gear",
	.family = "pump",
	.doc = "external gear pump with gap-flow leakage and viscous friction (Yang 2024)",
	.params = gear_params,
	.nparams = EHA_NPARAMS(gear_params),
	.size = sizeof(eha_pump_gear),
	.check = gear_check,
	.ops = &eha_pump_gear_ops,
};

/* x / x_reg limited to -1 .. 1: a sign that turns linearly over |x| < x_reg */
static double sat(double x, double x_reg)
{
	double r = x / x_reg;
	return r > 1.0 ? 1.0 : r < -1.0 ? -1.0 : r;
}

/* ------------------------------------------------------------ leakage */

double eha_gear_leak_end(const eha_pump_gear *p, double w, double dp, double mu)
{
	double lnr = log(p->r_dedendum / p->r_shaft);
	double d3 = p->gap_axial * p->gap_axial * p->gap_axial;
	double a = (4.0 * p->theta_b + p->theta_h) * d3 / (12.0 * mu * lnr);
	double b = p->density * (2.0 * p->theta_b + p->theta_h) *
	           (p->r_dedendum * p->r_dedendum - p->r_shaft * p->r_shaft) * d3 / (80.0 * mu * lnr);
	return a * dp + b * w * w * sat(dp, p->dp_reg);
}

double eha_gear_leak_radial(const eha_pump_gear *p, double w, double dp, double mu)
{
	double d2 = p->gap_radial;
	double P = p->width * dp * d2 * d2 * d2 / (6.0 * mu * p->tip_thickness * p->teeth_sealing);
	double C = p->width * w * p->r_addendum * d2;   /* drag flow B to A for w > 0 */
	if (P * C > 0.0) {
		/* pumping: the tips drag oil towards the high pressure side */
		double r = fabs(P) - fabs(C);
		return r > 0.0 ? (P > 0.0 ? r : -r) : 0.0;
	}
	/* driven by the load (or dp = 0, w = 0): the drag runs down the pressure */
	double f = fabs(dp) / p->dp_reg;
	return P - C * (f < 1.0 ? f : 1.0);
}

double eha_gear_flow(const eha_pump_gear *p, double w, double dp, double mu, double *q_leak)
{
	double ql = eha_gear_leak_end(p, w, dp, mu) + eha_gear_leak_radial(p, w, dp, mu);
	if (q_leak)
		*q_leak = ql;
	return p->displacement * w - ql;
}

double eha_gear_speed_for(const eha_pump_gear *p, double q, double dp, double mu)
{
	/* the leakage changes little with speed (d q_leak/dw / D ~ 4e-3 for
	   Yang's pump), so w = (q + q_leak(w)) / D contracts fast */
	double ql0;
	eha_gear_flow(p, 0.0, dp, mu, &ql0);
	double w = (q + ql0) / p->displacement;
	for (int k = 0; k < 50; k++) {
		double ql;
		eha_gear_flow(p, w, dp, mu, &ql);
		double wn = (q + ql) / p->displacement;
		if (fabs(wn - w) <= 1e-13 * (fabs(wn) + 1.0)) {
			w = wn;
			break;
		}
		w = wn;
	}
	return w;
}

/* ------------------------------------------------------------ friction */

double eha_gear_friction_end(const eha_pump_gear *p, double w, double mu)
{
	double Rf = p->r_dedendum, Rz = p->r_shaft, Ra = p->r_addendum, R = eha_gear_pitch_radius(p);
	double g = 2.0 * (Rf * Rf * Rf * Rf - Rz * Rz * Rz * Rz) + 4.0 / 3.0 * R * (Ra * Ra * Ra - Rf * Rf * Rf);
	return PI * mu * w * g / p->gap_axial;            /* N_m1 / w, eq. (24) */
}

double eha_gear_friction_radial(const eha_pump_gear *p, double w, double dp, double mu)
{
	double Ra = p->r_addendum, d2 = p->gap_radial;
	/* N_m2 / w of eq. (25): 2 R_a Z_0 B S_e [|dp| d2 / (2 S_e Z_0) + mu w R_a / d2], two gears */
	double t_pressure = Ra * p->width * d2 * fabs(dp);
	double k_visc = 2.0 * mu * Ra * Ra * p->teeth_sealing * p->width * p->tip_thickness / d2;
	return t_pressure * sat(w, p->w_reg) + k_visc * w;
}

double eha_gear_torque(const eha_pump_gear *p, double w, double dp, double mu, double *t_loss)
{
	double tf = eha_gear_friction_end(p, w, mu) + eha_gear_friction_radial(p, w, dp, mu);
	if (t_loss)
		*t_loss = tf;
	return p->displacement * dp + tf;
}

/* ------------------------------------------------------------ breakdown */

void eha_gear_loss_breakdown(const eha_pump_gear *p, double w, double dp, double mu, eha_gear_losses *out)
{
	double D = p->displacement;
	out->q_v1 = eha_gear_leak_end(p, w, dp, mu);
	out->q_v2 = eha_gear_leak_radial(p, w, dp, mu);
	out->n_leak = (out->q_v1 + out->q_v2) * dp;
	out->n_m1 = eha_gear_friction_end(p, w, mu) * w;
	out->n_m2 = eha_gear_friction_radial(p, w, dp, mu) * w;
	out->total = out->n_leak + out->n_m1 + out->n_m2;
	out->shaft = eha_gear_torque(p, w, dp, mu, NULL) * w;
	out->hydraulic = (D * w - out->q_v1 - out->q_v2) * dp;
	if (w * dp > 0.0) {
		double ideal = dp * D * w;
		out->eta_v = (D * w - out->q_v1 - out->q_v2) / (D * w);     /* eq. (23) */
		out->eta_m = ideal / (ideal + out->n_m1 + out->n_m2);       /* eq. (26) */
		out->eta = out->eta_m * out->eta_v;                          /* eq. (27) */
	} else {
		out->eta_v = out->eta_m = out->eta = NAN;
	}
}

/* ------------------------------------------------------------ operations */

static void gear_eval(const void *pump, double w, double dp, double eps, double dir, double mu, eha_pump_point *p)
{
	const eha_pump_gear *g = pump;
	double t_loss;
	(void)eps, (void)dir;
	p->D = g->displacement;
	p->q = eha_gear_flow(g, w, dp, mu, &p->q_leak);
	double t = eha_gear_torque(g, w, dp, mu, &t_loss);
	p->t_ideal = p->D * dp;
	p->t_fric = t - p->t_ideal;
}

static double gear_speed_for(const void *pump, double q, double dp, double mu)
{
	return eha_gear_speed_for(pump, q, dp, mu);
}

static double gear_inertia(const void *pump) { return ((const eha_pump_gear *)pump)->inertia; }
static double gear_none(const void *pump) { (void)pump; return 0.0; }

/* no drain and no static friction in Yang's model (eqs 21-28) */
const eha_pump_ops eha_pump_gear_ops = {
	"pump.gear", 0, 1, gear_eval, gear_speed_for, gear_inertia, gear_none, gear_none, NULL, NULL
};
