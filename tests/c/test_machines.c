/*
** test_machines.c -- the induction motor (Kloss and user curve), the PMSM
** with its drive and Yang 2024's losses, and Yang's gear pump, against
** values derived by hand (the arithmetic is in the comments; pi = 3.14159265).
*/
#include <math.h>
#include <string.h>

#include "model/motor_induction.h"
#include "model/motor_pmsm.h"
#include "model/pump_gear.h"
#include "tap.h"

#define PI 3.14159265358979323846

/* ------------------------------------------------------------ builders */

/* 400 Hz, 2 pole pairs: w_syn = 2 pi 400 / 2 = 400 pi = 1256.637061 rad/s (12000 rpm);
   M_k = 20 N m, s_k = 0.25, J = 1e-3 kg m^2, eta_s = 0.9 (the default) */
static int make_induction(eha_motor_induction *m, eha_err *err)
{
	memset(m, 0, sizeof *m);
	eha_params_defaults(&eha_motor_induction_desc, m);
	m->supply_frequency = 400.0;
	m->pole_pairs = 2.0;
	m->breakdown_torque = 20.0;
	m->breakdown_slip = 0.25;
	m->inertia = 1e-3;
	return eha_params_check(&eha_motor_induction_desc, m, err);
}

/* the machine-specific parameters are required; their table values are
   Yang's prototype (Table 2), which these tests use */
static void yang_values(const eha_component_desc *d, void *obj)
{
	for (int i = 0; i < d->nparams; i++)
		if (d->params[i].flags & EHA_P_REQUIRED)
			*eha_param_ptr(obj, &d->params[i]) = d->params[i].def;
}

static int make_pmsm(eha_motor_pmsm *m, eha_err *err)
{
	memset(m, 0, sizeof *m);
	eha_params_defaults(&eha_motor_pmsm_desc, m);
	yang_values(&eha_motor_pmsm_desc, m);
	return eha_params_check(&eha_motor_pmsm_desc, m, err);
}

static int make_gear(eha_pump_gear *p, eha_err *err)
{
	memset(p, 0, sizeof *p);
	eha_params_defaults(&eha_pump_gear_desc, p);
	yang_values(&eha_pump_gear_desc, p);
	p->density = 840.0;   /* Yang Table 2; an actuator copies its fluid's */
	return eha_params_check(&eha_pump_gear_desc, p, err);
}

/* the message of a check that must fail on one parameter value */
static const char *bad_value(const eha_component_desc *d, void *obj, size_t size, const char *name, double v,
                             void *scratch, eha_err *err)
{
	memcpy(scratch, obj, size);
	*eha_param_ptr(scratch, eha_param_find(d, name)) = v;
	if (eha_params_check(d, scratch, err) == 0)
		return "(accepted)";
	return err->msg;
}

/* ------------------------------------------------------------ induction */

static void test_induction(void)
{
	eha_err err;
	eha_motor_induction m, b;
	const double ws = 400.0 * PI;   /* 1256.637061 rad/s */

	tap_ok(make_induction(&m, &err) == 0, "induction: Kloss motor accepted");
	tap_rel(m.w_syn, 1256.6370614359173, 1e-14, "induction: w_syn = 2 pi f / p = 400 pi rad/s");

	/* synchronous speed given directly, alone and together with f/p */
	b = m;
	b.supply_frequency = NAN;
	b.pole_pairs = NAN;
	b.sync_speed = 1256.6370614359173;
	tap_ok(eha_params_check(&eha_motor_induction_desc, &b, &err) == 0 && b.w_syn == 1256.6370614359173,
	       "induction: sync_speed given directly");
	b = m;
	b.sync_speed = 400.0 * PI;
	tap_ok(eha_params_check(&eha_motor_induction_desc, &b, &err) == 0, "induction: sync_speed agreeing with f/p accepted");
	b.sync_speed = 1200.0;
	tap_ok(eha_params_check(&eha_motor_induction_desc, &b, &err) < 0, "induction: sync_speed disagreeing with f/p refused");
	tap_contains(err.msg, "'sync_speed' = 1200 rad/s disagrees with 'supply_frequency' = 400 Hz", "induction: message names both");
	b = m;
	b.supply_frequency = NAN;
	tap_ok(eha_params_check(&eha_motor_induction_desc, &b, &err) < 0, "induction: no synchronous speed refused");
	tap_contains(err.msg, "motor.induction: give 'sync_speed'", "induction: message says what to give");
	b = m;
	b.pole_pairs = NAN;
	eha_params_check(&eha_motor_induction_desc, &b, &err);
	tap_contains(err.msg, "needs 'pole_pairs'", "induction: frequency without pole pairs refused");
	b = m;
	b.pole_pairs = 2.5;
	eha_params_check(&eha_motor_induction_desc, &b, &err);
	tap_contains(err.msg, "'pole_pairs' = 2.5 must be an integer", "induction: fractional pole pairs refused");

	/* Kloss: M = 2 M_k s s_k / (s^2 + s_k^2) */
	tap_rel(eha_induction_torque(&m, ws * (1 - 0.25)), 20.0, 1e-14, "induction: M(s = s_k) = M_k");
	tap_near(eha_induction_torque(&m, ws), 0.0, 1e-12, "induction: M(s = 0) = 0 at synchronous speed");
	/* symmetric in log slip: M(s_k a) = M(s_k / a)
	   a = 2:   s = 0.5:   40*0.5*0.25/(0.25 + 0.0625) = 5/0.3125 = 16;  s = 0.125: 1.25/0.078125 = 16
	   a = 3.5: s = 0.875: 8.75/(0.765625 + 0.0625) = 10.566038 = s = 0.0714286
	   a = 10:  s = 2.5:   25/6.3125 = 3.960396 = s = 0.025: 0.25/0.063125 */
	static const double as[3] = { 2.0, 3.5, 10.0 }, mexp[3] = { 16.0, 10.566037735849056, 3.9603960396039604 };
	for (int k = 0; k < 3; k++) {
		double hi = eha_induction_torque(&m, ws * (1 - 0.25 * as[k]));
		double lo = eha_induction_torque(&m, ws * (1 - 0.25 / as[k]));
		tap_rel(hi, mexp[k], 1e-12, "induction: M(s_k a) by hand");
		tap_rel(lo, hi, 1e-12, "induction: M(s_k / a) = M(s_k a)");
	}
	/* generating: odd in s.  s = 0.1: 40*0.1*0.25/(0.01 + 0.0625) = 1/0.0725 = 13.793103 */
	tap_rel(eha_induction_torque(&m, ws * 1.1), -13.793103448275861, 1e-12, "induction: generating M(-0.1) = -M(0.1)");
	/* s > 1, turning backwards: w = -0.5 w_syn, s = 1.5: 15/(2.25 + 0.0625) = 6.486486 */
	tap_rel(eha_induction_torque(&m, -0.5 * ws), 6.486486486486487, 1e-12, "induction: plugging, s = 1.5");
	/* standstill s = 1: 10/1.0625 = 9.411765 N m starting torque */
	tap_rel(eha_induction_torque(&m, 0.0), 9.411764705882353, 1e-12, "induction: starting torque at s = 1");

	/* steady state: 12 N m, m = 0.6, s = 0.25*0.6/(1 + sqrt(1 - 0.36)) = 0.15/1.8 = 1/12,
	   w = ws (11/12) = 1151.917306 rad/s */
	double w;
	tap_ok(eha_induction_steady_speed(&m, 12.0, &w, &err) == 0, "induction: steady speed for 12 N m");
	tap_rel(w, 1151.9173063162575, 1e-12, "induction: s = 1/12 at 12 N m");
	tap_rel(eha_induction_torque(&m, w), 12.0, 1e-12, "induction: the steady speed reproduces the load torque");
	tap_ok(!eha_induction_beyond_breakdown(&m, w), "induction: steady point on the stable branch (s < s_k)");
	tap_ok(eha_induction_steady_speed(&m, -12.0, &w, &err) == 0 && fabs(w - 1361.356816555577) < 1e-9,
	       "induction: -12 N m (load drives): w = ws (13/12) = 1361.3568 rad/s, generating");
	tap_rel(eha_induction_torque(&m, w), -12.0, 1e-12, "induction: generating steady speed reproduces the load");
	eha_induction_steady_speed(&m, 0.0, &w, &err);
	tap_rel(w, ws, 1e-15, "induction: no load, synchronous speed");
	/* 1e-3 N m: s = 6.25e-6; the form s_k m / (1 + sqrt(1 - m^2)) has no cancellation (the
	   textbook M_k/M - sqrt((M_k/M)^2 - 1) subtracts two numbers of 2e4 here) */
	eha_induction_steady_speed(&m, 1e-3, &w, &err);
	tap_rel(eha_induction_torque(&m, w), 1e-3, 1e-9, "induction: small load without cancellation");
	eha_induction_steady_speed(&m, 20.0, &w, &err);
	tap_rel(w, 942.4777960769379, 1e-12, "induction: load = M_k gives s = s_k (w = 0.75 w_syn)");
	tap_rel(eha_induction_breakdown_speed(&m), 942.4777960769379, 1e-14, "induction: break-down speed w_syn (1 - s_k)");
	tap_ok(eha_induction_steady_speed(&m, 20.5, &w, &err) < 0, "induction: load above M_k is an error");
	tap_contains(err.msg, "motor.induction: load torque 20.5 N m exceeds the break-down torque 20 N m",
	             "induction: message names load and M_k");
	tap_ok(eha_induction_check_load(&m, -25.0, &err) < 0, "induction: driving load above M_k is an error");
	tap_contains(err.msg, "runs away as a generator", "induction: ... and says what happens");
	tap_ok(eha_induction_beyond_breakdown(&m, ws * 0.7) && eha_induction_beyond_breakdown(&m, 0.0),
	       "induction: s = 0.3 and standstill are past break-down");

	/* power at the 12 N m point: w_syn - w = ws/12 = 104.719755 rad/s
	   P_slip = 12 * 104.719755 = 1256.637061 W, P_ag = 12 * 1256.637061 = 15079.644737 W,
	   P_el = 15079.644737 / 0.9 = 16755.160819 W, P_stator = 1675.516082 W */
	double pe, psl, pst;
	eha_induction_steady_speed(&m, 12.0, &w, &err);
	double M = eha_induction_power(&m, w, &pe, &psl, &pst);
	tap_rel(psl, 1256.6370614359173, 1e-11, "induction: slip loss M (w_syn - w)");
	tap_rel(eha_induction_airgap_power(&m, w), 15079.644737231007, 1e-12, "induction: air-gap power M w_syn");
	tap_rel(pe, 16755.160819145563, 1e-12, "induction: input = P_ag / eta_s");
	tap_rel(pst, 1675.5160819145567, 1e-11, "induction: stator loss P_ag (1/eta_s - 1)");
	tap_rel(pe, M * w + psl + pst, 1e-13, "induction: P_el = M w + slip + stator");
	tap_rel(eha_induction_slip_loss(&m, w), psl, 1e-15, "induction: slip_loss agrees");
	tap_rel(eha_induction_input_power(&m, w), pe, 1e-15, "induction: input_power agrees");
	/* generating at -12 N m: P_ag = -15079.644737, P_el = 0.9 P_ag = -13571.680264 W, losses >= 0 */
	eha_induction_steady_speed(&m, -12.0, &w, &err);
	M = eha_induction_power(&m, w, &pe, &psl, &pst);
	tap_rel(pe, -13571.680263507906, 1e-12, "induction: generating returns P_ag eta_s");
	tap_ok(psl > 0 && fabs(psl - 1256.6370614359173) < 1e-7 && fabs(pst - 1507.9644737231) < 1e-7,
	       "induction: generating slip loss 1256.64 W and stator loss 1507.96 W, both >= 0");
	/* dw/dt at s = s_k with a 15 N m load and 1e-3 kg m^2 of pump: (20 - 15)/2e-3 = 2500 rad/s^2 */
	tap_rel(eha_induction_accel(&m, 0.75 * ws, 15.0, 1e-3), 2500.0, 1e-12, "induction: shaft acceleration");

	/* descriptor checks name component, parameter, value and range */
	tap_contains(bad_value(&eha_motor_induction_desc, &m, sizeof m, "breakdown_slip", 1.2, &b, &err),
	             "motor.induction: parameter 'breakdown_slip' = 1.2 is out of range (accepted: > 0 and < 1)",
	             "induction: break-down slip outside (0, 1)");
	tap_contains(bad_value(&eha_motor_induction_desc, &m, sizeof m, "stator_efficiency", 0.0, &b, &err),
	             "motor.induction: parameter 'stator_efficiency' = 0 is out of range (accepted: > 0 and <= 1)",
	             "induction: stator efficiency 0");
	tap_contains(bad_value(&eha_motor_induction_desc, &m, sizeof m, "breakdown_torque", NAN, &b, &err),
	             "motor.induction: parameter 'breakdown_torque' is required (in N m)", "induction: M_k required");
	tap_contains(bad_value(&eha_motor_induction_desc, &m, sizeof m, "inertia", -1e-3, &b, &err),
	             "'inertia' = -0.001 kg m^2 is out of range (accepted: > 0 kg m^2)", "induction: negative inertia");
}

/* ------------------------------------------------------------ induction curve */

static void test_induction_curve(void)
{
	eha_err err;
	eha_motor_induction m, b;
	const double ws = 400.0 * PI;
	/* stable branch 0.75 .. 1 (1.0 -> 0.8 -> 0), unstable below the peak */
	static const double x[5] = { 0.0, 0.5, 0.75, 0.9, 1.0 }, y[5] = { 0.4, 0.6, 1.0, 0.8, 0.0 };
	make_induction(&m, &err);
	m.curve = (eha_table1){ 5, x, y };
	tap_ok(eha_params_check(&eha_motor_induction_desc, &m, &err) == 0, "curve: normalised curve accepted");
	tap_ok(m.curve_peak_x == 0.75 && m.curve_peak_y == 1.0, "curve: peak at n/n_syn = 0.75, M/M_k = 1");
	/* x = 0.95: between (0.9, 0.8) and (1, 0): 0.4 -> 8 N m; mirrored at 1.05: -8 N m */
	tap_rel(eha_induction_torque(&m, 0.95 * ws), 8.0, 1e-12, "curve: interpolated torque");
	tap_rel(eha_induction_torque(&m, 1.05 * ws), -8.0, 1e-12, "curve: generating side by point symmetry");
	tap_rel(eha_induction_torque(&m, -0.2 * ws), 8.0, 1e-12, "curve: clamped below the first point (0.4 M_k)");
	double w;
	eha_induction_steady_speed(&m, 8.0, &w, &err);
	tap_rel(w, 0.95 * ws, 1e-12, "curve: steady speed for 8 N m at 0.95 n_syn");
	/* 18 N m = 0.9 M_k: stable crossing on (0.75, 1.0)-(0.9, 0.8): 0.75 + 0.15 (1 - 0.9)/0.2 = 0.825;
	   the unstable one at 0.6875 is not taken */
	eha_induction_steady_speed(&m, 18.0, &w, &err);
	tap_rel(w, 0.825 * ws, 1e-12, "curve: steady speed on the stable branch (0.825, not 0.6875)");
	tap_rel(eha_induction_torque(&m, w), 18.0, 1e-12, "curve: the steady speed reproduces the load");
	eha_induction_steady_speed(&m, -8.0, &w, &err);
	tap_rel(w, 1.05 * ws, 1e-12, "curve: generating steady speed");
	tap_ok(eha_induction_steady_speed(&m, 21.0, &w, &err) < 0, "curve: load above the curve's peak refused");
	tap_ok(eha_induction_breakdown_torque(&m) == 20.0 && fabs(eha_induction_breakdown_speed(&m) - 0.75 * ws) < 1e-9,
	       "curve: break-down torque and speed from the peak");
	tap_ok(eha_induction_beyond_breakdown(&m, 0.7 * ws) && !eha_induction_beyond_breakdown(&m, 0.8 * ws),
	       "curve: stability from the peak");

	static const double x_short[4] = { 0.0, 0.5, 0.75, 0.98 }, y_short[4] = { 0.4, 0.6, 1.0, 0.0 };
	b = m;
	b.curve = (eha_table1){ 4, x_short, y_short };
	eha_params_check(&eha_motor_induction_desc, &b, &err);
	tap_contains(err.msg, "curve must end at n/n_syn = 1", "curve: must reach synchronous speed");
	static const double y_off[5] = { 0.4, 0.6, 1.0, 0.8, 0.05 };
	b.curve = (eha_table1){ 5, x, y_off };
	eha_params_check(&eha_motor_induction_desc, &b, &err);
	tap_contains(err.msg, "must be M/M_k = 0 at n/n_syn = 1, it is 0.05", "curve: zero torque at synchronous speed");
	static const double y_nm[5] = { 8, 12, 20, 16, 0 };
	b.curve = (eha_table1){ 5, x, y_nm };
	eha_params_check(&eha_motor_induction_desc, &b, &err);
	tap_contains(err.msg, "curve peak M/M_k = 20 at n/n_syn = 0.75", "curve: a curve in N m is refused");
	static const double x_bad[5] = { 0.0, 0.75, 0.5, 0.9, 1.0 };
	b.curve = (eha_table1){ 5, x_bad, y };
	tap_ok(eha_params_check(&eha_motor_induction_desc, &b, &err) < 0, "curve: unsorted axis refused");
	tap_contains(err.msg, "motor.induction curve", "curve: message names the curve");
	static const double y_neg[5] = { -0.1, 0.6, 1.0, 0.8, 0.0 };
	b.curve = (eha_table1){ 5, x, y_neg };
	eha_params_check(&eha_motor_induction_desc, &b, &err);
	tap_contains(err.msg, "curve point 1 (n/n_syn = 0) has M/M_k = -0.1 < 0", "curve: negative torque below n_syn");
}

/* ------------------------------------------------------------ PMSM */

static void test_pmsm(void)
{
	eha_err err;
	eha_motor_pmsm m, b;
	tap_ok(make_pmsm(&m, &err) == 0, "pmsm: Yang defaults accepted");
	/* psi_f = 31.1 sqrt(2/3) / (4 * 104.719755) = 25.392044 / 418.879020 = 0.0606214 Wb */
	tap_rel(m.psi_f, 0.06062142629591833, 1e-12, "pmsm: flux linkage from 31.1 V/krpm line-line rms");
	tap_rel(eha_pmsm_ke_llrms_krpm(&m), 31.1, 1e-12, "pmsm: back-EMF constant back to 31.1 V/krpm");
	/* K_t = 1.5 * 4 * 0.0606214 = 0.363729 N m/A; i_max = 10 / 0.363729 = 27.4930 A */
	tap_rel(m.kt, 0.36372855777551, 1e-12, "pmsm: K_t = 1.5 p psi_f");
	tap_rel(m.i_lim, 27.49302958546332, 1e-12, "pmsm: default current limit 10 N m / K_t");
	tap_rel(eha_pmsm_torque(&m, 0.0, 10.0), 3.6372855777551, 1e-12, "pmsm: T = 1.5 p psi_f iq at 10 A");
	b = m;
	b.l_d = 2e-3;
	b.l_q = 3e-3;
	/* 1.5 * 4 * (0.0606214 * 10 + (2e-3 - 3e-3) * (-5) * 10) = 6 * (0.606214 + 0.05) = 3.937286 */
	tap_rel(eha_pmsm_torque(&b, -5.0, 10.0), 3.9372855777551004, 1e-12, "pmsm: reluctance term of eq. 45");

	/* losses at 3000 rpm (w = 100 pi = 314.159 rad/s) and iq = 20 A:
	   copper     3 (20/sqrt2)^2 0.53 = 3 * 200 * 0.53 = 318 W
	   iron       f = 4 * 314.159 / 2 pi = 200 Hz, (200/50)^1.3 = 4^1.3 = 6.062866;
	              2.24 * 0.519 * 1.059 * 1.5^2 = 2.770090; * 6.062866 = 16.794684 W
	   switching  6 * 0.5e-3 J * 10 kHz = 30 W
	   conduction 6/2 * (1.8 + 1.3)/2 * (2 sqrt2/pi)(20/sqrt2) = 3 * 1.55 * 12.732395 = 59.205639 W */
	const double w3 = 100.0 * PI;
	double cu, fe, sw, on;
	eha_pmsm_losses(&m, w3, 20.0, &cu, &fe, &sw, &on);
	tap_rel(cu, 318.0, 1e-12, "pmsm: copper loss eq. 29, 1.5 R iq^2");
	tap_rel(fe, 16.794684244840553, 1e-10, "pmsm: iron loss eq. 30 at 200 Hz, B = 1.5 T");
	tap_rel(sw, 30.0, 1e-12, "pmsm: switching loss eq. 33");
	tap_rel(on, 59.20563883018507, 1e-12, "pmsm: conduction loss eq. 34");
	double cu2, fe2, sw2, on2;
	eha_pmsm_losses(&m, -w3, -20.0, &cu2, &fe2, &sw2, &on2);
	tap_ok(cu2 == cu && fe2 == fe && sw2 == sw && on2 == on, "pmsm: losses even in speed and current");
	/* eq. (31) form: (n/750)^1.3 with n = 3000 rpm is the same 4^1.3 */
	tap_rel(fe, 2.24 * 0.519 * 1.059 * 2.25 * pow(3000.0 / 750.0, 1.3), 1e-12, "pmsm: iron loss as eq. 31 in rpm");
	/* input: T w = 7.274571 * 314.159265 = 2285.373930; + 318 + 16.794684 + 30 + 59.205639 = 2709.374253 W */
	tap_rel(eha_pmsm_input_power(&m, w3, 20.0), 2709.374253091731, 1e-11, "pmsm: input = T w + losses");
	/* regenerating: T w < 0, the losses still add */
	tap_rel(eha_pmsm_input_power(&m, w3, -20.0), -2285.373930016706 + 424.0003230750, 1e-9,
	        "pmsm: regenerating input = -T w + losses");
	/* conventions: I_p = iq/sqrt3 -> copper 3 (20/sqrt3)^2 0.53 = 400 * 0.53 = 212 W;
	   conduction 4.65 * (2 sqrt2/pi)(20/sqrt3) = 4.65 * 10.395957 = 48.341202 W */
	b = m;
	b.iq_per_irms = sqrt(3.0);
	eha_pmsm_losses(&b, w3, 20.0, &cu2, NULL, NULL, &on2);
	tap_rel(cu2, 212.0, 1e-12, "pmsm: iq_per_irms = sqrt3 reproduces the R iq^2 reading of eq. 29");
	tap_rel(on2, 48.341201676487934, 1e-12, "pmsm: ... and feeds I_norm of eq. 34");
	/* E_onoff at 20 A, scaled by I_norm = (2/pi) 20 = 12.732395 A: 30 * 12.732395/20 = 19.098593 W */
	b = m;
	b.e_switch_current = 20.0;
	eha_pmsm_losses(&b, w3, 20.0, NULL, NULL, &sw2, NULL);
	tap_rel(sw2, 19.098593171027442, 1e-12, "pmsm: switching energy scaled with current when asked");
	/* r_on = 0.01 Ohm adds 3 * 0.01 * 200 = 6 W */
	b = m;
	b.r_on = 0.01;
	eha_pmsm_losses(&b, w3, 20.0, NULL, NULL, NULL, &on2);
	tap_rel(on2, 59.20563883018507 + 6.0, 1e-12, "pmsm: resistive conduction n_s/2 R_on I_p^2");

	/* voltage at 3000 rpm, 20 A: w_e = 1256.637 rad/s,
	   v_q = 0.53 * 20 + 1256.637 * 0.0606214 = 10.6 + 76.179131 = 86.779131,
	   v_d = -1256.637 * 0.0029 * 20 = -72.884950, |v| = 113.326226 V */
	tap_rel(eha_pmsm_voltage(&m, w3, 20.0, 0.0), 113.32622578227046, 1e-12, "pmsm: phase voltage amplitude");
	tap_rel(eha_pmsm_voltage_max(&m), 186.65734202900603, 1e-12, "pmsm: SVPWM limit 323.3/sqrt3");
	/* no load: 186.657342 / (4 * 0.0606214) = 769.766 rad/s = 7350.7 rpm */
	tap_rel(eha_pmsm_no_load_speed(&m), 769.7663740121113, 1e-12, "pmsm: no-load speed");
	const double w6 = 200.0 * PI;   /* 6000 rpm */
	tap_ok(eha_pmsm_check_point(&m, w6, 10.0, &err) < 0, "pmsm: 10 N m at 6000 rpm beyond the bus voltage");
	tap_contains(err.msg, "motor.pmsm: 10 N m at 628.319 rad/s (6000 rpm) needs a phase voltage of 260.804 V",
	             "pmsm: message names the point and the voltage");
	tap_contains(err.msg, "u_dc/sqrt(3) = 186.657 V", "pmsm: ... and the limit");
	tap_ok(eha_pmsm_check_point(&m, 0.5 * w6, 7.0, &err) == 0, "pmsm: 7 N m at 3000 rpm reachable");
	tap_ok(eha_pmsm_check_point(&m, 0.0, 12.0, &err) < 0, "pmsm: 12 N m above the current limit");
	tap_contains(err.msg, "above the current limit i_max = 27.493 A", "pmsm: current limit message");

	double lo, hi;
	tap_ok(eha_pmsm_iq_range(&m, 0.0, &lo, &hi) == 0 && lo == -m.i_lim && hi == m.i_lim,
	       "pmsm: at standstill only the current limit");
	/* at 6000 rpm: (R^2 + (w_e L)^2) i^2 + 2 R w_e psi i + (w_e psi)^2 - V^2 = 0,
	   53.4026 i^2 + 161.495 i - 11629.6 = 0 -> i = 13.3212 A, -16.3453 A */
	eha_pmsm_iq_range(&m, w6, &lo, &hi);
	tap_near(hi, 13.321166324185054, 1e-9, "pmsm: voltage-limited current at 6000 rpm (4.85 N m)");
	tap_near(lo, -16.34533313347726, 1e-9, "pmsm: regenerating current limit at 6000 rpm");
	tap_ok(eha_pmsm_iq_range(&m, 800.0, &lo, &hi) == 1 && fabs(lo + 1.1899857868973185) < 1e-9 && lo == hi,
	       "pmsm: above the no-load speed no current meets the voltage");
	b = m;
	b.voltage_limit = 0.0;
	tap_ok(eha_pmsm_iq_range(&b, w6, &lo, &hi) == 0 && hi == m.i_lim, "pmsm: voltage_limit = 0 only checks");

	/* speed PI: e = 10 rad/s, z = 0.01 rad: u = 0.4 * 10 + 90 * 0.01 = 4.9 A, unlimited: dz/dt = e */
	tap_rel(eha_pmsm_iq_ref(&m, 100.0, 90.0, 0.01), 4.9, 1e-12, "pmsm: PI reference kp e + ki z");
	tap_rel(eha_pmsm_pi_rate(&m, 100.0, 90.0, 0.01), 10.0, 1e-12, "pmsm: dz/dt = e while unlimited");
	/* limited: e = 300, u = 120 A -> 27.4930 A; dz/dt = 300 + (27.4930 - 120)/0.4 = 68.732574 */
	tap_rel(eha_pmsm_iq_ref(&m, 300.0, 0.0, 0.0), m.i_lim, 1e-12, "pmsm: reference limited to i_max");
	tap_rel(eha_pmsm_pi_rate(&m, 300.0, 0.0, 0.0), 68.7325739636583, 1e-12, "pmsm: back-calculation while limited");
	/* current lag: (4.9 - 2)/3.2e-4 = 9062.5 A/s */
	tap_rel(eha_pmsm_iq_rate(&m, 4.9, 2.0), 9062.5, 1e-12, "pmsm: current lag rate");
	double dz, diq;
	double ref = eha_pmsm_control(&m, 100.0, 90.0, 0.01, 2.0, &dz, &diq);
	tap_ok(fabs(ref - 4.9) < 1e-12 && fabs(dz - 10.0) < 1e-12 && fabs(diq - 9062.5) < 1e-8,
	       "pmsm: control() gives the same three");

	/* closed speed loop, RK4 over 0.3 s: J dw/dt = K_t iq - 2 N m, w_ref = 200 rad/s.
	   At rest the integral holds the load: iq = 2/K_t = 5.498645 A, z = iq/ki = 0.0610961 rad. */
	{
		double y[3] = { 0.0, 0.0, 0.0 }, k[4][3], t_load = 2.0, h = 2e-5;
		for (int n = 0; n < 15000; n++) {
			for (int s = 0; s < 4; s++) {
				double yy[3];
				double c = s == 0 ? 0.0 : s == 3 ? 1.0 : 0.5;
				for (int i = 0; i < 3; i++)
					yy[i] = y[i] + (s == 0 ? 0.0 : c * h * k[s - 1][i]);
				eha_pmsm_control(&m, 200.0, yy[0], yy[1], yy[2], &k[s][1], &k[s][2]);
				k[s][0] = (m.kt * yy[2] - t_load) / m.inertia;
			}
			for (int i = 0; i < 3; i++)
				y[i] += h / 6.0 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
		}
		tap_near(y[0], 200.0, 1e-6, "pmsm: speed loop reaches the command");
		tap_rel(y[2], 2.0 / m.kt, 1e-6, "pmsm: steady current carries the load, 5.4986 A");
		tap_rel(y[1], 2.0 / m.kt / 90.0, 1e-6, "pmsm: the integral holds iq/ki (no wind-up left)");
	}

	/* descriptor checks */
	tap_contains(bad_value(&eha_motor_pmsm_desc, &m, sizeof m, "pole_pairs", 2.5, &b, &err),
	             "motor.pmsm: parameter 'pole_pairs' = 2.5 must be an integer", "pmsm: fractional pole pairs");
	tap_contains(bad_value(&eha_motor_pmsm_desc, &m, sizeof m, "switches", 5, &b, &err),
	             "'switches' = 5 must be an even integer", "pmsm: odd switch count");
	tap_contains(bad_value(&eha_motor_pmsm_desc, &m, sizeof m, "voltage_limit", 0.5, &b, &err),
	             "'voltage_limit' = 0.5 must be 0 or 1", "pmsm: voltage_limit flag");
	tap_contains(bad_value(&eha_motor_pmsm_desc, &m, sizeof m, "flux_density", 3.0, &b, &err),
	             "motor.pmsm: parameter 'flux_density' = 3 T is out of range (accepted: 0 .. 2.5 T)", "pmsm: B range");
	tap_contains(bad_value(&eha_motor_pmsm_desc, &m, sizeof m, "resistance", 0.0, &b, &err),
	             "motor.pmsm: parameter 'resistance' = 0 Ohm is out of range (accepted: > 0 Ohm)", "pmsm: R > 0");
	tap_contains(bad_value(&eha_motor_pmsm_desc, &m, sizeof m, "current_tau", INFINITY, &b, &err),
	             "'current_tau' = inf must be a finite number", "pmsm: infinite time constant");
	b = m;
	b.i_max = 20.0;
	eha_params_check(&eha_motor_pmsm_desc, &b, &err);
	tap_ok(b.i_lim == 20.0, "pmsm: a given i_max is used");
}

/* ------------------------------------------------------------ gear pump */

static void test_gear(void)
{
	eha_err err;
	eha_pump_gear p, b;
	const double mu = 0.012, D = 2.1e-6 / (2 * PI);   /* Yang Table 2: 0.012 Pa s, 2.1 mL/rev */
	tap_ok(make_gear(&p, &err) == 0, "gear: Yang Table 2 pump accepted");
	tap_rel(eha_gear_pitch_radius(&p), 0.011, 1e-14, "gear: R = m Z / 2 = 2 mm * 11 / 2");
	/* 2 pi B (R_a^2 - R^2) = 2 pi * 7e-3 * (169 - 121)e-6 = 2.111150 mL/rev */
	tap_rel(eha_gear_geometric_displacement(&p) * 2 * PI, 2.111150263212341e-06, 1e-12, "gear: displacement from the teeth");

	/* leakage at w = 400 rad/s, dp = 20 MPa, mu = 0.012 Pa s, gaps 15 um:
	   ln(8.5/7) = 0.194156014; d1^3 = 3.375e-15 m^3
	   end face: (4 * 2pi/11 + pi/11) = 9 pi/11 = 2.570431;
	     a = 2.570431 * 3.375e-15 / (12 * 0.012 * 0.194156) = 3.102845e-13 m^3/(s Pa)
	     a dp = 6.205691e-6 m^3/s
	     b = 840 * (5 pi/11 = 1.427997) * (72.25 - 49)e-6 * 3.375e-15 / (80 * 0.012 * 0.194156) = 5.049881e-16
	     b w^2 = 5.049881e-16 * 160000 = 8.079809e-11 m^3/s -> q_v1 = 6.205772e-6 m^3/s
	   radial: P = 7e-3 * 20e6 * 3.375e-15 / (6 * 0.012 * 0.64e-3 * 2) = 4.725e-7 / 9.216e-5 = 5.126953e-6
	     C = 7e-3 * 400 * 13e-3 * 15e-6 = 5.46e-7 -> q_v2 = 4.580953e-6 m^3/s
	   delivered: D w = 3.342254e-7 * 400 = 1.336902e-4; - 1.078672e-5 = 1.229034e-4 m^3/s */
	const double w = 400.0, dp = 20e6;
	tap_rel(eha_gear_leak_end(&p, w, dp, mu), 6.205771546e-06, 1e-9, "gear: end-face leakage eq. 21");
	tap_rel(eha_gear_leak_radial(&p, w, dp, mu), 4.580953125e-06, 1e-9, "gear: radial leakage eq. 22");
	double ql;
	double q = eha_gear_flow(&p, w, dp, mu, &ql);
	tap_rel(q, 1.229034275e-04, 1e-9, "gear: delivered flow D w - q_v1 - q_v2");
	tap_rel(ql, 6.205771546e-06 + 4.580953125e-06, 1e-9, "gear: q_leak = q_v1 + q_v2");
	/* the leakage law written out: D w - a dp - b w^2 - (P - C) */
	{
		double lnr = log(8.5 / 7.0), d3 = 15e-6 * 15e-6 * 15e-6;
		double law = D * w - 9 * PI / 11 * dp * d3 / (12 * mu * lnr)
		             - 840 * 5 * PI / 11 * (8.5e-3 * 8.5e-3 - 7e-3 * 7e-3) * w * w * d3 / (80 * mu * lnr)
		             - (7e-3 * dp * d3 / (6 * mu * 0.64e-3 * 2) - 7e-3 * w * 13e-3 * 15e-6);
		tap_rel(q, law, 1e-13, "gear: steady flow equals D w minus the leakage law");
	}
	/* reversed pumping (into B): same numbers mirrored */
	tap_rel(eha_gear_flow(&p, -w, -dp, mu, NULL), -1.229034275e-04, 1e-9, "gear: reversed pumping mirrored");
	/* viscosity is an input: doubling it halves q_v1; q_v2 = P/2 - C = 2.563477e-6 - 5.46e-7 */
	tap_rel(eha_gear_leak_end(&p, w, dp, 2 * mu), 6.205771546e-06 / 2, 1e-9, "gear: end-face leakage ~ 1/mu");
	tap_rel(eha_gear_leak_radial(&p, w, dp, 2 * mu), 2.0174765625e-06, 1e-9, "gear: radial Poiseuille ~ 1/mu, drag not");
	/* low pressure, fast: drag 8.58e-7 beats Poiseuille 2.56e-8 at 1 bar: no reverse leakage */
	tap_ok(eha_gear_leak_radial(&p, 200.0 * PI, 1e5, mu) == 0.0, "gear: drag cancels but never reverses the radial leakage");
	/* the load drives (w dp < 0): the drag adds, P - C = -5.126953e-6 - 5.46e-7 */
	tap_rel(eha_gear_leak_radial(&p, w, -dp, mu), -5.672953125e-06, 1e-9, "gear: overrunning, drag adds to the leakage");
	tap_ok(fabs(eha_gear_leak_end(&p, w, 1.0, mu) + eha_gear_leak_radial(&p, w, 1.0, mu)) < 1e-11 &&
	       fabs(eha_gear_leak_end(&p, w, -1.0, mu) + eha_gear_leak_radial(&p, w, -1.0, mu)) < 1e-11,
	       "gear: leakage continuous through dp = 0");

	/* leakage loss q_leak dp >= 0 and total loss >= 0 in all four quadrants */
	static const double ws[5] = { 628.3, 400.0, 5.0, 0.5, 0.0 }, dps[6] = { 28e6, 20e6, 1e6, 5e4, 10.0, 0.0 };
	for (int quad = 0; quad < 4; quad++) {
		double sw_ = quad == 0 || quad == 3 ? 1.0 : -1.0, sp = quad < 2 ? 1.0 : -1.0;
		int leak_ok = 1, loss_ok = 1;
		for (int i = 0; i < 5; i++)
			for (int j = 0; j < 6; j++) {
				eha_gear_losses L;
				eha_gear_loss_breakdown(&p, sw_ * ws[i], sp * dps[j], mu, &L);
				leak_ok &= (L.q_v1 + L.q_v2) * sp * dps[j] >= 0.0 && L.q_v1 * sp * dps[j] >= 0 && L.q_v2 * sp * dps[j] >= 0;
				loss_ok &= L.n_m1 >= 0 && L.n_m2 >= 0 && L.total >= 0 &&
				           fabs(L.shaft - L.hydraulic - L.total) <= 1e-9 * (fabs(L.shaft) + 1.0);
			}
		tap_ok(leak_ok, "gear: quadrant %d (w %s, dp %s): leakage runs from high to low pressure", quad + 1,
		       sw_ > 0 ? "> 0" : "< 0", sp > 0 ? "> 0" : "< 0");
		tap_ok(loss_ok, "gear: quadrant %d: friction and total loss >= 0, shaft = hydraulic + loss", quad + 1);
	}

	/* friction at 400 rad/s, 20 MPa (n = 3819.7186 rpm):
	   eq. 24: 2 (R_f^4 - R_z^4) + 4/3 R (R_a^3 - R_f^3) = 2 * 2.81910e-9 + 4/3 * 0.011 * 1.582875e-6 = 2.885362e-8 m^4
	     t1 = pi * 0.012 * 400 / 15e-6 * 2.885362e-8 = 0.029006828 N m, N_m1 = 11.602731 W
	   eq. 25: U = w R_a = 400 * 0.013 = 5.2 m/s; the printed prefactor pi n R_a / 15 = 2 U = 10.4 m/s
	     (both gears), Z_0 B S_e = 2 * 7e-3 * 0.64e-3 = 8.96e-6 m^2,
	     |dp| d2 / (2 S_e Z_0) = 20e6 * 15e-6 / 2.56e-3 = 117187.5 Pa, mu U / d2 = 0.012 * 5.2 / 15e-6 = 4160 Pa,
	     N_m2 = 10.4 * 8.96e-6 * 121347.5 = 11.307645 W, t2 = 0.028269114 N m */
	tap_rel(eha_gear_friction_end(&p, w, mu), 0.02900682763, 1e-9, "gear: end-face friction torque eq. 24");
	{
		double n = 30.0 * w / PI, R = 0.011, Ra = 0.013, Rf = 8.5e-3, Rz = 7e-3;
		double nm1 = pow(PI, 3) * n * n * mu / (25 * 15e-6) * ((pow(Rf, 4) - pow(Rz, 4)) / 18 + R * (pow(Ra, 3) - pow(Rf, 3)) / 27);
		double nm2 = PI * n * Ra / 15 * 2 * 7e-3 * 0.64e-3 * (dp * 15e-6 / (2 * 0.64e-3 * 2) + 2 * PI * n * Ra * mu / (60 * 15e-6));
		tap_rel(eha_gear_friction_end(&p, w, mu) * w, nm1, 1e-12, "gear: N_m1 equals eq. 24 written in rpm");
		tap_rel(eha_gear_friction_radial(&p, w, dp, mu) * w, nm2, 1e-12, "gear: N_m2 equals eq. 25 written in rpm");
	}
	tap_rel(eha_gear_friction_radial(&p, w, dp, mu) * w, 11.30764544, 1e-9, "gear: tip friction power eq. 25");
	/* torque = D dp + t1 + t2 = 3.342254e-7 * 20e6 + 0.029007 + 0.028269 = 6.684508 + 0.057276 = 6.741784 N m */
	double tl;
	tap_rel(eha_gear_torque(&p, w, dp, mu, &tl), 6.741783551, 1e-9, "gear: shaft torque D dp + friction");
	tap_rel(tl, 0.02900682763 + 0.0282691136, 1e-9, "gear: friction part");
	tap_rel(eha_gear_torque(&p, -w, dp, mu, NULL), 6.684507610 - 0.0572759412, 1e-9,
	        "gear: friction opposes a reversed rotation");
	tap_near(eha_gear_friction_radial(&p, 0.0, dp, mu), 0.0, 1e-15, "gear: no tip friction torque at standstill");

	/* efficiencies (eqs 23, 26, 27) and total loss (28) at the same point:
	   eta_v = 1.229034e-4 / 1.336902e-4 = 0.919315,
	   eta_m = 133.6902 * 20e6 ... = 2673.803 / (2673.803 + 11.602731 + 11.307645) = 0.991504,
	   eta = 0.911505; total = 1.078672e-5 * 20e6 + 22.910376 = 215.734 + 22.910 = 238.644870 W */
	eha_gear_losses L;
	eha_gear_loss_breakdown(&p, w, dp, mu, &L);
	tap_rel(L.eta_v, 0.9193154881, 1e-9, "gear: volumetric efficiency eq. 23");
	tap_rel(L.eta_m, 0.991504334, 1e-9, "gear: mechanical efficiency eq. 26");
	tap_rel(L.eta, 0.9115052908, 1e-9, "gear: overall efficiency eq. 27");
	tap_rel(L.total, 238.6448699, 1e-9, "gear: total loss eq. 28");
	tap_rel(L.shaft, L.hydraulic + L.total, 1e-13, "gear: shaft power = hydraulic power + losses");
	eha_gear_loss_breakdown(&p, w, -dp, mu, &L);
	tap_ok(isnan(L.eta_v) && isnan(L.eta_m), "gear: no pump efficiency while the load drives");
	/* the chosen gaps at the rated corner, 28 MPa and 6000 rpm: eta_v = 0.928532 */
	eha_gear_loss_breakdown(&p, 200.0 * PI, 28e6, mu, &L);
	tap_rel(L.eta_v, 0.928532162, 1e-8, "gear: eta_v 92.9 % at 28 MPa, 6000 rpm with 15 um gaps");
	/* inverse: the speed for the delivered flow of the hand point */
	tap_rel(eha_gear_speed_for(&p, 1.229034275e-04, dp, mu), 400.0, 1e-8, "gear: speed for a flow inverts the flow law");

	/* descriptor checks */
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "r_dedendum", 6.5e-3, &b, &err),
	             "pump.gear: 'r_dedendum' = 0.0065 m must be > 'r_shaft' = 0.007 m", "gear: R_f > R_z");
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "gap_axial", 0.0, &b, &err),
	             "pump.gear: parameter 'gap_axial' = 0 m is out of range (accepted: > 0 and <= 0.0005 m)", "gear: gap > 0");
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "gap_radial", -1e-5, &b, &err),
	             "parameter 'gap_radial' = -1e-05 m is out of range", "gear: negative radial gap");
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "displacement", 9.94e-6 / (2 * PI), &b, &err),
	             "disagrees with the tooth geometry, 2 pi B (R_a^2 - R^2) = 2.11115 mL/rev", "gear: displacement vs teeth");
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "r_addendum", 8e-3, &b, &err),
	             "'r_addendum' = 0.008 m must be > 'r_dedendum' = 0.0085 m", "gear: R_a > R_f");
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "teeth_sealing", 11, &b, &err),
	             "'teeth_sealing' = 11 must be an integer below 'teeth' = 11", "gear: Z_0 < Z");
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "teeth", 11.5, &b, &err),
	             "'teeth' = 11.5 must be an integer", "gear: integer teeth");
	tap_contains(bad_value(&eha_pump_gear_desc, &p, sizeof p, "module", 3e-3, &b, &err),
	             "the pitch radius m Z / 2 = 0.0165 m", "gear: pitch circle outside the teeth");
}

int main(void)
{
	test_induction();
	test_induction_curve();
	test_pmsm();
	test_gear();
	return tap_done();
}
