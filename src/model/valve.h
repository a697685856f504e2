/*
** valve.h -- valves of the EHA circuit.
**
** relief: a pressure relief valve with a static characteristic: closed below
** the opening pressure, then the flow rises linearly to the nominal flow at
** the opening pressure plus the override (pressure rise at nominal flow).
**
** check: a check valve with the turbulent orifice law of a poppet,
** q = k * sqrt(dp - p_crack), regularised below `dp_transition` above the
** cracking pressure so that the flow has a finite slope at opening: BDF's
** Newton iteration needs a finite Jacobian, and sqrt has none at 0.
*/
#ifndef EHA_VALVE_H
#define EHA_VALVE_H

#include <math.h>

#include "model/param.h"

typedef struct eha_relief {
	double p_open;      /* opening pressure, Pa */
	double q_nom;       /* nominal flow, m^3/s */
	double p_override;  /* pressure rise above p_open at q_nom, Pa */
} eha_relief;

typedef struct eha_check {
	double k;              /* flow coefficient, m^3/(s sqrt(Pa)) */
	double p_crack;        /* cracking pressure, Pa */
	double dp_transition;  /* regularisation width above cracking, Pa */
} eha_check;

extern const eha_component_desc eha_relief_desc, eha_check_desc;

/* flow through the relief valve for the pressure difference dp (>= 0 flows) */
static inline double eha_relief_flow(const eha_relief *r, double dp)
{
	double d = dp - r->p_open;
	return d > 0.0 ? r->q_nom * d / r->p_override : 0.0;
}

/* flow through the check valve for dp = p_in - p_out; zero when closed.
   q = k d / (d^2 + dt^2)^(1/4): k sqrt(d) for d >> dt, slope k/sqrt(dt) at 0. */
static inline double eha_check_flow(const eha_check *c, double dp)
{
	double d = dp - c->p_crack;
	if (d <= 0.0)
		return 0.0;
	return c->k * d / sqrt(sqrt(d * d + c->dp_transition * c->dp_transition));
}

/*
** shuttle: the flow-balancing valve of a single-rod EHA.  A differential
** cylinder takes (A_A - A_B) v more or less from one side than the pump moves;
** a pilot-operated shuttle connects the low-pressure side to the reservoir.
** Modelled as a laminar conductance from each side to the reservoir, weighted
** by how far the other side's pressure is above it: w_B = (1 + tanh(dp/dp_switch))/2
** for side B (low when dp = p_A - p_B > 0), w_A = 1 - w_B.  Every flow runs
** down its own pressure difference, so the valve only dissipates.
*/
typedef struct eha_shuttle {
	double conductance;    /* m^3/(s Pa) of the open side */
	double dp_switch;      /* Pa: pressure difference that shifts the spool */
} eha_shuttle;

extern const eha_component_desc eha_shuttle_desc;

/* flows from the reservoir into sides A and B */
static inline void eha_shuttle_flows(const eha_shuttle *v, double pa, double pb, double pr, double *qa, double *qb)
{
	double wb = 0.5 * (1.0 + tanh((pa - pb) / v->dp_switch));
	*qa = (1.0 - wb) * v->conductance * (pr - pa);
	*qb = wb * v->conductance * (pr - pb);
}

#endif
