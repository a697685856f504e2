/*
** weight.h -- weight and envelope estimates of an EHA (Frischemeier
** section 4, "Estimating EHA Weight and Dimensions"): the regression forms
** of its two tables with the coefficients as inputs (the paper gives the
** forms, not the coefficients), and the envelope rules of its text.
**
** SI basis of every coefficient: masses kg, lengths m, areas m^2, volumes
** m^3, displacements m^3/rad, powers W, speeds rad/s, torques N m.
**
** Table 1, the wet weight:
**   cylinder with valve block   m_Zyl = k0 + k1 V_H + k2 n_V
**       V_H = A_Z (x_max - x_min) the stroke volume, n_V the valves
**   axial piston pump           m_P   = k0 + k1 V_g,max
**   AC or DC motor              m_mot = k0 (P_mot,cont / n_mot,max)^k1
**       P_mot,cont / n_mot,max = M_mot,nom, the nominal torque (N m)
**   accumulator                 m_Acc = k0 + k1 A_Acc + k2 V_Acc
**       A_Acc the cooling surface (section 3.3, eq 7), V_Acc its fluid volume
**   power electronics (EHA-SM)  m_PWM = k0 + k1 P_DC,cont
** A linear form's intercept k0 may be of either sign (a fitted line), its
** slopes are >= 0 and the mass it gives must be > 0; the motor's k0 > 0 and
** k1 > 0 (a power law of a mass that grows with the torque).
**
** Table 2, the dimensions:
**   cylinder   h_Zyl = k0 + k1 d_Z
**              b_Zyl = k2 + k3 d_Z^2 / h_Zyl
**              l_Zyl = k4 + k5 (x_max - x_min)
**       d_Z the piston diameter: d_Z^2 = 4 A_Z / pi + d_rod^2 (d_rod = 0
**       unless the cylinder is a synchronizing one whose A_Z is the annulus)
**   pump       l_P = (2/3) k0 cbrt(1 + k1 V_g,max)
**              d_P = 2 sqrt(A_P / pi) = (2 / sqrt(pi)) l_P / lambda_P,
**       lambda_P = l_P / sqrt(A_P) a typical ratio, A_P = b_P h_P
**   motor      V_mot = (pi/4) d_mot^2 l_mot = k0 M_mot,nom^k1,
**       l_mot / d_mot within [ld_min, ld_max]
**   accumulator  (pi/4) d_Acc^2 l_Acc = V_Acc,body, l_Acc / d_Acc in [ld_min, ld_max]
**   power electronics: a cuboid sized by its cooling surface, "the same
**       considerations ... as with the accumulator, but for a cuboid":
**       A_PWM = k_A P_DC,cont (k_A = (1 - eta_PWM) / (alpha dTheta), m^2/W),
**       the whole surface 2 (l b + l h + b h) = A_PWM at the thickness h
**       and l / b = r: b = (sqrt((r+1)^2 h^2 + 2 r A_PWM) - (r+1) h) / (2 r)
**
** Readings of the extraction (fractions come out as numerator then
** denominator, as in "2p~ lP~P" = (2/sqrt(pi)) l_P/lambda_P and
** "Pmot;contnmot;max" = P_mot,cont/n_mot,max; exponents follow their base,
** as in "Mk1mot;nom" and "d2Z"):
**   - "bZyl ~ k2 + k3 d2ZhZyl": b_Zyl = k2 + k3 d_Z^2 / h_Zyl.  h_Zyl right
**     after d_Z^2 is its denominator (the parameter column's "x_max -
**     x_min" follows it), and it makes the form a length with k3
**     dimensionless: the section b h grows with the bore's d_Z^2.
**   - "lP ~ k0 ~ 23 3p1 + k1 Vg": l_P = k0 (2/3) cbrt(1 + k1 V_g).  "23"
**     is a fraction 2/3 rendered like the others, before the radical (an
**     exponent would follow its base), and "3p" is the radical with its
**     index 3 over "1 + k1 Vg": a length that grows with the cube root of
**     the displacement, the geometric similarity of pumps.  The constant
**     2/3 only rescales k0; it is kept so that a k0 fitted to the paper's
**     form is used as it is.
**
** The envelope (section 4): motor and pump on one axis parallel to the
** cylinder, the accumulator on the cylinder's other side.
**   height  the largest of d_mot, d_P, h_Zyl and d_Acc; when the cylinder is
**           the tallest, h_Zyl plus a margin for the piping
**   length  the largest of l_Zyl, l_P + l_mot and l_Acc
**   width   max(d_mot, d_P) + b_Zyl + d_Acc (side by side)
** "While cylinder and pump dimensions d, l are fairly fixed, the motor can
** be varied as a function of its nominal torque, within some l/d limits.
** The accumulator is only fixed by volume, within a range of l/d.  Sizing
** steps should be (with increasing strictness): first not to exceed l_Zyl,
** second: choosing the max. allowable height h_lim, third: choosing l_lim."
** Read as steps, each stricter limit overriding the one before it, for the
** motor (its line: l_P + l_mot) and the accumulator (l_Acc) in turn:
**   start  l/d = ld_max, the slimmest (the height is limited, the width not)
**   rule 1 the line longer than l_Zyl: the l/d that makes it l_Zyl
**   rule 2 its diameter above h_lim: the l/d that makes it h_lim (longer)
**   rule 3 the line longer than l_lim: the l/d that makes it l_lim (fatter)
** each clipped to [ld_min, ld_max].  The rule (or range end) that set the
** l/d last is its binding rule; every rule the final envelope does not
** meet is reported with its excess (rule 1 by the line beyond l_Zyl, rule 2
** by each part taller than h_lim, rule 3 by each part longer than l_lim).
** The cylinder and the pump are fixed: a limit they exceed is reported,
** no l/d can meet it.  The power electronics are sized but not placed (the
** paper does not place them; they often sit apart from the actuator).
*/
#ifndef EHA_WEIGHT_H
#define EHA_WEIGHT_H

#include "core/err.h"

typedef enum eha_wt_part {
	EHA_WT_CYLINDER = 0,
	EHA_WT_PUMP,
	EHA_WT_MOTOR,
	EHA_WT_ACCUMULATOR,
	EHA_WT_ELECTRONICS,
	EHA_WT_NPARTS
} eha_wt_part;

/* what set a free part's l/d, and the rules of a violation */
typedef enum eha_wt_rule {
	EHA_WT_RULE_NONE = 0,
	EHA_WT_RULE_L_ZYL,     /* rule 1: do not exceed l_Zyl */
	EHA_WT_RULE_H_LIM,     /* rule 2: the largest allowable height */
	EHA_WT_RULE_L_LIM,     /* rule 3: the largest allowable length */
	EHA_WT_RULE_LD_MIN,    /* the l/d range's lower end */
	EHA_WT_RULE_LD_MAX     /* the l/d range's upper end */
} eha_wt_rule;

#define EHA_WT_MAX_VIOL 12

typedef struct eha_wt_violation {
	eha_wt_rule rule;      /* L_ZYL, H_LIM or L_LIM */
	eha_wt_part part;      /* the part that exceeds it */
	double value, limit;   /* m: the part's line length or height, and the limit */
} eha_wt_violation;

typedef struct eha_weight_in {
	/* what the design gives */
	double area;           /* A_Z, m^2, > 0 */
	double rod;            /* rod diameter d_rod, m, >= 0 (0: d_Z from A_Z alone) */
	double stroke;         /* x_max - x_min, m, > 0 */
	double valves;         /* n_V, >= 0 */
	double V_g;            /* V_g,max, m^3/rad, > 0 */
	double P_mot, n_mot;   /* P_mot,cont W and n_mot,max rad/s, > 0 */
	int electronics;       /* estimate the power electronics (EHA-SM) */
	double P_dc;           /* P_DC,cont, W, > 0 */
	int accumulator;       /* estimate the accumulator */
	double A_acc, V_acc;   /* its cooling surface m^2 and fluid volume m^3, >= 0 */
	double V_acc_body;     /* its body's volume for the envelope, m^3, > 0 */
	int envelope;          /* size and arrange the parts (the table 2 coefficients) */
	double h_lim, l_lim;   /* m, > 0; INFINITY: no limit */
	double piping;         /* the height margin when the cylinder is the tallest, m, >= 0 */
	/* table 1 */
	double cyl_m[3];       /* k0 kg, k1 kg/m^3, k2 kg per valve */
	double pump_m[2];      /* k0 kg, k1 kg/(m^3/rad) */
	double mot_m[2];       /* k0 kg/(N m)^k1, k1 */
	double acc_m[3];       /* k0 kg, k1 kg/m^2, k2 kg/m^3 */
	double pe_m[2];        /* k0 kg, k1 kg/W */
	/* table 2 */
	double cyl_s[6];       /* k0 m, k1, k2 m, k3, k4 m, k5 */
	double pump_s[2];      /* k0 m, k1 rad/m^3 */
	double pump_lambda;    /* lambda_P = l_P / sqrt(A_P), > 0 */
	double mot_s[2];       /* k0 m^3/(N m)^k1, k1 */
	double mot_ld[2];      /* l_mot / d_mot range, 0 < min <= max */
	double acc_ld[2];      /* l_Acc / d_Acc range */
	double pe_area;        /* k_A, m^2/W, > 0 */
	double pe_thickness;   /* h_PWM, m, > 0 */
	double pe_lb;          /* l_PWM / b_PWM >= 1 */
} eha_weight_in;

typedef struct eha_weight {
	/* table 1 */
	double V_H;            /* m^3 */
	double M_nom;          /* P_mot,cont / n_mot,max, N m */
	double mass[EHA_WT_NPARTS];  /* kg (0: not estimated) */
	double total;          /* kg */
	/* table 2 */
	double d_Z, h_zyl, b_zyl, l_zyl;
	double l_P, d_P;
	double V_mot, ld_mot, d_mot, l_mot;
	double ld_acc, d_acc, l_acc;
	double A_pe, l_pe, b_pe, h_pe;
	eha_wt_rule bind_mot, bind_acc;
	/* the envelope */
	double height, length, width;
	eha_wt_part tallest, longest;
	int piping_added;      /* the cylinder is the tallest: height = h_Zyl + piping */
	eha_wt_rule binding;   /* the highest rule that set an l/d (rule 3 > 2 > 1 > the range ends) */
	int n_viol;
	eha_wt_violation viol[EHA_WT_MAX_VIOL];
} eha_weight;

/* "cylinder", "pump", ... and "l_Zyl", "h_lim", "l_lim", "ld_min", "ld_max" ("none") */
const char *eha_wt_part_name(eha_wt_part p);
const char *eha_wt_rule_name(eha_wt_rule r);

/* each form of the tables as text ("m = k0 + k1 V_g"): table 1 when size is 0, table 2 otherwise (NULL: none) */
const char *eha_wt_form(eha_wt_part p, int size);

/* table 1 (Frischemeier section 4, table 1) */
double eha_wt_cylinder_mass(const double k[3], double V_H, double n_V);
double eha_wt_pump_mass(const double k[2], double V_g);
double eha_wt_motor_mass(const double k[2], double M_nom);
double eha_wt_accumulator_mass(const double k[3], double A_acc, double V_acc);
double eha_wt_electronics_mass(const double k[2], double P_dc);

/* table 2 (Frischemeier section 4, table 2) */
double eha_wt_piston_diameter(double area, double rod);
void eha_wt_cylinder_size(const double k[6], double d_Z, double stroke, double *h, double *b, double *l);
double eha_wt_pump_length(const double k[2], double V_g);
double eha_wt_pump_diameter(double l_P, double lambda);
double eha_wt_motor_volume(const double k[2], double M_nom);
/* a round body of volume V at l/d = r: its diameter and length */
void eha_wt_body(double V, double r, double *d, double *l);
/* the cuboid of whole surface A, thickness h and l/b = r: its l and b */
void eha_wt_cuboid(double A, double h, double r, double *l, double *b);

/*
** The l/d of a free part by the three rules: its volume V, its range,
** l_fix the fixed length on its axis (the pump's for the motor, 0 for the
** accumulator), the limits (INFINITY: none).  Writes the l/d, diameter and
** length of the part (not the line) and returns the binding rule.
*/
eha_wt_rule eha_wt_choose(double V, const double ld[2], double l_fix, double l_zyl, double h_lim, double l_lim,
                          double *ld_out, double *d, double *l);

/* the inputs; -1 naming the part, the coefficient, its value and the accepted range */
int eha_weight_check(const eha_weight_in *in, eha_err *err);
/* every estimate; -1 with the reason (a form that gives a mass <= 0, a body shorter than its stroke ...) */
int eha_weight_estimate(const eha_weight_in *in, eha_weight *out, eha_err *err);

#endif
