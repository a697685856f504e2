/*
** servovalve.h -- the four-way servo valve of a valve-controlled actuator
** (CVA, Yang 2024 section 2.2 (1)).
**
** Spool (both models).  The command u (V) sets the spool target
** x_t = K_v u (Yang eq 19), limited to +-stroke.  The spool follows it
**   - at once (no lag given: Yang's "proportional element", eq 19),
**   - as a first-order lag:   dx/dt = (x_t - x) / tau,
**   - or as a second-order one: d2x/dt2 = wn^2 (x_t - x) - 2 zeta wn dx/dt.
** The position used by the flow laws is clamped to +-stroke (the spool's
** mechanical stop; a first-order spool never leaves the range anyway, an
** underdamped second-order one may overshoot in its state).
**
** servovalve.linear: q_L = K_q x_v - K_c p_L (Yang eq 16), p_L = p_A - p_B,
** q_L into port A and out of port B.  The centre (clearance) leakage P -> T,
** rated leak_flow at leak_dp (Yang Table 1: 0.5 L/min at 100 bar), scales
** as sqrt(dp_PT) (orifice-type leakage; Yang's load-holding loss
** DN_v = p_p q_vl10 sqrt(p_p / 10 MPa)).  When K_c is not given it is the
** null value of a valve whose leakage is all through its four edges,
**   K_c0 = q_leak(p_s) / (2 p_s) = leak_flow / (2 sqrt(p_s leak_dp))
** (Merritt 1967, critical-centre valve with turbulent leakage: derivation in
** servovalve.c), so it needs the supply pressure: eha_servovalve_linear_kc.
**
** servovalve.orifice: the orifice law on each of the four metering edges,
**   q_i = C_d (w max(0, +-x_v + u_i) + a_leak) sqrt(2/rho) reg(dp_i)
**   reg(dp) = dp / (dp^2 + dp_t^2)^(1/4)   (= sign(dp) sqrt|dp| for |dp| >> dp_t)
** edges P->A and B->T open for x_v > 0, P->B and A->T for x_v < 0; u_i > 0 is
** underlap, u_i < 0 overlap.  a_leak, the clearance leakage area per edge,
** reproduces leak_flow at leak_dp through the centred valve with A and B
** blocked (two paths of two edges in series).  The area gradient w is given
** or follows from the rated flow: q_r through P->A->B->T at full stroke with
** the total valve drop dp_r (ISO 10770-1 convention; Yang Table 1: 24 L/min
** at 70 bar), each edge taking dp_r/2:
**   q_r = C_d w x_max sqrt(dp_r / rho)   =>   w = q_r / (C_d x_max sqrt(dp_r / rho))
** and then C_d w sqrt(2/rho) = q_r sqrt(2 / dp_r) / x_max needs no density.
** Every edge flow goes with its pressure drop, so each edge's throttling
** power dp_i q_i >= 0; together they are the valve's loss (Yang eq 11 is the
** case of a driven load, see eha_servovalve_yang_loss).
*/
#ifndef EHA_SERVOVALVE_H
#define EHA_SERVOVALVE_H

#include "model/param.h"

typedef struct eha_spool {
	double command_gain;    /* K_v, spool position per command volt, m/V (Yang eq 19) */
	double stroke;          /* spool travel limit +-x_max, m */
	double time_constant;   /* first-order lag, s (NAN: none) */
	double natural_freq;    /* second-order natural frequency, rad/s (NAN: none) */
	double damping;         /* second-order damping ratio (with natural_freq) */
} eha_spool;

typedef struct eha_servovalve_linear {
	eha_spool spool;
	double flow_gain;       /* K_q, m^3/s per m of spool travel = m^2/s (Yang eq 16) */
	double flow_pressure;   /* K_c, m^3/(s Pa) (NAN: from the leakage) */
	double leak_flow;       /* rated centre leakage P -> T, m^3/s */
	double leak_dp;         /* P -> T pressure drop of that rating, Pa */
	double dp_transition;   /* laminar regularisation of the leakage, Pa */
} eha_servovalve_linear;

typedef struct eha_servovalve_orifice {
	eha_spool spool;
	double cd;              /* discharge coefficient C_d */
	double area_gradient;   /* w, m^2 of opening per m of travel = m (NAN: from the rating) */
	double rated_flow;      /* q_r, m^3/s (NAN: w given) */
	double rated_dp;        /* total valve drop of the rating, Pa */
	double underlap;        /* all four edges, m: > 0 underlap, < 0 overlap */
	double underlap_pa, underlap_bt, underlap_pb, underlap_at;   /* per edge, m (NAN: underlap) */
	double leak_flow;       /* rated clearance leakage of the centred valve, m^3/s */
	double leak_dp;         /* P -> T drop of that rating, Pa */
	double dp_transition;   /* laminar regularisation dp_t, Pa */
} eha_servovalve_orifice;

extern const eha_component_desc eha_servovalve_linear_desc;    /* "servovalve.linear" */
extern const eha_component_desc eha_servovalve_orifice_desc;   /* "servovalve.orifice" */

/* ---------------------------------------------------------------- spool */

/* 0 (proportional), 1 or 2: the number of spool states the system keeps */
int eha_spool_order(const eha_spool *s);
/* target position K_v u limited to +-stroke, m */
double eha_spool_target(const eha_spool *s, double u);
/* y = { x } (order 1) or { x, dx/dt } (order 2); writes ydot[0 .. order-1] */
void eha_spool_rhs(const eha_spool *s, double u, const double *y, double *ydot);
/* the spool position the flow laws use: the target (order 0), else y[0], clamped to +-stroke */
double eha_spool_position(const eha_spool *s, double u, const double *y);

/* ----------------------------------------------------------- both models */

enum { EHA_SV_PA, EHA_SV_BT, EHA_SV_PB, EHA_SV_AT, EHA_SV_EDGES };

typedef struct eha_servovalve_flows {
	double q[EHA_SV_EDGES];     /* edge flows, m^3/s, positive in the named direction */
	double loss[EHA_SV_EDGES];  /* dp_i q_i, W (>= 0 for the orifice model) */
	double q_a, q_b;            /* net flow out of the valve into port A, into port B */
	double q_p, q_t;            /* drawn from port P, delivered to port T */
	double q_leak;              /* clearance-leakage part of q_p */
	double loss_leak;           /* leakage part of the loss (Yang's servo valve leakage loss DN_v), W */
	double loss_throttle;       /* the rest: throttling (Yang eq 11), W */
	double loss_total;          /* = p_P q_p - p_T q_t - p_A q_a - p_B q_b, W */
} eha_servovalve_flows;

/* Yang eq 11 as printed: (p_s - p_t - |p_1 - p_2|) q, W.  It equals the
   edge sum of a critical-centre valve driving a symmetric load; with an
   aiding load the true loss is larger. */
double eha_servovalve_yang_loss(double ps, double pt, double p1, double p2, double q);

/* ---------------------------------------------------- servovalve.linear */

/* K_c at supply pressure drop dp_s = p_S - p_T: flow_pressure when given, else
   leak_flow / (2 sqrt(dp_s leak_dp)); 0 without leakage */
double eha_servovalve_linear_kc(const eha_servovalve_linear *sv, double dp_s);
/* centre leakage P -> T at dp = p_S - p_T (odd, regularised), m^3/s */
double eha_servovalve_linear_leak(const eha_servovalve_linear *sv, double dp);
/* q_L = K_q x_v - K_c p_L (eq 16) with K_c = eha_servovalve_linear_kc(sv, p_S - p_T) */
double eha_servovalve_linear_qL(const eha_servovalve_linear *sv, double xv, double ps, double pt, double pa, double pb);
/* all flows and losses; q_a = q_L, q_b = -q_L, the supply gives |q_L| + leakage;
   loss_total = (p_S - p_T)(|q_L| + q_leak) - p_L q_L */
void eha_servovalve_linear_flows(const eha_servovalve_linear *sv, double xv, double ps, double pt,
                                 double pa, double pb, eha_servovalve_flows *out);

/* --------------------------------------------------- servovalve.orifice */

/* C_d w sqrt(2/rho): flow per metre of opening per sqrt(Pa), m^2/(s sqrt(Pa)) */
double eha_servovalve_orifice_gain(const eha_servovalve_orifice *sv, double rho);
/* the area gradient w, given or derived from the rating, m */
double eha_servovalve_area_gradient(const eha_servovalve_orifice *sv, double rho);
/* clearance leakage area per edge times C_d sqrt(2/rho), m^3/(s sqrt(Pa)) */
double eha_servovalve_orifice_leak_gain(const eha_servovalve_orifice *sv);
/* edge opening +-x_v + u_i (may be negative: closed), m */
double eha_servovalve_opening(const eha_servovalve_orifice *sv, int edge, double xv);
/* the regularised root: dp / (dp^2 + dpt^2)^(1/4) */
double eha_servovalve_reg_sqrt(double dp, double dpt);
/* the four edge flows, net port flows and losses at spool position xv (m) */
void eha_servovalve_orifice_flows(const eha_servovalve_orifice *sv, double rho, double xv, double ps, double pt,
                                  double pa, double pb, eha_servovalve_flows *out);

#endif
