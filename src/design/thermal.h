/*
** thermal.h -- the thermal rating of an EHA (Frischemeier 3.3, "Accumulator
** Size"): the largest energy a duty cycle dissipates, the heat economy of the
** whole actuator, and the cooling surface the accumulator must give.
**
**   eq 5   dE_loss,max = max_i  integral_0^{T_op,i} (P_mot,i - F_i xdot_i) dt
**          over the operating points (duty cycles) i: the input power less
**          the mechanical output, integrated over each point's operating time
**   eq 6   dE_loss,max = alpha_EHA A_EHA dTheta_min T*_op / 2
**                        + c_f,EHA m_EHA dTheta_min
**          dTheta_min = Theta_fluid,max - Theta_env,max (the worst case): the
**          actuator's mean temperature rises linearly from Theta_env,max to
**          Theta_fluid,max during T*_op, so its mean excess over the
**          environment is dTheta_min / 2 (the first term: the heat given to
**          the environment; the second: the heat the actuator stores)
**   eq 7   A_Acc >= 2 kappa_loss [dE_loss,max - c_f,EHA m_EHA dTheta_min]
**                   / (alpha_Acc dTheta_min T*_op)
**          kappa_loss < 1 the share of the heat given to the environment that
**          the accumulator takes (here (0, 1]: 1, the accumulator alone)
**
** Readings of the extraction (the PDF's Greek letters and operators are
** lost; each reading is the one that makes eqs 5-7 agree with each other
** and with the text):
** The lost glyphs are U+FFFD, written "~" here.
**   - "~~" before "EHA", "Acc" and in "average heat transfer coefficient
**     ~~": alpha with a bar, the mean heat transfer coefficient (convection
**     and radiation), W/(m^2 K).
**   - the single "~" before "cf;EHA": a bar, c-bar_f,EHA, the mean
**     specific heat of the actuator (casing, fluid), J/(kg K); multiplied by
**     m_EHA it is the heat capacity "the heat storing capacity of the EHA".
**   - "#" is theta (temperature), "T ~op" is T*_op, "~loss" is
**     kappa_loss (the text: "a fraction ... < 1 ... awarded to the
**     accumulator").
**   - eq 5's lost glyph between "Pmot;i" and "Fi _xi" is a minus (the same
**     glyph stands for the minus in "#fluid;max ~ #env;max"), "Z" the
**     integral sign, "_xi" xdot_i.
**   - eq 6's "T ~op2": T*_op over 2 (a flattened fraction): with the
**     linear rise, the mean temperature excess is dTheta_min / 2.
**   - eq 7's "AAcc ~ 2": ">=" (a least surface); its fraction: numerator
**     2 kappa_loss [...], denominator alpha_Acc dTheta_min T*_op, the lost
**     glyphs between the factors being multiplication dots.  This is eq 6
**     with kappa_loss of its first term given to the accumulator:
**     kappa [dE - c m dTheta] = alpha_Acc A_Acc dTheta T*_op / 2.
**
** Derived (also eq 6, solved for another unknown):
**   the required alpha_EHA A_EHA = 2 [dE_loss,max - c m dTheta] / (dTheta T*_op)
**   the heat capacity suffices when the bracket [dE - c m dTheta] <= 0: the
**     worst cycle's energy heats the actuator less than dTheta_min even
**     without cooling, and eq 7 needs no surface (A_Acc = 0)
**   with a design's alpha_EHA A_EHA given:
**     t_spread = 2 [dE_loss,max - c m dTheta] / (alpha A dTheta): eq 6 for
**       T*_op with the energy fixed, the shortest time over which the worst
**       energy may be dissipated before Theta_fluid,max is passed (0 when
**       the heat capacity alone holds it)
**     t_reach = c m dTheta / (P - alpha A dTheta / 2): eq 6 for T*_op with
**       the energy growing as P T*_op, P a point's mean loss power
**       dE_i / T_op,i sustained: when the design reaches Theta_fluid,max
**       (infinite when P <= alpha A dTheta / 2: under eq 6's linear rise the
**       surface carries that power before the limit)
**     theta_end = Theta_env,max + dE_loss,max / (alpha A T*_op / 2 + c m):
**       eq 6 for dTheta, the temperature the worst cycle ends at
** Temperatures are kelvin, energies J, times s, SI throughout.
*/
#ifndef EHA_THERMAL_H
#define EHA_THERMAL_H

#include "core/err.h"

typedef struct eha_thermal_point {
	double dE;             /* eq 5's integral over the point, J (finite; may be < 0 when stores gave back) */
	double t_op;           /* its operating time T_op,i, s, > 0 */
} eha_thermal_point;

typedef struct eha_thermal_in {
	const eha_thermal_point *points;
	int n;                 /* >= 1 */
	double alpha_acc;      /* the accumulator's alpha, W/(m^2 K), > 0 */
	double kappa;          /* kappa_loss, (0, 1] */
	double c_f;            /* mean specific heat, J/(kg K), > 0 */
	double mass;           /* m_EHA, kg, > 0 */
	double theta_env;      /* Theta_env,max, K, > 0 */
	double theta_fluid;    /* Theta_fluid,max, K, > theta_env */
	double t_op;           /* T*_op, s, > 0; NAN: the worst point's T_op,i */
	double alpha_eha;      /* W/(m^2 K), > 0; NAN with area_eha NAN: no design given */
	double area_eha;       /* m^2, > 0 */
} eha_thermal_in;

typedef struct eha_thermal_pt_out {
	double power;          /* mean loss power dE_i / T_op,i, W */
	double t_reach;        /* with a design: when P sustained reaches Theta_fluid,max, s (INFINITY: never) */
} eha_thermal_pt_out;

typedef struct eha_thermal {
	int worst;             /* eq 5: the index (0-based) of the largest dE */
	double dE_max;         /* eq 5, J */
	double dtheta;         /* dTheta_min, K */
	double t_op;           /* T*_op used, s */
	double heat_capacity;  /* c_f m dTheta_min, J */
	double bracket;        /* dE_max - c_f m dTheta_min, J */
	int self_sufficient;   /* bracket <= 0 */
	double area_acc;       /* eq 7, m^2 (0 when self-sufficient) */
	double alphaA_req;     /* eq 6 solved for alpha_EHA A_EHA, W/K (0 when self-sufficient) */
	/* with a design (has_design): */
	int has_design;
	double alphaA;         /* alpha_EHA A_EHA, W/K */
	double E_cap;          /* eq 6's right-hand side for the design over T*_op, J */
	double theta_end;      /* eq 6 solved for dTheta, K */
	double t_spread;       /* eq 6 solved for T*_op, dE fixed, s */
	double t_reach;        /* the least of the points' t_reach, s (INFINITY: never) */
	int reach_point;       /* the point (0-based) that reaches first, -1: none */
	double p_carry;        /* alpha A dTheta / 2: the loss power below which t_reach is infinite, W */
} eha_thermal;

/* eq 6's right-hand side: the energy the actuator takes in T*_op between the two temperatures, J */
double eha_thermal_eq6(double alphaA, double c_m, double dtheta, double t_op);
/* eq 7: the accumulator's cooling surface, m^2 (the formula as written: < 0 when self-sufficient) */
double eha_thermal_eq7(double dE, double c_m, double dtheta, double kappa, double alpha_acc, double t_op);
/* eq 6 solved for alpha_EHA A_EHA, W/K (< 0 when self-sufficient) */
double eha_thermal_alphaA(double dE, double c_m, double dtheta, double t_op);
/* eq 6 solved for T*_op with dE fixed, s (< 0 when self-sufficient) */
double eha_thermal_t_spread(double dE, double c_m, double dtheta, double alphaA);
/* eq 6 solved for T*_op with dE = P T*_op, s (INFINITY when P <= alphaA dtheta / 2) */
double eha_thermal_t_reach(double P, double c_m, double dtheta, double alphaA);

/* the checks of the inputs; -1 naming the value and the accepted range */
int eha_thermal_check(const eha_thermal_in *in, eha_err *err);
/* eqs 5-7 and the derived values; pt (n entries, may be NULL) gets each point's */
int eha_thermal_rate(const eha_thermal_in *in, eha_thermal *out, eha_thermal_pt_out *pt, eha_err *err);

#endif
