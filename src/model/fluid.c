/*
** fluid.c -- fluid parameters.  Defaults: the EHA study's Table 3 bulk
** modulus (1.3e9 Pa, effective value with entrained air and hose compliance)
** and 850 kg/m^3, a typical density of aviation mineral oil (MIL-PRF-5606).
*/
#include "model/fluid.h"

#include <math.h>

static const eha_param fluid_params[] = {
	{ "bulk_modulus", &EHA_DIM_PRESSURE, offsetof(eha_fluid, bulk_modulus), 1.3e9, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "effective bulk modulus" },
	{ "density", &EHA_DIM_DENSITY, offsetof(eha_fluid, density), 850.0, 0, INFINITY,
	  EHA_P_LO_OPEN, "kg/m^3", "density" },
};

const eha_component_desc eha_fluid_desc = {
	"fluid", fluid_params, EHA_NPARAMS(fluid_params), sizeof(eha_fluid), NULL
};
