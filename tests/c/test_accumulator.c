/*
** test_accumulator.c -- the gas-charged accumulator (model/accumulator.h)
** against closed forms worked by hand, numerical derivatives and a
** trapezoid integral, and its parameter checks through eha_params_check.
**
** The test accumulator: precharge p0 = 1 MPa gauge, V0 = 1 L, ambient
** p_a = 0.1 MPa (round, so the hand values are short; one test uses the
** fluid's default ambient), so the absolute precharge P0 = 1.1 MPa and
** P0 V0 = 1100 J.
*/
#include <math.h>
#include <string.h>

#include "model/accumulator.h"
#include "model/fluid.h"
#include "model/registry.h"
#include "tap.h"

static const double P0G = 1e6, V0 = 1e-3, PA = 1e5;

static eha_accumulator acc(double n, double p_start)
{
	return (eha_accumulator){ .precharge_pressure = P0G, .gas_volume = V0, .polytropic_index = n,
	                          .pressure = p_start };
}

/* trapezoid integral of the gauge pressure p(v) over [v0, v1], N pieces */
static double trapezoid(const eha_accumulator *a, double v0, double v1, int N)
{
	double h = (v1 - v0) / N, s = 0.5 * (eha_accumulator_pressure(a, PA, v0, NULL) + eha_accumulator_pressure(a, PA, v1, NULL));
	for (int i = 1; i < N; i++)
		s += eha_accumulator_pressure(a, PA, v0 + i * h, NULL);
	return s * h;
}

static void test_registry_and_params(void)
{
	eha_err err;
	char name[160];

	const eha_component_desc *d = eha_kind_find("accumulator");
	tap_ok(d == &eha_accumulator_desc, "the registry has the kind 'accumulator'");
	tap_ok(d && strcmp(d->family, "accumulator") == 0 && d->ops == NULL,
	       "its family is 'accumulator', no operations table");
	tap_ok(eha_kind_in_family("accumulator", "accumulator") == &eha_accumulator_desc,
	       "eha_kind_in_family finds it in its family");

	eha_accumulator a;
	eha_params_defaults(&eha_accumulator_desc, &a);
	tap_near(a.polytropic_index, 1.4, 0.0, "default polytropic_index (adiabatic nitrogen)");
	tap_ok(isnan(a.precharge_pressure) && isnan(a.gas_volume) && isnan(a.pressure),
	       "precharge_pressure, gas_volume and pressure have no default");
	tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) != 0, "nothing given: refused");
	tap_contains(err.msg, "accumulator: parameter 'precharge_pressure' is required", "the message names it");

	a = acc(1.4, 3e6);
	tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) == 0, "a valid accumulator passes");

	/* the cross-parameter check: the filling pressure below the precharge */
	a = acc(1.4, 5e5);
	err.msg[0] = '\0';
	tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) != 0, "pressure 0.5 MPa < precharge 1 MPa: refused");
	tap_contains(err.msg, "accumulator: parameter 'pressure' = 500000 Pa", "the message names component, parameter, value");
	tap_contains(err.msg, "precharge_pressure = 1e+06 Pa", "and the precharge it must reach");

	a = acc(1.4, P0G);
	tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) == 0, "pressure == precharge_pressure is accepted");

	double bad_n[] = { 0.99, 1.7 }, good_n[] = { 1.0, 1.67 };
	for (int i = 0; i < 2; i++) {
		a = acc(bad_n[i], 3e6);
		err.msg[0] = '\0';
		snprintf(name, sizeof name, "polytropic_index %g refused", bad_n[i]);
		tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) != 0, "%s", name);
		tap_contains(err.msg, "(accepted: 1 .. 1.67)", "the message gives the range");
		a = acc(good_n[i], 3e6);
		tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) == 0, "polytropic_index %g accepted", good_n[i]);
	}
	a = acc(1.4, 3e6);
	a.precharge_pressure = 0.0;
	err.msg[0] = '\0';
	tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) != 0, "precharge_pressure 0 refused");
	tap_contains(err.msg, "accumulator: parameter 'precharge_pressure' = 0 Pa is out of range", "the message names it");
	a = acc(1.4, 3e6);
	a.gas_volume = -1e-3;
	tap_ok(eha_params_check(&eha_accumulator_desc, &a, &err) != 0, "gas_volume -1 L refused");
}

static void test_isothermal(void)
{
	eha_accumulator a = acc(1.0, 3e6);
	/* n = 1: P V_g = P0 V0 = 1.1e6 * 1e-3 = 1100 J.  At p = 3 MPa (P = 3.1 MPa)
	   V_g = 1100 / 3.1e6, V_l = V0 (1 - 1.1/3.1) = 1e-3 * 2/3.1 = 6.451612903225806e-4 m^3 */
	double v1 = eha_accumulator_volume(&a, PA, 3e6);
	tap_rel(v1, 6.451612903225806e-4, 1e-12, "isothermal: V_l(3 MPa) = V0 (1 - P0/P)");
	double v2 = eha_accumulator_volume(&a, PA, 2e7);
	tap_rel((3e6 + PA) * (V0 - v1), 1100.0, 1e-12, "isothermal: P V_g = P0 V0 at 3 MPa");
	tap_rel((2e7 + PA) * (V0 - v2), 1100.0, 1e-12, "isothermal: P V_g = P0 V0 at 20 MPa");
	/* C = P0 V0 / P^2 = 1100 / 3.1e6^2 = 1.1446409989594173e-10 m^3/Pa */
	tap_rel(eha_accumulator_compliance(&a, PA, 3e6), 1.1446409989594173e-10, 1e-12,
	        "isothermal: compliance P0 V0 / P^2 at 3 MPa");
	/* from empty to V0/2 (start state at the precharge, V_s = 0):
	   E = P0 V0 ln 2 - p_a V0/2 = 1100 ln 2 - 50 = 712.4618986159398 J */
	eha_accumulator e = acc(1.0, P0G);
	tap_rel(eha_accumulator_energy(&e, PA, V0 / 2), 712.4618986159398, 1e-12,
	        "isothermal: E(V0/2) from empty = P0 V0 ln 2 - p_a V0/2");
}

static void test_adiabatic(void)
{
	eha_accumulator a = acc(1.4, 3e6);
	eha_accumulator_state st = EHA_ACCUMULATOR_FULL;
	/* halving the gas volume: P = P0 2^1.4 = 1.1e6 * 2.6390158215457884,
	   gauge p = 2802917.403700367 Pa */
	double p = eha_accumulator_pressure(&a, PA, V0 / 2, &st);
	tap_rel(p, 2802917.403700367, 1e-12, "adiabatic: p(V0/2) = P0 2^1.4 - p_a");
	tap_ok(st == EHA_ACCUMULATOR_CHARGED, "adiabatic: V0/2 stored is CHARGED");
	tap_rel(eha_accumulator_volume(&a, PA, 2802917.403700367), V0 / 2, 1e-12, "adiabatic: V_l(P0 2^1.4 - p_a) = V0/2");
	/* from empty to V0/2: E = P0 V0 (2^0.4 - 1)/0.4 - p_a V0/2
	   = 1100 * 0.3195079107728942 / 0.4 - 50 = 828.646754625459 J */
	eha_accumulator e = acc(1.4, P0G);
	tap_rel(eha_accumulator_energy(&e, PA, V0 / 2), 828.646754625459, 1e-12,
	        "adiabatic: E(V0/2) from empty = P0 V0 (2^0.4 - 1)/0.4 - p_a V0/2");
	/* the start state V_s = V0 (1 - (1.1/3.1)^(1/1.4)) */
	tap_rel(eha_accumulator_start_volume(&a, PA), V0 * (1.0 - pow(1.1 / 3.1, 1.0 / 1.4)), 1e-12,
	        "adiabatic: start volume at 3 MPa = V0 (1 - (P0/P)^(1/n))");
	tap_near(eha_accumulator_start_volume(&e, PA), 0.0, 0.0, "start at the precharge: V_s = 0 exactly");
}

static void test_round_trip(void)
{
	double ns[] = { 1.0, 1.2, 1.4, 1.67 }, ps[] = { 1.0001e6, 3e6, 2e7, 3.5e7 };
	double worst = 0.0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			eha_accumulator a = acc(ns[i], 3e6);
			double v = eha_accumulator_volume(&a, PA, ps[j]);
			double r = fabs(eha_accumulator_pressure(&a, PA, v, NULL) / ps[j] - 1.0);
			if (r > worst)
				worst = r;
		}
	tap_near(worst, 0.0, 1e-12, "p(V_l(p)) = p for n = 1, 1.2, 1.4, 1.67 and p = 1.0001 .. 35 MPa (worst rel. error)");
}

static void test_empty_and_full(void)
{
	eha_accumulator a = acc(1.4, 3e6);
	eha_accumulator_state st = EHA_ACCUMULATOR_CHARGED;
	tap_near(eha_accumulator_volume(&a, PA, P0G), 0.0, 0.0, "V_l(precharge) = 0");
	tap_near(eha_accumulator_volume(&a, PA, 5e5), 0.0, 0.0, "V_l(below precharge) = 0");
	tap_near(eha_accumulator_volume(&a, PA, -2e5), 0.0, 0.0, "V_l(below ambient) = 0, no NaN");
	tap_near(eha_accumulator_pressure(&a, PA, 0.0, &st), P0G, 0.0, "p(0) = precharge");
	tap_ok(st == EHA_ACCUMULATOR_EMPTY, "V_l = 0: reported EMPTY");
	st = EHA_ACCUMULATOR_CHARGED;
	tap_near(eha_accumulator_pressure(&a, PA, -1e-5, &st), P0G, 0.0, "p(-10 mL) = precharge");
	tap_ok(st == EHA_ACCUMULATOR_EMPTY, "V_l < 0: reported EMPTY");
	/* continuity at empty: p(dv) - p0 = n P0 dv/V0 = 1.4 * 1.1e6 * 1e-9 = 1.54e-3 Pa */
	tap_near(eha_accumulator_pressure(&a, PA, 1e-12, NULL) - P0G, 1.54e-3, 1e-8, "p(1e-12 m^3) - p0 = n P0 dV/V0");
	tap_near(eha_accumulator_compliance(&a, PA, 5e5), 0.0, 0.0, "compliance below precharge = 0");
	/* at the precharge: V0 / (n P0) = 1e-3 / (1.4 * 1.1e6) = 6.493506493506494e-10 */
	tap_rel(eha_accumulator_compliance(&a, PA, P0G), 6.493506493506494e-10, 1e-12,
	        "compliance at precharge (right derivative) = V0 / (n P0)");

	/* the gas floor: V_g >= 1e-6 V0, p_max = P0 (1e-6)^-1.4 - p_a = 1.1e6 * 10^8.4 - 1e5 */
	double pmax = 1.1e6 * pow(10.0, 8.4) - PA;
	st = EHA_ACCUMULATOR_CHARGED;
	double p = eha_accumulator_pressure(&a, PA, V0, &st);
	tap_rel(p, pmax, 1e-9, "V_l = V0: the gas floor's pressure, finite");
	tap_ok(st == EHA_ACCUMULATOR_FULL, "V_l = V0: reported FULL");
	tap_rel(eha_accumulator_pressure(&a, PA, 2 * V0, NULL), pmax, 1e-9, "V_l = 2 V0: still the floor's pressure");
	tap_ok(isfinite(eha_accumulator_energy(&a, PA, 2 * V0)) && eha_accumulator_energy(&a, PA, 2 * V0) >
	       eha_accumulator_energy(&a, PA, V0), "energy past the floor finite and increasing");
	tap_ok(eha_accumulator_volume(&a, PA, 1e12) < V0, "V_l(1 TPa) < V0");
}

static void test_compliance_difference(void)
{
	double ns[] = { 1.0, 1.2, 1.4 }, ps[] = { 1.5e6, 3e6, 2e7 };
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			eha_accumulator a = acc(ns[i], 3e6);
			double h = 1e-4 * ps[j];
			double cd = (eha_accumulator_volume(&a, PA, ps[j] + h) - eha_accumulator_volume(&a, PA, ps[j] - h)) / (2 * h);
			char name[96];
			snprintf(name, sizeof name, "n = %g, p = %g MPa: compliance = central difference of V_l (h = 1e-4 p)",
			         ns[i], ps[j] / 1e6);
			tap_rel(eha_accumulator_compliance(&a, PA, ps[j]), cd, 1e-7, name);
		}
}

static void test_energy(void)
{
	double ns[] = { 1.0, 1.2, 1.4 };
	char name[128];
	for (int i = 0; i < 3; i++) {
		eha_accumulator a = acc(ns[i], 3e6);
		double vs = eha_accumulator_start_volume(&a, PA);
		snprintf(name, sizeof name, "n = %g: E(start) = 0", ns[i]);
		tap_near(eha_accumulator_energy(&a, PA, vs), 0.0, 1e-12, name);
		/* compression from 3 MPa to 30 MPa: the trapezoid of the gauge pressure,
		   1e5 pieces (its error ~ dv^2/12 p'' ~ 1e-9 relative) */
		double v1 = eha_accumulator_volume(&a, PA, 3e7);
		snprintf(name, sizeof name, "n = %g: E(30 MPa) = trapezoid of (P - p_a) dV from 3 MPa", ns[i]);
		tap_rel(eha_accumulator_energy(&a, PA, v1), trapezoid(&a, vs, v1, 100000), 1e-6, name);
		/* expansion from 3 MPa to empty: negative, the trapezoid run backwards */
		snprintf(name, sizeof name, "n = %g: E(empty) = trapezoid from 3 MPa down to V_l = 0", ns[i]);
		tap_rel(eha_accumulator_energy(&a, PA, 0.0), trapezoid(&a, vs, 0.0, 100000), 1e-6, name);
		/* the ledger identity: dE/dV_l = p (so dE/dt = p q), central differences */
		double vols[] = { -2e-4, 0.5 * vs, vs, v1 }, worst = 0.0;
		for (int k = 0; k < 4; k++) {
			double h = 1e-6 * V0, v = vols[k];
			double d = (eha_accumulator_energy(&a, PA, v + h) - eha_accumulator_energy(&a, PA, v - h)) / (2 * h);
			double r = fabs(d / eha_accumulator_pressure(&a, PA, v, NULL) - 1.0);
			if (r > worst)
				worst = r;
		}
		snprintf(name, sizeof name, "n = %g: dE/dV_l = p(V_l) at -0.2 L, V_s/2, V_s, V(30 MPa) (worst rel.)", ns[i]);
		tap_near(worst, 0.0, 1e-7, name);
		/* empty: E(v < 0) = E(0) + p0 v exactly as a line */
		snprintf(name, sizeof name, "n = %g: E(-0.1 L) = E(0) - p0 * 0.1 L", ns[i]);
		tap_rel(eha_accumulator_energy(&a, PA, -1e-4), eha_accumulator_energy(&a, PA, 0.0) - P0G * 1e-4, 1e-12, name);
	}
	/* n -> 1: the expm1 form is continuous with the logarithm (no cancellation) */
	eha_accumulator a1 = acc(1.0, 3e6), an = acc(1.0 + 1e-9, 3e6);
	double v = eha_accumulator_volume(&a1, PA, 3e7);
	tap_rel(eha_accumulator_energy(&an, PA, v), eha_accumulator_energy(&a1, PA, v), 1e-7,
	        "n = 1 + 1e-9: E equals the isothermal E to 1e-7");
}

static void test_fluid_ambient(void)
{
	eha_fluid f;
	eha_params_defaults(&eha_fluid_desc, &f);
	eha_accumulator a = acc(1.4, 2.5e6);
	double v = eha_accumulator_start_volume(&a, f.ambient);
	/* V_s = V0 (1 - (1.101325/2.601325)^(1/1.4)) */
	tap_rel(v, V0 * (1.0 - pow((1e6 + 101325.0) / (2.5e6 + 101325.0), 1.0 / 1.4)), 1e-12,
	        "with the fluid's default ambient (101325 Pa): start volume at 2.5 MPa");
	tap_rel(eha_accumulator_pressure(&a, f.ambient, v, NULL), 2.5e6, 1e-12, "and back to 2.5 MPa");
}

/* the worked case of man/ehalab-lua.7 (eha.accumulator): 0.5 L precharged to
   10 bar, n = 1.4, ambient 101325 Pa, filled to 15 bar; the page prints four
   significant figures, so 5e-4 relative.  The same closed forms evaluated in
   plain Python (and the energy by a 1e5-piece trapezoid, 116.84500 J) gave
   0.117305 L, 0.067516 L, 116.845 J, -143.506 J, 0.0170705 L/bar. */
static void test_man_page_case(void)
{
	eha_accumulator a = { .precharge_pressure = 1e6, .gas_volume = 0.5e-3, .polytropic_index = 1.4, .pressure = 1.5e6 };
	double pa = 101325.0, vs = eha_accumulator_start_volume(&a, pa), v2 = eha_accumulator_volume(&a, pa, 2e6);
	tap_rel(vs * 1e3, 0.1173, 5e-4, "man page: V_s = V_l(15 bar) = 0.1173 L");
	tap_rel((v2 - vs) * 1e3, 0.0675, 5e-4, "man page: V_l(20 bar) - V_s = 0.0675 L");
	tap_rel(eha_accumulator_energy(&a, pa, v2), 116.8, 5e-4, "man page: E(V_l(20 bar)) = 116.8 J");
	tap_rel(eha_accumulator_energy(&a, pa, 0.0), -143.5, 5e-4, "man page: E(0) = -143.5 J");
	double c = eha_accumulator_compliance(&a, pa, 1.5e6);
	tap_rel(c * 1e8, 0.01707, 5e-4, "man page: C(15 bar) = 0.01707 L/bar");
	tap_rel(1.0 / (c * 1e8), 58.58, 5e-4, "man page: K = 1/C = 58.58 bar/L");
}

int main(void)
{
	test_registry_and_params();
	test_isothermal();
	test_adiabatic();
	test_round_trip();
	test_empty_and_full();
	test_compliance_difference();
	test_energy();
	test_fluid_ambient();
	test_man_page_case();
	return tap_done();
}
