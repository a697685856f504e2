/*
** supply.c -- reservoir parameter table.
*/
#include "model/supply.h"

#include <math.h>

static const eha_param reservoir_params[] = {
	{ "pressure", &EHA_DIM_PRESSURE, offsetof(eha_reservoir, pressure), 0, 0, INFINITY,
	  EHA_P_REQUIRED, "Pa", "reservoir (boost) pressure, gauge" },
};

const eha_component_desc eha_reservoir_desc = {
	"reservoir", reservoir_params, EHA_NPARAMS(reservoir_params), sizeof(eha_reservoir), NULL
};
