/*
** test_model.c -- component laws against hand-derived values, and the FPVS
** actuator's power ledger, end stops and holding equilibrium.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/metrics.h"
#include "core/suggest.h"
#include "study/run.h"
#include "system/hydrostatic.h"
#include "tap.h"

#define PI 3.14159265358979323846

static const double D = 9.94e-6 / (2 * PI);          /* m^3/rad */
static const double K_IN = 7.08e-13;                  /* m^3/(s Pa) */
static double ws[5] = { 0, 50, 100, 150, 200 }, ps[6] = { 0, 5e6, 10e6, 15e6, 20e6, 25e6 };
static double Q[30], T[30], qaxis[16], wz[96];

static void make_pump(eha_pump_map *p)
{
	for (int i = 0; i < 5; i++)
		for (int j = 0; j < 6; j++) {
			Q[i * 6 + j] = D * ws[i] - K_IN * ps[j];
			T[i * 6 + j] = D * ps[j] * 1.06 + 0.3 + 2e-3 * ws[i];
		}
	*p = (eha_pump_map){ .displacement = D, .drain = 2.5e-12 };
	p->flow = (eha_table2){ 5, 6, ws, ps, Q };
	p->torque = (eha_table2){ 5, 6, ws, ps, T };
	eha_err err;
	if (eha_pump_map_check_tables(p, &err) < 0)
		printf("# %s\n", err.msg);
	eha_pump_map_derive_speed(p, qaxis, wz);
}

/* the EHA study actuator (same parameters as examples/eha_study_20kN.lua) */
static void make_eha(eha_hydrostatic *a)
{
	*a = (eha_hydrostatic){ 0 };
	a->arch = EHA_ARCH_FPVS;
	eha_params_defaults(&eha_fluid_desc, &a->fluid);
	a->fluid.bulk_modulus = 1.3e9;
	a->motor_kind = &eha_motor_lag2_desc;
	a->lag2 = (eha_motor_lag2){ 20, 1, 188 };
	a->pump_kind = &eha_pump_map_desc;
	make_pump(&a->pmap);
	a->rod.cyl = (eha_cylinder){ .area = 2.372e-3, .area_b = 2.372e-3, .stroke = 0.1, .x_min = -0.05, .x_max = 0.05,
	                         .dead_volume = 3e-5, .line_volume = 1e-3, .leakage = 1e-14,
	                         .stop_stiffness = 1e8, .stop_damping = 1e5 };
	a->rod.friction_kind = &eha_lugre_set_desc;
	a->rod.lugre.set[0] = (eha_lugre_set){ 271.65, 1364.15, 0.006968, 5e6, 0.1, 1712.65, 0.48 };
	a->rod.lugre.set[1] = (eha_lugre_set){ 235.29, 1124.50, 0.008257, 2.5e6, 0.1, 1183.28, 0.67 };
	a->rod.load = (eha_load){ 100, 4e5, 0, 0 };
	a->relief = (eha_relief){ 25e6, 1.667e-3, 2.5e6 };
	a->has_relief = 1;
	a->check = (eha_check){ 7.5e-7, 1e5, 1e4 };
	a->has_check = 1;
	a->res.pressure = 1e6;
	a->ctrl = (eha_pid){ .kp = 2.2, .ki = 0.3, .flow_gain = 5.33e-3, .anti_windup = 1, .output_max = NAN,
	                    .speed_gain = NAN, .voltage_gain = NAN, .displacement_gain = NAN };
	eha_err err;
	if (eha_hydrostatic_init(a, &err) < 0)
		printf("# %s\n", err.msg);
}

static int run_step(eha_hydrostatic *a, double from, double to, double duration, eha_result *r, eha_err *err)
{
	a->base.command = (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = from, .y1 = to };
	eha_run_opts o = { .duration = duration, .dt_out = 1e-3, .rtol = 1e-6 };
	r->cap = eha_run_samples(&o);
	r->data = malloc(sizeof(double) * (size_t)r->cap * (size_t)eha_result_channels(a->base.cls));
	return eha_run(&a->base, &o, r, err);
}

static double last(const eha_result *r, const char *name)
{
	return eha_result_series(r, eha_result_find(r->cls, name))[r->n - 1];
}

int main(void)
{
	eha_err err;
	eha_pump_map pump;
	make_pump(&pump);

	/* pump: steady flow = D w - k_in dp (EHA study eqs 1-3), in every quadrant */
	double ql;
	tap_rel(eha_pump_map_flow(&pump, 120.0, 12e6, &ql), D * 120.0 - K_IN * 12e6, 1e-12, "pump: q = D w - k_in dp at 120 rad/s, 12 MPa");
	tap_rel(ql, K_IN * 12e6, 1e-12, "pump: leakage = k_in dp");
	tap_rel(eha_pump_map_flow(&pump, -80.0, 12e6, NULL), -D * 80.0 - K_IN * 12e6, 1e-12, "pump: reversed speed, leakage still A to B");
	tap_rel(eha_pump_map_flow(&pump, 80.0, -7e6, NULL), D * 80.0 + K_IN * 7e6, 1e-12, "pump: aiding load, leakage B to A");
	/* inverse speed map: speed_for(flow(w, dp), dp) = w */
	static const double wq[4][2] = { { 150, 18e6 }, { -60, 9e6 }, { 40, -3e6 }, { -170, -21e6 } };
	for (int k = 0; k < 4; k++) {
		double q = eha_pump_map_flow(&pump, wq[k][0], wq[k][1], NULL);
		tap_near(eha_pump_map_speed_for(&pump, q, wq[k][1]), wq[k][0], 1e-6 * 200, "pump: inverse speed map recovers the speed");
	}
	double tl;
	tap_rel(eha_pump_map_torque(&pump, 100.0, 10e6, &tl), D * 10e6 * 1.06 + 0.3 + 0.2, 1e-12, "pump: torque map");
	tap_rel(eha_pump_map_torque(&pump, -100.0, 10e6, NULL), D * 10e6 - (D * 10e6 * 0.06 + 0.5), 1e-12,
	        "pump: friction opposes a reversed rotation");
	/* a map that delivers more than it displaces is refused */
	double Qbad[30];
	for (int k = 0; k < 30; k++)
		Qbad[k] = Q[k];
	Qbad[2 * 6 + 3] = D * ws[2] * 1.1;
	eha_pump_map bad = pump;
	bad.flow.z = Qbad;
	tap_ok(eha_pump_map_check_tables(&bad, &err) < 0, "pump: flow above D*w refused");
	tap_contains(err.msg, "more than D*w", "pump: the message says why");

	/* valves */
	eha_check cv = { 7.5e-7, 1e5, 1e4 };
	tap_ok(eha_check_flow(&cv, 0.99e5) == 0.0, "check valve: closed below cracking");
	tap_rel(eha_check_flow(&cv, 1e5 + 1e6), 7.5e-7 * sqrt(1e6), 1e-4, "check valve: k sqrt(dp) far above cracking");
	eha_relief rv = { 25e6, 1.667e-3, 2.5e6 };
	tap_ok(eha_relief_flow(&rv, 24.9e6) == 0.0, "relief: closed below opening");
	tap_rel(eha_relief_flow(&rv, 27.5e6), 1.667e-3, 1e-12, "relief: nominal flow at opening + override");

	/* LuGre: in steady sliding dz/dt = 0 and F = g(v) + sigma2 v */
	eha_lugre f;
	f.set[0] = (eha_lugre_set){ 271.65, 1364.15, 0.006968, 5e6, 0.1, 1712.65, 0.48 };
	f.set[1] = (eha_lugre_set){ 235.29, 1124.50, 0.008257, 2.5e6, 0.1, 1183.28, 0.67 };
	double v = 0.02, g = 271.65 + (1364.15 - 271.65) * exp(-pow(v / 0.006968, 0.48));
	double zd, F = eha_lugre_eval(&f, v, g / 5e6, &zd);
	tap_near(zd, 0.0, 1e-12, "lugre: steady state dz/dt = 0 at z = g(v)/sigma0");
	tap_rel(F, g + 1712.65 * v, 1e-9, "lugre: steady force g(v) + sigma2 v (positive set)");
	double vn = -0.01, gn = 235.29 + (1124.50 - 235.29) * exp(-pow(0.01 / 0.008257, 0.67));
	F = eha_lugre_eval(&f, vn, -gn / 2.5e6, &zd);
	tap_rel(F, -(gn + 1183.28 * 0.01), 1e-9, "lugre: steady force, negative set");

	/* the actuator: the three steps of the study, ledger closed within 0.5 % */
	static const double steps[3] = { 0.01, 0.025, 0.05 };
	for (int k = 0; k < 3; k++) {
		eha_hydrostatic a;
		eha_result r = { 0 };
		make_eha(&a);
		int rc = run_step(&a, 0.0, steps[k], 10.0, &r, &err);
		tap_ok(rc == 0 && r.n == 10001, "fpvs: %.0f mm step over 10 s (%d samples)", steps[k] * 1e3, r.n);
		tap_ok(fabs(r.balance.relative) < 0.005, "fpvs: %.0f mm step, energy balance residual %.3g of %.1f J input",
		       steps[k] * 1e3, r.balance.relative, r.balance.input);
		/* the step has settled: position near the command, velocity ~ 0 */
		tap_near(last(&r, "x"), steps[k], 0.02 * steps[k], "fpvs: final position within 2 % of the command");
		/* holding: the pump delivers what leaks, so D w = leakage + drain + cylinder leakage */
		double w = last(&r, "w"), dp = last(&r, "dp"), pa = last(&r, "p_A");
		double leak = K_IN * dp + 2.5e-12 * (pa - 1e6) + 1e-14 * dp;
		tap_rel(D * w, leak, 0.05, "fpvs: holding speed covers the leakage");
		/* the load pressure carries the spring: dp A = k x (+ friction within its static force) */
		tap_near(dp * 2.372e-3, 4e5 * last(&r, "x"), 1364.15, "fpvs: load pressure carries the spring force");
		free(r.data);
	}

	/* into the end stop: start at -40 mm and command the upper stop's 50 mm through a spring-free load */
	{
		eha_hydrostatic a;
		eha_result r = { 0 };
		make_eha(&a);
		a.rod.load.spring = 0.0;
		a.rod.cyl.x_max = 0.03;       /* a stop below the command: the rod must land on it */
		a.rod.cyl.x_min = -0.07;
		int rc = run_step(&a, -0.04, 0.03, 3.0, &r, &err);
		tap_ok(rc == 0, "end stop: run completed%s%s", rc ? ": " : "", rc ? err.msg : "");
		tap_ok(r.stats.events >= 1, "end stop: contact found by a root (%ld events)", r.stats.events);
		double xmax = eha_result_series(&r, eha_result_find(r.cls, "x"))[0];
		for (int k = 0; k < r.n; k++)
			xmax = fmax(xmax, eha_result_series(&r, eha_result_find(r.cls, "x"))[k]);
		tap_ok(xmax > 0.03 && xmax < 0.03 + 5e-4, "end stop: penetration %.3g mm under 0.5 mm", (xmax - 0.03) * 1e3);
		tap_ok(fabs(r.balance.relative) < 0.005, "end stop: energy balance residual %.3g", r.balance.relative);
		free(r.data);
	}

	/* "did you mean": one rule for every name (core/suggest.h) */
	{
		static const char *const names[] = { "area", "area_b", "stroke", "dead_volume", "bulk_modulus" };
		eha_suggest sg;
		eha_suggest_init(&sg, "aera");
		for (int i = 0; i < 5; i++)
			eha_suggest_add(&sg, names[i]);
		tap_ok(eha_suggest_best(&sg) && strcmp(eha_suggest_best(&sg), "area") == 0, "suggest: 'aera' -> 'area' (2 edits)");
		eha_suggest_init(&sg, "bulkmodulus");
		for (int i = 0; i < 5; i++)
			eha_suggest_add(&sg, names[i]);
		tap_ok(eha_suggest_best(&sg) && strcmp(eha_suggest_best(&sg), "bulk_modulus") == 0,
		       "suggest: 'bulkmodulus' -> 'bulk_modulus' (1 of 11)");
		eha_suggest_init(&sg, "pressure");
		for (int i = 0; i < 5; i++)
			eha_suggest_add(&sg, names[i]);
		tap_ok(eha_suggest_best(&sg) == NULL, "suggest: 'pressure' is not near any (nothing offered)");
		eha_suggest_init(&sg, NULL);
		eha_suggest_add(&sg, "area");
		tap_ok(eha_suggest_best(&sg) == NULL, "suggest: a key that is no name gets nothing");
		char long_name[200];
		memset(long_name, 'a', sizeof long_name - 1);
		long_name[sizeof long_name - 1] = '\0';
		eha_suggest_init(&sg, "aaaa");
		eha_suggest_add(&sg, long_name);
		tap_ok(eha_suggest_best(&sg) == NULL && eha_edit_distance(long_name, "aaaa") == 64,
		       "suggest: a 199-character candidate is skipped, its distance capped at 64");
	}
	return tap_done();
}
