/*
** thermal_lumped.h -- a lumped oil temperature that a run carries (Frischemeier 3.3
** rates the accumulator's surface from the heat economy of eq 6; this is the
** same balance in time, beyond the paper):
**
**   C dT/dt = P_loss - G (T - T_amb)
**
** C the heat capacity of oil, casing and accumulator (J/K), G the
** conductance to the environment (W/K: the mean heat transfer coefficient
** times the cooling surface, alpha A), P_loss the sum of the ledger's loss
** terms at each instant -- every watt the ledger loses heats the oil.  The
** fluid's viscosity follows T through its viscosity table, so the pump's
** and the lines' losses change over a duty cycle, and the continuous rating
** can be checked against the fluid's temperature limit in time.  The heat
** is not a term of the mechanical ledger: the losses left it already.
*/
#ifndef EHA_THERMAL_LUMPED_H
#define EHA_THERMAL_LUMPED_H

#include "model/param.h"

typedef struct eha_thermal_lumped {
	double heat_capacity;   /* C, J/K */
	double conductance;     /* G, W/K */
	double ambient;         /* T_amb, K (NAN: the start temperature) */
	double temperature;     /* T at the start, K (NAN: the fluid's) */
} eha_thermal_lumped;

extern const eha_component_desc eha_thermal_lumped_desc;    /* "thermal.lumped" */

/* dT/dt at T with the loss power p_loss (W) */
static inline double eha_thermal_lumped_rate(const eha_thermal_lumped *h, double T, double p_loss)
{
	return (p_loss - h->conductance * (T - h->ambient)) / h->heat_capacity;
}

#endif
