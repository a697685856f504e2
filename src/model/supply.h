/*
** supply.h -- pressure sources.  reservoir: the pressurised reservoir of an
** EHA (EHA study Fig. 3a), an ideal pressure source: it feeds the circuit
** through the check valves and takes the case drain.
*/
#ifndef EHA_SUPPLY_H
#define EHA_SUPPLY_H

#include "model/param.h"

typedef struct eha_reservoir {
	double pressure;    /* Pa (gauge) */
} eha_reservoir;

extern const eha_component_desc eha_reservoir_desc;

#endif
