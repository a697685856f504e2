/*
** test_weight.c -- the weight and envelope estimates of design/weight.h
** (Frischemeier section 4, tables 1 and 2): each regression form against a
** value worked by hand, the pump's and the cuboid's closed forms, the l/d
** rules on a constructed body where each rule binds in turn, the whole
** estimate's envelope and what it reports, and the refusals.
**
** The constructed body: V = (pi/4) 0.1^3 m^3, so that cbrt(4 V / pi) =
** 0.1 m and a body of l/d = r has d = 0.1 r^(-1/3), l = 0.1 r^(2/3); the
** l/d values below are powers of 2 (and 2 sqrt 2), so the hand values are
** exact: r = 2 sqrt 2 gives l = 0.2, d = 0.1/sqrt 2; r = 1.953125 = (5/4)^3
** gives d = 0.08, l = 0.15625; r = 4.096 = (1.6)^3 gives d = 0.0625, l = 0.256.
*/
#include "tap.h"

#include <math.h>

#include "design/weight.h"

#define PI 3.14159265358979323846

static const double V100 = PI / 4 * 1e-3;  /* cbrt(4 V / pi) = 0.1 m */

static void regressions(void)
{
	/* table 1: m = k0 + k1 V_H + k2 n_V, 10 kg + 1e4 kg/m^3 x 5e-4 m^3 + 2 kg x 4 = 23 kg */
	tap_near(eha_wt_cylinder_mass((double[]){ 10, 1e4, 2 }, 5e-4, 4), 23.0, 1e-12, "table 1 cylinder: 10 + 5 + 8 kg");
	/* m = k0 + k1 V_g: 1 kg + 1e6 kg/(m^3/rad) x 1e-6 m^3/rad */
	tap_near(eha_wt_pump_mass((double[]){ 1, 1e6 }, 1e-6), 2.0, 1e-12, "table 1 pump: 1 + 1 kg");
	/* m = k0 (P/n)^k1: 2 (1000 W / 100 rad/s)^0.5 = 2 sqrt 10 */
	tap_near(eha_wt_motor_mass((double[]){ 2, 0.5 }, 1000.0 / 100.0), 2 * sqrt(10.0), 1e-12,
	         "table 1 motor: 2 (10 N m)^0.5 = 6.3246 kg");
	tap_near(eha_wt_motor_mass((double[]){ 1.25, 0.9 }, 4.0), 1.25 * 3.4822022531844965, 1e-12,
	         "table 1 motor: 1.25 (4 N m)^0.9 = 4.3528 kg (4^0.9 = 3.4822)");
	/* m = k0 + k1 A + k2 V: 1 + 10 x 0.1 + 1000 x 1e-3 */
	tap_near(eha_wt_accumulator_mass((double[]){ 1, 10, 1000 }, 0.1, 1e-3), 3.0, 1e-12, "table 1 accumulator: 1 + 1 + 1 kg");
	/* m = k0 + k1 P: 1 kg + 1e-3 kg/W x 2 kW */
	tap_near(eha_wt_electronics_mass((double[]){ 1, 1e-3 }, 2000), 3.0, 1e-12, "table 1 electronics: 1 + 2 kg");

	/* table 2: the bore of A = (pi/4) 0.08^2 is 80 mm; with a 40 mm rod the annulus (pi/4)(0.08^2 - 0.04^2) */
	tap_near(eha_wt_piston_diameter(PI / 4 * 0.0064, 0), 0.08, 1e-15, "d_Z of (pi/4) 80^2 mm^2 is 80 mm");
	tap_near(eha_wt_piston_diameter(PI / 4 * (0.0064 - 0.0016), 0.04), 0.08, 1e-15, "d_Z of the annulus and its 40 mm rod");
	double h, b, l;
	eha_wt_cylinder_size((double[]){ 0.02, 1.0, 0.01, 1.25, 0.2, 1.0 }, 0.08, 0.1, &h, &b, &l);
	tap_near(h, 0.10, 1e-15, "table 2 h_Zyl = 0.02 + 1.0 x 0.08 = 0.10 m");
	tap_near(b, 0.09, 1e-15, "table 2 b_Zyl = 0.01 + 1.25 x 0.08^2 / 0.10 = 0.09 m");
	tap_near(l, 0.30, 1e-15, "table 2 l_Zyl = 0.2 + 1.0 x 0.1 = 0.30 m");
	/* l_P = (2/3) k0 cbrt(1 + k1 V_g): (2/3) 0.075 cbrt(1 + 7e6 x 1e-6) = (2/3) 0.075 x 2 = 0.1 m */
	tap_near(eha_wt_pump_length((double[]){ 0.075, 7e6 }, 1e-6), 0.1, 1e-15, "table 2 l_P = (2/3) 0.075 cbrt 8 = 0.1 m");
	/* d_P = (2 / sqrt pi) l_P / lambda: lambda = 2 / sqrt(pi) gives d_P = l_P; and A_P = (l_P / lambda)^2 */
	tap_near(eha_wt_pump_diameter(0.1, 2 / sqrt(PI)), 0.1, 1e-15, "table 2 d_P = l_P at lambda = 2 / sqrt(pi)");
	double dP = eha_wt_pump_diameter(0.1, 1.5);
	tap_near(PI / 4 * dP * dP, (0.1 / 1.5) * (0.1 / 1.5), 1e-15, "table 2 d_P's circle has the area A_P = (l_P / lambda)^2");
	/* V_mot = k0 M^k1 */
	tap_near(eha_wt_motor_volume((double[]){ 2e-4, 1.0 }, 4.0), 8e-4, 1e-18, "table 2 V_mot = 2e-4 x 4 m^3");
	double d;
	eha_wt_body(V100, 1.0, &d, &l);
	tap_near(d, 0.1, 1e-15, "a body of (pi/4) 0.1^3 m^3 at l/d = 1: d = 0.1 m");
	tap_near(l, 0.1, 1e-15, "... l = 0.1 m");
	eha_wt_body(V100, 8.0, &d, &l);
	tap_near(d, 0.05, 1e-15, "at l/d = 8: d = 0.05 m");
	tap_near(l, 0.4, 1e-15, "... l = 0.4 m");
	/* the cuboid: 2 (l b + l h + b h) = 0.2 m^2 at h = 0.05 m, l = 2 b: 2 b^2 + 0.15 b - 0.1 = 0 */
	eha_wt_cuboid(0.2, 0.05, 2.0, &l, &b);
	tap_near(b, (-0.15 + sqrt(0.0225 + 0.8)) / 4, 1e-15, "cuboid: b = (-0.15 + sqrt(0.15^2 + 8 x 0.1)) / 4 = 0.18923 m");
	tap_near(l, 2 * b, 1e-15, "cuboid: l = 2 b");
	tap_near(2 * (l * b + (l + b) * 0.05), 0.2, 1e-15, "cuboid: its whole surface is A");
}

/* the rules on the constructed body (l_fix = 0.1 m, the pump), range [0.5, 8] */
static void rules(void)
{
	const double ld[2] = { 0.5, 8.0 };
	double r, d, l;
	eha_wt_rule why;

	/* no rule bites: the slimmest */
	why = eha_wt_choose(V100, ld, 0.1, 1.0, INFINITY, INFINITY, &r, &d, &l);
	tap_ok(why == EHA_WT_RULE_LD_MAX && fabs(r - 8) < 1e-12, "free: the slimmest, l/d = 8 (%s, %g)", eha_wt_rule_name(why), r);

	/* rule 1: l_Zyl = 0.3, room 0.2 m: l/d = 2 sqrt 2, d = 0.1 / sqrt 2 */
	why = eha_wt_choose(V100, ld, 0.1, 0.3, INFINITY, INFINITY, &r, &d, &l);
	tap_ok(why == EHA_WT_RULE_L_ZYL, "rule 1 binds (%s)", eha_wt_rule_name(why));
	tap_near(r, 2 * sqrt(2.0), 1e-12, "rule 1: l/d = 2 sqrt 2");
	tap_near(l, 0.2, 1e-14, "rule 1: the line fills l_Zyl: l = 0.3 - 0.1 m");
	tap_near(d, 0.1 / sqrt(2.0), 1e-14, "rule 1: d = 0.1 / sqrt 2 m");

	/* rule 2: l_Zyl = 0.2 gives l/d = 1, d = 0.1 > h_lim = 0.08: l/d = (0.1/0.08)^3, longer than l_Zyl */
	why = eha_wt_choose(V100, ld, 0.1, 0.2, 0.08, 0.3, &r, &d, &l);
	tap_ok(why == EHA_WT_RULE_H_LIM, "rule 2 binds (%s)", eha_wt_rule_name(why));
	tap_near(r, 1.953125, 1e-12, "rule 2: l/d = 1.25^3");
	tap_near(d, 0.08, 1e-14, "rule 2: d = h_lim");
	tap_near(l, 0.15625, 1e-14, "rule 2: l = 0.1 x 1.5625 m, the line 0.25625 m beyond l_Zyl");

	/* rule 3: h_lim = 0.0625 needs l/d 4.096 (the line 0.356 m) > l_lim = 0.3: back to l = 0.2, d above h_lim */
	why = eha_wt_choose(V100, ld, 0.1, 0.2, 0.0625, 0.3, &r, &d, &l);
	tap_ok(why == EHA_WT_RULE_L_LIM, "rule 3 binds (%s)", eha_wt_rule_name(why));
	tap_near(r, 2 * sqrt(2.0), 1e-12, "rule 3: l/d = 2 sqrt 2");
	tap_near(l, 0.2, 1e-14, "rule 3: the line is l_lim = 0.3 m");
	tap_near(d, 0.1 / sqrt(2.0), 1e-14, "rule 3: d = 0.0707 m > h_lim: rule 2 gives way");

	/* rule 2 beyond the range: h_lim = 0.04 needs l/d 15.6 > 8: the range's end, d = 0.05 */
	why = eha_wt_choose(V100, ld, 0.1, 0.2, 0.04, INFINITY, &r, &d, &l);
	tap_ok(why == EHA_WT_RULE_LD_MAX, "h_lim beyond the range: the upper end binds (%s)", eha_wt_rule_name(why));
	tap_near(d, 0.05, 1e-14, "... d = 0.05 m, 10 mm above h_lim");

	/* rule 1 beyond the range: room 0.03 m needs l/d 0.164 < 0.5 */
	why = eha_wt_choose(V100, ld, 0.1, 0.13, INFINITY, INFINITY, &r, &d, &l);
	tap_ok(why == EHA_WT_RULE_LD_MIN && r == 0.5, "l_Zyl beyond the range: the lower end binds (%s, %g)",
	       eha_wt_rule_name(why), r);
	/* no room at all on the pump's axis */
	why = eha_wt_choose(V100, ld, 0.1, 0.08, INFINITY, INFINITY, &r, &d, &l);
	tap_ok(why == EHA_WT_RULE_LD_MIN && r == 0.5, "a pump longer than l_Zyl: the lower end (%s)", eha_wt_rule_name(why));
}

/* the constructed actuator: d_Z = 80 mm, stroke 0.1 m, l_Zyl = 0.3 m, l_P = 0.1 m, the motor the body above */
static eha_weight_in constructed(void)
{
	eha_weight_in in = {
		.area = PI / 4 * 0.0064, .rod = 0, .stroke = 0.1, .valves = 4, .V_g = 1e-6, .P_mot = 1000, .n_mot = 100,
		.electronics = 1, .P_dc = 2000, .accumulator = 1, .A_acc = 0.1, .V_acc = 1e-3, .V_acc_body = V100,
		.envelope = 1, .h_lim = INFINITY, .l_lim = INFINITY, .piping = 0.01,
		.cyl_m = { 10, 1e4, 2 }, .pump_m = { 1, 1e6 }, .mot_m = { 2, 0.5 }, .acc_m = { 1, 10, 1000 }, .pe_m = { 1, 1e-3 },
		.cyl_s = { 0.02, 1.0, 0.01, 1.25, 0.2, 1.0 }, .pump_s = { 0.075, 7e6 }, .pump_lambda = 1.5,
		/* V_mot = k0 M with M = 10 N m: V100 */
		.mot_s = { V100 / 10, 1.0 }, .mot_ld = { 0.5, 8 }, .acc_ld = { 1, 4 },
		.pe_area = 1e-4, .pe_thickness = 0.05, .pe_lb = 2,
	};
	return in;
}

static int has_viol(const eha_weight *o, eha_wt_rule rule, eha_wt_part part, double excess, double tol)
{
	for (int i = 0; i < o->n_viol; i++)
		if (o->viol[i].rule == rule && o->viol[i].part == part)
			return fabs(o->viol[i].value - o->viol[i].limit - excess) <= tol;
	return 0;
}

static void estimate(void)
{
	eha_weight_in in = constructed();
	eha_weight o;
	eha_err e = { "" };
	int rc = eha_weight_estimate(&in, &o, &e);
	tap_ok(rc == 0, "the constructed estimate runs (%s)", e.msg);
	tap_near(o.V_H, PI / 4 * 0.0064 * 0.1, 1e-18, "V_H = A_Z (x_max - x_min)");
	tap_near(o.M_nom, 10, 1e-12, "M_nom = P_mot,cont / n_mot,max = 1000 W / 100 rad/s");
	tap_near(o.mass[EHA_WT_CYLINDER], 10 + 1e4 * PI / 4 * 0.0064 * 0.1 + 8, 1e-12, "cylinder: 10 + 5.0265 + 8 kg");
	tap_near(o.mass[EHA_WT_MOTOR], 2 * sqrt(10.0), 1e-12, "motor: 2 sqrt(10) kg");
	tap_near(o.total, 23.0265482457 + 2 + 6.3245553203 + 3 + 3, 1e-9, "total: 37.351 kg, the five parts");
	tap_near(o.l_P, 0.1, 1e-15, "l_P = 0.1 m");
	tap_near(o.d_P, 2 / sqrt(PI) * 0.1 / 1.5, 1e-15, "d_P = (2 / sqrt pi) 0.1 / 1.5 = 75.2 mm");
	/* the motor by rule 1 (room 0.2 m), the accumulator at its range's end (l_Zyl 0.3 needs l/d 5.2 > 4) */
	tap_ok(o.bind_mot == EHA_WT_RULE_L_ZYL, "the motor's l/d set by rule 1 (%s)", eha_wt_rule_name(o.bind_mot));
	tap_near(o.d_mot, 0.1 / sqrt(2.0), 1e-14, "d_mot = 70.7 mm");
	tap_ok(o.bind_acc == EHA_WT_RULE_LD_MAX, "the accumulator's l/d at its range's upper end (%s)",
	       eha_wt_rule_name(o.bind_acc));
	tap_near(o.d_acc, 0.1 / cbrt(4.0), 1e-14, "d_Acc = 0.1 / cbrt 4 = 63.0 mm");
	tap_near(o.l_acc, 0.1 * cbrt(16.0), 1e-14, "l_Acc = 0.1 x 4^(2/3) = 252 mm");
	/* the envelope: the cylinder (100 mm) the tallest with 10 mm of piping; the cylinder and the line both 0.3 m */
	tap_ok(o.tallest == EHA_WT_CYLINDER && o.piping_added, "the cylinder is the tallest: the piping margin is added");
	tap_near(o.height, 0.11, 1e-14, "height = h_Zyl + piping = 110 mm");
	tap_near(o.length, 0.3, 1e-14, "length = l_Zyl = l_P + l_mot = 300 mm");
	tap_ok(o.longest == EHA_WT_CYLINDER, "a tie in length stays with the cylinder (%s)", eha_wt_part_name(o.longest));
	tap_near(o.width, 0.0752252778 + 0.09 + 0.1 / cbrt(4.0), 1e-9, "width = max(d_mot, d_P) + b_Zyl + d_Acc");
	tap_ok(o.n_viol == 0, "no limit, nothing violated (%d)", o.n_viol);
	tap_near(2 * (o.l_pe * o.b_pe + (o.l_pe + o.b_pe) * o.h_pe), 1e-4 * 2000, 1e-14, "electronics: the cuboid's surface = 0.2 m^2");

	/* h_lim = 0.09 m: the cylinder with its piping (110 mm) exceeds it, no l/d can help */
	in.h_lim = 0.09;
	rc = eha_weight_estimate(&in, &o, &e);
	tap_ok(rc == 0 && has_viol(&o, EHA_WT_RULE_H_LIM, EHA_WT_CYLINDER, 0.02, 1e-12) && o.n_viol == 1,
	       "h_lim below the cylinder: reported, by 20 mm (%d violations)", o.n_viol);

	/* rule 2 on the motor: a shorter cylinder (l_Zyl = 0.2: the motor 0.1 m at d = 0.1) under h_lim = 0.08 */
	in = constructed();
	in.cyl_s[4] = 0.1;       /* l_Zyl = 0.2 m */
	in.cyl_s[0] = 0.0005;    /* h_Zyl = 80.5 mm, just above its bore (h_Zyl <= d_Z is refused) */
	in.piping = 0.0;
	in.accumulator = 0;
	in.h_lim = 0.08;
	rc = eha_weight_estimate(&in, &o, &e);
	tap_ok(rc == 0 && o.bind_mot == EHA_WT_RULE_H_LIM && o.binding == EHA_WT_RULE_H_LIM,
	       "rule 2 binds the motor in the whole estimate (%s: %s)", eha_wt_rule_name(o.bind_mot), e.msg);
	tap_near(o.d_mot, 0.08, 1e-14, "... d_mot = h_lim");
	tap_ok(has_viol(&o, EHA_WT_RULE_L_ZYL, EHA_WT_MOTOR, 0.05625, 1e-12),
	       "... and rule 1 reported: the line 256.25 mm beyond l_Zyl = 200 mm by 56.25 mm");
	tap_ok(has_viol(&o, EHA_WT_RULE_H_LIM, EHA_WT_CYLINDER, 0.0005, 1e-12),
	       "... the cylinder's 80.5 mm above h_lim by 0.5 mm");
	/* rule 3: l_lim = 0.3 under h_lim = 0.0625 */
	in.h_lim = 0.0625;
	in.l_lim = 0.3;
	rc = eha_weight_estimate(&in, &o, &e);
	tap_ok(rc == 0 && o.bind_mot == EHA_WT_RULE_L_LIM && o.binding == EHA_WT_RULE_L_LIM, "rule 3 binds the motor (%s)",
	       eha_wt_rule_name(o.bind_mot));
	tap_ok(has_viol(&o, EHA_WT_RULE_H_LIM, EHA_WT_MOTOR, 0.1 / sqrt(2.0) - 0.0625, 1e-12),
	       "... rule 2 reported: d_mot 70.7 mm above h_lim = 62.5 mm");
	tap_ok(!has_viol(&o, EHA_WT_RULE_L_LIM, EHA_WT_MOTOR, 0, 1), "... rule 3 met");
	tap_near(o.length, 0.3, 1e-14, "... the length is l_lim");
	/* the cylinder longer than l_lim: reported on the cylinder */
	in.l_lim = 0.15;
	rc = eha_weight_estimate(&in, &o, &e);
	tap_ok(rc == 0 && has_viol(&o, EHA_WT_RULE_L_LIM, EHA_WT_CYLINDER, 0.05, 1e-12),
	       "l_lim below l_Zyl: the cylinder reported, by 50 mm");
	/* the masses only */
	in = constructed();
	in.envelope = 0;
	in.mot_ld[0] = -1;       /* not read without the envelope */
	rc = eha_weight_estimate(&in, &o, &e);
	tap_ok(rc == 0 && o.height == 0 && fabs(o.total - 37.3511035660) < 1e-9, "the masses without the envelope (%s)", e.msg);
}

static void refused(const char *name, eha_weight_in in, const char *frag)
{
	eha_weight o;
	eha_err e = { "" };
	int rc = eha_weight_estimate(&in, &o, &e);
	tap_ok(rc == -1, "%s is refused", name);
	tap_contains(e.msg, frag, name);
}

static void refusals(void)
{
	eha_weight_in in = constructed();
	in.mot_m[0] = -2;
	refused("a negative motor k0", in,
	        "weight: motor: coefficient k0 = -2 must be > 0 and finite (m = k0 (P_mot,cont / n_mot,max)^k1)");
	in = constructed();
	in.pump_m[1] = -1e6;
	refused("a negative slope", in, "weight: pump: coefficient k1 = -1e+06 must be >= 0 and finite (m = k0 + k1 V_g)");
	in = constructed();
	in.pump_s[1] = NAN;
	refused("a missing size coefficient (NaN)", in, "weight: pump: size coefficient k1 = nan must be >= 0");
	in = constructed();
	in.mot_ld[0] = 3;
	in.mot_ld[1] = 1;
	refused("an l/d range upside down", in, "weight: motor: the l/d range ld = { 3, 1 } must have 0 < min <= max");
	in = constructed();
	in.acc_ld[0] = 0;
	refused("an l/d range from 0", in, "weight: accumulator: the l/d range ld = { 0, 4 }");
	in = constructed();
	in.cyl_m[0] = -40;
	refused("an intercept that makes the mass negative", in, "weight: cylinder: the form gives m = -26.9735 kg at V_H = ");
	in = constructed();
	in.cyl_s[0] = -0.05;
	refused("a cylinder lower than its bore", in, "must exceed the piston diameter d_Z = 0.08 m");
	in = constructed();
	in.cyl_s[4] = -0.05;
	refused("a cylinder shorter than its stroke", in, "l_Zyl = 0.05 m is not longer than its stroke 0.1 m");
	in = constructed();
	in.valves = 2.5;
	refused("half a valve", in, "the number of valves n_V = 2.5 must be a whole number >= 0");
	in = constructed();
	in.h_lim = 0;
	refused("a zero height limit", in, "the envelope limit h_lim = 0 m must be > 0");
	in = constructed();
	in.pe_lb = 0.5;
	refused("an electronics l/b below 1", in, "weight: electronics: size coefficient lb = 0.5 must be >= 1");
	in = constructed();
	in.P_mot = 0;
	refused("no motor power", in, "weight: motor: P_mot,cont (W) = 0 must be > 0");
}

int main(void)
{
	regressions();
	rules();
	estimate();
	refusals();
	return tap_done();
}
