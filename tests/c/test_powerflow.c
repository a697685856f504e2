/*
** test_powerflow.c -- the study-layer models behind the Power and Operating
** points screens (src/study/powerflow.[ch], src/study/envelope.[ch]),
** without a terminal.
**
** Power flow: a real run of the DC-motor EHA-SM (the actuator of
** test_hydrostatic.c, sized for Frischemeier's 102 kN / 3.9 kW example)
** extending against an external load, grouped into the chain's stages:
** every stage passes on what it received minus its losses and stored power,
** the percentages of the input add up to 100 % within the balance residual,
** averages are E/t, and a ledger term no table knows lands in "other".
**
** Envelope, each from a built actuator (the EHA-SM with the motor swapped):
** hand-computed points of the DC voltage line and peak torque, the Kloss
** curve at s_k (= M_k), s = 0 (= 0), s_k/2 and -s_k, a normalised induction
** curve, the PMSM envelope against the figures derived in
** src/model/motor_pmsm.h, a speed source, the OP mapping T = D F/A,
** w = A v/D through the actuator's own pump and cylinder, and the
** architectures without a motor.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study/envelope.h"
#include "study/run.h"
#include "system/hydrostatic.h"
#include "study/powerflow.h"
#include "fixture_sm.h"
#include "tap.h"

#define PI 3.14159265358979323846


/* the P_ channel of a term at sample k, straight from the result */
static double raw(const eha_result *r, const char *prefix, const char *name, int k)
{
	char buf[96];
	snprintf(buf, sizeof buf, "%s%s", prefix, name);
	int c = eha_result_find(r->cls, buf);
	return c < 0 ? NAN : eha_result_series(r, c)[k];
}

/*
** The EHA-SM of fixture_sm.h with the motor the caller put in (its kind and
** its parameters), and the pump and cylinder the Operating points figures
** use (D = 4.37e-7 m^3/rad, A = 4.928e-3 m^2), built the way eha.actuator
** builds one: the motor's parameters checked by its kind's table (which
** also derives, e.g., an induction motor's w_syn), the architecture and
** output gain its input needs, then eha_hydrostatic_init.
*/
static int build(eha_hydrostatic *a, eha_err *err)
{
	/* every member of the motor union is at its address */
	if (eha_params_check(a->motor_kind, &a->lag2, err) < 0)
		return -1;
	a->plin.displacement = 4.37e-7;
	a->rod.cyl.area = a->rod.cyl.area_b = 4.928e-3;
	const eha_motor_ops *mo = a->motor_kind->ops;
	if (mo->input == EHA_MOTOR_FIXED) {
		/* a motor on its own curve turns a servopump at its speed (vpfs) */
		a->arch = EHA_ARCH_VPFS;
		a->pump_kind = &eha_pump_servo_desc;
		a->plin.wn = 100;
		a->plin.zeta = 0.7;
		a->plin.stroke_time = 0.05;
		a->ctrl.voltage_gain = NAN;
		a->ctrl.displacement_gain = 100;
	} else if (mo->input == EHA_MOTOR_SPEED) {
		a->ctrl.voltage_gain = NAN;
		a->ctrl.speed_gain = 1e4;
	}
	return eha_hydrostatic_init(a, err);
}

/* an architecture with a cylinder and neither motor nor pump (a cva that exposes its parts) */
static const eha_cylinder lone_cylinder = { .area = 1e-3, .area_b = 1e-3 };
static const void *cylinder_only(const eha_system *s, const char *slot, const eha_component_desc **kind)
{
	if (strcmp(slot, "cylinder") == 0) {
		*kind = &eha_cylinder_desc;
		return &lone_cylinder;
	}
	*kind = NULL;
	return NULL;
}

/* a motor kind whose operations have no envelope (none of torque_range .. describe) */
static const eha_motor_ops odd_ops = { .input = EHA_MOTOR_VOLTAGE };
static const eha_component_desc odd_kind = { .name = "motor.odd", .family = "motor", .doc = "no envelope",
	                                     .ops = &odd_ops };
static const eha_motor_dc odd_params;
static const void *odd_motor(const eha_system *s, const char *slot, const eha_component_desc **kind)
{
	if (strcmp(slot, "motor") == 0) {
		*kind = &odd_kind;
		return &odd_params;
	}
	*kind = NULL;
	return NULL;
}

static int find_term(const eha_powerflow *pf, const char *name)
{
	for (int i = 0; i < pf->nterm; i++)
		if (strcmp(pf->term[i].name, name) == 0)
			return i;
	return -1;
}

static void check_chain(const eha_powerflow *pf, int m, const char *what)
{
	/* each stage: out = in - loss - stored, in = previous out + entering */
	double flow = 0.0, worst = 0.0, entered = 0.0, left = 0.0;
	for (int s = 0; s < EHA_PF_OUTPUT; s++) {
		const eha_pf_stage *st = &pf->stage[s];
		worst = fmax(worst, fabs(st->in[m] - (flow + st->entering[m])));
		worst = fmax(worst, fabs(st->out[m] - (st->in[m] - st->loss[m] - st->stored[m])));
		entered += st->entering[m];
		left += st->loss[m] + st->stored[m];
		flow = st->out[m];
	}
	tap_ok(worst <= 1e-9 * fabs(pf->input[m]), "%s: every stage passes on in - loss - stored (worst %.2e W)", what, worst);
	/* what reaches the output is the input minus everything that left on the way */
	tap_near(pf->stage[EHA_PF_OUTPUT].in[m], entered - left, 1e-9 * fabs(pf->input[m]),
	         "chain: the output stage receives the input minus every loss and stored power (W)");
	tap_near(pf->stage[EHA_PF_OUTPUT].in[m] - pf->stage[EHA_PF_OUTPUT].out[m], pf->residual[m],
	         1e-9 * fabs(pf->input[m]), "chain: arriving minus leaving at the output is the residual (W)");
	/* the percentages of everything that leaves, plus the residual, are the whole input */
	double sum = 0.0;
	for (int i = 0; i < pf->nterm; i++)
		if (pf->term[i].kind != EHA_PW_INPUT)
			sum += pf->term[i].pct[m];
	tap_near(sum + pf->residual_pct[m], 100.0, 1e-9, "chain: % of output, losses and stored plus the residual = 100 %");
	/* within the residual of the chain, or of the run's balance (closed-form stored energies) */
	double tol = fmax(fabs(pf->residual_pct[m]), 100.0 * fabs(pf->balance.relative)) + 1e-9;
	tap_near(sum, 100.0, tol, "chain: % of output, losses and stored = 100 % within the balance residual");
}

int main(void)
{
	/* ---------------------------------------------------------- the stages */
	tap_ok(strcmp(eha_pf_stage_name(EHA_PF_LINES), "lines and valves") == 0 &&
	       strcmp(eha_pf_stage_name(EHA_PF_OTHER), "other") == 0 && strcmp(eha_pf_stage_name(99), "?") == 0,
	       "stage names: 'lines and valves', 'other', '?' out of range");

	/* ------------------------------------------ a real run of the EHA-SM */
	eha_hydrostatic a;
	eha_err err;
	make_sm(&a);
	int init = eha_hydrostatic_init(&a, &err);
	tap_ok(init == 0, "fpvs/dc built (%s)", init == 0 ? "ok" : err.msg);
	a.base.command = (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = 0, .y1 = 0.01 };
	a.base.load = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = 20e3 };
	a.base.has_load = 1;
	eha_run_opts o = { .duration = 0.3, .dt_out = 1e-3, .rtol = 1e-7 };
	eha_result r;
	memset(&r, 0, sizeof r);
	r.cap = eha_run_samples(&o);
	r.data = malloc(sizeof(double) * (size_t)r.cap * (size_t)eha_result_channels(a.base.cls));
	int rc = eha_run(&a.base, &o, &r, &err);
	tap_ok(rc == 0, "fpvs/dc: 10 mm step against 20 kN simulated (%s)", rc == 0 ? "ok" : err.msg);

	eha_powerflow pf;
	/* computed before the check: the arguments of tap_ok are evaluated in
	   no set order, and pf.k read before the call was uninitialised (valgrind) */
	int pfc = eha_powerflow_compute(&pf, &r, NAN);
	tap_ok(pfc == 0 && pf.k == r.n - 1, "compute at the end: the last sample (%d)", pf.k);
	tap_ok(pf.nterm == r.cls->npower, "every ledger term is there (%d)", pf.nterm);
	int nin = 0;
	for (int s = 0; s < EHA_PF_NSTAGES; s++)
		nin += pf.stage[s].nterm;
	tap_ok(nin == pf.nterm && pf.stage[EHA_PF_OTHER].nterm == 0, "each term in one stage, none in other");
	int ic = find_term(&pf, "motor_copper"), il = find_term(&pf, "pump_leakage"), io = find_term(&pf, "load");
	tap_ok(ic >= 0 && il >= 0 && io >= 0 && pf.term[ic].stage == EHA_PF_MOTOR && pf.term[il].stage == EHA_PF_PUMP &&
	       pf.term[io].stage == EHA_PF_OUTPUT, "motor_copper, pump_leakage, load found in their stages");
	/* the stages the architecture gave its terms (the ledger's own, system.h) */
	static const struct { const char *name; int stage; } want[] = {
		{ "electrical", EHA_PF_DRIVE }, { "power_stage", EHA_PF_DRIVE }, { "motor_copper", EHA_PF_MOTOR },
		{ "rotor_kinetic", EHA_PF_MOTOR }, { "inductance", EHA_PF_MOTOR }, { "pump_leakage", EHA_PF_PUMP },
		{ "pump_friction", EHA_PF_PUMP }, { "check_valves", EHA_PF_LINES }, { "relief_valves", EHA_PF_LINES },
		{ "friction", EHA_PF_CYLINDER }, { "hydraulic", EHA_PF_CYLINDER }, { "gas", EHA_PF_CYLINDER },
		{ "kinetic", EHA_PF_CYLINDER }, { "load", EHA_PF_OUTPUT },
	};
	int wrong = 0;
	for (size_t w = 0; w < sizeof want / sizeof want[0]; w++) {
		int k = find_term(&pf, want[w].name);
		if (k < 0 || pf.term[k].stage != want[w].stage) {
			wrong++;
			tap_ok(0, "stage of %s: %d, want %d", want[w].name, k < 0 ? -1 : pf.term[k].stage, want[w].stage);
		}
	}
	tap_ok(wrong == 0, "each of %d terms in the stage the chain needs (drive .. output)", (int)(sizeof want / sizeof want[0]));

	/* averaged over the run: E / t and the result's balance */
	double tend = eha_result_series(&r, 0)[r.n - 1];
	tap_near(pf.t, tend, 0.0, "compute at the end: t is the last sample's (s)");
	tap_rel(pf.term[ic].w[EHA_PF_AVG], raw(&r, "E_", "motor_copper", r.n - 1) / tend, 1e-12,
	        "average motor_copper = E_motor_copper / t (W)");
	tap_rel(pf.input[EHA_PF_AVG], r.balance.input / tend, 1e-9, "average input = balance input / t (W)");
	tap_rel(pf.output[EHA_PF_AVG], r.balance.output / tend, 1e-9, "average output = balance output / t (W)");
	tap_ok(fabs(pf.residual_pct[EHA_PF_AVG]) < 0.5, "average residual %.3g %% of the input (< 0.5 %%)",
	       pf.residual_pct[EHA_PF_AVG]);
	tap_ok(pf.output[EHA_PF_AVG] > 0.1 * pf.input[EHA_PF_AVG], "the load takes a real share: %.0f of %.0f W",
	       pf.output[EHA_PF_AVG], pf.input[EHA_PF_AVG]);
	check_chain(&pf, EHA_PF_AVG, "average over [0, 0.3 s]");
	tap_rel(pf.term[io].pct[EHA_PF_AVG], 100.0 * r.energy[io] / r.balance.input, 1e-9,
	        "average load % = E_load / E_input");

	/* instantaneous, mid-run while the rod moves: the sample nearest 0.0504 s */
	eha_powerflow_compute(&pf, &r, 0.0504);
	int k = pf.k;
	tap_near(pf.t, 0.050, 1e-9, "compute at 0.0504 s: the nearest sample, 0.050 s");
	tap_rel(pf.term[ic].w[EHA_PF_INST], raw(&r, "P_", "motor_copper", k), 1e-15, "instantaneous motor_copper = P_motor_copper (W)");
	tap_rel(pf.term[il].w[EHA_PF_INST], raw(&r, "P_", "pump_leakage", k), 1e-15, "instantaneous pump_leakage = P_pump_leakage (W)");
	tap_rel(pf.term[ic].w[EHA_PF_AVG], raw(&r, "E_", "motor_copper", k) / pf.t, 1e-12,
	        "average at 0.05 s = E_motor_copper(0.05 s) / 0.05 s (W)");
	tap_rel(pf.stage[EHA_PF_DRIVE].entering[EHA_PF_INST], raw(&r, "P_", "electrical", k), 1e-15,
	        "the electrical input enters at the drive (W)");
	tap_rel(pf.stage[EHA_PF_OUTPUT].out[EHA_PF_INST], raw(&r, "P_", "load", k), 1e-15, "what leaves the output stage is P_load (W)");
	tap_ok(pf.stage[EHA_PF_DRIVE].out[EHA_PF_INST] < pf.stage[EHA_PF_DRIVE].in[EHA_PF_INST] &&
	       pf.stage[EHA_PF_MOTOR].out[EHA_PF_INST] < pf.stage[EHA_PF_MOTOR].in[EHA_PF_INST],
	       "power decreases through drive (%.0f -> %.0f W) and motor (-> %.0f W)",
	       pf.stage[EHA_PF_DRIVE].in[EHA_PF_INST], pf.stage[EHA_PF_DRIVE].out[EHA_PF_INST],
	       pf.stage[EHA_PF_MOTOR].out[EHA_PF_INST]);
	check_chain(&pf, EHA_PF_INST, "instantaneous at 0.05 s");
	/* the instantaneous residual is the ledger's own, from the P_ channels by kind */
	double res = 0.0;
	for (int i = 0; i < r.cls->npower; i++) {
		double w = raw(&r, "P_", r.cls->power[i].name, k);
		res += r.cls->power[i].kind == EHA_PW_INPUT ? w : -w;
	}
	tap_near(pf.residual[EHA_PF_INST], res, 1e-9 * fabs(pf.input[EHA_PF_INST]), "instantaneous residual from the channels (W)");
	tap_ok(fabs(pf.residual_pct[EHA_PF_INST]) < 1.0, "instantaneous residual %.3g %% of the input", pf.residual_pct[EHA_PF_INST]);

	/* the sample search */
	tap_ok(eha_pf_sample(&r, -1.0) == 0 && eha_pf_sample(&r, 1e9) == r.n - 1 && eha_pf_sample(&r, 0.1004) == 100 &&
	       eha_pf_sample(&r, 0.1006) == 101, "sample: clamped at both ends, nearest inside");
	/* no samples: named, NAN, -1 */
	int n_saved = r.n;
	r.n = 0;
	tap_ok(eha_powerflow_compute(&pf, &r, NAN) == -1 && pf.k == -1 && isnan(pf.input[EHA_PF_INST]) && pf.nterm > 0,
	       "no samples yet: -1, terms named, values NAN");
	r.n = n_saved;
	free(r.data);

	/* ------------------- a term of no stage lands in "other" and counts */
	static const eha_power_term fake_terms[] = {
		{ "electrical", EHA_PW_INPUT, EHA_STAGE_DRIVE, "" },
		{ "motor_copper", EHA_PW_LOSS, EHA_STAGE_MOTOR, "" },
		{ "flux_capacitor", EHA_PW_LOSS, EHA_STAGE_OTHER, "" },
		{ "warp_core", EHA_PW_STORED, EHA_STAGE_OTHER, "" },
		{ "load", EHA_PW_OUTPUT, EHA_STAGE_OUTPUT, "" },
	};
	eha_system_class fake = { .architecture = "test", .noutputs = 0, .npower = 5, .power = fake_terms };
	int nch = eha_result_channels(&fake);
	tap_ok(nch == 11, "fake class: t, 5 P_, 5 E_ channels (%d)", nch);
	double data[11 * 2];
	eha_result fr = { .cls = &fake, .nch = nch, .cap = 2, .n = 2, .data = data };
	/* t = 0, 2 s; P: 100 in, 10 copper, 20 flux, 5 stored, 60 out (5 W residual); E at 2 s: 2x half of that */
	const double P[5] = { 100, 10, 20, 5, 60 }, E[5] = { 100, 10, 20, 5, 60 };
	data[0 * 2 + 0] = 0.0;
	data[0 * 2 + 1] = 2.0;
	for (int i = 0; i < 5; i++) {
		data[(1 + i) * 2 + 0] = data[(1 + i) * 2 + 1] = P[i];
		data[(6 + i) * 2 + 0] = 0.0;
		data[(6 + i) * 2 + 1] = E[i];
	}
	fr.balance = (eha_balance){ 100, 60, 30, 5, 5, 0.05 };
	eha_powerflow_compute(&pf, &fr, NAN);
	int iflux = find_term(&pf, "flux_capacitor"), iwarp = find_term(&pf, "warp_core");
	tap_ok(iflux >= 0 && pf.term[iflux].stage == EHA_PF_OTHER && pf.term[iwarp].stage == EHA_PF_OTHER &&
	       pf.stage[EHA_PF_OTHER].nterm == 2, "unknown terms flux_capacitor and warp_core in other");
	tap_near(pf.stage[EHA_PF_OTHER].in[EHA_PF_INST], 90.0, 1e-12, "other receives 100 - 10 W (W)");
	tap_near(pf.stage[EHA_PF_OTHER].out[EHA_PF_INST], 65.0, 1e-12, "other passes on 90 - 20 - 5 W (W)");
	tap_near(pf.residual[EHA_PF_INST], 5.0, 1e-12, "residual 100 - 60 - 30 - 5 W (W)");
	tap_near(pf.term[iflux].pct[EHA_PF_INST], 20.0, 1e-12, "flux_capacitor: 20 % of the input");
	tap_near(pf.term[iflux].w[EHA_PF_AVG], 10.0, 1e-12, "flux_capacitor average: 20 J / 2 s (W)");
	tap_near(pf.stage[EHA_PF_OUTPUT].in[EHA_PF_AVG], 32.5, 1e-12, "average: the output receives 50 - 5 - 10 - 2.5 W (W)");
	check_chain(&pf, EHA_PF_INST, "fake ledger");
	tap_near(pf.balance.residual, 5.0, 0.0, "the result's balance is copied (J)");
	/* t = 0 alone: no average */
	eha_powerflow_compute(&pf, &fr, 0.0);
	tap_ok(pf.k == 0 && isnan(pf.term[iflux].w[EHA_PF_AVG]) && pf.term[iflux].w[EHA_PF_INST] == 20.0,
	       "at t = 0: instantaneous only, the average is NAN");
	/* no input: percentages NAN */
	data[1 * 2 + 1] = 0.0;
	eha_powerflow_compute(&pf, &fr, NAN);
	tap_ok(isnan(pf.term[iflux].pct[EHA_PF_INST]), "no input: percentages NAN");

	/* ---------------------------------------------------------- envelope */
	eha_hydrostatic act;
	eha_envelope env;
	eha_motor_dc dc = { .k_m = 0.22, .resistance = 0.08, .inductance = 4e-4, .inertia = 3e-4, .viscous = 1e-5,
	                    .friction = 0.02, .breakaway = 0.04, .t_pwm = 1e-4, .u_max = 270, .i_max = 60, .eta_pwm = 0.97 };
	make_sm(&act);
	act.dc = dc;
	rc = build(&act, &err);
	tap_ok(rc == 0 && eha_envelope_from_system(&env, &act.base, &err) == 0 && env.shape == EHA_ENV_LIMITS &&
	       strcmp(env.kind, "motor.dc") == 0 && !env.continuous,
	       "envelope: the EHA-SM's DC motor from the built actuator (no continuous rating)");
	double lo, hi;
	tap_near(eha_envelope_peak_torque(&env), 13.2, 1e-12, "dc: peak torque k_m i_max = 0.22 x 60 (N m)");
	eha_envelope_torque_range(&env, 0.0, &lo, &hi);
	tap_ok(hi == 13.2 * 1.0 && lo == -hi, "dc: at standstill +-13.2 N m (the current, not the 742.5 N m voltage line): %g %g", lo, hi);
	eha_envelope_torque_range(&env, 1220.0, &lo, &hi);
	tap_near(hi, 4.4, 1e-9, "dc: at 1220 rad/s the voltage line limits: 0.22 (270 - 268.4) / 0.08 = 4.4 N m");
	tap_near(lo, -13.2, 1e-12, "dc: braking at 1220 rad/s: the current limit (N m)");
	tap_near(eha_envelope_speed_max(&env), 270 / 0.22, 1e-9, "dc: no-load speed u_max / k_m (rad/s)");
	tap_ok(eha_envelope_torque_range(&env, 1300.0, &lo, &hi) == 1, "dc: 1300 rad/s is beyond the no-load speed");
	char desc[200];
	tap_contains(eha_envelope_describe(&env, desc, sizeof desc), "voltage limit 270 V", "describe: the DC limits");
	/* the pump and the cylinder of the same actuator, for the OP mapping */
	tap_ok(env.displacement == 4.37e-7 && env.area == 4.928e-3, "from the actuator: displacement and area");
	double T, w;
	eha_envelope_op_motor(&env, 102e3, 0.0, &T, &w);
	tap_near(T, 4.37e-7 * 102e3 / 4.928e-3, 1e-12, "OP0 102 kN at the shaft: D F / A = 9.045 N m");
	tap_near(w, 0.0, 0.0, "OP0 at standstill");
	eha_envelope_op_motor(&env, 48.75e3, 0.080, &T, &w);
	tap_near(w, 4.928e-3 * 0.080 / 4.37e-7, 1e-9, "OP1 80 mm/s at the shaft: A v / D = 902 rad/s");
	eha_envelope_torque_range(&env, w, &lo, &hi);
	tap_ok(T < hi, "OP1 (%.2f N m at %.0f rpm) inside the peak envelope (%.2f N m)", T, w * 60 / (2 * PI), hi);
	/* the envelope reads the actuator's own parameters, not a copy (envelope.h: its lifetime is the actuator's) */
	act.dc.i_max = 50;
	tap_near(eha_envelope_peak_torque(&env), 11.0, 1e-12, "the actuator's parameters, not a copy: i_max 50 A gives 11 N m");

	make_sm(&act);
	act.dc = dc;
	act.dc.i_max = NAN;
	rc = build(&act, &err);
	tap_ok(rc == 0 && eha_envelope_from_system(&env, &act.base, &err) == 0, "dc without i_max built (%s)",
	       rc == 0 ? "ok" : err.msg);
	eha_envelope_torque_range(&env, 1200.0, &lo, &hi);
	tap_near(hi, 0.22 * (270 - 264) / 0.08, 1e-9, "dc: voltage line at 1200 rad/s: 0.22 (270 - 264) / 0.08 = 16.5 N m");
	eha_envelope_torque_range(&env, 1000.0, &lo, &hi);
	tap_near(hi, 0.22 * (270 - 220) / 0.08, 1e-9, "dc without i_max: the voltage line alone at 1000 rad/s (137.5 N m)");
	tap_contains(eha_envelope_describe(&env, desc, sizeof desc), "no current limit", "describe: no current limit");

	/* a motor failing its check is never built, so it has no envelope */
	make_sm(&act);
	act.dc = dc;
	act.dc.k_m = -1;
	rc = build(&act, &err);
	tap_ok(rc == -1 && strstr(err.msg, "k_m") != NULL, "a motor failing its check: not built, no envelope (%s)", err.msg);

	/* induction, Kloss: the curve at slip s is at w = w_syn (1 - s) */
	eha_motor_induction im;
	eha_params_defaults(&eha_motor_induction_desc, &im);
	im.sync_speed = 2 * PI * 50;
	im.breakdown_torque = 50;
	im.breakdown_slip = 0.2;
	im.inertia = 0.01;
	im.curve = (eha_table1){ 0, NULL, NULL };
	make_sm(&act);
	act.motor_kind = &eha_motor_induction_desc;
	act.im = im;
	rc = build(&act, &err);
	tap_ok(rc == 0 && eha_envelope_from_system(&env, &act.base, &err) == 0 && env.shape == EHA_ENV_CURVE,
	       "envelope: an induction motor on Kloss, vpfs (%s)", rc == 0 ? "ok" : err.msg);
	tap_ok(env.displacement == 4.37e-7, "a servopump: its largest displacement D_max");
	double wsyn = 2 * PI * 50;
	eha_envelope_torque_range(&env, wsyn * (1 - 0.2), &lo, &hi);
	tap_near(hi, 50.0, 1e-12, "Kloss: M(s_k) = M_k (N m)");
	tap_ok(lo == hi, "induction: one torque per speed, the stationary curve (lo = hi)");
	eha_envelope_torque_range(&env, wsyn, &lo, &hi);
	tap_near(hi, 0.0, 0.0, "Kloss: M(0) = 0");
	eha_envelope_torque_range(&env, wsyn * (1 - 0.1), &lo, &hi);
	tap_near(hi, 40.0, 1e-12, "Kloss: M(s_k/2) = 2 M_k 0.02/0.05 = 40 N m");
	eha_envelope_torque_range(&env, wsyn * (1 + 0.2), &lo, &hi);
	tap_near(hi, -50.0, 1e-12, "Kloss: generating, M(-s_k) = -M_k");
	/* the same two points as the induction motor's, at its own speeds */
	eha_envelope_torque_range(&env, 2 * PI * 50 * 0.8, &lo, &hi);
	tap_near(hi, 50.0, 1e-9, "induction: the curve at s = s_k is M_k (N m)");
	eha_envelope_torque_range(&env, 2 * PI * 50, &lo, &hi);
	tap_near(hi, 0.0, 1e-12, "induction: the curve at synchronous speed is 0");
	tap_near(eha_envelope_peak_torque(&env), 50.0, 1e-12, "induction: peak = M_k (N m)");
	tap_near(eha_envelope_speed_max(&env), wsyn, 1e-12, "induction: the largest speed is w_syn (rad/s)");
	tap_contains(eha_envelope_describe(&env, desc, sizeof desc), "Kloss curve", "describe: the Kloss curve");

	/* induction with the script's normalised curve, in the actuator's memory */
	static const double curve_n[4] = { 0, 0.5, 0.9, 1 }, curve_m[4] = { 0.5, 0.8, 1, 0 };
	eha_params_defaults(&eha_motor_induction_desc, &im);
	im.sync_speed = 314.159;
	im.breakdown_torque = 40;
	im.breakdown_slip = 0.3;
	im.inertia = 0.01;
	im.curve = (eha_table1){ 4, curve_n, curve_m };
	make_sm(&act);
	act.motor_kind = &eha_motor_induction_desc;
	act.im = im;
	rc = build(&act, &err);
	tap_ok(rc == 0 && eha_envelope_from_system(&env, &act.base, &err) == 0 && env.shape == EHA_ENV_CURVE,
	       "envelope: induction with its curve (%s)", rc == 0 ? "ok" : err.msg);
	tap_contains(eha_envelope_describe(&env, desc, sizeof desc), "stationary curve", "describe: the script's curve");
	eha_envelope_torque_range(&env, 0.5 * 314.159, &lo, &hi);
	tap_near(hi, 0.8 * 40, 1e-9, "induction curve: M(n_syn/2) = 0.8 M_k (N m)");

	eha_motor_pmsm pm;
	eha_params_defaults(&eha_motor_pmsm_desc, &pm);
	pm.pole_pairs = 4;
	pm.resistance = 0.53;
	pm.l_d = pm.l_q = 2.9e-3;
	pm.psi_f = 0.060621;
	pm.inertia = 3.3e-4;
	pm.u_dc = 323.3;
	pm.iron_mass = 2.24;
	pm.i_max = NAN;
	pm.voltage_limit = 0;
	make_sm(&act);
	act.motor_kind = &eha_motor_pmsm_desc;
	act.pmsm = pm;
	rc = build(&act, &err);
	tap_ok(rc == 0 && eha_envelope_from_system(&env, &act.base, &err) == 0 && env.shape == EHA_ENV_LIMITS,
	       "envelope: Yang's PMSM (%s)", rc == 0 ? "ok" : err.msg);
	tap_near(eha_envelope_peak_torque(&env), 10.0, 1e-9, "pmsm: without i_max the 10 N m nominal current (N m)");
	eha_envelope_torque_range(&env, 1000 * 2 * PI / 60, &lo, &hi);
	tap_near(hi, 10.0, 1e-9, "pmsm: 10 N m at 1000 rpm (current-limited)");
	eha_envelope_torque_range(&env, 6000 * 2 * PI / 60, &lo, &hi);
	tap_rel(hi, 4.85, 0.01, "pmsm: 4.85 N m at 6000 rpm, the voltage limit (motor_pmsm.h), even with voltage_limit = 0");
	tap_rel(eha_envelope_speed_max(&env) * 60 / (2 * PI), 7350, 0.002, "pmsm: no-load speed 7350 rpm");

	make_sm(&act);
	act.motor_kind = &eha_motor_lag2_desc;
	act.lag2 = (eha_motor_lag2){ .wn = 20, .zeta = 1, .speed_max = 300 };
	rc = build(&act, &err);
	tap_ok(rc == 0 && eha_envelope_from_system(&env, &act.base, &err) == 0 && env.shape == EHA_ENV_SPEED,
	       "envelope: a speed source (lag2) (%s)", rc == 0 ? "ok" : err.msg);
	tap_ok(eha_envelope_torque_range(&env, 200, &lo, &hi) == 0 && isinf(hi) && eha_envelope_torque_range(&env, 301, &lo, &hi) == 1 &&
	       isnan(eha_envelope_peak_torque(&env)) && eha_envelope_speed_max(&env) == 300,
	       "lag2: torque unlimited inside +-speed_max, nothing beyond, no peak");

	/* no motor: an architecture that exposes no components (the cva today), and one
	   with a cylinder but no motor or pump (the cva once it exposes its parts) */
	eha_system_class no_parts = { .architecture = "cva" };
	eha_system sys_none = { .cls = &no_parts };
	rc = eha_envelope_from_system(&env, &sys_none, &err);
	tap_ok(rc == -1 && env.shape == EHA_ENV_NONE && isnan(env.area) && isnan(env.displacement) &&
	       eha_envelope_op_motor(&env, 1e3, 0.1, &T, &w) == -1 && isnan(T),
	       "no component operation: -1, no motor, no OP mapping (%s)", err.msg);
	eha_system_class cyl_only = { .architecture = "cva", .component = cylinder_only };
	eha_system sys_cyl = { .cls = &cyl_only };
	rc = eha_envelope_from_system(&env, &sys_cyl, &err);
	tap_ok(rc == -1 && env.shape == EHA_ENV_NONE && env.area == 1e-3 && isnan(env.displacement) &&
	       eha_envelope_op_motor(&env, 1e3, 0.1, &T, &w) == -1, "a cva has no motor: -1, no OP mapping (%s)", err.msg);
	tap_contains(eha_envelope_describe(&env, desc, sizeof desc), "no motor", "describe: no motor");
	tap_ok(isnan(eha_envelope_peak_torque(&env)) && isnan(eha_envelope_speed_max(&env)) &&
	       eha_envelope_torque_range(&env, 0.0, &lo, &hi) == -1 && isnan(lo) && isnan(hi),
	       "no motor: no peak, no speed, no torque range");
	rc = eha_envelope_from_system(&env, NULL, &err);
	tap_ok(rc == -1 && env.shape == EHA_ENV_NONE, "no actuator: -1 (%s)", err.msg);

	/* a motor kind without the envelope operations: its name, and why not */
	eha_system_class odd = { .architecture = "test", .component = odd_motor };
	eha_system sys_odd = { .cls = &odd };
	rc = eha_envelope_from_system(&env, &sys_odd, &err);
	tap_ok(rc == -1 && env.shape == EHA_ENV_NONE && strcmp(env.kind, "motor.odd") == 0 && strstr(err.msg, "motor.odd"),
	       "a motor kind without envelope operations: -1 (%s)", err.msg);
	tap_contains(eha_envelope_describe(&env, desc, sizeof desc), "no motor: motor.odd", "describe: names the kind");
	return tap_done();
}
