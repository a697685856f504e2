/*
** load.c -- load parameter table.
*/
#include "model/load.h"

#include <math.h>

static const eha_param load_params[] = {
	{ "mass", &EHA_DIM_MASS, offsetof(eha_load, mass), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "kg", "total moved mass" },
	{ "spring", &EHA_DIM_STIFFNESS, offsetof(eha_load, spring), 0.0, 0, INFINITY,
	  0, "N/m", "load spring rate about x = 0" },
	{ "damping", &EHA_DIM_DAMPING, offsetof(eha_load, damping), 0.0, 0, INFINITY,
	  0, "N s/m", "parallel viscous damping" },
	{ "force", &EHA_DIM_FORCE, offsetof(eha_load, force), 0.0, -INFINITY, INFINITY,
	  0, "N", "constant external force (positive opposes extension)" },
};

const eha_component_desc eha_load_desc = {
	.name = "load",
	.family = "load",
	.doc = "the moved mass and its spring, damping and constant force",
	.params = load_params,
	.nparams = EHA_NPARAMS(load_params),
	.size = sizeof(eha_load),
	.check = NULL,
};
