/*
** test_cva.c -- the valve-controlled actuator (system/cva.h) against
** hand-derived values: the orifice law at a steady opening, the pipeline
** loss, the no-load velocity of an open-loop valve step, a closed-loop step,
** the energy balance of every supply with both valve models, load holding
** through leakage, and the combinations eha_cva_init refuses.
**
** Parameters are Yang 2024 Table 1 (the CVA model) unless marked "chosen":
**   pressure line d_p1 = 10 mm, l_p1 = 10 m, 6 elbows (xi_1 = 0.14),
**     4 adaptors d_a1 = 6 mm (xi_2 = 0.42, xi_3 = 3.16), 1 filter
**   return line d_p2 = 16 mm, l_p2 = 10 m, d_a2 = 9.6 mm; Table 1 gives no
**     counts for it: chosen the same as the pressure side
**   servo valve K_q = 8 L/min/mm, K_v = 0.5 mm/V, leakage 0.5 L/min at
**     100 bar, nominal flow 24 L/min at 70 bar
**   cylinder A_p = 0.00377 m^2 (Table 10: 80 mm piston, 40 mm rod, so
**     symmetric), V_t = 5.28e-4 m^3, C_ip = 4e-14 m^3/(s Pa), C_ep = 0,
**     stroke +-60 mm
**   beta_e = 1.6e9 Pa, rho = 840 kg/m^3, nu = 13.928 mm^2/s at 40 degC
**     (the default viscosity table, Yang Table 22, gives it), m_t = 7.2 kg
**   supply 28 MPa (Yang section 2.1)
** Chosen:
**   spool stroke 6 mm: the orifice valve rated 24 L/min at 70 bar has at a
**     28 MPa drop the no-load gain 24 L/min * sqrt(280/70) / x_max, which is
**     Table 1's K_q = 8 L/min/mm for x_max = 6 mm; so both valve models
**     agree at no load
**   filter drop 1 bar at 24 L/min (a typical high-pressure element at its
**     rated flow; Yang gives no filter law)
**   reservoir 0.35 MPa (Yang's P_0 is not given; a bootstrap reservoir of an
**     aircraft system holds 3-5 bar)
**   viscous seal friction 4000 N s/m (200 N at 50 mm/s, 0.2 % of the
**     100 kN rating): it gives the hydraulic resonance (w_h = 4890 rad/s)
**     a damping ratio of about 0.06, which Yang's K_c alone (~1e-5) does
**     not; without it a P loop is unstable at any useful gain (K < 2 xi_h w_h)
**   port volume 1 cm^3: a 6 mm (NG6, Table 10) passage 35 mm long
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study/run.h"
#include "system/cva.h"
#include "tap.h"

#define PI 3.14159265358979323846
#define LPM (1e-3 / 60.0)

static const double AREA = 0.00377, BETA = 1.6e9, RHO = 840.0, MASS = 7.2, NU40 = 13.928e-6;
static const double PSUP = 28e6, PRES = 0.35e6, XMAX = 6e-3, KV = 0.5e-3, KQ = 8 * LPM / 1e-3;
static const double QR = 24 * LPM, DPR = 7e6, QLEAK = 0.5 * LPM, DPLEAK = 10e6, B_VISC = 4000.0;

static void make_line(eha_line *l, double d, double da)
{
	eha_params_defaults(&eha_line_desc, l);
	l->length = 10.0;
	l->diameter = d;
	l->n_elbows = 6;
	l->n_adaptors = 4;
	l->adaptor_diameter = da;
	l->n_filters = 1;
	l->filter_dp = 1e5;
	l->filter_flow = 24 * LPM;
}

/* the kinds' records (model/registry.h) */
#define SUP_CONST (&eha_supply_constant_desc)
#define SUP_COMP (&eha_supply_compensated_desc)
#define SUP_RELIEF (&eha_supply_relief_desc)
#define VALVE_LIN (&eha_servovalve_linear_desc)
#define VALVE_ORF (&eha_servovalve_orifice_desc)

static void make_cva(eha_cva *a, const eha_component_desc *sup, const eha_component_desc *valve)
{
	memset(a, 0, sizeof *a);
	eha_params_defaults(&eha_fluid_desc, &a->fluid);
	a->fluid.bulk_modulus = BETA;
	a->fluid.density = RHO;
	eha_viscosity_init(&a->viscosity);          /* 40 degC, Yang Table 22 */
	/* the supply and the valve share their slots' unions: fill the chosen kind only */
	a->supply_kind = sup;
	if (sup == SUP_CONST) {
		a->sup_const.pressure = PSUP;
	} else if (sup == SUP_COMP) {
		eha_params_defaults(&eha_supply_compensated_desc, &a->sup_comp);
		a->sup_comp.p_set = PSUP;
		a->sup_comp.dp_droop = 0.05 * PSUP;
		a->sup_comp.q_max = 30 * LPM;               /* chosen: above the valve's 24 L/min */
	} else if (sup == SUP_RELIEF) {
		eha_params_defaults(&eha_supply_relief_desc, &a->sup_relief);
		a->sup_relief.pump_flow = 20 * LPM;         /* chosen */
		a->sup_relief.volume = 1e-3;                /* chosen: 1 L manifold */
		a->sup_relief.relief.p_open = PSUP;
		a->sup_relief.relief.q_nom = 20 * LPM;
		a->sup_relief.relief.p_override = 0.1 * PSUP;
	}
	a->res.pressure = PRES;
	make_line(&a->pressure_line, 10e-3, 6e-3);
	make_line(&a->return_line, 16e-3, 9.6e-3);
	a->valve_kind = valve;
	if (valve == VALVE_LIN) {
		eha_params_defaults(&eha_servovalve_linear_desc, &a->sv_lin);
		a->sv_lin.spool.command_gain = KV;
		a->sv_lin.spool.stroke = XMAX;
		a->sv_lin.flow_gain = KQ;
		a->sv_lin.leak_flow = QLEAK;
	} else if (valve == VALVE_ORF) {
		eha_params_defaults(&eha_servovalve_orifice_desc, &a->sv_orf);
		a->sv_orf.spool.command_gain = KV;
		a->sv_orf.spool.stroke = XMAX;
		a->sv_orf.rated_flow = QR;
		a->sv_orf.leak_flow = QLEAK;
	}
	a->port_volume = 1e-6;
	double dead = 0.5 * (5.28e-4 - AREA * 0.12);  /* V_t less the swept volume, per chamber */
	a->rod.cyl = (eha_cylinder){ .area = AREA, .area_b = AREA, .stroke = 0.12, .x_min = -0.06, .x_max = 0.06,
	                             .dead_volume = dead, .line_volume = 0.0, .leakage = 4e-14,
	                             .stop_stiffness = 1e9, .stop_damping = 1e5 };
	a->rod.friction_kind = &eha_coulomb_desc;
	a->rod.dry = (eha_dry_friction){ .coulomb = 0, .breakaway = 0, .viscous = B_VISC };
	a->rod.load = (eha_load){ .mass = MASS };
	/* P control, loop gain K_vg K_v K_q / A = 20 1/s */
	a->ctrl = (eha_pid){ .kp = 1, .flow_gain = NAN, .speed_gain = NAN, .voltage_gain = 20 * AREA / (KV * KQ),
	                     .displacement_gain = NAN, .output_max = NAN };
}

typedef struct run { eha_result r; int rc; eha_err err; } run;

static void simulate(eha_cva *a, eha_signal cmd, int open_loop, double duration, run *out)
{
	memset(out, 0, sizeof *out);
	if (eha_cva_init(a, &out->err) < 0) {
		out->rc = -1;
		printf("# init: %s\n", out->err.msg);
		return;
	}
	a->base.command = cmd;
	a->base.open_loop = open_loop;
	/* no hmax: the hydraulic mode (w_h ~ 4900 rad/s, xi ~ 0.02-0.06) would
	   ring at solver level with BDF of order 3-5; the CVA class asks for
	   CVODE's stability limit detection, which lowers the order (ode.h) */
	eha_run_opts o = { .duration = duration, .dt_out = 1e-3, .rtol = 1e-7 };
	out->r.cap = eha_run_samples(&o);
	out->r.data = malloc(sizeof(double) * (size_t)out->r.cap * (size_t)eha_result_channels(a->base.cls));
	out->rc = eha_run(&a->base, &o, &out->r, &out->err);
	if (out->rc < 0)
		printf("# run: %s\n", out->err.msg);
}

static double at(const eha_result *r, const char *name, double t)
{
	int c = eha_result_find(r->cls, name);
	if (c < 0)
		return NAN;
	const double *ts = eha_result_series(r, 0), *ys = eha_result_series(r, c);
	for (int k = 1; k < r->n; k++)
		if (ts[k] >= t)
			return ys[k - 1] + (ys[k] - ys[k - 1]) * (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
	return ys[r->n - 1];
}

static double energy(const eha_result *r, const char *term)
{
	for (int k = 0; k < r->cls->npower; k++)
		if (strcmp(r->cls->power[k].name, term) == 0)
			return r->energy[k];
	return NAN;
}

/* orifice edge gain k = q_r / (x_max sqrt(dp_r/2)) and clearance gain k_l = q_leak / sqrt(2 dp_leak) */
static const double *gains(void)
{
	static double g[2];
	g[0] = QR / (XMAX * sqrt(0.5 * DPR));
	g[1] = QLEAK / sqrt(2 * DPLEAK);
	return g;
}

/* Hagen-Poiseuille (laminar) + sum xi rho V^2/2 + linear filter: a Table 1 line at flow q */
static double line_hand(double d, double da, double q)
{
	double A = PI * d * d / 4, V = q / A, re = fabs(V) * d / NU40;
	double r = (da / d) * (da / d);
	double xi = 6 * 0.14 + 4 * (0.42 + (1 / r - 1) * (1 / r - 1));
	if (re > 2300)
		return NAN;   /* the hand value is the laminar one */
	return 128 * NU40 * RHO * 10.0 * q / (PI * d * d * d * d) + xi * 0.5 * RHO * V * fabs(V) + 1e5 * q / (24 * LPM);
}

int main(void)
{
	eha_cva a;
	run R;
	const double k = gains()[0], kl = gains()[1];
	tap_rel(k * sqrt(0.5 * PSUP), KQ, 1e-12, "valve data: rated 24 L/min at 70 bar with 6 mm stroke gives K_q = 8 L/min/mm at 28 MPa");

	/* the parts a study can ask for by slot (system.h component) */
	make_cva(&a, SUP_COMP, VALVE_ORF);
	eha_err cerr;
	tap_ok(eha_cva_init(&a, &cerr) == 0, "compensated supply, orifice valve: built");
	const eha_component_desc *ck = NULL;
	tap_ok(a.cls.component(&a.base, "supply", &ck) == (const void *)&a.sup_comp && ck == SUP_COMP,
	       "component: the supply of its kind");
	tap_ok(a.cls.component(&a.base, "valve", &ck) == (const void *)&a.sv_orf && ck == VALVE_ORF,
	       "component: the valve of its kind");
	tap_ok(a.cls.component(&a.base, "motor", &ck) == NULL && ck == NULL, "component: a cva has no motor");

	/* (1) orifice valve held at 1 mm (2 V), rod moving at constant speed, no load */
	make_cva(&a, SUP_CONST, VALVE_ORF);
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.01, .y0 = 0, .y1 = 2.0 }, 1, 0.3, &R);
	tap_ok(R.rc == 0, "orifice, open loop 2 V: simulated (%ld steps)", R.r.stats.steps);
	double t1 = 0.25, v = at(&R.r, "v", t1), xv = at(&R.r, "x_spool", t1);
	double pa = at(&R.r, "p_A", t1), pb = at(&R.r, "p_B", t1), pp = at(&R.r, "p_P", t1), pt = at(&R.r, "p_T", t1);
	tap_rel(xv, 1e-3, 1e-12, "spool at K_v u = 0.5 mm/V * 2 V (Yang eq 19)");
	tap_rel(at(&R.r, "v", 0.3), v, 1e-4, "constant velocity reached by 0.25 s");
	/* edge P->A open by x_v plus clearance, edge A->T closed but leaking */
	double qa_hand = (k * xv + kl) * sqrt(pp - pa) - kl * sqrt(pa - pt);
	double qb_hand = (k * xv + kl) * sqrt(pb - pt) - kl * sqrt(pp - pb);
	tap_rel(AREA * v, qa_hand, 1e-4, "q = A v: the orifice law P->A at the run's pressures (m^3/s)");
	tap_rel(AREA * v, qb_hand, 1e-4, "q = A v: the orifice law B->T at the run's pressures (m^3/s)");
	tap_rel(at(&R.r, "q_valve_A", t1), AREA * v + 4e-14 * (pa - pb), 1e-6, "valve flow into A = A v + internal leakage");
	tap_rel(pa - pb, B_VISC * v / AREA, 1e-3, "load pressure carries the viscous friction only");

	/* (2) pipeline loss in the run: eha_line_dp at the run's flows, and the laminar hand value */
	double ql = at(&R.r, "q_line", t1), qt = at(&R.r, "q_return", t1);
	double dpl = at(&R.r, "p_S", t1) - pp, dpr = pt - PRES;
	tap_rel(dpl, eha_line_dp(&a.pressure_line, NU40, RHO, ql, NULL), 1e-9, "pressure line: p_S - p_P = eha_line_dp(q_line)");
	tap_rel(dpr, eha_line_dp(&a.return_line, NU40, RHO, qt, NULL), 1e-9, "return line: p_T - p_res = eha_line_dp(q_return)");
	tap_rel(dpl, line_hand(10e-3, 6e-3, ql), 1e-6, "pressure line: Hagen-Poiseuille + 6 elbows + 4 adaptors + filter (Pa)");
	tap_rel(dpr, line_hand(16e-3, 9.6e-3, qt), 1e-6, "return line: the same with d_p2 = 16 mm, d_a2 = 9.6 mm (Pa)");
	tap_rel(at(&R.r, "P_pressure_line", t1), dpl * ql, 1e-9, "P_pressure_line = dp q (Yang eq 8, W)");
	tap_rel(at(&R.r, "P_return_line", t1), dpr * qt, 1e-9, "P_return_line = dp q (Yang eq 9, W)");
	tap_rel(ql, qt, 1e-4, "steady: return flow = supply flow (symmetric cylinder)");

	/* (3) open-loop step, no-load velocity from the supply pressure minus the line losses */
	{
		/* symmetric edges: p_A = (p_P + p_T + p_L)/2; iterate the line drops and p_L = b v / A */
		double q = KQ * 1e-3, qp = q, pl = 0, D = PSUP;
		for (int it = 0; it < 50; it++) {
			D = PSUP - eha_line_dp(&a.pressure_line, NU40, RHO, qp, NULL) - eha_line_dp(&a.return_line, NU40, RHO, qp, NULL);
			q = (k * 1e-3 + kl) * sqrt(0.5 * (D - pl)) - kl * sqrt(0.5 * (D + pl));
			qp = (k * 1e-3 + kl) * sqrt(0.5 * (D - pl)) + kl * sqrt(0.5 * (D + pl));
			pl = B_VISC * (q / AREA) / AREA;
		}
		tap_rel(at(&R.r, "v", 0.3), q / AREA, 5e-4, "orifice: velocity = q_valve(1 mm, p_s - p_t - line losses) / A (m/s)");
		tap_rel(at(&R.r, "p_P", 0.3) - at(&R.r, "p_T", 0.3), D, 1e-3, "orifice: valve drop p_P - p_T from the line losses (Pa)");
	}
	tap_ok(fabs(R.r.balance.relative) < 0.005, "orifice open loop: energy balance %.2e of %.1f J", R.r.balance.relative,
	       R.r.balance.input);
	free(R.r.data);

	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.sv_lin.spool.time_constant = 3e-3;    /* Table 1: step time <= 10 ms, ~3 time constants */
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.01, .y0 = 0, .y1 = 2.0 }, 1, 0.2, &R);
	tap_ok(R.rc == 0, "linear, open loop 2 V, first-order spool: simulated (%ld steps)", R.r.stats.steps);
	tap_rel(at(&R.r, "x_spool", 0.013), 1e-3 * (1 - exp(-1.0)), 1e-3, "spool lag: 63.2 % of the step at t0 + tau");
	tap_rel(at(&R.r, "v", 0.2), KQ * KV * 2.0 / AREA, 1e-3, "linear: velocity K_q K_v u / A (Yang eq 20 at s -> 0, m/s)");
	tap_ok(fabs(R.r.balance.relative) < 0.005, "linear open loop: energy balance %.2e", R.r.balance.relative);
	free(R.r.data);

	/* (4) closed-loop P step of 5 mm; and PI through flow_gain with the orifice valve */
	make_cva(&a, SUP_CONST, VALVE_LIN);
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = 0, .y1 = 0.005 }, 0, 0.5, &R);
	tap_ok(R.rc == 0, "P control, 5 mm step: simulated (%ld steps)", R.r.stats.steps);
	tap_near(at(&R.r, "x", 0.3), 0.005, 1e-4, "P control: within 2 % of the command at 0.3 s (6 time constants of 1/20 s)");
	tap_near(at(&R.r, "x", 0.05), 0.005 * (1 - exp(-1.0)), 2e-4, "P control: first-order response, 63 % at 1/K = 50 ms");
	free(R.r.data);
	make_cva(&a, SUP_CONST, VALVE_ORF);
	a.ctrl.voltage_gain = NAN;
	a.ctrl.flow_gain = 20 * AREA;
	a.ctrl.ki = 20;
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = 0, .y1 = 0.005 }, 0, 0.5, &R);
	tap_ok(R.rc == 0, "PI through flow_gain, orifice valve: simulated");
	tap_near(at(&R.r, "x", 0.5), 0.005, 1e-4, "PI, flow_gain: within 2 % of the command");
	tap_rel(at(&R.r, "q_demand", 0.0), 20 * AREA * 0.005, 1e-9, "flow_gain: demand flow_gain * kp e at t = 0");
	tap_rel(at(&R.r, "x_spool_cmd", 0.0), 20 * AREA * 0.005 / KQ, 1e-9, "flow_gain: spool target q_demand / K_q0");
	free(R.r.data);

	/* (5) the energy balance, every supply and valve, out and back */
	static const double pt_[] = { 0, 0.02, 0.3, 0.32 }, py_[] = { 0, 0.004, 0.004, -0.004 };
	eha_signal prof = { .kind = EHA_SIG_PWL, .n = 4, .pt = pt_, .py = py_ };
	const eha_component_desc *const sups[3] = { SUP_CONST, SUP_COMP, SUP_RELIEF };
	const eha_component_desc *const vals[2] = { VALVE_LIN, VALVE_ORF };
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 2; j++) {
			make_cva(&a, sups[i], vals[j]);
			simulate(&a, prof, 0, 0.6, &R);
			const char *sn = sups[i]->name, *vn = vals[j]->name;
			tap_ok(R.rc == 0 && fabs(R.r.balance.relative) < 0.005,
			       "%s + %s: energy balance %.2e of %.1f J in (residual %.2e J, %ld steps)", sn, vn,
			       R.r.balance.relative, R.r.balance.input, R.r.balance.residual, R.r.stats.steps);
			tap_near(at(&R.r, "x", 0.6), -0.004, 1e-4, "  back at -4 mm");
			if (sups[i] == SUP_RELIEF)
				tap_ok(energy(&R.r, "supply_relief") > 0.5 * energy(&R.r, "supply"),
				       "  relief supply: the relief valve burns most of the input (%.0f of %.0f J)",
				       energy(&R.r, "supply_relief"), energy(&R.r, "supply"));
			if (sups[i] == SUP_COMP) {
				/* supply.h: P_in = p (q + q_l(p)) / eta_hm, q_l = q_max (1/eta_v - 1) p / p_ff, eta_hm = eta / eta_v */
				double p = at(&R.r, "p_S", 0.01) - PRES, q = at(&R.r, "q_pump", 0.01);
				double q_l = 30 * LPM * (1 / 0.95 - 1) * p / (0.95 * PSUP), pin = p * (q + q_l) / (0.85 / 0.95);
				tap_rel(at(&R.r, "P_supply", 0.01), pin, 1e-9, "  compensated: shaft power p (q + q_l) / eta_hm at 10 ms (W)");
				tap_rel(at(&R.r, "P_supply_pump", 0.01), pin - p * q, 1e-9, "  compensated: pump loss P_in - p q (W)");
				tap_rel(p, PSUP - 0.05 * PSUP * q / (30 * LPM), 1e-9, "  compensated: outlet on the droop line (Pa)");
			}
			free(R.r.data);
		}
	/* a compensated pump with an outlet volume (a pressure state), 2nd-order spool, LuGre friction */
	make_cva(&a, SUP_COMP, VALVE_ORF);
	a.sup_comp.volume = 5e-4;
	a.sv_orf.spool.natural_freq = 2 * PI * 150;   /* chosen: a 150 Hz, 0.7 damped spool, 10 ms step time */
	a.sv_orf.spool.damping = 0.7;
	a.rod.friction_kind = &eha_lugre_set_desc;
	for (int d = 0; d < 2; d++)
		a.rod.lugre.set[d] = (eha_lugre_set){ .Fc = 300, .Fs = 400, .vs = 0.01, .sigma0 = 1e7, .sigma1 = 2e3,
		                                       .sigma2 = B_VISC, .alpha = 2 };
	simulate(&a, prof, 0, 0.6, &R);
	tap_ok(R.rc == 0 && fabs(R.r.balance.relative) < 0.005,
	       "compensated + volume, 2nd-order spool, LuGre: energy balance %.2e of %.1f J (%d states)",
	       R.r.balance.relative, R.r.balance.input, R.r.cls->nstates);
	tap_near(at(&R.r, "x", 0.6), -0.004, 1e-4, "  with LuGre friction: back at -4 mm");
	tap_ok(R.r.cls->nstates == 10 && eha_result_find(R.r.cls, "P_bristle") > 0 && eha_result_find(R.r.cls, "q_relief") < 0,
	       "  layout: x v p_A p_B p_P p_T p_S x_v x_vd z; a bristle term, no relief channel");
	free(R.r.data);
	/* single-rod cylinder: 80 mm piston, 40 mm rod (Yang Table 10), orifice valve (the linear
	   valve's load flow, Yang eq 16, needs equal areas: refused below) */
	for (int i = 0; i < 3; i += 2) {
		make_cva(&a, sups[i], VALVE_ORF);
		a.rod.cyl.area = PI / 4 * 0.08 * 0.08;
		a.rod.cyl.area_b = AREA;
		simulate(&a, prof, 0, 0.6, &R);
		tap_ok(R.rc == 0 && fabs(R.r.balance.relative) < 0.005, "single-rod + %s: energy balance %.2e of %.1f J",
		       sups[i]->name, R.r.balance.relative, R.r.balance.input);
		/* a P loop holds an offset: the centred valve leaves both chambers near (p_P + p_T)/2, whose net force
		   (A_A - A_B) p = 17 kN the valve must be off-centre to cancel */
		tap_near(at(&R.r, "x", 0.6), -0.004, 2.5e-4, "  single-rod: back at -4 mm, less the P-control offset");
		free(R.r.data);
	}

	/* (6) load holding: valve centred, 20 kN against extension; the rod drifts through the leakage */
	for (int j = 0; j < 2; j++) {
		make_cva(&a, SUP_CONST, vals[j]);
		a.base.load = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = 20e3 };
		a.base.has_load = 1;
		simulate(&a, (eha_signal){ .kind = EHA_SIG_CONST, .y0 = 0 }, 1, 1.0, &R);
		tap_ok(R.rc == 0, "load holding, %s: simulated", vals[j]->name);
		double vd = (at(&R.r, "x", 1.0) - at(&R.r, "x", 0.5)) / 0.5;
		double Pp = at(&R.r, "p_P", 0.75), Pt = at(&R.r, "p_T", 0.75);
		double pl = (20e3 + B_VISC * vd) / AREA, want;
		if (vals[j] == VALVE_LIN) {
			/* Yang eq 20 at s -> 0: x' = -K_ct F / A^2, K_ct = K_c + C_ip, K_c0 = q_leak(dp_s) / (2 dp_s) */
			double kc = QLEAK / (2 * sqrt((Pp - Pt) * DPLEAK));
			want = -(kc + 4e-14) * pl / AREA;
		} else {
			/* the four clearance edges: q_A + q_B = 0 fixes the mean pressure m, q_A - C_ip p_L = A v */
			double lo = Pt, hi = Pp;
			for (int it = 0; it < 200; it++) {
				double m = 0.5 * (lo + hi), A_ = m + pl / 2, B_ = m - pl / 2;
				double s = kl * (sqrt(Pp - A_) - sqrt(A_ - Pt)) + kl * (sqrt(Pp - B_) - sqrt(B_ - Pt));
				if (s > 0) lo = m; else hi = m;
			}
			double m = 0.5 * (lo + hi), A_ = m + pl / 2;
			want = (kl * (sqrt(Pp - A_) - sqrt(A_ - Pt)) - 4e-14 * pl) / AREA;
		}
		tap_rel(vd, want, 1e-2, vals[j] == VALVE_LIN ? "load holding, linear: drift -(K_c + C_ip) F / A^2 (m/s)"
		                                                         : "load holding, orifice: drift from the edge leakage law (m/s)");
		tap_ok(fabs(R.r.balance.relative) < 0.005, "  load holding: energy balance %.2e", R.r.balance.relative);
		free(R.r.data);
	}

	/* (7) combinations eha_cva_init refuses, each naming the parameter */
	eha_err err;
	make_cva(&a, NULL, VALVE_LIN);
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "'supply'"), "no supply: %s", err.msg);
	make_cva(&a, SUP_CONST, NULL);
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "'valve'"), "no valve: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_ORF);
	a.sv_orf.spool.stroke = 0;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "'stroke'"), "spool stroke 0: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.sup_const.pressure = -1e5;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "'pressure'") && strstr(err.msg, "reservoir"),
	       "supply below the reservoir: %s", err.msg);
	make_cva(&a, SUP_RELIEF, VALVE_LIN);
	a.sup_relief.volume = NAN;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "'volume'"), "relief supply without a volume: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.ctrl.voltage_gain = NAN;
	a.ctrl.speed_gain = 1;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "speed_gain"), "a speed gain on a valve: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.rod.cyl.area = PI / 4 * 0.08 * 0.08;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "area_b"), "linear valve on a single-rod cylinder: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.pressure_line.diameter = 0;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "pressure_line") && strstr(err.msg, "'diameter'"),
	       "a line without a diameter: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.viscosity.temperature = 150 + 273.15;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "'temperature'"), "oil outside the viscosity table: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.sv_lin.spool.command_gain = 0;
	tap_ok(eha_cva_init(&a, &err) < 0 && strstr(err.msg, "'command_gain'"), "no spool command gain: %s", err.msg);
	make_cva(&a, SUP_CONST, VALVE_LIN);
	a.ctrl.voltage_gain = NAN;
	simulate(&a, (eha_signal){ .kind = EHA_SIG_STEP, .t0 = 0.0, .y0 = 0, .y1 = 0.005 }, 0, 0.1, &R);
	tap_ok(R.rc < 0 && strstr(R.err.msg, "voltage_gain"), "closed loop without an output gain: %s", R.err.msg);
	free(R.r.data);
	return tap_done();
}
