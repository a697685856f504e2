/*
** servovalve_ops.h -- what every servo valve kind does for the
** valve-controlled actuator it meters: one operations table per kind,
** defined next to the kind's model (servovalve.c: linear, orifice), so that
** the system calls the operations and never asks which kind it has.
**
** Sign conventions as in servovalve.h: positive spool travel connects P to
** A and B to T.  Each operation takes the kind's struct
** (eha_servovalve_linear or eha_servovalve_orifice).
*/
#ifndef EHA_SERVOVALVE_OPS_H
#define EHA_SERVOVALVE_OPS_H

#include "model/param.h"
#include "model/servovalve.h"

typedef struct eha_servovalve_ops {
	const eha_component_desc *desc;   /* the kind's record: its name, parameter table and checks */
	const eha_spool *(*spool)(const void *valve);   /* its spool: lag, stroke, command gain */
	/* flows and losses at spool position xv (m), port pressures ps (P), pt,
	   pa, pb (Pa) and oil density rho (kg/m^3); no allocation */
	void (*flows)(const void *valve, double rho, double xv, double ps, double pt, double pa, double pb,
	              eha_servovalve_flows *f);
	/* what the valve needs of the assembly (after its own parameter check):
	   the cylinder's areas area_a, area_b (m^2), the density; 0 or -1 with
	   a message that starts with the kind's name */
	int (*check)(const void *valve, double area_a, double area_b, double rho, eha_err *err);
	/* the no-load flow gain K_q0 at the supply's nominal pressure rise p_nominal, m^2/s */
	double (*flow_gain)(const void *valve, double rho, double p_nominal);
} eha_servovalve_ops;

extern const eha_servovalve_ops eha_servovalve_linear_ops, eha_servovalve_orifice_ops;

#endif
