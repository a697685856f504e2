/*
** line.h -- a hydraulic pipeline with its local losses, after Yang 2024
** eqs 1-10 (power loss along the pipeline of a valve-controlled actuator).
**
** One eha_line is one side of the circuit: the pressure line from the pump
** to the servo valve port P, or the return line from port T to the
** reservoir (Yang uses the same equations for both, with d_p2, d_a2, l_p2 on
** the return side).  For a flow q (m^3/s, signed) the pressure drop is
**
**   V  = 4 q / (pi d^2),  Re = |V| d / nu                             (eq 1)
**   dp_friction = lambda(Re) rho V|V|/2 * l/d                         (eq 2, 3)
**   dp_elbows   = n_e xi_1 rho V|V|/2                                 (eq 4, 8)
**   dp_adaptors = n_a (xi_2 + xi_3) rho V|V|/2                        (eq 5-8)
**   dp_filters  = n_f [dp_r (q/q_r)(nu/nu_r) + xi_f rho V|V|/2]       (P_h4 of eq 8; law chosen, line.c)
**   dp = sum,   power loss N = dp q >= 0                              (eq 8, 9)
**
** lambda = 64/Re up to Re_lam = 2300 and 0.316 Re^-0.25 (Blasius) from
** Re_turb on (eq 2).  Yang switches at 2300 directly, where the two laws
** differ by a factor 1.64: dp(q) would jump, have no inverse over the gap,
** and put a discontinuity in the right-hand side.  Here lambda Re^2 (which is
** proportional to dp) is bridged from Re_lam to Re_turb (default 4000) by a
** cubic Hermite matching both laws in value and slope: dp(q) is C^1,
** odd, and strictly increasing (the bridge is checked monotone, line.c).
**
** All local losses use the velocity of the pipe itself, as Yang writes eqs
** 4 and 5; xi_2 comes from the contraction table of eq 6 and xi_3 from eq 7,
**   xi_3 = ((d_p/d_a)^2 - 1)^2
** (Borda-Carnot referred to the pipe velocity; Table 1: d_a/d_p = 0.6 gives
** 0.42 and 3.16), unless given explicitly.
*/
#ifndef EHA_LINE_H
#define EHA_LINE_H

#include "model/param.h"

typedef struct eha_line {
	double length;          /* l_p, m (eq 3) */
	double diameter;        /* d_p, inner diameter, m (eq 1) */
	double re_laminar;      /* laminar up to here (eq 2: 2300) */
	double re_turbulent;    /* Blasius from here on (chosen: 4000) */
	double n_elbows;        /* k_h2 (eq 8) */
	double xi_elbow;        /* xi_1 (eq 4: 0.14) */
	double n_adaptors;      /* k_h3 (eq 8) */
	double adaptor_diameter;/* d_a, inner diameter of an adaptor, m (eq 6, 7) */
	double xi_contraction;  /* xi_2 (eq 6 from (d_a/d_p)^2 when NAN) */
	double xi_expansion;    /* xi_3 (eq 7 when NAN) */
	double n_filters;       /* k_h4 (eq 8) */
	double filter_dp;       /* pressure drop of one filter at filter_flow, Pa */
	double filter_flow;     /* rated flow of the filter, m^3/s */
	double filter_nu;       /* kinematic viscosity of the rating, m^2/s (NAN: no viscosity scaling) */
	double xi_filter;       /* quadratic loss coefficient of one filter housing (pipe velocity) */
} eha_line;

extern const eha_component_desc eha_line_desc;   /* "line" */

/* the pressure-drop terms of one evaluation, each signed like q (Pa) */
typedef struct eha_line_parts {
	double velocity;        /* V, m/s */
	double re;              /* Reynolds number (eq 1), >= 0 */
	double lambda;          /* friction factor (eq 2 with the bridge); INFINITY at q = 0 */
	double friction;        /* P_h1 */
	double elbows;          /* k_h2 P_h2 */
	double adaptors;        /* k_h3 P_h3 */
	double filters;         /* k_h4 P_h4 */
	double total;           /* P_ph */
} eha_line_parts;

/* xi_2 of eq 6 for the area ratio r = (d_a/d_p)^2 */
double eha_line_xi_contraction(double r);
/* xi_3 of eq 7 for the area ratio r = (d_a/d_p)^2: (1/r - 1)^2 */
double eha_line_xi_expansion(double r);
/* lambda Re^2 as a function of Re >= 0 (eq 2 with the bridge); *slope = d/dRe (may be NULL) */
double eha_line_friction_number(const eha_line *l, double re, double *slope);

/*
** Pressure drop along the line (Pa) for a flow q (m^3/s) with kinematic
** viscosity nu (m^2/s) and density rho (kg/m^3): odd and strictly increasing
** in q.  *ddp_dq (may be NULL) gets the slope d(dp)/dq > 0, Pa s/m^3.
*/
double eha_line_dp(const eha_line *l, double nu, double rho, double q, double *ddp_dq);
/* the same, term by term (for the power ledger) */
void eha_line_dp_parts(const eha_line *l, double nu, double rho, double q, eha_line_parts *out);
/*
** The inverse: the flow q with eha_line_dp(q) = dp.  Bracketed Newton with
** bisection, to 1e-13 relative in q; 0 for dp = 0, finite for any finite dp,
** NAN for NAN.  A few dp evaluations (no allocation): usable in the RHS.
*/
double eha_line_flow(const eha_line *l, double nu, double rho, double dp);
/* power loss dp q (eq 8, 9), W, >= 0 */
double eha_line_power(const eha_line *l, double nu, double rho, double q);
/* fluid volume of the line pi d^2/4 l, m^3 (for a capacitance in the system) */
double eha_line_volume(const eha_line *l);

#endif
