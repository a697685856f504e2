/*
** test_hydraulics.c -- the valve-controlled side's model layer against
** hand-derived values: fluid viscosity (Yang 2024 Table 22), pipeline
** pressure drop (Yang eqs 1-10), servo valve (Yang eq 16, orifice law per
** edge, leakage), hydraulic supplies, and the parameter descriptors.
** The arithmetic behind every expected value is written beside it.
*/
#include <math.h>
#include <string.h>

#include "model/fluid.h"
#include "model/line.h"
#include "model/servovalve.h"
#include "model/supply.h"
#include "tap.h"

#define PI 3.14159265358979323846
#define LPM (1e-3 / 60.0)          /* 1 L/min in m^3/s */
#define RHO 840.0                  /* Yang Table 1 density */

/* a line of Yang Table 1's pressure side, pipe only: d_p1 = 10 mm, l_p1 = 10 m */
static eha_line yang_pipe(void)
{
	eha_line l;
	eha_params_defaults(&eha_line_desc, &l);
	l.length = 10.0;
	l.diameter = 10e-3;
	return l;
}

static void test_fluid(void)
{
	eha_err err;
	eha_viscosity v;
	double nu, mu;
	eha_viscosity_init(&v);

	/* "fluid" stays as it was: two parameters, same defaults */
	eha_fluid f;
	eha_params_defaults(&eha_fluid_desc, &f);
	tap_ok(strcmp(eha_fluid_desc.name, "fluid") == 0 && eha_fluid_desc.nparams == 6,
	       "fluid: descriptor 'fluid' with bulk_modulus, density and the four cavitation parameters");
	tap_ok(f.bulk_modulus == 1.3e9 && f.density == 850.0, "fluid: defaults 1.3e9 Pa, 850 kg/m^3");

	/* default temperature 40 degC = 313.15 K, valid */
	tap_near(v.temperature, 313.15, 1e-12, "viscosity: default temperature 40 degC in K");
	tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) == 0, "viscosity: defaults pass the check");

	/* table points: Yang Table 22 as printed */
	mu = eha_viscosity_eval(&v, 40.0 + 273.15, RHO, &nu);
	tap_rel(mu, 0.0117, 1e-14, "viscosity: 40 degC dynamic = 0.0117 Pa s (Table 22)");
	tap_rel(nu, 13.928e-6, 1e-14, "viscosity: 40 degC kinematic = 13.928 mm^2/s (Table 22, Table 1)");
	mu = eha_viscosity_eval(&v, -55.0 + 273.15, RHO, &nu);
	tap_rel(mu, 1.362, 1e-14, "viscosity: -55 degC dynamic = 1.362 Pa s (first point)");
	mu = eha_viscosity_eval(&v, 135.0 + 273.15, RHO, &nu);
	tap_rel(nu, 4.027e-6, 1e-14, "viscosity: 135 degC kinematic = 4.027 mm^2/s (last point)");

	/* 30 degC, half way between 20 and 40 degC: log-linear = geometric mean
	   mu = sqrt(0.0189 * 0.0117) = sqrt(2.2113e-4) = 0.0148704
	   nu = sqrt(22.482 * 13.928) = sqrt(313.129) = 17.69546 mm^2/s */
	mu = eha_viscosity_eval(&v, 303.15, RHO, &nu);
	tap_rel(mu, 0.014870440477672, 1e-12, "viscosity: 30 degC dynamic = sqrt(0.0189 * 0.0117)");
	tap_rel(nu, 17.695459756672e-6, 1e-12, "viscosity: 30 degC kinematic = sqrt(22.482 * 13.928) mm^2/s");
	/* 25 degC, a quarter of the way: 0.0189^0.75 * 0.0117^0.25 = 0.0167646 */
	mu = eha_viscosity_eval(&v, 298.15, RHO, NULL);
	tap_rel(mu, 0.016764585441579, 1e-12, "viscosity: 25 degC = 0.0189^0.75 0.0117^0.25");

	/* monotone over the whole table, 0.5 K steps */
	{
		int ok = 1;
		double prev = INFINITY;
		for (double T = 218.15; T <= 408.15; T += 0.5) {
			double m = eha_viscosity_eval(&v, T, RHO, NULL);
			if (!(m < prev)) ok = 0;
			prev = m;
		}
		tap_ok(ok, "viscosity: strictly decreasing from -55 to 135 degC");
	}

	/* out of range: an error naming the range, NAN from the evaluation */
	tap_ok(eha_viscosity_check_temperature(&v, 150.0 + 273.15, &err) < 0, "viscosity: 150 degC refused");
	tap_contains(err.msg, "'temperature' = 150 degC (423.15 K)", "viscosity: message gives the temperature");
	tap_contains(err.msg, "-55 .. 135 degC = 218.15 .. 408.15 K", "viscosity: message gives the table range");
	tap_ok(isnan(eha_viscosity_eval(&v, 423.15, RHO, NULL)), "viscosity: no silent clamp (NAN above the table)");
	tap_ok(eha_viscosity_check_temperature(&v, -60.0 + 273.15, &err) < 0 && strstr(err.msg, "-60 degC") != NULL,
	       "viscosity: -60 degC refused: %s", err.msg);
	v.temperature = 423.15;
	tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) < 0, "viscosity: the component check refuses 150 degC");
	tap_contains(err.msg, "fluid: ", "viscosity: message names the component");
	v.temperature = -10.0;
	tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) < 0, "viscosity: negative kelvin refused by the range");
	tap_contains(err.msg, "(accepted: > 0 K)", "viscosity: message gives the range of 'temperature'");

	/* a constant: any temperature, nu = mu / rho = 0.012/840 = 1.42857e-5 */
	eha_viscosity_init(&v);
	v.viscosity = 0.012;
	v.temperature = 500.0;
	tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) == 0, "viscosity: constant needs no table range");
	mu = eha_viscosity_eval(&v, 500.0, RHO, &nu);
	tap_rel(nu, 0.012 / 840.0, 1e-14, "viscosity: constant mu, nu = mu/rho");
	v.kinematic = 1e-5;
	tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) < 0 && strstr(err.msg, "not both") != NULL,
	       "viscosity: dynamic and kinematic constants together refused");

	/* a user table (T K, mu Pa s): 300 K 0.02, 340 K 0.005; at 320 K
	   sqrt(0.02 * 0.005) = 0.01, nu = 0.01 / 850 */
	{
		static const double tx[] = { 300.0, 340.0 }, ty[] = { 0.02, 0.005 };
		eha_viscosity_init(&v);
		v.table = (eha_table1){ 2, tx, ty };
		v.temperature = 320.0;
		tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) == 0, "viscosity: user table accepted");
		mu = eha_viscosity_eval(&v, 320.0, 850.0, &nu);
		tap_rel(mu, 0.01, 1e-12, "viscosity: user table, log-linear mid point");
		tap_rel(nu, 0.01 / 850.0, 1e-12, "viscosity: user table, nu = mu/rho");
		v.temperature = 350.0;
		tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) < 0 && strstr(err.msg, "table given") != NULL,
		       "viscosity: user table range enforced: %s", err.msg);
		static const double bx[] = { 300.0, 300.0 };
		v.table = (eha_table1){ 2, bx, ty };
		v.temperature = 300.0;
		tap_ok(eha_params_check(&eha_viscosity_desc, &v, &err) < 0, "viscosity: non-increasing table refused");
	}
}

static void test_line(void)
{
	eha_err err;
	eha_line l = yang_pipe();
	double nu40 = 13.928e-6, mu40 = RHO * nu40;   /* mu = 0.01169952 Pa s */
	tap_ok(eha_params_check(&eha_line_desc, &l, &err) == 0, "line: Yang pressure pipe passes the check");

	/* eq 6 and 7 */
	tap_ok(eha_line_xi_contraction(0.36) == 0.42 && eha_line_xi_contraction(0.4) == 0.42 &&
	       eha_line_xi_contraction(0.5) == 0.35 && eha_line_xi_contraction(0.7) == 0.25 &&
	       eha_line_xi_contraction(0.9) == 0.15, "line: contraction table of eq 6");
	/* (d_a/d_p)^2 = 0.36: (1/0.36 - 1)^2 = 1.7778^2 = 3.1605 (Table 1: 3.16) */
	tap_rel(eha_line_xi_expansion(0.36), 3.1604938271605, 1e-12, "line: eq 7 at d_a/d_p = 0.6 gives Table 1's 3.16");

	/* laminar: 1 L/min at 40 degC.  V = 4q/(pi d^2) = 6.6667e-5/3.1416e-4 = 0.21221 m/s,
	   Re = 0.21221 * 0.01 / 13.928e-6 = 152.4 < 2300.  Hagen-Poiseuille:
	   dp = 128 mu l q / (pi d^4) = 128 * 0.01169952 * 10 * 1.6667e-5 / (pi 1e-8) = 7944.69 Pa */
	{
		eha_line_parts pt;
		double q = 1.0 * LPM;
		double want = 128.0 * mu40 * 10.0 * q / (PI * 1e-8);
		tap_rel(eha_line_dp(&l, nu40, RHO, q, NULL), want, 1e-12, "line: laminar dp = 128 mu l q/(pi d^4)");
		tap_rel(want, 7944.6888, 1e-7, "line: laminar hand value 7944.69 Pa");
		eha_line_dp_parts(&l, nu40, RHO, q, &pt);
		tap_rel(pt.re, 152.3597, 1e-6, "line: Re = 4 q/(pi d nu) = 152.36 (eq 1)");
		tap_rel(pt.lambda, 64.0 / pt.re, 1e-12, "line: lambda = 64/Re (eq 2)");
	}

	/* turbulent: 12 L/min at 100 degC (nu = 5.579 mm^2/s).  V = 2.54648 m/s,
	   Re = 2.54648 * 0.01 / 5.579e-6 = 4564.4 > 4000; Blasius (eq 2)
	   lambda = 0.316 * 4564.4^-0.25 = 0.316 / 8.2194 = 0.038445,
	   dp = lambda rho V^2/2 l/d = 0.038445 * 840 * 6.4846/2 * 1000 = 104705.8 Pa (eq 3) */
	{
		double q = 12.0 * LPM, nu = 5.579e-6;
		double V = 4.0 * q / (PI * 1e-4), re = V * 0.01 / nu, lam = 0.316 * pow(re, -0.25);
		double want = lam * RHO * V * V / 2.0 * 10.0 / 0.01;
		tap_rel(eha_line_dp(&l, nu, RHO, q, NULL), want, 1e-12, "line: turbulent dp = Blasius lambda rho V^2/2 l/d");
		tap_rel(want, 104705.78, 1e-7, "line: turbulent hand value 104705.8 Pa");
	}

	/* local losses, Yang Table 1: 6 elbows xi_1 = 0.14, 4 adaptors d_a = 6 mm
	   (xi_2 = 0.42, xi_3 = 3.1605), at 12 L/min, 100 degC:
	   sum xi = 6*0.14 + 4*(0.42 + 3.1605) = 0.84 + 14.3220 = 15.1620,
	   rho V^2/2 = 840 * 2.54648^2 / 2 = 2723.48 Pa; elbows 0.84 * 2723.48 = 2287.7 Pa,
	   adaptors 14.3220 * 2723.48 = 39006.1 Pa, together 41293.8 Pa (eqs 4, 5, 8) */
	{
		eha_line y = yang_pipe();
		eha_line_parts pt;
		y.n_elbows = 6;
		y.n_adaptors = 4;
		y.adaptor_diameter = 6e-3;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) == 0, "line: Table 1 fittings pass the check");
		eha_line_dp_parts(&y, 5.579e-6, RHO, 12.0 * LPM, &pt);
		double dyn = 0.5 * RHO * pt.velocity * pt.velocity;
		tap_rel(pt.elbows, 6 * 0.14 * dyn, 1e-12, "line: elbows 6 xi_1 rho V^2/2 (eq 4)");
		tap_rel(pt.adaptors, 4 * (0.42 + 3.1604938271605) * dyn, 1e-12, "line: adaptors 4 (xi_2 + xi_3) rho V^2/2 (eq 5)");
		tap_rel(pt.elbows + pt.adaptors, 41293.843, 1e-7, "line: local losses 41293.8 Pa by hand");
		tap_rel(pt.total, pt.friction + pt.elbows + pt.adaptors + pt.filters, 1e-14, "line: total = sum of the terms (eq 8)");
		tap_rel(eha_line_dp(&y, 5.579e-6, RHO, 12.0 * LPM, NULL), pt.total, 1e-12, "line: dp agrees with its parts");
		/* power loss (eq 8): dp q */
		tap_rel(eha_line_power(&y, 5.579e-6, RHO, 12.0 * LPM), pt.total * 12.0 * LPM, 1e-12, "line: power loss dp q");
		tap_ok(eha_line_power(&y, 5.579e-6, RHO, -12.0 * LPM) > 0.0, "line: power loss >= 0 for reverse flow");
		/* explicit xi_2 / xi_3 override the tables */
		y.xi_contraction = 0.5;
		y.xi_expansion = 1.0;
		eha_line_dp_parts(&y, 5.579e-6, RHO, 12.0 * LPM, &pt);
		tap_rel(pt.adaptors, 4 * 1.5 * dyn, 1e-12, "line: explicit xi_contraction/xi_expansion used");
	}

	/* filter (Darcy, linear in q and nu): 1 bar at 12 L/min rated at 13.928 mm^2/s;
	   at 6 L/min and 27.856 mm^2/s: 1e5 * 0.5 * 2 = 1e5 Pa */
	{
		eha_line y = yang_pipe();
		eha_line_parts pt;
		y.n_filters = 1;
		y.filter_dp = 1e5;
		y.filter_flow = 12.0 * LPM;
		y.filter_nu = nu40;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) == 0, "line: filter passes the check");
		eha_line_dp_parts(&y, 2.0 * nu40, RHO, 6.0 * LPM, &pt);
		tap_rel(pt.filters, 1e5, 1e-12, "line: filter dp = dp_r (q/q_r)(nu/nu_r)");
	}

	/* continuity and slope continuity of lambda Re^2 at both ends of the bridge */
	{
		double s1, s2, e = 1e-7;
		double a = eha_line_friction_number(&l, 2300.0 - e, &s1), b = eha_line_friction_number(&l, 2300.0 + e, &s2);
		tap_ok(fabs(a - b) < 1e-9 * a && fabs(s1 - s2) < 1e-6 * s1, "line: continuous with slope at Re 2300 (%g vs %g)", a, b);
		a = eha_line_friction_number(&l, 4000.0 - e, &s1);
		b = eha_line_friction_number(&l, 4000.0 + e, &s2);
		tap_ok(fabs(a - b) < 1e-9 * a && fabs(s1 - s2) < 1e-6 * s1, "line: continuous with slope at Re 4000 (%g vs %g)", a, b);
		/* the Blasius side at 4000: 0.316 * 4000^1.75 = 635758.3 */
		tap_rel(eha_line_friction_number(&l, 4000.0, NULL), 0.316 * pow(4000.0, 1.75), 1e-12, "line: bridge ends on Blasius");
		/* dp just below and above the flow of Re = 2300: q = Re pi d nu / 4 */
		double q23 = 2300.0 * PI * 0.01 * nu40 / 4.0;
		double d1 = eha_line_dp(&l, nu40, RHO, q23 * (1 - 1e-9), NULL), d2 = eha_line_dp(&l, nu40, RHO, q23 * (1 + 1e-9), NULL);
		tap_ok(fabs(d2 - d1) < 1e-8 * d1 && d2 > d1, "line: dp(q) continuous and increasing across Re 2300");
		/* strictly increasing on a fine grid through the bridge */
		int ok = 1;
		double prev = -1.0, q40 = 4000.0 * PI * 0.01 * nu40 / 4.0;
		for (int i = 0; i <= 2000; i++) {
			double q = q23 * 0.9 + (q40 * 1.1 - q23 * 0.9) * i / 2000.0, g;
			double dp = eha_line_dp(&l, nu40, RHO, q, &g);
			if (!(dp > prev) || !(g > 0.0)) ok = 0;
			prev = dp;
		}
		tap_ok(ok, "line: dp strictly increasing, slope > 0, through the transition");
	}

	/* analytic slope against a central difference (laminar, bridge, turbulent) */
	{
		double qs[3] = { 1.0 * LPM, 30.0 * LPM, 100.0 * LPM }, worst = 0.0;
		for (int i = 0; i < 3; i++) {
			double g, h = qs[i] * 1e-6;
			eha_line_dp(&l, nu40, RHO, qs[i], &g);
			double fd = (eha_line_dp(&l, nu40, RHO, qs[i] + h, NULL) - eha_line_dp(&l, nu40, RHO, qs[i] - h, NULL)) / (2 * h);
			double r = fabs(g - fd) / fd;
			if (r > worst) worst = r;
		}
		tap_ok(worst < 1e-6, "line: d(dp)/dq matches a central difference (worst %.2g)", worst);
	}

	/* odd symmetry and the inverse, with all the fittings of Table 1 plus a filter */
	{
		eha_line y = yang_pipe();
		y.n_elbows = 6;
		y.n_adaptors = 4;
		y.adaptor_diameter = 6e-3;
		y.n_filters = 1;
		y.filter_dp = 0.5e5;
		y.filter_flow = 12.0 * LPM;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) == 0, "line: full line passes the check");
		double worst_inv = 0.0, worst_odd = 0.0, worst_inv_pipe = 0.0;
		for (int i = 0; i <= 140; i++) {
			double q = 1e-9 * pow(10.0, 7.0 * i / 140.0);   /* 1e-9 .. 1e-2 m^3/s */
			double dp = eha_line_dp(&y, nu40, RHO, q, NULL);
			double r = fabs(eha_line_flow(&y, nu40, RHO, dp) - q) / q;
			if (r > worst_inv) worst_inv = r;
			r = fabs(eha_line_dp(&y, nu40, RHO, -q, NULL) + dp) / dp;
			if (r > worst_odd) worst_odd = r;
			r = fabs(eha_line_flow(&y, nu40, RHO, -dp) + q) / q;
			if (r > worst_inv) worst_inv = r;
			dp = eha_line_dp(&l, nu40, RHO, q, NULL);
			r = fabs(eha_line_flow(&l, nu40, RHO, dp) - q) / q;
			if (r > worst_inv_pipe) worst_inv_pipe = r;
		}
		tap_ok(worst_inv < 1e-10, "line: flow(dp(q)) = q to 1e-10 over 1e-9 .. 1e-2 m^3/s, both signs (worst %.2g)", worst_inv);
		tap_ok(worst_inv_pipe < 1e-10, "line: same for the bare pipe (worst %.2g)", worst_inv_pipe);
		tap_ok(worst_odd == 0.0, "line: dp(-q) = -dp(q) exactly (worst %.2g)", worst_odd);
		tap_ok(eha_line_flow(&y, nu40, RHO, 0.0) == 0.0 && eha_line_dp(&y, nu40, RHO, 0.0, NULL) == 0.0,
		       "line: no flow without pressure drop, and back");
		double big = 1e12, qb = eha_line_flow(&y, nu40, RHO, big);
		tap_ok(isfinite(qb) && fabs(eha_line_dp(&y, nu40, RHO, qb, NULL) - big) < 1e-10 * big,
		       "line: inverse of a huge dp (1e12 Pa) is finite and exact (q = %g)", qb);
		double tiny = 1e-6, qt = eha_line_flow(&y, nu40, RHO, tiny);
		tap_ok(qt > 0.0 && fabs(eha_line_dp(&y, nu40, RHO, qt, NULL) - tiny) < 1e-10 * tiny,
		       "line: inverse of a tiny dp (1e-6 Pa)");
		tap_ok(isnan(eha_line_flow(&y, nu40, RHO, NAN)), "line: NAN in, NAN out");
	}

	tap_rel(eha_line_volume(&l), PI / 4 * 1e-4 * 10.0, 1e-14, "line: volume pi d^2/4 l = 0.785 L");

	/* descriptor checks */
	{
		eha_line y = yang_pipe();
		y.diameter = 0.0;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0, "line: zero diameter refused");
		tap_contains(err.msg, "line: parameter 'diameter' = 0 m is out of range (accepted: > 0 m)", "line: message names it all");
		y = yang_pipe();
		y.n_adaptors = 2;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0 && strstr(err.msg, "adaptor_diameter") != NULL,
		       "line: adaptors without a diameter refused: %s", err.msg);
		y.adaptor_diameter = 12e-3;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0 && strstr(err.msg, "<= 0.01 m") != NULL,
		       "line: adaptor wider than the pipe refused: %s", err.msg);
		y = yang_pipe();
		y.n_elbows = 2.5;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0 && strstr(err.msg, "'n_elbows' = 2.5") != NULL,
		       "line: half an elbow refused: %s", err.msg);
		y = yang_pipe();
		y.re_turbulent = 2000.0;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0 && strstr(err.msg, "re_turbulent") != NULL,
		       "line: re_turbulent below re_laminar refused: %s", err.msg);
		y = yang_pipe();
		y.filter_dp = 1e5;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0 && strstr(err.msg, "filter_flow") != NULL,
		       "line: filter drop without its rated flow refused: %s", err.msg);
		y = yang_pipe();
		y.n_filters = 1;
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0, "line: a filter without any law refused");
		eha_params_defaults(&eha_line_desc, &y);
		tap_ok(eha_params_check(&eha_line_desc, &y, &err) < 0 && strstr(err.msg, "'length' is required") != NULL,
		       "line: length is required: %s", err.msg);
	}
}

/* servovalve.orifice: Yang Table 1 rating (24 L/min at 70 bar), stroke 1 mm (test value) */
static eha_servovalve_orifice yang_valve(void)
{
	eha_servovalve_orifice sv;
	eha_params_defaults(&eha_servovalve_orifice_desc, &sv);
	sv.spool.command_gain = 0.5e-3;    /* Table 1: 0.5 mm/V */
	sv.spool.stroke = 1e-3;
	sv.rated_flow = 24.0 * LPM;
	return sv;
}

static void test_servovalve(void)
{
	eha_err err;
	eha_servovalve_flows fl;

	/* spool */
	{
		eha_spool s = { 0.5e-3, 1e-3, NAN, NAN, NAN };
		double y[2] = { 0.0, 0.0 }, yd[2];
		tap_ok(eha_spool_order(&s) == 0, "spool: no lag given = proportional (Yang eq 19)");
		tap_rel(eha_spool_position(&s, 1.0, NULL), 0.5e-3, 1e-14, "spool: x = K_v u = 0.5 mm at 1 V");
		tap_rel(eha_spool_target(&s, 5.0), 1e-3, 1e-14, "spool: limited to +stroke");
		tap_rel(eha_spool_target(&s, -5.0), -1e-3, 1e-14, "spool: limited to -stroke");
		s.time_constant = 5e-3;
		eha_spool_rhs(&s, 1.0, y, yd);
		/* (0.5 mm - 0) / 5 ms = 0.1 m/s */
		tap_ok(eha_spool_order(&s) == 1 && fabs(yd[0] - 0.1) < 1e-14, "spool: first order dx/dt = (x_t - x)/tau = 0.1 m/s");
		s.time_constant = NAN;
		s.natural_freq = 600.0;
		s.damping = 0.7;
		y[0] = 0.2e-3;
		y[1] = 0.05;
		eha_spool_rhs(&s, 1.0, y, yd);
		/* 600^2 (0.5e-3 - 0.2e-3) - 2 0.7 600 0.05 = 108 - 42 = 66 m/s^2 */
		tap_ok(eha_spool_order(&s) == 2 && yd[0] == 0.05 && fabs(yd[1] - 66.0) < 1e-10,
		       "spool: second order: x'' = wn^2 (x_t - x) - 2 zeta wn x' = 66 m/s^2 (%g)", yd[1]);
		y[0] = 1.3e-3;
		tap_rel(eha_spool_position(&s, 1.0, y), 1e-3, 1e-14, "spool: overshooting state clamped to the stroke");
	}

	/* linearised (Yang eq 16): K_q = 8 L/min/mm = 1.3333e-4/1e-3 = 0.133333 m^2/s, K_c = 1e-12;
	   x = 0.6 mm, p_L = 12 - 7 = 5 MPa: q_L = 0.133333 * 6e-4 - 1e-12 * 5e6 = 8e-5 - 5e-6 = 7.5e-5 m^3/s */
	{
		eha_servovalve_linear sv;
		eha_params_defaults(&eha_servovalve_linear_desc, &sv);
		sv.spool.command_gain = 0.5e-3;
		sv.spool.stroke = 1e-3;
		sv.flow_gain = 8.0 * LPM / 1e-3;
		sv.flow_pressure = 1e-12;
		tap_ok(eha_params_check(&eha_servovalve_linear_desc, &sv, &err) == 0, "servovalve.linear: passes the check");
		tap_rel(eha_servovalve_linear_qL(&sv, 0.6e-3, 28e6, 0.0, 12e6, 7e6), 7.5e-5, 1e-12, "servovalve.linear: q_L = K_q x_v - K_c p_L");
		eha_servovalve_linear_flows(&sv, 0.6e-3, 28e6, 0.0, 12e6, 7e6, &fl);
		/* loss = (28 - 0 - 5) MPa * 7.5e-5 = 1725 W, = Yang eq 11 for this driven load */
		tap_rel(fl.loss_total, 23e6 * 7.5e-5, 1e-12, "servovalve.linear: loss (p_s - p_t - p_L) q_L = 1725 W");
		tap_rel(fl.loss_total, eha_servovalve_yang_loss(28e6, 0.0, 12e6, 7e6, 7.5e-5), 1e-12, "servovalve.linear: = Yang eq 11");
		tap_ok(fl.q_a == 7.5e-5 && fl.q_b == -7.5e-5 && fl.q_p == 7.5e-5, "servovalve.linear: q_A = q_L = -q_B, supply |q_L|");
		/* leakage and K_c from it: 0.5 L/min at 100 bar; at p_s = 28 MPa
		   K_c0 = 8.3333e-6 / (2 sqrt(2.8e7 * 1e7)) = 8.3333e-6 / 3.3466e7 = 2.4901e-13 */
		sv.flow_pressure = NAN;
		sv.leak_flow = 0.5 * LPM;
		tap_rel(eha_servovalve_linear_kc(&sv, 28e6), 2.4900596e-13, 1e-7, "servovalve.linear: K_c0 = q_leak/(2 p_s) from the leakage");
		/* leak at 100 bar: 8.3333e-6 (1 + (1e5/1e7)^2)^-1/4 = 8.3333e-6 (1 - 2.5e-5) */
		tap_rel(eha_servovalve_linear_leak(&sv, 10e6), 0.5 * LPM, 3e-5, "servovalve.linear: leakage 0.5 L/min at 100 bar");
		/* aiding load (p_L < 0 with q_L > 0): loss = (p_s - p_t)(|q_L| + q_l) - p_L q_L, more than eq 11 */
		eha_servovalve_linear_flows(&sv, 0.6e-3, 28e6, 0.0, 7e6, 12e6, &fl);
		double qL = fl.q_a;
		tap_rel(fl.loss_total, 28e6 * (qL + fl.q_leak) + 5e6 * qL, 1e-12, "servovalve.linear: aiding-load loss closes the balance");
		tap_rel(fl.loss_total, 28e6 * fl.q_p - 0.0 * fl.q_t - 7e6 * fl.q_a - 12e6 * fl.q_b, 1e-12,
		        "servovalve.linear: loss = p_P q_P - p_T q_T - p_A q_A - p_B q_B");
	}

	/* orifice law with an explicit gradient: w = 5 mm, C_d = 0.61, rho = 850,
	   x = 0.2 mm, dp_PA = 7 MPa:  q = C_d w x sqrt(2 dp/rho)
	   = 0.61 * 5e-3 * 2e-4 * sqrt(1.4e7/850) = 6.1e-7 * 128.34 = 7.8286e-5 m^3/s
	   times the regularisation (1 + (1e5/7e6)^2)^-1/4 = 1 - 5.1e-5 */
	{
		eha_servovalve_orifice sv = yang_valve();
		sv.rated_flow = NAN;
		sv.area_gradient = 5e-3;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) == 0, "servovalve.orifice: explicit w passes");
		eha_servovalve_orifice_flows(&sv, 850.0, 0.2e-3, 21e6, 0.0, 14e6, 7e6, &fl);
		double want = 0.61 * 5e-3 * 2e-4 * sqrt(2.0 * 7e6 / 850.0) * pow(1.0 + pow(1e5 / 7e6, 2), -0.25);
		tap_rel(fl.q[EHA_SV_PA], want, 1e-12, "servovalve.orifice: q_PA = C_d w x sqrt(2 dp/rho), regularised");
		tap_rel(fl.q[EHA_SV_PA], 7.8286052e-5, 1e-4, "servovalve.orifice: q_PA = 7.83e-5 m^3/s by hand");
		tap_rel(fl.q[EHA_SV_BT], want, 1e-12, "servovalve.orifice: q_BT with the same 7 MPa drop");
		tap_ok(fl.q[EHA_SV_PB] == 0.0 && fl.q[EHA_SV_AT] == 0.0, "servovalve.orifice: P->B and A->T closed for x > 0");
		/* drops balance (21-14 = 7-0): the edge sum is Yang eq 11 */
		tap_rel(fl.loss_total, eha_servovalve_yang_loss(21e6, 0.0, 14e6, 7e6, fl.q[EHA_SV_PA]), 1e-12,
		        "servovalve.orifice: edge losses = Yang eq 11 (14 MPa * q) for a driven load");
		/* reversed: same flows mirrored */
		eha_servovalve_orifice_flows(&sv, 850.0, -0.2e-3, 21e6, 0.0, 7e6, 14e6, &fl);
		tap_rel(fl.q[EHA_SV_PB], want, 1e-12, "servovalve.orifice: x < 0 opens P->B symmetrically");
	}

	/* rated-flow parameterisation: w = q_r/(C_d x_max sqrt(dp_r/rho))
	   = 4e-4 / (0.61 * 1e-3 * sqrt(7e6/840)) = 4e-4 / (0.61e-3 * 91.287) = 7.1832e-3 m */
	{
		eha_servovalve_orifice sv = yang_valve();
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) == 0, "servovalve.orifice: rated flow passes");
		tap_rel(eha_servovalve_area_gradient(&sv, RHO), 7.1832467e-3, 1e-7, "servovalve.orifice: w from 24 L/min @ 70 bar");
		tap_rel(eha_servovalve_orifice_gain(&sv, RHO), 0.61 * 7.1832467e-3 * sqrt(2.0 / RHO), 1e-7,
		        "servovalve.orifice: gain C_d w sqrt(2/rho) = q_r sqrt(2/dp_r)/x_max");
		/* full stroke, A tied to B at the mid pressure: 70 bar across the valve gives 24 L/min
		   (within the regularisation: (1 + (1e5/3.5e6)^2)^-1/4 = 1 - 2.04e-4) */
		eha_servovalve_orifice_flows(&sv, RHO, 1e-3, 7e6, 0.0, 3.5e6, 3.5e6, &fl);
		tap_rel(fl.q[EHA_SV_PA], 24.0 * LPM, 2.1e-4, "servovalve.orifice: rated flow reproduced at 70 bar");
		/* critical centre at x = 0: nothing flows */
		eha_servovalve_orifice_flows(&sv, RHO, 0.0, 28e6, 0.0, 14e6, 14e6, &fl);
		tap_ok(fl.q_p == 0.0 && fl.q_t == 0.0 && fl.loss_total == 0.0, "servovalve.orifice: critical centre shut at x = 0");
	}

	/* underlap 20 um at x = 0, p_S = 21 MPa, p_A = p_B = 10.5 MPa: each edge
	   q = k u sqrt(10.5e6), k = q_r/(x_max sqrt(dp_r/2)) = 4e-4/(1e-3 * 1870.83) = 2.13809e-4,
	   q = 2.13809e-4 * 2e-5 * 3240.37 = 1.38564e-5 m^3/s (0.83 L/min) per edge */
	{
		eha_servovalve_orifice sv = yang_valve();
		sv.underlap = 20e-6;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) == 0, "servovalve.orifice: underlap passes");
		eha_servovalve_orifice_flows(&sv, RHO, 0.0, 21e6, 0.0, 10.5e6, 10.5e6, &fl);
		double reg = pow(1.0 + pow(1e5 / 10.5e6, 2), -0.25);
		tap_rel(fl.q[EHA_SV_PA], 1.3856406e-5 * reg, 1e-7, "servovalve.orifice: underlap edge flow at x = 0");
		tap_ok(fl.q[EHA_SV_PA] == fl.q[EHA_SV_PB] && fl.q[EHA_SV_AT] == fl.q[EHA_SV_BT] && fl.q_a == 0.0,
		       "servovalve.orifice: centred underlapped valve: equal edges, no net port flow");
		tap_rel(fl.q_p, 2.0 * 1.3856406e-5 * reg, 1e-7, "servovalve.orifice: centre flow P->T through both paths");
		/* x = u/2: P->A opens 1.5 u, A->T 0.5 u */
		tap_rel(eha_servovalve_opening(&sv, EHA_SV_PA, 10e-6), 30e-6, 1e-12, "servovalve.orifice: P->A opening x + u");
		tap_rel(eha_servovalve_opening(&sv, EHA_SV_AT, 10e-6), 10e-6, 1e-12, "servovalve.orifice: A->T opening -x + u");
		/* overlap 20 um: closed until x > 20 um, then x - 20 um */
		sv.underlap = -20e-6;
		eha_servovalve_orifice_flows(&sv, RHO, 15e-6, 21e6, 0.0, 10.5e6, 10.5e6, &fl);
		tap_ok(fl.q_p == 0.0 && fl.q_t == 0.0, "servovalve.orifice: overlapped valve shut at 15 um");
		eha_servovalve_orifice_flows(&sv, RHO, 30e-6, 21e6, 0.0, 10.5e6, 10.5e6, &fl);
		tap_rel(fl.q[EHA_SV_PA], 2.13809e-4 * 10e-6 * sqrt(10.5e6) * reg, 1e-5, "servovalve.orifice: opens by x - overlap");
		/* per-edge override: only A->T underlapped */
		sv.underlap = 0.0;
		sv.underlap_at = 5e-6;
		tap_rel(eha_servovalve_opening(&sv, EHA_SV_AT, 0.0), 5e-6, 1e-12, "servovalve.orifice: per-edge underlap override");
		tap_rel(eha_servovalve_opening(&sv, EHA_SV_PB, 0.0), 0.0, 1e-12, "servovalve.orifice: other edges keep 'underlap'");
	}

	/* clearance leakage 0.5 L/min at 100 bar (Yang Table 1).  At p_S = 28 MPa, A and B
	   blocked at 14 MPa: q = 8.3333e-6 sqrt(28/10) = 1.3944e-5 m^3/s, and its power
	   28e6 * 1.3944e-5 = 390.44 W = Yang's DN_v = p_p q_vl10 sqrt(p_p/10 MPa) */
	{
		eha_servovalve_orifice sv = yang_valve();
		sv.leak_flow = 0.5 * LPM;
		eha_servovalve_orifice_flows(&sv, RHO, 0.0, 10e6, 0.0, 5e6, 5e6, &fl);
		tap_rel(fl.q_p, 0.5 * LPM, 2e-4, "servovalve.orifice: leakage 0.5 L/min at 100 bar reproduced");
		eha_servovalve_orifice_flows(&sv, RHO, 0.0, 28e6, 0.0, 14e6, 14e6, &fl);
		tap_rel(fl.loss_leak, 390.44134571590, 1e-4, "servovalve.orifice: leakage loss = Yang DN_v at 28 MPa (390.4 W)");
		tap_rel(fl.loss_leak, fl.loss_total, 1e-12, "servovalve.orifice: centred critical valve: all loss is leakage");
		/* null K_c of the orifice model = the linear model's K_c0 = q_leak(p_s)/(2 p_s) */
		double h = 1e3, qa1, qa2;
		eha_servovalve_orifice_flows(&sv, RHO, 0.0, 28e6, 0.0, 14e6 + h / 2, 14e6 - h / 2, &fl);
		qa1 = fl.q_a;
		eha_servovalve_orifice_flows(&sv, RHO, 0.0, 28e6, 0.0, 14e6 - h / 2, 14e6 + h / 2, &fl);
		qa2 = fl.q_a;
		/* p_L runs from -h to +h: a change of 2 h */
		tap_rel(-(qa1 - qa2) / (2 * h), 2.4900596e-13, 1e-3, "servovalve.orifice: dq_A/dp_L at null = K_c0 of servovalve.linear");
		/* a general point: the power balance closes and every edge loss is >= 0,
		   even with p_A above supply (reverse flow through P->A) */
		sv.underlap = 5e-6;
		eha_servovalve_orifice_flows(&sv, RHO, 0.3e-3, 21e6, 0.5e6, 23e6, 4e6, &fl);
		double bal = 21e6 * fl.q_p - 0.5e6 * fl.q_t - 23e6 * fl.q_a - 4e6 * fl.q_b;
		tap_rel(fl.loss_total, bal, 1e-9, "servovalve.orifice: loss = p_P q_P - p_T q_T - p_A q_A - p_B q_B");
		tap_ok(fl.q[EHA_SV_PA] < 0.0 && fl.loss[0] >= 0 && fl.loss[1] >= 0 && fl.loss[2] >= 0 && fl.loss[3] >= 0,
		       "servovalve.orifice: reverse flow P->A, every edge loss >= 0");
		tap_ok(fl.loss_throttle >= 0.0 && fl.loss_leak >= 0.0, "servovalve.orifice: throttling and leakage parts >= 0");
	}

	/* laminar regularisation: odd, finite slope at 0: C/sqrt(dp_t) */
	tap_ok(eha_servovalve_reg_sqrt(-3e5, 1e5) == -eha_servovalve_reg_sqrt(3e5, 1e5) && eha_servovalve_reg_sqrt(0, 1e5) == 0,
	       "servovalve: regularised root is odd");
	tap_rel(eha_servovalve_reg_sqrt(1.0, 1e5) / 1.0, 1.0 / sqrt(1e5), 1e-9, "servovalve: slope at 0 = 1/sqrt(dp_t)");

	/* descriptor checks */
	{
		eha_servovalve_orifice sv = yang_valve();
		sv.rated_flow = NAN;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) < 0, "servovalve.orifice: no w and no rating refused");
		tap_ok(strstr(err.msg, "servovalve.orifice") && strstr(err.msg, "area_gradient") && strstr(err.msg, "rated_flow"),
		       "servovalve.orifice: message names both ways: %s", err.msg);
		sv = yang_valve();
		sv.area_gradient = 5e-3;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) < 0 && strstr(err.msg, "not both"),
		       "servovalve.orifice: both w and rating refused");
		sv = yang_valve();
		sv.underlap = -1.2e-3;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) < 0, "servovalve.orifice: overlap beyond the stroke refused");
		tap_contains(err.msg, "parameter 'underlap' = -0.0012 m is out of range (accepted: -0.001 .. 0.001 m",
		             "servovalve.orifice: message names parameter, value and range");
		sv = yang_valve();
		sv.underlap_at = 2e-3;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) < 0 && strstr(err.msg, "'underlap_at' = 0.002"),
		       "servovalve.orifice: per-edge underlap checked by its own name: %s", err.msg);
		sv = yang_valve();
		sv.cd = 1.5;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) < 0, "servovalve.orifice: cd > 1 refused");
		tap_contains(err.msg, "parameter 'cd' = 1.5 is out of range (accepted: > 0 and <= 1)", "servovalve.orifice: cd message");
		sv = yang_valve();
		sv.spool.time_constant = 3e-3;
		sv.spool.natural_freq = 600.0;
		sv.spool.damping = 0.7;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) < 0 && strstr(err.msg, "not both"),
		       "servovalve: first and second order spool together refused");
		sv.spool.time_constant = NAN;
		sv.spool.damping = NAN;
		tap_ok(eha_params_check(&eha_servovalve_orifice_desc, &sv, &err) < 0 && strstr(err.msg, "needs 'damping'"),
		       "servovalve: natural_freq without damping refused");
		eha_servovalve_linear lv;
		eha_params_defaults(&eha_servovalve_linear_desc, &lv);
		lv.spool.command_gain = 0.5e-3;
		lv.spool.stroke = 1e-3;
		tap_ok(eha_params_check(&eha_servovalve_linear_desc, &lv, &err) < 0 && strstr(err.msg, "'flow_gain' is required"),
		       "servovalve.linear: flow_gain required: %s", err.msg);
		tap_ok(eha_param_find(&eha_servovalve_linear_desc, "stroke") != NULL &&
		       eha_param_find(&eha_servovalve_orifice_desc, "command_gain") != NULL,
		       "servovalve: spool parameters in both descriptors");
	}
}

static void test_supply(void)
{
	eha_err err;

	/* reservoir unchanged */
	tap_ok(strcmp(eha_reservoir_desc.name, "reservoir") == 0 && eha_reservoir_desc.nparams == 1 &&
	       eha_param_find(&eha_reservoir_desc, "pressure") != NULL, "reservoir: descriptor unchanged");

	/* constant: 28 MPa (Yang 2.1) * 12 L/min = 28e6 * 2e-4 = 5600 W */
	{
		eha_supply_constant s = { 28e6 };
		tap_ok(eha_params_check(&eha_supply_constant_desc, &s, &err) == 0, "supply.constant: passes");
		tap_rel(eha_supply_constant_power(&s, 12.0 * LPM), 5600.0, 1e-12, "supply.constant: p q = 5600 W");
	}

	/* compensated: p_set 21 MPa, q_max 1 L/s; droop default 5 % = 1.05 MPa, full flow up to 19.95 MPa */
	{
		eha_supply_compensated s;
		eha_params_defaults(&eha_supply_compensated_desc, &s);
		s.p_set = 21e6;
		s.q_max = 1e-3;
		tap_ok(eha_params_check(&eha_supply_compensated_desc, &s, &err) == 0, "supply.compensated: passes");
		tap_rel(s.dp_droop, 1.05e6, 1e-12, "supply.compensated: droop defaults to 5 % of p_set");
		tap_rel(eha_supply_compensated_flow(&s, 19e6), 1e-3, 1e-14, "supply.compensated: full flow below the droop band");
		/* band mid point 20.475 MPa: (21 - 20.475)/1.05 = 0.5 */
		tap_rel(eha_supply_compensated_flow(&s, 20.475e6), 0.5e-3, 1e-9, "supply.compensated: half flow mid-band");
		tap_ok(eha_supply_compensated_flow(&s, 21.5e6) == 0.0, "supply.compensated: no flow above p_set");
		tap_rel(eha_supply_compensated_pressure(&s, 0.5e-3), 20.475e6, 1e-12, "supply.compensated: static p(q) inverts q(p)");
		tap_ok(isnan(eha_supply_compensated_pressure(&s, 2e-3)), "supply.compensated: demand above q_max has no pressure");
		/* leakage at 19.95 MPa: q_max (1/0.95 - 1) = 5.2632e-5 */
		tap_rel(eha_supply_compensated_leak(&s, 19.95e6), 1e-3 * (1 / 0.95 - 1), 1e-12, "supply.compensated: leakage from eta_v");
		/* full flow at 19.95 MPa: P_in = p q / eta = 19.95e6 * 1e-3 / 0.85 = 23470.6 W */
		double loss;
		tap_rel(eha_supply_compensated_input_power(&s, 19.95e6, 1e-3, &loss), 23470.588235294, 1e-12,
		        "supply.compensated: P_in = p q/eta at full flow (Yang 4.3: 85 %)");
		tap_rel(loss, 23470.588235294 - 19950.0, 1e-11, "supply.compensated: loss = P_in - p q");
		/* dead head 21 MPa: q_l = 5.2632e-5 * 21/19.95 = 5.5402e-5, eta_hm = 0.85/0.95 = 0.894737,
		   P_in = 21e6 * 5.5402e-5 / 0.894737 = 1300.31 W */
		tap_rel(eha_supply_compensated_input_power(&s, 21e6, 0.0, NULL), 1300.3095975232, 1e-11,
		        "supply.compensated: standby loss at dead head 1300.3 W");
		s.dp_droop = 25e6;
		tap_ok(eha_params_check(&eha_supply_compensated_desc, &s, &err) < 0 && strstr(err.msg, "'dp_droop' = 2.5e+07"),
		       "supply.compensated: droop larger than p_set refused: %s", err.msg);
		s.dp_droop = 1e6;
		s.efficiency = 0.97;
		tap_ok(eha_params_check(&eha_supply_compensated_desc, &s, &err) < 0 && strstr(err.msg, "'efficiency' = 0.97"),
		       "supply.compensated: overall above volumetric efficiency refused: %s", err.msg);
	}

	/* relief: 12 L/min fixed pump into 1 L, relief at 28 MPa (q_nom = pump flow,
	   override 10 % = 2.8 MPa), beta 1.6e9 (Yang Table 1) */
	{
		eha_supply_relief s;
		eha_params_defaults(&eha_supply_relief_desc, &s);
		s.pump_flow = 12.0 * LPM;
		s.volume = 1e-3;
		s.relief.p_open = 28e6;
		tap_ok(eha_params_check(&eha_supply_relief_desc, &s, &err) == 0, "supply.relief: passes");
		tap_ok(s.relief.q_nom == s.pump_flow && fabs(s.relief.p_override - 2.8e6) < 1e-6,
		       "supply.relief: q_nom = pump flow, override 10 %% of p_open by default");
		/* at 29.4 MPa: 2e-4 * 1.4/2.8 = 1e-4 */
		tap_rel(eha_supply_relief_flow(&s, 29.4e6), 1e-4, 1e-12, "supply.relief: relief flow (valve.h law)");
		tap_ok(eha_supply_relief_flow(&s, 27e6) == 0.0, "supply.relief: relief shut below p_open");
		/* dp/dt = 1.6e9/1e-3 (2e-4 - 1e-4 - 5e-5) = 1.6e12 * 5e-5 = 8e7 Pa/s */
		tap_rel(eha_supply_relief_dpdt(&s, 1.6e9, 29.4e6, 5e-5), 8e7, 1e-9, "supply.relief: dp/dt = beta/V (q_p - q_r - q_out)");
		tap_rel(eha_supply_volume_dpdt(1.6e9, 1e-3, 2e-4, 1e-4, 5e-5), 8e7, 1e-9, "supply: volume dp/dt helper");
		/* steady: 28 + 2.8 (2e-4 - 1e-4)/2e-4 = 29.4 MPa; no demand 30.8 MPa */
		tap_rel(eha_supply_relief_steady(&s, 1e-4), 29.4e6, 1e-12, "supply.relief: steady pressure at 6 L/min demand");
		tap_near(eha_supply_relief_dpdt(&s, 1.6e9, eha_supply_relief_steady(&s, 1e-4), 1e-4), 0.0, 1e-3,
		         "supply.relief: dp/dt = 0 at the steady pressure");
		tap_rel(eha_supply_relief_p0(&s), 30.8e6, 1e-12, "supply.relief: initial pressure = steady at no demand");
		tap_ok(isnan(eha_supply_relief_steady(&s, 3e-4)), "supply.relief: no steady state when demand exceeds the pump");
		/* P_in = 30.8e6 * 2e-4 / 0.85 = 7247.06 W, relief dissipates 30.8e6 * 2e-4 = 6160 W */
		double rl;
		tap_rel(eha_supply_relief_input_power(&s, 30.8e6, &rl), 7247.0588235294, 1e-11, "supply.relief: P_in = p q_pump/eta");
		tap_rel(rl, 6160.0, 1e-12, "supply.relief: relief loss p q_relief");
		eha_params_defaults(&eha_supply_relief_desc, &s);
		s.pump_flow = 2e-4;
		s.relief.p_open = 28e6;
		tap_ok(eha_params_check(&eha_supply_relief_desc, &s, &err) < 0, "supply.relief: volume required");
		tap_contains(err.msg, "supply.relief: parameter 'volume' is required (in m^3)", "supply.relief: message names it");
	}
}

/*
** The cavitation compliance of fluid.h against its closed form.  Defaults:
** p_amb = p_rel = 101325 Pa, p_vap = 1000 Pa, a = 0.01; K = 100325 Pa.
*/
static void test_cavitation(void)
{
	eha_fluid f;
	eha_err err;
	eha_params_defaults(&eha_fluid_desc, &f);
	double phi;
	/* above the gas-release pressure: exactly nothing */
	tap_ok(eha_fluid_gas_compliance(&f, 0.0, &phi) == 0.0 && phi == 0.0, "cavitation: none at 0 Pa gauge (= p_rel)");
	tap_ok(eha_fluid_gas_compliance(&f, 5e5, &phi) == 0.0 && eha_fluid_stiffness(&f, 5e5) == f.bulk_modulus,
	       "cavitation: none above p_rel, stiffness = bulk modulus");
	/* at p_abs = 51325 Pa: u = 50000, w = 50325, K = 100325
	   phi = 0.01 u^2/(K w) = 4.9516e-3, C = 0.01 u (2w + u)/(K w^2) = 2.9646e-7 1/Pa */
	double p = 51325.0 - 101325.0, u = 50000.0, w = 50325.0, K = 100325.0;
	double c = eha_fluid_gas_compliance(&f, p, &phi);
	tap_rel(phi, 0.01 * u * u / (K * w), 1e-12, "cavitation: phi = a u^2/(K w) at half an atmosphere");
	tap_rel(c, 0.01 * u * (2 * w + u) / (K * w * w), 1e-12, "cavitation: C = a u (2w + u)/(K w^2)");
	/* C is -dphi/dp: central difference */
	double h = 1.0, pp, pm;
	eha_fluid_gas_compliance(&f, p + h, &pp);
	eha_fluid_gas_compliance(&f, p - h, &pm);
	tap_rel(-(pp - pm) / (2 * h), c, 1e-6, "cavitation: C = -dphi/dp (central difference)");
	/* continuous at p_rel (zero slope): C just below it is tiny */
	tap_ok(eha_fluid_gas_compliance(&f, -1.0, NULL) < 1e-11, "cavitation: C -> 0 at p_rel (C1 onset)");
	/* the floor: towards p_vap the stiffness vanishes */
	tap_ok(eha_fluid_stiffness(&f, 1000.0 + 1.0 - 101325.0) < 1e-3 * f.bulk_modulus,
	       "cavitation: stiffness < 1e-3 beta within 1 Pa of the vapour pressure");
	tap_ok(eha_fluid_stiffness(&f, -2e5) > 0.0 && isfinite(eha_fluid_stiffness(&f, -2e5)),
	       "cavitation: a trial state below vacuum stays finite and positive");
	f.vapour = 2e5;
	tap_ok(eha_params_check(&eha_fluid_desc, &f, &err) < 0, "cavitation: vapour above gas release refused");
	tap_contains(err.msg, "'vapour_pressure' = 200000 Pa must be below 'gas_release_pressure'", "cavitation: ... named");
}

int main(void)
{
	test_fluid();
	test_cavitation();
	test_line();
	test_servovalve();
	test_supply();
	return tap_done();
}
