/*
** test_hydrostatic.c -- the EHA architectures beyond the foundation's FPVS:
** DC motor with PWM lag (EHA-SM), servopump (EHA-SP, VPVS), linear pump
** leakage, stiction of the rod, differential cylinder with shuttle valve,
** parallel damper; each against a hand-derived value, and the energy
** balance of every architecture within 0.5 % of its input energy.
**
** The actuator is sized for Frischemeier's example requirement (stall
** 102 kN, 3.9 kW at 80 mm/s): 25 MPa load pressure at stall gives
** A = 102e3/25e6 = 4.08e-3 m^2; 80 mm/s needs A v = 3.26e-4 m^3/s, which a
** 2 cm^3/rev pump (3.18e-7 m^3/rad) delivers at ~1050 rad/s (10 000 rpm).
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study/run.h"
#include "system/hydrostatic.h"
#include "fixture_sm.h"
#include "tap.h"

#define PI 3.14159265358979323846

static void make_sp(eha_hydrostatic *a, eha_hyd_arch arch)
{
	make_sm(a);
	a->arch = arch;
	a->motor_kind = &eha_motor_lag2_desc;
	a->lag2 = (eha_motor_lag2){ .wn = 60, .zeta = 1, .speed_max = 1100 };
	a->motor_speed = arch == EHA_ARCH_VPFS ? 1050 : 150;
	a->pump_kind = &eha_pump_servo_desc;
	a->plin.wn = 150;
	a->plin.zeta = 0.7;
	a->plin.stroke_time = 0.05;
	a->ctrl = (eha_pid){ .kp = 1, .flow_gain = NAN, .speed_gain = NAN, .voltage_gain = NAN,
	                     .displacement_gain = 30 * AREA / 1050, .output_max = NAN };
}

typedef struct run { eha_result r; int rc; eha_err err; } run;

static void simulate(eha_hydrostatic *a, eha_signal cmd, int open_loop, double duration, run *out)
{
	memset(out, 0, sizeof *out);
	if (eha_hydrostatic_init(a, &out->err) < 0) {
		out->rc = -1;
		printf("# init: %s\n", out->err.msg);
		return;
	}
	a->base.command = cmd;
	a->base.open_loop = open_loop;
	eha_run_opts o = { .duration = duration, .dt_out = 1e-4, .rtol = 1e-7 };
	out->r.cap = eha_run_samples(&o);
	out->r.data = malloc(sizeof(double) * (size_t)out->r.cap * (size_t)eha_result_channels(a->base.cls));
	out->rc = eha_run(&a->base, &o, &out->r, &out->err);
	if (out->rc < 0)
		printf("# run: %s\n", out->err.msg);
}

static double at(const eha_result *r, const char *name, double t)
{
	int c = eha_result_find(r->cls, name);
	const double *ts = eha_result_series(r, 0), *ys = eha_result_series(r, c);
	for (int k = 1; k < r->n; k++)
		if (ts[k] >= t)
			return ys[k - 1] + (ys[k] - ys[k - 1]) * (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
	return ys[r->n - 1];
}

static double maxabs(const eha_result *r, const char *name)
{
	int c = eha_result_find(r->cls, name);
	double m = 0;
	for (int k = 0; k < r->n; k++)
		m = fmax(m, fabs(eha_result_series(r, c)[k]));
	return m;
}

int main(void)
{
	eha_hydrostatic a;
	run R;

	/* linear pump, Frischemeier eqs 9-10: Q = D w (1 - K_Lin) - K_Lp dp well above dp_smooth */
	eha_pump_linear lp = { .displacement = D, .leak_speed = 0.03, .leak_pressure = 2e-13, .dp_smooth = 1e5 };
	double ql, q = eha_pump_linear_flow(&lp, D, 1000.0, 20e6, &ql);
	double s = 20e6 / sqrt(20e6 * 20e6 + 1e10);
	tap_rel(q, D * 1000.0 * (1 - 0.03 * s) - 2e-13 * 20e6, 1e-12, "pump.linear: Q = D w (1 - K_Lin) - K_Lp dp (eqs 9-10)");
	tap_rel(q, D * 1000.0 * 0.97 - 4e-6, 1e-6, "pump.linear: 1000 rad/s, 20 MPa: 0.97 D w - 4e-6 m^3/s");
	/* driven backwards by the load (dp > 0 while w < 0): leakage still runs A to B */
	eha_pump_linear_flow(&lp, D, -1000.0, 20e6, &ql);
	tap_ok(ql * 20e6 > 0, "pump.linear: leakage dissipates when the load drives the pump (%.3g W)", ql * 20e6);
	double w = eha_pump_linear_speed_for(&lp, D, 3e-4, 15e6), qback;
	tap_rel(eha_pump_linear_flow(&lp, D, w, 15e6, &qback), 3e-4, 1e-4, "pump.linear: speed_for inverts the flow law");

	/* DC motor PWM stage: a 100 V open-loop voltage step reaches 63.2 % after T_PWM */
	make_sm(&a);
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.01, .y0 = 0, .y1 = 100 }, 1, 0.03, &R);
	tap_ok(R.rc == 0, "motor.dc open loop: voltage step simulated");
	tap_rel(at(&R.r, "u_motor", 0.01 + 2e-4), 100 * (1 - exp(-1.0)), 2e-3,
	        "motor.dc: PWM lag 63.2 % of the step at t0 + T_PWM");
	tap_rel(at(&R.r, "u_motor", 0.01 + 6e-4), 100 * (1 - exp(-3.0)), 2e-3, "motor.dc: 95.0 % at t0 + 3 T_PWM");
	/* the winding equation, L di/dt = U - R i - K_m w, from the sampled series */
	double tm = 0.02, h = 1e-4;
	double didt = (at(&R.r, "i_motor", tm + h) - at(&R.r, "i_motor", tm - h)) / (2 * h);
	double lhs = 1e-3 * didt, rhs = at(&R.r, "u_motor", tm) - 0.1 * at(&R.r, "i_motor", tm) - 0.2 * at(&R.r, "w", tm);
	tap_near(lhs, rhs, 0.01 * fabs(at(&R.r, "u_motor", tm)), "motor.dc: L di/dt = U - R i - K_m w at 20 ms (V)");
	tap_ok(fabs(R.r.balance.relative) < 0.005, "motor.dc open loop: energy balance %.2e of %.1f J",
	       R.r.balance.relative, R.r.balance.input);
	free(R.r.data);

	/* EHA-SM, P control, 10 mm step: settles, the ledger closes */
	make_sm(&a);
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = 0, .y1 = 0.01 }, 0, 1.0, &R);
	tap_ok(R.rc == 0, "fpvs/dc: 10 mm step simulated (%ld steps, %ld events)", R.r.stats.steps, R.r.stats.events);
	tap_near(at(&R.r, "x", 1.0), 0.01, 2e-4, "fpvs/dc: final position within 2 % of the command");
	tap_ok(fabs(R.r.balance.relative) < 0.005, "fpvs/dc: energy balance %.2e of %.1f J electrical",
	       R.r.balance.relative, R.r.balance.input);
	free(R.r.data);

	/* stiction: an external force below the break-away force holds the rod exactly */
	make_sm(&a);
	a.base.load = (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.01, .y0 = 0, .y1 = 1400 };
	a.base.has_load = 1;
	a.has_check = 0;
	simulate(&a, (eha_signal){ .kind = EHA_SIG_CONST, .y0 = 0 }, 1, 0.1, &R);
	tap_ok(R.rc == 0 && maxabs(&R.r, "x") == 0.0, "stiction: 1400 N < 1500 N break-away: the rod does not move (%.3g m)",
	       maxabs(&R.r, "x"));
	free(R.r.data);
	make_sm(&a);
	a.base.load = (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.01, .y0 = 0, .y1 = 1600 };
	a.base.has_load = 1;
	a.has_check = 0;
	simulate(&a, (eha_signal){ .kind = EHA_SIG_CONST, .y0 = 0 }, 1, 0.1, &R);
	tap_ok(R.rc == 0 && maxabs(&R.r, "x") > 1e-6, "stiction: 1600 N > 1500 N: the rod breaks away (%.3g m)",
	       maxabs(&R.r, "x"));
	tap_ok(R.r.stats.events >= 1, "stiction: the release is an event (%ld)", R.r.stats.events);
	tap_ok(fabs(R.r.balance.relative) < 0.005 || fabs(R.r.balance.residual) < 1e-6,
	       "stiction: energy balance %.2e (residual %.2e J)", R.r.balance.relative, R.r.balance.residual);
	free(R.r.data);

	/* EHA-SP: servopump at constant speed, displacement P control */
	make_sp(&a, EHA_ARCH_VPFS);
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = 0, .y1 = 0.01 }, 0, 1.0, &R);
	tap_ok(R.rc == 0, "vpfs: 10 mm step simulated (%ld steps)", R.r.stats.steps);
	tap_near(at(&R.r, "x", 1.0), 0.01, 2e-4, "vpfs: final position within 2 % of the command");
	tap_ok(fabs(R.r.balance.relative) < 0.005, "vpfs: energy balance %.2e of %.1f J shaft",
	       R.r.balance.relative, R.r.balance.input);
	/* the displacement rate limit: from 0 to D_max takes at least stroke_time */
	int c = eha_result_find(R.r.cls, "displacement");
	double rate = 0;
	for (int k = 1; k < R.r.n; k++)
		rate = fmax(rate, fabs(eha_result_series(&R.r, c)[k] - eha_result_series(&R.r, c)[k - 1]) / 1e-4);
	tap_ok(rate <= D / 0.05 * 1.001, "vpfs: displacement rate %.3g <= D_max/stroke_time = %.3g m^3/(rad s)", rate, D / 0.05);
	free(R.r.data);

	/* VPVS: both variable */
	make_sp(&a, EHA_ARCH_VPVS);
	a.ctrl.displacement_gain = NAN;
	a.ctrl.flow_gain = 30 * AREA;
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = 0, .y1 = 0.01 }, 0, 1.0, &R);
	tap_ok(R.rc == 0, "vpvs: 10 mm step simulated (%ld steps)", R.r.stats.steps);
	tap_near(at(&R.r, "x", 1.0), 0.01, 2e-4, "vpvs: final position within 2 % of the command");
	tap_ok(fabs(R.r.balance.relative) < 0.005, "vpvs: energy balance %.2e of %.1f J", R.r.balance.relative, R.r.balance.input);
	free(R.r.data);

	/* single-rod cylinder with a shuttle valve, and the parallel damper */
	make_sm(&a);
	a.rod.cyl.area_b = 0.6 * AREA;
	a.shuttle = (eha_shuttle){ .conductance = 1e-9, .dp_switch = 5e5 };
	a.has_shuttle = 1;
	a.rod.damper = (eha_damper){ .coefficient = 1e6 };
	a.rod.has_damper = 1;
	simulate(&a, (eha_signal){ .kind = EHA_SIG_PWL, .n = 4, .pt = (double[]){ 0, 0.01, 0.5, 0.51 },
	                           .py = (double[]){ 0, 0.02, 0.02, -0.02 } }, 0, 1.2, &R);
	tap_ok(R.rc == 0, "differential cylinder: out and back simulated");
	tap_near(at(&R.r, "x", 1.2), -0.02, 4e-4, "differential cylinder: back at -20 mm");
	tap_ok(maxabs(&R.r, "q_shuttle") > 1e-6, "differential cylinder: the shuttle balances %.3g m^3/s",
	       maxabs(&R.r, "q_shuttle"));
	tap_ok(fabs(R.r.balance.relative) < 0.005, "differential cylinder: energy balance %.2e of %.1f J",
	       R.r.balance.relative, R.r.balance.input);
	double E_damp = R.r.energy[0];
	for (int k = 0; k < R.r.cls->npower; k++)
		if (strcmp(R.r.cls->power[k].name, "damper") == 0)
			E_damp = R.r.energy[k];
	tap_ok(E_damp > 0.0, "damper: dissipates %.3g J", E_damp);
	free(R.r.data);

	/* the controller's deadband: zero inside, continuous outside */
	eha_pid db = { .deadband = 1e-3 };
	tap_ok(eha_pid_error(&db, 0.5e-3) == 0.0 && eha_pid_error(&db, -1e-3) == 0.0, "deadband: errors within it are 0");
	tap_near(eha_pid_error(&db, 2.5e-3), 1.5e-3, 1e-15, "deadband: e - d outside");
	tap_near(eha_pid_error(&db, -2.5e-3), -1.5e-3, 1e-15, "deadband: e + d below");
	db.deadband = 0.0;
	tap_ok(eha_pid_error(&db, 0.5e-3) == 0.5e-3, "deadband 0: the error as it is");

	/* impossible combinations */
	eha_err err;
	make_sm(&a);
	a.pump_kind = &eha_pump_servo_desc;
	tap_ok(eha_hydrostatic_init(&a, &err) < 0 && strstr(err.msg, "vpfs"), "fpvs with a servopump is refused: %s", err.msg);
	make_sp(&a, EHA_ARCH_VPFS);
	a.motor_speed = 0;
	tap_ok(eha_hydrostatic_init(&a, &err) < 0 && strstr(err.msg, "motor_speed"), "vpfs without motor_speed: %s", err.msg);
	make_sp(&a, EHA_ARCH_VPFS);
	a.ctrl.displacement_gain = NAN;
	a.ctrl.voltage_gain = 1;
	tap_ok(eha_hydrostatic_init(&a, &err) < 0 && strstr(err.msg, "voltage_gain"), "a voltage gain without a DC motor: %s", err.msg);
	return tap_done();
}
