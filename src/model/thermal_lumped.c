/*
** thermal_lumped.c -- the lumped oil temperature's parameters (thermal_lumped.h).  No
** defaults for the capacity and the conductance: they are the actuator's
** (oil, casing, accumulator, their surface); the temperatures default to
** the fluid's at the start (an actuator that starts in equilibrium with
** its environment).
*/
#include "model/thermal_lumped.h"

#include <math.h>
#include <stddef.h>

/* J/K and W/K from the SI exponents (kg m^2 s^-2 K^-1, kg m^2 s^-3 K^-1) */
static const eha_dim DIM_HEAT_CAPACITY = { .m = 2, .kg = 1, .s = -2, .K = -1 };
static const eha_dim DIM_CONDUCTANCE = { .m = 2, .kg = 1, .s = -3, .K = -1 };

static const eha_param thermal_params[] = {
	{ "heat_capacity", &DIM_HEAT_CAPACITY, offsetof(eha_thermal_lumped, heat_capacity), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "J/K", "heat capacity of oil, casing and accumulator (mass times specific heat)" },
	{ "conductance", &DIM_CONDUCTANCE, offsetof(eha_thermal_lumped, conductance), 0, 0, INFINITY, EHA_P_REQUIRED, "W/K",
	  "heat conductance to the environment: mean transfer coefficient times the cooling surface (alpha A)" },
	{ "ambient", &EHA_DIM_TEMPERATURE, offsetof(eha_thermal_lumped, ambient), 0, 0, INFINITY, EHA_P_OPTIONAL | EHA_P_LO_OPEN, "K",
	  "environment temperature (default: the start temperature)" },
	{ "temperature", &EHA_DIM_TEMPERATURE, offsetof(eha_thermal_lumped, temperature), 0, 0, INFINITY, EHA_P_OPTIONAL | EHA_P_LO_OPEN, "K",
	  "oil temperature at the start (default: the fluid's)" },
};

const eha_component_desc eha_thermal_lumped_desc = {
	.name = "thermal.lumped",
	.family = "thermal",
	.doc = "a lumped oil temperature the run carries: the ledger's losses heat it, a conductance cools it",
	.params = thermal_params,
	.nparams = EHA_NPARAMS(thermal_params),
	.size = sizeof(eha_thermal_lumped),
	.check = NULL,
	.ops = NULL,
};
