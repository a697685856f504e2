/*
** test_linear.c -- the linear model of an actuator (study/linear.h):
**
** (a) an FPVS built to be a known third-order system recovers its poles and
**     its frequency response: a motor.lag2 speed source (wn, zeta) drives a
**     leak-free, frictionless pump.linear into a cylinder of very stiff oil,
**     under a P position controller with a speed gain:
**         x / x_ref = K wn^2 / (s (s^2 + 2 zeta wn s + wn^2) + K wn^2),
**         K = kp speed_gain D / A.
**     The reference roots come from Cardano's formula, not from LAPACK.  The
**     oil's compliance is the one thing the cubic neglects: with it the rod
**     follows the pump's displacement through H(s) = 1 / (1 + s^2/wh^2),
**     wh^2 = beta A^2 (1/V_A + 1/V_B) / m, which moves a root lambda of the
**     cubic P(s) = 0 by d_lambda = K wn^2 lambda^2 / (wh^2 P'(lambda)) to
**     first order; the tolerance is 2 |d_lambda| + 1e-9 |lambda|.
** (b) halving or doubling the Jacobian's steps moves no eigenvalue by more
**     than 1e-6 of its modulus (of 1 1/s, for the ones below that).
** (c) the EHA-SM fixture (tests/c/fixture_sm.h) at rest: its rod and its
**     motor shaft are stuck, and the modes text says so; linearised sliding
**     it says so too.  Stuck, x, v and w are zero eigenvalues (their rows
**     are zero) beside the sealed circuit's mean pressure, which is one in
**     both (no drain, no external leakage, the check valves closed: the oil
**     in the circuit is constant); sliding, every other eigenvalue has
**     Re < 0.  A controller deadband: taken outside it the model is the one
**     without; as it is, the position pole is a zero eigenvalue.  B, C and D
**     of outputs that are inputs (x_ref, F_external) or sums of states (dp).
** (d) bad input is refused with a message naming the value and the range.
*/
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "study/linear.h"
#include "system/hydrostatic.h"
#include "fixture_sm.h"
#include "tap.h"

#define PI 3.14159265358979323846

/* the third-order actuator */
static const double WN = 60.0, ZETA = 0.5, KP = 2.0, BETA = 1e12, MASS = 200.0;
static const double K_LOOP = 10.0;            /* 1/s: kp speed_gain D / A */

static void make_cubic(eha_hydrostatic *a)
{
	memset(a, 0, sizeof *a);
	a->arch = EHA_ARCH_FPVS;
	eha_params_defaults(&eha_fluid_desc, &a->fluid);
	a->fluid.bulk_modulus = BETA;
	a->motor_kind = &eha_motor_lag2_desc;
	a->lag2 = (eha_motor_lag2){ .wn = WN, .zeta = ZETA, .speed_max = 1e5 };
	a->pump_kind = &eha_pump_linear_desc;
	a->plin = (eha_pump_linear){ .displacement = D, .dp_smooth = 1e5 };   /* no leakage, no friction */
	a->rod.cyl = (eha_cylinder){ .area = AREA, .area_b = AREA, .stroke = 0.1, .x_min = -0.05, .x_max = 0.05,
	                             .dead_volume = 5e-5, .line_volume = 1e-4, .stop_stiffness = 1e9, .stop_damping = 1e6 };
	a->rod.load = (eha_load){ .mass = MASS };
	a->res.pressure = 5e5;
	a->ctrl = (eha_pid){ .kp = KP, .speed_gain = K_LOOP * AREA / (KP * D), .flow_gain = NAN, .voltage_gain = NAN,
	                     .displacement_gain = NAN, .output_max = NAN };
	eha_err err;
	if (eha_hydrostatic_init(a, &err) < 0)
		printf("# %s\n", err.msg);
}

static void make_fixture(eha_hydrostatic *a)
{
	make_sm(a);
	eha_err err;
	if (eha_hydrostatic_init(a, &err) < 0)
		printf("# %s\n", err.msg);
}

/* the roots of s^3 + a s^2 + b s + c by Cardano (depressed cubic t^3 + p t + q, s = t - a/3) */
static int cardano(double a, double b, double c, double complex r[3])
{
	double p = b - a * a / 3.0, q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
	double disc = q * q / 4.0 + p * p * p / 27.0;
	if (disc >= 0.0) {
		double u = cbrt(-q / 2.0 + sqrt(disc)), v = cbrt(-q / 2.0 - sqrt(disc));
		r[0] = u + v - a / 3.0;
		r[1] = -(u + v) / 2.0 - a / 3.0 + I * sqrt(3.0) / 2.0 * (u - v);
		r[2] = conj(r[1]);
		return 1;
	}
	double m = 2.0 * sqrt(-p / 3.0), th = acos(3.0 * q / (p * m)) / 3.0;
	for (int k = 0; k < 3; k++)
		r[k] = m * cos(th - 2.0 * PI * k / 3.0) - a / 3.0;
	return 3;
}

static double complex cubic_response(double f)
{
	double complex s = I * 2.0 * PI * f;
	return K_LOOP * WN * WN / (s * (s * s + 2.0 * ZETA * WN * s + WN * WN) + K_LOOP * WN * WN);
}

static int find_state(const eha_linear *L, const char *name)
{
	for (int i = 0; i < L->n; i++)
		if (strcmp(L->states[i].name, name) == 0)
			return i;
	return -1;
}

/*
** A closed circuit without case drain or external leakage keeps its oil:
** its mean pressure is an eigenvalue 0 whose eigenvector moves p_A and p_B
** alike and nothing else (the check valves open only below the boost
** pressure less their cracking pressure).
*/
static int mean_pressure_mode(const eha_linear *L, int k)
{
	int ia = find_state(L, "p_A"), ib = find_state(L, "p_B");
	if (ia < 0 || ib < 0 || L->eig[k].wn > 1e-9)
		return 0;
	double va = hypot(L->vec_re[k][ia], L->vec_im[k][ia]);
	if (fabs(L->vec_re[k][ia] - L->vec_re[k][ib]) > 1e-6 * va || fabs(L->vec_im[k][ia] - L->vec_im[k][ib]) > 1e-6 * va)
		return 0;
	for (int i = 0; i < L->n; i++)
		if (i != ia && i != ib && hypot(L->vec_re[k][i], L->vec_im[k][i]) / L->nominal[i] > 1e-6)
			return 0;
	return 1;
}

static void print_eigen(const eha_linear *L, const char *title)
{
	printf("# %s: %d states, %d evaluations, %.1f us\n", title, L->n, L->evals, L->wall_time * 1e6);
	printf("#   %14s %14s %12s %10s  %-16s %s\n", "re (1/s)", "im (rad/s)", "f (Hz)", "zeta", "state", "participant");
	for (int k = 0; k < L->n; k++)
		printf("#   %14.6g %14.6g %12.6g %10.4g  %-16s %s (%.2f)\n", L->eig[k].re, L->eig[k].im, L->eig[k].f, L->eig[k].zeta,
		       L->states[L->eig[k].state].name, L->states[L->eig[k].participant].name,
		       L->participation[k][L->eig[k].participant]);
}

static void test_cubic(void)
{
	eha_hydrostatic a;
	make_cubic(&a);
	eha_lin_opts o = { .command = 0.0 };
	eha_linear L;
	eha_err err;
	int rc = eha_linearize(&a.base, &o, &L, &err);
	if (!tap_ok(rc == 0, "third-order FPVS: linearised (%s)", rc ? err.msg : "ok"))
		return;
	print_eigen(&L, "third-order FPVS");
	/* the reference: Cardano's roots of s^3 + 2 zeta wn s^2 + wn^2 s + K wn^2 */
	const double ca = 2.0 * ZETA * WN, cb = WN * WN, cc = K_LOOP * WN * WN;
	double complex r[3];
	cardano(ca, cb, cc, r);
	/* the neglected compliance: wh^2 = beta A^2 (1/V_A + 1/V_B) / m at mid-stroke */
	double V = a.rod.cyl.dead_volume + a.rod.cyl.line_volume + AREA * 0.05;
	double wh2 = BETA * AREA * AREA * (2.0 / V) / MASS;
	printf("# hydraulic mode of the stiff oil: wh = %.6g rad/s\n", sqrt(wh2));
	/* the sealed circuit's mean pressure, then the cubic's three (a pair, imaginary part + first) */
	tap_ok(mean_pressure_mode(&L, 0), "third-order FPVS: the slowest mode is the sealed circuit's mean pressure "
	       "(eigenvalue %.3g, eigenvector p_A = p_B)", L.eig[0].re);
	int first = mean_pressure_mode(&L, 0) ? 1 : 0;
	for (int k = 0; k < 3; k++) {
		double complex lam = L.eig[first + k].re + I * L.eig[first + k].im;
		int best = 0;
		for (int j = 1; j < 3; j++)
			if (cabs(r[j] - lam) < cabs(r[best] - lam))
				best = j;
		double complex ref = r[best];
		double complex dP = 3.0 * ref * ref + 2.0 * ca * ref + cb;
		double shift = cabs(cc * ref * ref / (wh2 * dP));
		double tol = 2.0 * shift + 1e-9 * cabs(ref);
		char what[320];
		snprintf(what, sizeof what, "third-order FPVS: eigenvalue %d = %.9g%+.9gj equals Cardano's root %.9g%+.9gj "
		         "(|difference|, 1/s; predicted shift by the oil's compliance %.3g)", k + 1, creal(lam), cimag(lam),
		         creal(ref), cimag(ref), shift);
		tap_near(cabs(lam - ref), 0.0, tol, what);
	}
	tap_ok(L.n == first + 5 && L.eig[first + 3].wn > 100.0 * L.eig[first + 2].wn, "third-order FPVS: the next mode "
	       "(%.4g rad/s, the oil's) is far above the cubic's (%.4g rad/s)", L.eig[first + 3].wn, L.eig[first + 2].wn);
	tap_rel(L.eig[L.n - 1].wn, sqrt(wh2), 1e-3, "third-order FPVS: the fastest mode is the hydraulic one, "
	        "sqrt(beta A^2 (1/V_A + 1/V_B) / m) (rad/s)");
	/* the bode of x / x_ref below 10 Hz: the cubic's within 0.05 dB and 0.2 degrees */
	enum { NF = 41 };
	double f[NF], g[NF], gdb[NF], ph[NF];
	for (int k = 0; k < NF; k++)
		f[k] = 0.1 * pow(100.0, k / (double)(NF - 1));      /* 0.1 .. 10 Hz */
	if (!tap_ok(eha_linear_bode(&L, EHA_LIN_COMMAND, 0, f, NF, g, gdb, ph, &err) == 0, "third-order FPVS: bode"))
		return;
	double worst_db = 0.0, worst_ph = 0.0, prev = 0.0;
	for (int k = 0; k < NF; k++) {
		double complex G = cubic_response(f[k]);
		double ref_ph = carg(G) * 180.0 / PI;
		ref_ph += 360.0 * nearbyint((prev - ref_ph) / 360.0);
		prev = ref_ph;
		worst_db = fmax(worst_db, fabs(gdb[k] - 20.0 * log10(cabs(G))));
		worst_ph = fmax(worst_ph, fabs(ph[k] - ref_ph));
	}
	printf("# bode at 10 Hz: %.4f dB, %.3f deg (cubic: %.4f dB, %.3f deg)\n", gdb[NF - 1], ph[NF - 1],
	       20.0 * log10(cabs(cubic_response(10.0))), carg(cubic_response(10.0)) * 180.0 / PI - 360.0);
	tap_near(worst_db, 0.0, 0.05, "third-order FPVS: largest gain difference to the cubic, 0.1-10 Hz (dB)");
	tap_near(worst_ph, 0.0, 0.2, "third-order FPVS: largest phase difference to the cubic, 0.1-10 Hz (deg)");
	double g0;
	eha_linear_bode(&L, EHA_LIN_COMMAND, 0, &(double){ 1e-5 }, 1, &g0, NULL, NULL, &err);
	tap_near(g0, 1.0, 1e-6, "third-order FPVS: gain at 1e-5 Hz is 1 (the P loop holds the command)");
	tap_ok(ph[NF - 1] < -180.0 && ph[NF - 1] > -270.0, "third-order FPVS: phase unwrapped past -180 degrees at 10 Hz "
	       "(%.2f deg)", ph[NF - 1]);
	/* B, C, D: the command enters through the controller only; x is a state */
	int ix = find_state(&L, "x"), iw = find_state(&L, "w_rate");
	tap_near(L.C[0][ix], 1.0, 1e-9, "third-order FPVS: C of output x on state x is 1");
	tap_near(L.D[0][EHA_LIN_COMMAND], 0.0, 1e-12, "third-order FPVS: D of x on the command is 0");
	tap_rel(L.B[iw][EHA_LIN_COMMAND], WN * WN * KP * a.ctrl.speed_gain, 1e-8,
	        "third-order FPVS: B of w_rate on the command is wn^2 kp speed_gain (1/s^2 per m)");
	int iv = find_state(&L, "v");
	tap_rel(L.B[iv][EHA_LIN_LOAD], -1.0 / MASS, 1e-8, "third-order FPVS: B of v on the load is -1/m");
}

/* eigenvalues at the default step and at half and twice it: the largest move, relative */
static double step_change(const eha_system *s, const eha_lin_opts *base, char *where, size_t n)
{
	eha_linear L0, L1;
	eha_err err;
	eha_lin_opts o = *base;
	if (eha_linearize(s, &o, &L0, &err) < 0) {
		snprintf(where, n, "%s", err.msg);
		return INFINITY;
	}
	double worst = 0.0;
	snprintf(where, n, "no mode: all bit-identical");
	for (int m = 0; m < 2; m++) {
		o.rel_step = EHA_LIN_STEP * (m ? 2.0 : 0.5);
		if (eha_linearize(s, &o, &L1, &err) < 0) {
			snprintf(where, n, "%s", err.msg);
			return INFINITY;
		}
		for (int k = 0; k < L0.n; k++) {
			double d = hypot(L1.eig[k].re - L0.eig[k].re, L1.eig[k].im - L0.eig[k].im) / fmax(L0.eig[k].wn, 1.0);
			if (d > worst) {
				worst = d;
				snprintf(where, n, "mode %d (%s, %.4g Hz), step x %g", k + 1, L0.states[L0.eig[k].state].name,
				         L0.eig[k].f, o.rel_step / EHA_LIN_STEP);
			}
		}
	}
	return worst;
}

static void test_steps(void)
{
	eha_hydrostatic a, b;
	make_cubic(&a);
	make_fixture(&b);
	char where[EHA_ERR_MSG];
	eha_lin_opts o = { .command = 0.0 };
	double d = step_change(&a.base, &o, where, sizeof where);
	tap_ok(d < 1e-6, "step insensitivity, third-order FPVS: halving or doubling h moves the eigenvalues by %.3g "
	       "(< 1e-6; largest at %s)", d, where);
	o.friction = EHA_LIN_SLIDING;
	d = step_change(&b.base, &o, where, sizeof where);
	tap_ok(d < 1e-6, "step insensitivity, EHA-SM fixture sliding: %.3g (< 1e-6; largest at %s)", d, where);
	o.friction = EHA_LIN_AS_IS;
	d = step_change(&b.base, &o, where, sizeof where);
	tap_ok(d < 1e-6, "step insensitivity, EHA-SM fixture stuck: %.3g (< 1e-6; largest at %s)", d, where);
	o.friction = EHA_LIN_SLIDING;
	o.load = 50e3;
	d = step_change(&b.base, &o, where, sizeof where);
	tap_ok(d < 1e-6, "step insensitivity, EHA-SM fixture sliding under 50 kN: %.3g (< 1e-6; largest at %s)", d, where);
}

static int count_zero(const eha_linear *L, double tol)
{
	int z = 0;
	for (int k = 0; k < L->n; k++)
		z += L->eig[k].wn <= tol;
	return z;
}

static void test_modes(void)
{
	eha_hydrostatic a;
	make_fixture(&a);
	eha_linear L;
	eha_err err;
	eha_lin_opts o = { .command = 0.01, .friction = EHA_LIN_AS_IS };
	int rc = eha_linearize(&a.base, &o, &L, &err);
	if (!tap_ok(rc == 0, "EHA-SM fixture at rest, stuck: linearised (%s)", rc ? err.msg : "ok"))
		return;
	printf("# modes: %s\n", L.modes);
	print_eigen(&L, "EHA-SM fixture at rest, as it is (stuck)");
	tap_contains(L.modes, "rod: stuck (break-away 1500 N): x and v do not move", "stuck: the modes say the rod is stuck");
	tap_contains(L.modes, "motor shaft: stuck", "stuck: ... and the motor shaft");
	tap_contains(L.modes, "end stops: free", "stuck: ... the end stops free");
	tap_contains(L.modes, "check valves: A closed, B closed", "stuck: ... the check valves closed");
	tap_contains(L.modes, "cavitation: none; drive limits: not reached", "stuck: ... no cavitation, no drive limit");
	tap_ok(count_zero(&L, 1e-9) == 4, "stuck: four zero eigenvalues, x, v and w held and the sealed circuit's mean "
	       "pressure (%d)", count_zero(&L, 1e-9));
	tap_near(L.y0[find_state(&L, "x")], 0.01, 1e-12, "stuck: the operating point is at the command (m)");
	double g;
	double f1 = 1.0;
	eha_linear_bode(&L, EHA_LIN_COMMAND, 0, &f1, 1, &g, NULL, NULL, &err);
	tap_near(g, 0.0, 1e-12, "stuck: the rod does not follow the command (gain at 1 Hz)");

	/* the same, sliding (the default) */
	o.friction = EHA_LIN_SLIDING;
	rc = eha_linearize(&a.base, &o, &L, &err);
	if (!tap_ok(rc == 0, "EHA-SM fixture at rest, sliding: linearised (%s)", rc ? err.msg : "ok"))
		return;
	printf("# modes: %s\n", L.modes);
	print_eigen(&L, "EHA-SM fixture at rest, sliding");
	tap_contains(L.modes, "rod: stuck (break-away 1500 N), taken as sliding: Coulomb 1000 N a constant (dropped), "
	             "viscous 20000 N s/m kept", "sliding: the modes say the rod is taken as sliding");
	tap_contains(L.modes, "motor shaft: stuck (break-away 0.18 N m), taken as turning +", "sliding: ... and the shaft turning");
	tap_ok(count_zero(&L, 1e-9) == 1 && mean_pressure_mode(&L, 0), "sliding: one zero eigenvalue, the sealed "
	       "circuit's mean pressure (%d)", count_zero(&L, 1e-9));
	int stable = 1;
	for (int k = 1; k < L.n; k++)
		stable &= L.eig[k].re < 0.0;
	tap_ok(stable, "sliding: every other eigenvalue of the P loop has Re < 0");
	eha_linear_bode(&L, EHA_LIN_COMMAND, 0, &(double){ 0.01 }, 1, &g, NULL, NULL, &err);
	tap_near(g, 1.0, 1e-3, "sliding: x follows a slow command (gain at 0.01 Hz)");
	/* the caller's actuator is untouched: its friction and modes are as they were */
	tap_ok(a.rod.hybrid == 1 && a.rod.dry.coulomb == 1000.0 && a.shaft_hybrid == 1,
	       "the linearisation worked on a copy (the actuator's friction is unchanged)");
	/* the modes operation alone describes and changes nothing */
	char buf[512];
	double y[EHA_MAX_STATES];
	a.base.cls->initial(&a.base, y, &err);
	int len = a.base.cls->modes(&a.base, y, 0, buf, sizeof buf);
	tap_ok(len == (int)strlen(buf) && strstr(buf, "rod: stuck") && a.rod.hybrid == 1,
	       "modes(NONE) describes without changing the rod: \"%s\"", buf);
	char small[24];
	len = a.base.cls->modes(&a.base, y, 0, small, sizeof small);
	tap_ok(len == (int)strlen(buf) && strlen(small) == sizeof small - 1, "modes: a short buffer is cut, the length "
	       "returned is the whole text's (%d)", len);
	/* a deadband in the controller: an error within it has no gain (the
	   position pole becomes a zero eigenvalue); taken outside it (the
	   default) the model is the one without a deadband, the error being 0 */
	eha_hydrostatic d;
	make_fixture(&d);
	d.ctrl.deadband = 1e-4;
	eha_linear L0, Ld;
	eha_lin_opts od = { .command = 0.01 };
	o.friction = EHA_LIN_SLIDING;
	rc = eha_linearize(&a.base, &o, &L0, &err) | eha_linearize(&d.base, &od, &Ld, &err);
	double worst = 0.0;
	for (int k = 0; k < L0.n; k++)
		worst = fmax(worst, hypot(Ld.eig[k].re - L0.eig[k].re, Ld.eig[k].im - L0.eig[k].im) / fmax(L0.eig[k].wn, 1.0));
	tap_ok(rc == 0 && worst < 1e-12, "deadband taken outside: the eigenvalues of the loop without one (%.2g)", worst);
	tap_contains(Ld.modes, "position controller: error 0 mm within its deadband of +-0.1 mm, taken outside it",
	             "deadband taken outside: the modes say so");
	od.deadband_as_is = 1;
	rc = eha_linearize(&d.base, &od, &Ld, &err);
	tap_ok(rc == 0 && count_zero(&Ld, 1e-9) == 2, "deadband as it is: the position pole is a second zero eigenvalue "
	       "(%d zeros)", count_zero(&Ld, 1e-9));
	tap_contains(Ld.modes, "within its deadband of +-0.1 mm: no gain from the position", "deadband as it is: the modes say so");
	tap_ok(d.ctrl.deadband == 1e-4, "the actuator's deadband is unchanged");

	/* time per linearisation */
	struct timespec t0, t1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	int reps = 200;
	for (int k = 0; k < reps; k++)
		eha_linearize(&a.base, &o, &L, &err);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	double us = ((double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec)) / reps * 1e6;
	printf("# EHA-SM fixture: %.1f us per linearisation (%d states, %d evaluations)\n", us, L.n, L.evals);
}

static void test_outputs(void)
{
	eha_hydrostatic a;
	make_fixture(&a);
	eha_linear L;
	eha_err err;
	eha_lin_opts o = { .command = 0.0, .load = 20e3, .noutputs = 3, .outputs = { "x_ref", "F_external", "dp" } };
	int rc = eha_linearize(&a.base, &o, &L, &err);
	if (!tap_ok(rc == 0, "outputs x_ref, F_external, dp: linearised (%s)", rc ? err.msg : "ok"))
		return;
	printf("# modes: %s\n", L.modes);
	tap_near(L.D[0][EHA_LIN_COMMAND], 1.0, 1e-9, "D of x_ref on the command is 1");
	tap_near(L.D[1][EHA_LIN_LOAD], 1.0, 1e-9, "D of F_external on the load is 1");
	tap_near(L.z0[2] * AREA, 20e3, 1.0, "the operating point carries the load: dp A (N)");
	tap_near(L.C[2][find_state(&L, "p_A")], 1.0, 1e-9, "C of dp on p_A is 1");
	tap_near(L.C[2][find_state(&L, "p_B")], -1.0, 1e-9, "C of dp on p_B is -1");
	/* the static stiffness of the P loop: a load step moves x by F / (K_x), from the DC gain */
	double re[EHA_LIN_MAX_OUT * EHA_LIN_NIN], im[EHA_LIN_MAX_OUT * EHA_LIN_NIN];
	int ok = eha_linear_response(&L, 1e-4, re, im, &err) == 0;
	tap_ok(ok, "response at 1e-4 Hz");
	tap_near(re[2 * EHA_LIN_NIN + EHA_LIN_LOAD] * AREA, 1.0, 1e-6, "at 1e-4 Hz the load pressure carries a load "
	         "change: d(dp)/dF A");
}

static void test_bad(void)
{
	eha_hydrostatic a;
	make_fixture(&a);
	eha_linear L;
	eha_err err;
	eha_lin_opts o = { .command = 0.06 };
	tap_ok(eha_linearize(&a.base, &o, &L, &err) < 0, "an operating point beyond x_max is refused");
	tap_contains(err.msg, "x_ref = 0.06 m is outside the stroke [-0.05, 0.05] m", "... naming the value and the stroke");
	o = (eha_lin_opts){ .command = 0.0, .noutputs = 1, .outputs = { "p_a" } };
	tap_ok(eha_linearize(&a.base, &o, &L, &err) < 0, "an unknown output is refused");
	tap_contains(err.msg, "unknown output 'p_a' (did you mean 'p_A'?); the fpvs outputs are x_ref, x, v,",
	             "... naming it, the nearest and the list");
	o = (eha_lin_opts){ .command = 0.0, .load = 150e3 };
	a.relief = (eha_relief){ 22e6, 5e-4, 2e6 };
	a.has_relief = 1;
	tap_ok(eha_linearize(&a.base, &o, &L, &err) < 0, "a load beyond the relief valves is refused");
	tap_contains(err.msg, "linearize: fpvs: no equilibrium under the initial load of 150000 N", "... with the equilibrium's reason");
	a.has_relief = 0;
	o = (eha_lin_opts){ .command = 0.0, .open_loop = 1, .noutputs = 1, .outputs = { "x_ref" } };
	tap_ok(eha_linearize(&a.base, &o, &L, &err) < 0, "open loop, the output x_ref (NaN) is refused");
	tap_contains(err.msg, "output 'x_ref' is not defined at this operating point (nan) (open loop)", "... naming it");
	o = (eha_lin_opts){ .command = 0.0 };
	if (eha_linearize(&a.base, &o, &L, &err) < 0)
		return;
	double f[2] = { 1.0, -1.0 }, g[2];
	tap_ok(eha_linear_bode(&L, EHA_LIN_COMMAND, 0, f, 0, g, NULL, NULL, &err) < 0, "bode: an empty list is refused");
	tap_contains(err.msg, "bode: the frequency list is empty", "... saying so");
	tap_ok(eha_linear_bode(&L, EHA_LIN_COMMAND, 0, f, 2, g, NULL, NULL, &err) < 0, "bode: a negative frequency is refused");
	tap_contains(err.msg, "frequency 2 = -1 Hz must be > 0 and finite", "... naming it");
	tap_ok(eha_linear_bode(&L, EHA_LIN_COMMAND, 1, f, 1, g, NULL, NULL, &err) < 0, "bode: an output it does not have");
	a.base.sample_fn = (eha_sample_fn)1;    /* never called: refused first */
	tap_ok(eha_linearize(&a.base, &o, &L, &err) < 0 && strstr(err.msg, "discrete (control.lua) controller"),
	       "a discrete controller is refused: %s", err.msg);
}

int main(void)
{
	test_cubic();
	test_steps();
	test_modes();
	test_outputs();
	test_bad();
	return tap_done();
}
