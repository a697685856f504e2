/*
** test_thermal.c -- the thermal rating (design/thermal.h, Frischemeier 3.3,
** eqs 5-7) against values computed by hand, written out next to each check:
** three duty points, dTheta_min = 90 - 50 = 40 K, c_f m = 900 J/K.
*/
#include "tap.h"

#include "design/thermal.h"

/* eq 5's energies: 50 W for 600 s, 800 W (2000 W in, 1200 W out) for 60 s, 25 W for 1000 s */
static const eha_thermal_point pts[] = { { 30000.0, 600.0 }, { 48000.0, 60.0 }, { 25000.0, 1000.0 } };

static eha_thermal_in base(void)
{
	return (eha_thermal_in){ .points = pts, .n = 3, .alpha_acc = 10.0, .kappa = 0.5, .c_f = 900.0, .mass = 1.0,
	                         .theta_env = 323.15, .theta_fluid = 363.15, .t_op = NAN, .alpha_eha = NAN,
	                         .area_eha = NAN };
}

static void bad(eha_thermal_in in, const char *frag, const char *name)
{
	eha_thermal o;
	eha_err e = { "" };
	int rc = eha_thermal_rate(&in, &o, NULL, &e);
	tap_ok(rc < 0, "%s is refused", name);
	tap_contains(e.msg, frag, name);
}

int main(void)
{
	eha_thermal o;
	eha_thermal_pt_out pt[3];
	eha_err e = { "" };

	/* the single equations */
	tap_near(eha_thermal_eq6(8.0, 900.0, 40.0, 60.0), 45600.0, 1e-9, "eq 6: 8 W/K 40 K 60 s / 2 + 900 J/K 40 K = 45600 J");
	tap_near(eha_thermal_eq7(48000.0, 900.0, 40.0, 0.5, 10.0, 60.0), 0.5, 1e-15,
	         "eq 7: 2 0.5 (48000 - 36000) / (10 40 60) = 0.5 m^2");
	tap_near(eha_thermal_alphaA(48000.0, 900.0, 40.0, 60.0), 10.0, 1e-13, "eq 6 for alpha A: 2 12000 / (40 60) = 10 W/K");
	tap_near(eha_thermal_t_spread(48000.0, 900.0, 40.0, 8.0), 75.0, 1e-12, "eq 6 for T*_op, dE fixed: 2 12000 / (8 40) = 75 s");
	tap_near(eha_thermal_t_reach(800.0, 900.0, 40.0, 8.0), 56.25, 1e-12,
	         "eq 6 for T*_op, dE = P T: 36000 / (800 - 8 40 / 2) = 56.25 s");
	tap_ok(isinf(eha_thermal_t_reach(160.0, 900.0, 40.0, 8.0)), "t_reach: P = alpha A dTheta / 2 = 160 W never reaches");
	/* t_reach closes eq 6: at 56.25 s the energy 800 W T equals its right-hand side */
	tap_near(800.0 * 56.25, eha_thermal_eq6(8.0, 900.0, 40.0, 56.25), 1e-9, "t_reach: P T = eq 6 at T (45000 J)");
	/* eq 7 with kappa = 1 and alpha_Acc = alpha_EHA is eq 6's required surface */
	tap_near(eha_thermal_eq7(48000.0, 900.0, 40.0, 1.0, 10.0, 60.0), eha_thermal_alphaA(48000.0, 900.0, 40.0, 60.0) / 10.0,
	         1e-15, "eq 7 with kappa = 1 is eq 6's alpha A over alpha_Acc (1 m^2)");

	/* the whole rating, no design given */
	eha_thermal_in in = base();
	int rc = eha_thermal_rate(&in, &o, pt, &e);
	tap_ok(rc == 0, "rating: accepted (%s)", rc == 0 ? "" : e.msg);
	tap_ok(o.worst == 1, "eq 5: the worst point is the second (48 kJ), got %d", o.worst + 1);
	tap_near(o.dE_max, 48000.0, 0.0, "eq 5: dE_loss,max = 48000 J");
	tap_near(o.dtheta, 40.0, 1e-12, "dTheta_min = 363.15 - 323.15 = 40 K");
	tap_near(o.t_op, 60.0, 0.0, "T*_op defaults to the worst point's 60 s");
	tap_near(o.heat_capacity, 36000.0, 1e-9, "c_f m dTheta_min = 900 1 40 = 36000 J");
	tap_near(o.bracket, 12000.0, 1e-9, "the bracket 48000 - 36000 = 12000 J");
	tap_ok(!o.self_sufficient, "the heat capacity does not suffice");
	tap_near(o.area_acc, 0.5, 1e-14, "eq 7: A_Acc = 0.5 m^2");
	tap_near(o.alphaA_req, 10.0, 1e-12, "eq 6: the required alpha_EHA A_EHA = 10 W/K");
	tap_ok(!o.has_design && isinf(o.t_reach) && o.reach_point == -1, "no design: no t_reach");
	tap_near(pt[0].power, 50.0, 1e-12, "point 1's mean loss power 30000 J / 600 s = 50 W");
	tap_near(pt[1].power, 800.0, 1e-12, "point 2's mean loss power 800 W");

	/* T*_op given */
	in.t_op = 120.0;
	eha_thermal_rate(&in, &o, NULL, &e);
	tap_near(o.area_acc, 0.25, 1e-14, "eq 7 with T*_op = 120 s: 2 0.5 12000 / (10 40 120) = 0.25 m^2");

	/* a design: alpha_EHA A_EHA = 10 W/(m^2 K) 0.8 m^2 = 8 W/K */
	in = base();
	in.alpha_eha = 10.0;
	in.area_eha = 0.8;
	rc = eha_thermal_rate(&in, &o, pt, &e);
	tap_ok(rc == 0 && o.has_design, "a design: accepted");
	tap_near(o.alphaA, 8.0, 1e-14, "alpha A = 8 W/K");
	tap_near(o.E_cap, 45600.0, 1e-9, "eq 6's right-hand side for the design: 9600 + 36000 = 45600 J");
	tap_near(o.theta_end, 323.15 + 48000.0 / 1140.0, 1e-10,
	         "eq 6 for dTheta: 323.15 K + 48000 / (8 60 / 2 + 900) = 365.2553 K");
	tap_near(o.t_spread, 75.0, 1e-12, "t_spread = 75 s");
	tap_near(o.p_carry, 160.0, 1e-12, "alpha A dTheta / 2 = 160 W");
	tap_near(o.t_reach, 56.25, 1e-12, "t_reach: the 800 W point reaches 90 degC at 56.25 s");
	tap_ok(o.reach_point == 1 && isinf(pt[0].t_reach) && isinf(pt[2].t_reach),
	       "t_reach: only the 800 W point reaches (50 W and 25 W are below 160 W)");

	/* self-sufficient: 2 kg store 72000 J > 48000 J */
	in = base();
	in.mass = 2.0;
	in.alpha_eha = 10.0;
	in.area_eha = 0.8;
	eha_thermal_rate(&in, &o, NULL, &e);
	tap_ok(o.self_sufficient, "2 kg: the heat capacity 72000 J holds the worst 48000 J");
	tap_near(o.bracket, -24000.0, 1e-9, "the bracket 48000 - 72000 = -24000 J");
	tap_ok(o.area_acc == 0.0 && o.alphaA_req == 0.0 && o.t_spread == 0.0,
	       "self-sufficient: no surface, no alpha A needed, no least time");
	tap_near(o.theta_end, 323.15 + 48000.0 / (240.0 + 1800.0), 1e-10, "self-sufficient: it ends at 346.68 K, below 363.15 K");
	/* the edge: exactly the heat capacity */
	static const eha_thermal_point edge[] = { { 36000.0, 60.0 } };
	in = base();
	in.points = edge;
	in.n = 1;
	eha_thermal_rate(&in, &o, NULL, &e);
	tap_ok(o.self_sufficient && o.area_acc == 0.0, "dE = c m dTheta exactly: self-sufficient (bracket <= 0)");

	/* bad input */
	in = base();
	in.theta_fluid = in.theta_env;
	bad(in, "theta_fluid_max = 323.15 K (50.00 degC) must be above theta_env_max", "theta_fluid_max = theta_env_max");
	in = base();
	in.theta_fluid = 300.0;
	bad(in, "accepted: theta_fluid_max > theta_env_max", "theta_fluid_max below theta_env_max");
	in = base();
	in.kappa = 0.0;
	bad(in, "kappa_loss = 0 is out of range (accepted: (0, 1]", "kappa_loss = 0");
	in.kappa = 1.2;
	bad(in, "kappa_loss = 1.2 is out of range", "kappa_loss = 1.2");
	in = base();
	in.alpha_acc = -5.0;
	bad(in, "alpha_acc = -5 W/(m^2 K) is out of range (accepted: > 0", "alpha_acc < 0");
	in = base();
	in.alpha_eha = 0.0;
	in.area_eha = 1.0;
	bad(in, "alpha_eha = 0 W/(m^2 K) is out of range", "alpha_eha = 0");
	in = base();
	in.alpha_eha = 10.0;
	bad(in, "area_eha is missing", "alpha_eha without area_eha");
	in = base();
	in.n = 0;
	bad(in, "the duty list is empty", "an empty duty list");
	static const eha_thermal_point zero_t[] = { { 100.0, 0.0 } };
	in = base();
	in.points = zero_t;
	in.n = 1;
	bad(in, "duty point 1: its operating time T_op = 0 s must be > 0", "a zero operating time");
	in = base();
	in.mass = 0.0;
	bad(in, "mass = 0 kg is out of range", "mass = 0");
	in = base();
	in.t_op = -1.0;
	bad(in, "t_op = -1 s is out of range", "t_op < 0");
	return tap_done();
}
