/*
** weight.c -- weight and envelope estimates (weight.h, Frischemeier
** section 4, tables 1 and 2 and the envelope rules of its text).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "design/weight.h"

#define PI 3.14159265358979323846
/* a length set exactly at a limit must not count as beyond it */
#define REL 1e-12
/* ... nor be reported as a violation */
#define REL_VIOL 1e-9

static const char *const part_names[EHA_WT_NPARTS] = { "cylinder", "pump", "motor", "accumulator", "electronics" };

const char *eha_wt_part_name(eha_wt_part p)
{
	return p >= 0 && p < EHA_WT_NPARTS ? part_names[p] : "?";
}

const char *eha_wt_rule_name(eha_wt_rule r)
{
	switch (r) {
	case EHA_WT_RULE_L_ZYL: return "l_Zyl";
	case EHA_WT_RULE_H_LIM: return "h_lim";
	case EHA_WT_RULE_L_LIM: return "l_lim";
	case EHA_WT_RULE_LD_MIN: return "ld_min";
	case EHA_WT_RULE_LD_MAX: return "ld_max";
	default: return "none";
	}
}

/* the forms, as the messages and the design sheet quote them */
static const char *const mass_forms[EHA_WT_NPARTS] = {
	"m = k0 + k1 V_H + k2 n_V",
	"m = k0 + k1 V_g",
	"m = k0 (P_mot,cont / n_mot,max)^k1",
	"m = k0 + k1 A_Acc + k2 V_Acc",
	"m = k0 + k1 P_DC,cont",
};
static const char *const size_forms[EHA_WT_NPARTS] = {
	"h_Zyl = k0 + k1 d_Z, b_Zyl = k2 + k3 d_Z^2 / h_Zyl, l_Zyl = k4 + k5 (x_max - x_min)",
	"l_P = (2/3) k0 cbrt(1 + k1 V_g), d_P = (2 / sqrt(pi)) l_P / lambda",
	"V_mot = (pi/4) d_mot^2 l_mot = k0 M_nom^k1, l_mot / d_mot in ld",
	"(pi/4) d_Acc^2 l_Acc = V_Acc,body, l_Acc / d_Acc in ld",
	"A_PWM = surface P_DC,cont = 2 (l b + l h + b h), h = thickness, l / b = lb",
};

const char *eha_wt_form(eha_wt_part p, int size)
{
	if (p < 0 || p >= EHA_WT_NPARTS)
		return NULL;
	return size ? size_forms[p] : mass_forms[p];
}

/* ---- table 1: the wet weight (Frischemeier section 4, table 1) ---- */

/* Frischemeier section 4, table 1: m_Zyl = k0 + k1 V_H + k2 n_V */
double eha_wt_cylinder_mass(const double k[3], double V_H, double n_V)
{
	return k[0] + k[1] * V_H + k[2] * n_V;
}

/* Frischemeier section 4, table 1: m_P = k0 + k1 V_g,max */
double eha_wt_pump_mass(const double k[2], double V_g)
{
	return k[0] + k[1] * V_g;
}

/* Frischemeier section 4, table 1: m_mot = k0 (P_mot,cont / n_mot,max)^k1, the ratio being the nominal torque */
double eha_wt_motor_mass(const double k[2], double M_nom)
{
	return k[0] * pow(M_nom, k[1]);
}

/* Frischemeier section 4, table 1: m_Acc = k0 + k1 A_Acc + k2 V_Acc */
double eha_wt_accumulator_mass(const double k[3], double A_acc, double V_acc)
{
	return k[0] + k[1] * A_acc + k[2] * V_acc;
}

/* Frischemeier section 4, table 1: m_PWM = k0 + k1 P_DC,cont */
double eha_wt_electronics_mass(const double k[2], double P_dc)
{
	return k[0] + k[1] * P_dc;
}

/* ---- table 2: the dimensions (Frischemeier section 4, table 2) ---- */

/* the bore of A_Z (plus the rod of a synchronizing cylinder, whose A_Z is the annulus) */
double eha_wt_piston_diameter(double area, double rod)
{
	return sqrt(4.0 * area / PI + rod * rod);
}

/* Frischemeier section 4, table 2: h = k0 + k1 d_Z, b = k2 + k3 d_Z^2 / h (weight.h: the reading), l = k4 + k5 stroke */
void eha_wt_cylinder_size(const double k[6], double d_Z, double stroke, double *h, double *b, double *l)
{
	*h = k[0] + k[1] * d_Z;
	*b = k[2] + k[3] * d_Z * d_Z / *h;
	*l = k[4] + k[5] * stroke;
}

/* Frischemeier section 4, table 2: l_P = (2/3) k0 cbrt(1 + k1 V_g) (weight.h: the reading of "k0 ~ 23 3p1 + k1 Vg") */
double eha_wt_pump_length(const double k[2], double V_g)
{
	return 2.0 / 3.0 * k[0] * cbrt(1.0 + k[1] * V_g);
}

/* Frischemeier section 4, table 2: d_P = 2 sqrt(A_P / pi) with sqrt(A_P) = l_P / lambda_P */
double eha_wt_pump_diameter(double l_P, double lambda)
{
	return 2.0 / sqrt(PI) * l_P / lambda;
}

/* Frischemeier section 4, table 2: V_mot = (pi/4) d_mot^2 l_mot = k0 M_mot,nom^k1 */
double eha_wt_motor_volume(const double k[2], double M_nom)
{
	return k[0] * pow(M_nom, k[1]);
}

/* (pi/4) d^2 l = V with l = r d: d = cbrt(4 V / (pi r)) */
void eha_wt_body(double V, double r, double *d, double *l)
{
	*d = cbrt(4.0 * V / (PI * r));
	*l = r * *d;
}

/*
** The power electronics' cuboid (section 4: "the same considerations
** apply as with the accumulator, but for a cuboid"): the whole surface
** 2 (l b + l h + b h) = A with l = r b is r b^2 + (r + 1) h b - A/2 = 0,
** whose positive root, written without the cancellation of -B + sqrt(B^2 + C)
** at a thick plate: b = (A/2) / ((r+1) h / 2 + sqrt(((r+1) h / 2)^2 + r A / 2)).
*/
void eha_wt_cuboid(double A, double h, double r, double *l, double *b)
{
	double B = 0.5 * (r + 1.0) * h;
	*b = 0.5 * A / (B + sqrt(B * B + 0.5 * r * A));
	*l = r * *b;
}

/* the l/d that gives a body of volume V the length l, and the diameter d */
static double ld_for_length(double V, double l)
{
	return pow(l / cbrt(4.0 * V / PI), 1.5);
}

static double ld_for_diameter(double V, double d)
{
	return 4.0 * V / (PI * d * d * d);
}

static int beyond(double x, double lim)
{
	return x > lim * (1.0 + REL);
}

/* the three rules (weight.h), step by step; *step the last step that changed the l/d (0: none did) */
static eha_wt_rule choose(double V, const double ld[2], double l_fix, double l_zyl, double h_lim, double l_lim,
                          double *ld_out, double *d, double *l, int *step)
{
	double r = ld[1];
	eha_wt_rule why = EHA_WT_RULE_LD_MAX;    /* the slimmest: least height */
	*step = 0;
	eha_wt_body(V, r, d, l);
	/* rule 1: do not exceed l_Zyl */
	if (beyond(l_fix + *l, l_zyl)) {
		double room = l_zyl - l_fix, r1 = room > 0.0 ? ld_for_length(V, room) : 0.0;
		if (r1 > ld[0]) {
			r = r1;
			why = EHA_WT_RULE_L_ZYL;
		} else {
			r = ld[0];
			why = EHA_WT_RULE_LD_MIN;
		}
		*step = 1;
		eha_wt_body(V, r, d, l);
	}
	/* rule 2: the largest allowable height, taking the length it needs */
	if (isfinite(h_lim) && beyond(*d, h_lim)) {
		double r2 = ld_for_diameter(V, h_lim);
		if (r2 < ld[1]) {
			r = r2;
			why = EHA_WT_RULE_H_LIM;
		} else {
			r = ld[1];
			why = EHA_WT_RULE_LD_MAX;
		}
		*step = 2;
		eha_wt_body(V, r, d, l);
	}
	/* rule 3: the largest allowable length, the strictest: taller again */
	if (isfinite(l_lim) && beyond(l_fix + *l, l_lim)) {
		double room = l_lim - l_fix, r3 = room > 0.0 ? ld_for_length(V, room) : 0.0;
		if (r3 > ld[0]) {
			r = r3;
			why = EHA_WT_RULE_L_LIM;
		} else {
			r = ld[0];
			why = EHA_WT_RULE_LD_MIN;
		}
		*step = 3;
		eha_wt_body(V, r, d, l);
	}
	*ld_out = r;
	return why;
}

eha_wt_rule eha_wt_choose(double V, const double ld[2], double l_fix, double l_zyl, double h_lim, double l_lim,
                          double *ld_out, double *d, double *l)
{
	int step;
	return choose(V, ld, l_fix, l_zyl, h_lim, l_lim, ld_out, d, l, &step);
}

/* ---- checks ---- */

enum { ANY, NONNEG, POS };

static const char *range_text(int kind)
{
	return kind == POS ? "> 0 and finite" : kind == NONNEG ? ">= 0 and finite" : "finite";
}

static int coef(eha_err *err, eha_wt_part p, int size, const char *name, double v, int kind)
{
	int ok = isfinite(v) && (kind == ANY || (kind == NONNEG && v >= 0.0) || (kind == POS && v > 0.0));
	if (ok)
		return 0;
	return eha_err_set(err, "weight: %s: %scoefficient %s = %g must be %s (%s)", eha_wt_part_name(p),
	                   size ? "size " : "", name, v, range_text(kind), eha_wt_form(p, size));
}

static int ld_range(eha_err *err, eha_wt_part p, const double ld[2])
{
	if (isfinite(ld[0]) && isfinite(ld[1]) && ld[0] > 0.0 && ld[0] <= ld[1])
		return 0;
	return eha_err_set(err, "weight: %s: the l/d range ld = { %g, %g } must have 0 < min <= max, finite (%s)",
	                   eha_wt_part_name(p), ld[0], ld[1], eha_wt_form(p, 1));
}

static int input(eha_err *err, const char *what, double v, int kind)
{
	if (isfinite(v) && (kind == ANY || (kind == NONNEG && v >= 0.0) || (kind == POS && v > 0.0)))
		return 0;
	return eha_err_set(err, "weight: %s = %g must be %s", what, v, range_text(kind));
}

static int limit(eha_err *err, const char *what, double v)
{
	if (v > 0.0 && !isnan(v))         /* INFINITY: no limit */
		return 0;
	return eha_err_set(err, "weight: the envelope limit %s = %g m must be > 0", what, v);
}

int eha_weight_check(const eha_weight_in *in, eha_err *err)
{
	/* what the design gives */
	if (input(err, "cylinder: the piston area A_Z", in->area, POS) || input(err, "cylinder: the stroke x_max - x_min",
	    in->stroke, POS) || input(err, "cylinder: the rod diameter d_rod", in->rod, NONNEG) ||
	    input(err, "pump: the displacement V_g,max (m^3/rad)", in->V_g, POS) ||
	    input(err, "motor: P_mot,cont (W)", in->P_mot, POS) || input(err, "motor: n_mot,max (rad/s)", in->n_mot, POS))
		return -1;
	if (!(in->valves >= 0.0 && in->valves <= 1e6 && in->valves == floor(in->valves)))
		return eha_err_set(err, "weight: cylinder: the number of valves n_V = %g must be a whole number >= 0",
		                   in->valves);
	if (in->electronics && input(err, "electronics: P_DC,cont (W)", in->P_dc, POS))
		return -1;
	if (in->accumulator && (input(err, "accumulator: the cooling surface A_Acc (m^2)", in->A_acc, NONNEG) ||
	                        input(err, "accumulator: the fluid volume V_Acc (m^3)", in->V_acc, NONNEG)))
		return -1;
	/* table 1: intercepts of either sign, slopes >= 0, the motor's power law > 0 */
	const eha_wt_part C = EHA_WT_CYLINDER, P = EHA_WT_PUMP, M = EHA_WT_MOTOR, A = EHA_WT_ACCUMULATOR,
	                  E = EHA_WT_ELECTRONICS;
	if (coef(err, C, 0, "k0", in->cyl_m[0], ANY) || coef(err, C, 0, "k1", in->cyl_m[1], NONNEG) ||
	    coef(err, C, 0, "k2", in->cyl_m[2], NONNEG) || coef(err, P, 0, "k0", in->pump_m[0], ANY) ||
	    coef(err, P, 0, "k1", in->pump_m[1], NONNEG) || coef(err, M, 0, "k0", in->mot_m[0], POS) ||
	    coef(err, M, 0, "k1", in->mot_m[1], POS))
		return -1;
	if (in->accumulator && (coef(err, A, 0, "k0", in->acc_m[0], ANY) || coef(err, A, 0, "k1", in->acc_m[1], NONNEG) ||
	                        coef(err, A, 0, "k2", in->acc_m[2], NONNEG)))
		return -1;
	if (in->electronics && (coef(err, E, 0, "k0", in->pe_m[0], ANY) || coef(err, E, 0, "k1", in->pe_m[1], NONNEG)))
		return -1;
	if (!in->envelope)
		return 0;
	/* table 2 */
	static const char *const k[6] = { "k0", "k1", "k2", "k3", "k4", "k5" };
	for (int i = 0; i < 6; i++)
		if (coef(err, C, 1, k[i], in->cyl_s[i], i % 2 ? NONNEG : ANY))
			return -1;
	if (coef(err, P, 1, "k0", in->pump_s[0], POS) || coef(err, P, 1, "k1", in->pump_s[1], NONNEG) ||
	    coef(err, P, 1, "lambda", in->pump_lambda, POS) || coef(err, M, 1, "k0", in->mot_s[0], POS) ||
	    coef(err, M, 1, "k1", in->mot_s[1], POS) || ld_range(err, M, in->mot_ld))
		return -1;
	if (in->accumulator && (ld_range(err, A, in->acc_ld) ||
	                        input(err, "accumulator: the body volume V_Acc,body (m^3)", in->V_acc_body, POS)))
		return -1;
	if (in->electronics && (coef(err, E, 1, "surface", in->pe_area, POS) ||
	                        coef(err, E, 1, "thickness", in->pe_thickness, POS)))
		return -1;
	if (in->electronics && !(in->pe_lb >= 1.0 && isfinite(in->pe_lb)))
		return eha_err_set(err, "weight: electronics: size coefficient lb = %g must be >= 1 and finite (%s)", in->pe_lb,
		                   eha_wt_form(E, 1));
	if (limit(err, "h_lim", in->h_lim) || limit(err, "l_lim", in->l_lim) ||
	    input(err, "the piping margin", in->piping, NONNEG))
		return -1;
	return 0;
}

/* ---- the estimate ---- */

/* a mass form that leaves the physical range: its coefficients do not fit this design (or its units) */
static int mass_ok(eha_err *err, eha_wt_part p, double m, const char *at)
{
	if (m > 0.0 && isfinite(m))
		return 0;
	return eha_err_set(err, "weight: %s: the form gives m = %g kg at %s: a mass must be > 0 (%s; the coefficients' "
	                   "basis is SI)", eha_wt_part_name(p), m, at, eha_wt_form(p, 0));
}

static void violation(eha_weight *o, eha_wt_rule rule, eha_wt_part part, double value, double lim)
{
	if (!(value > lim * (1.0 + REL_VIOL)) || o->n_viol >= EHA_WT_MAX_VIOL)
		return;
	o->viol[o->n_viol++] = (eha_wt_violation){ rule, part, value, lim };
}

int eha_weight_estimate(const eha_weight_in *in, eha_weight *o, eha_err *err)
{
	char at[160];
	memset(o, 0, sizeof *o);
	if (eha_weight_check(in, err) < 0)
		return -1;
	/* table 1 */
	o->V_H = in->area * in->stroke;
	o->M_nom = in->P_mot / in->n_mot;
	o->mass[EHA_WT_CYLINDER] = eha_wt_cylinder_mass(in->cyl_m, o->V_H, in->valves);
	snprintf(at, sizeof at, "V_H = %g m^3, n_V = %g", o->V_H, in->valves);
	if (mass_ok(err, EHA_WT_CYLINDER, o->mass[EHA_WT_CYLINDER], at) < 0)
		return -1;
	o->mass[EHA_WT_PUMP] = eha_wt_pump_mass(in->pump_m, in->V_g);
	snprintf(at, sizeof at, "V_g = %g m^3/rad", in->V_g);
	if (mass_ok(err, EHA_WT_PUMP, o->mass[EHA_WT_PUMP], at) < 0)
		return -1;
	o->mass[EHA_WT_MOTOR] = eha_wt_motor_mass(in->mot_m, o->M_nom);
	snprintf(at, sizeof at, "P_mot,cont / n_mot,max = %g N m", o->M_nom);
	if (mass_ok(err, EHA_WT_MOTOR, o->mass[EHA_WT_MOTOR], at) < 0)
		return -1;
	if (in->accumulator) {
		o->mass[EHA_WT_ACCUMULATOR] = eha_wt_accumulator_mass(in->acc_m, in->A_acc, in->V_acc);
		snprintf(at, sizeof at, "A_Acc = %g m^2, V_Acc = %g m^3", in->A_acc, in->V_acc);
		if (mass_ok(err, EHA_WT_ACCUMULATOR, o->mass[EHA_WT_ACCUMULATOR], at) < 0)
			return -1;
	}
	if (in->electronics) {
		o->mass[EHA_WT_ELECTRONICS] = eha_wt_electronics_mass(in->pe_m, in->P_dc);
		snprintf(at, sizeof at, "P_DC,cont = %g W", in->P_dc);
		if (mass_ok(err, EHA_WT_ELECTRONICS, o->mass[EHA_WT_ELECTRONICS], at) < 0)
			return -1;
	}
	for (int i = 0; i < EHA_WT_NPARTS; i++)
		o->total += o->mass[i];
	if (!in->envelope)
		return 0;

	/* table 2: the fixed parts */
	o->d_Z = eha_wt_piston_diameter(in->area, in->rod);
	eha_wt_cylinder_size(in->cyl_s, o->d_Z, in->stroke, &o->h_zyl, &o->b_zyl, &o->l_zyl);
	/* a body that cannot hold its bore or its stroke: coefficients in another basis (mm?) or out of their range */
	if (!(o->h_zyl > o->d_Z) || !(o->b_zyl > o->d_Z))
		return eha_err_set(err, "weight: cylinder: h_Zyl = %g m and b_Zyl = %g m must exceed the piston diameter d_Z = %g "
		                   "m (%s; lengths in m)", o->h_zyl, o->b_zyl, o->d_Z, eha_wt_form(EHA_WT_CYLINDER, 1));
	if (!(o->l_zyl > in->stroke))
		return eha_err_set(err, "weight: cylinder: l_Zyl = %g m is not longer than its stroke %g m (%s; lengths in m)",
		                   o->l_zyl, in->stroke, eha_wt_form(EHA_WT_CYLINDER, 1));
	o->l_P = eha_wt_pump_length(in->pump_s, in->V_g);
	o->d_P = eha_wt_pump_diameter(o->l_P, in->pump_lambda);
	if (in->electronics) {
		o->A_pe = in->pe_area * in->P_dc;
		o->h_pe = in->pe_thickness;
		eha_wt_cuboid(o->A_pe, o->h_pe, in->pe_lb, &o->l_pe, &o->b_pe);
	}

	/* the free parts by the rules, the motor on the pump's axis */
	int step_mot, step_acc = -1;
	o->V_mot = eha_wt_motor_volume(in->mot_s, o->M_nom);
	o->bind_mot = choose(o->V_mot, in->mot_ld, o->l_P, o->l_zyl, in->h_lim, in->l_lim, &o->ld_mot, &o->d_mot, &o->l_mot,
	                     &step_mot);
	o->binding = o->bind_mot;
	if (in->accumulator) {
		o->bind_acc = choose(in->V_acc_body, in->acc_ld, 0.0, o->l_zyl, in->h_lim, in->l_lim, &o->ld_acc, &o->d_acc,
		                     &o->l_acc, &step_acc);
		if (step_acc > step_mot)
			o->binding = o->bind_acc;
	}

	/* the envelope: the tallest part (the cylinder with the piping), the longest line, side by side */
	double hgt[EHA_WT_ACCUMULATOR + 1] = { o->h_zyl, o->d_P, o->d_mot, in->accumulator ? o->d_acc : 0.0 };
	double len[EHA_WT_ACCUMULATOR + 1] = { o->l_zyl, 0.0, o->l_P + o->l_mot, in->accumulator ? o->l_acc : 0.0 };
	o->tallest = EHA_WT_CYLINDER;
	o->longest = EHA_WT_CYLINDER;
	for (int i = 1; i <= EHA_WT_ACCUMULATOR; i++) {
		/* a part only takes over when it is larger by more than rounding: a tie stays with the cylinder */
		if (beyond(hgt[i], hgt[o->tallest]))
			o->tallest = (eha_wt_part)i;
		if (beyond(len[i], len[o->longest]))
			o->longest = (eha_wt_part)i;
	}
	o->piping_added = o->tallest == EHA_WT_CYLINDER;
	hgt[EHA_WT_CYLINDER] += o->piping_added ? in->piping : 0.0;
	o->height = hgt[o->tallest];
	o->length = len[o->longest];
	o->width = fmax(o->d_mot, o->d_P) + o->b_zyl + (in->accumulator ? o->d_acc : 0.0);

	/* what the envelope does not meet, rule by rule */
	violation(o, EHA_WT_RULE_L_ZYL, EHA_WT_MOTOR, len[EHA_WT_MOTOR], o->l_zyl);
	if (in->accumulator)
		violation(o, EHA_WT_RULE_L_ZYL, EHA_WT_ACCUMULATOR, o->l_acc, o->l_zyl);
	if (isfinite(in->h_lim))
		for (int i = 0; i <= EHA_WT_ACCUMULATOR; i++)
			if (i != EHA_WT_ACCUMULATOR || in->accumulator)
				violation(o, EHA_WT_RULE_H_LIM, (eha_wt_part)i, hgt[i], in->h_lim);
	if (isfinite(in->l_lim))
		for (int i = 0; i <= EHA_WT_ACCUMULATOR; i++)
			if (i != EHA_WT_PUMP && (i != EHA_WT_ACCUMULATOR || in->accumulator))
				violation(o, EHA_WT_RULE_L_LIM, (eha_wt_part)i, len[i], in->l_lim);
	return 0;
}
