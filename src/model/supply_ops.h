/*
** supply_ops.h -- what every hydraulic supply kind does for the
** valve-controlled actuator it feeds: one operations table per kind,
** defined next to the kind's model (supply.c: constant, compensated,
** relief), so that the system calls the operations and never asks which
** kind it has.
**
** A supply feeds its consumers through the pressure line (a compensated
** pump without a volume sits on its characteristic in series with it, so
** the line is part of what a supply evaluates), or directly when the
** actuator has none (env->line NULL: port P is the supply's outlet, and the
** consumers' draw q_out is the flow out of it).  Pressures are gauge: the
** outlet is p_S = p_res + dp, dp the rise of supply.h; flows in m^3/s,
** powers in W.  Each operation takes the kind's struct (eha_supply_constant,
** eha_supply_compensated or eha_supply_relief).
*/
#ifndef EHA_SUPPLY_OPS_H
#define EHA_SUPPLY_OPS_H

#include "model/line.h"
#include "model/param.h"

/* what surrounds the supply in the circuit */
typedef struct eha_supply_env {
	const eha_line *line;   /* the pressure line, supply outlet to the consumers (NULL: none, a direct connection) */
	double nu, rho;         /* the oil's kinematic viscosity (m^2/s) and density (kg/m^3) */
	double beta;            /* bulk modulus, Pa */
	double p_res;           /* the reservoir the pump draws from, Pa */
	double volume;          /* V_S, the supply volume with its share of the line (m^3; 0: no pressure state) */
} eha_supply_env;

/* the supply at one operating point */
typedef struct eha_supply_point {
	double ps;              /* outlet pressure, gauge */
	double q_line;          /* into the pressure line */
	double q_pump;          /* delivered by the pump (drawn from the reservoir) */
	double q_relief;        /* back to the reservoir through the relief valve */
	double p_in;            /* input power (ledger "supply") */
	double loss_pump;       /* shaft power minus dp q_pump (ledger "supply_pump") */
	double loss_relief;     /* relief throttling (ledger "supply_relief") */
	double q_leak;          /* pump leakage back to the reservoir, part of the displaced flow */
	double loss_leak;       /* dp q_leak (ledger "supply_pump_leakage"; inside loss_pump's complement) */
	double dps;             /* dp_S/dt of the pressure state, beta/V_S (net inflow); 0 without one */
	double relief_target;   /* the relief opening the pressure asks for (a state supply's relief lag) */
	double drelief;         /* d/dt of the relief opening state; 0 without one */
} eha_supply_point;

typedef struct eha_supply_ops {
	const eha_component_desc *desc;   /* the kind's record: its name, parameter table and checks */
	int has_pump;              /* a pump of its own: q_pump and the supply_pump loss are recorded */
	int has_relief;            /* a relief valve: q_relief and the supply_relief loss are recorded */
	/* the nominal pressure rise, Pa (sizes the valve's no-load flow gain) */
	double (*nominal)(const void *supply);
	/* the supply volume whose pressure is a state, m^3; 0: the outlet pressure is no state */
	double (*volume)(const void *supply);
	/* at the pressure state ps_state (ignored without one) and the relief
	   opening state xr (ignored without one) with the line ending at p_P = pp,
	   or without a line the consumers drawing q_out at the outlet: flows,
	   powers and the states' rates; no allocation */
	void (*eval)(const void *supply, const eha_supply_env *env, double ps_state, double xr, double pp, double q_out,
	             eha_supply_point *o);
	/* the outlet pressure the initial state starts from, nothing drawn */
	double (*initial)(const void *supply, const eha_supply_env *env);
	/* the outlet pressure at rest while the consumers draw q through the
	   line to p_P = pp (the initial state's fixed-point iteration) */
	double (*rest)(const void *supply, const eha_supply_env *env, double q, double pp);
	/* 1 when the relief valve's opening is a state (a relief with a lag), its
	   nominal size (the tolerance's scale) in *nominal; 0 otherwise */
	int (*relief_state)(const void *supply, double *nominal);
	/* 1 when the pump leaks (the supply_pump_leakage term is recorded) */
	int (*leaks)(const void *supply);
} eha_supply_ops;

extern const eha_supply_ops eha_supply_constant_ops, eha_supply_compensated_ops, eha_supply_relief_ops, eha_supply_pump_ops;

#endif
