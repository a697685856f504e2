/*
** valve.c -- valve parameter tables.
*/
#include "model/valve.h"

static int relief_fill(void *obj, eha_err *err)
{
	eha_relief *r = obj;
	(void)err;
	/* the override defaults to 10 % of the opening pressure, a typical
	   direct-operated relief valve characteristic */
	if (isnan(r->p_override))
		r->p_override = 0.1 * r->p_open;
	return 0;
}

static const eha_param relief_params[] = {
	{ "p_open", &EHA_DIM_PRESSURE, offsetof(eha_relief, p_open), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Pa", "opening pressure" },
	{ "q_nom", &EHA_DIM_FLOW, offsetof(eha_relief, q_nom), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/s", "nominal flow" },
	{ "p_override", &EHA_DIM_PRESSURE, offsetof(eha_relief, p_override), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "Pa", "pressure rise above p_open at q_nom (default 10 % of p_open)" },
};

const eha_component_desc eha_relief_desc = {
	.name = "valve.relief",
	.family = "valve",
	.doc = "cross-port relief valves",
	.params = relief_params,
	.nparams = EHA_NPARAMS(relief_params),
	.size = sizeof(eha_relief),
	.check = relief_fill,
};

static const eha_param check_params[] = {
	{ "k", &EHA_DIM_NONE, offsetof(eha_check, k), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/(s Pa^0.5)", "flow coefficient of q = k sqrt(dp)" },
	{ "p_crack", &EHA_DIM_PRESSURE, offsetof(eha_check, p_crack), 0.0, 0, INFINITY,
	  0, "Pa", "cracking pressure" },
	{ "dp_transition", &EHA_DIM_PRESSURE, offsetof(eha_check, dp_transition), 1e4, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "width of the laminar region above cracking (numerical)" },
};

const eha_component_desc eha_check_desc = {
	.name = "valve.check",
	.family = "valve",
	.doc = "make-up check valves from the reservoir",
	.params = check_params,
	.nparams = EHA_NPARAMS(check_params),
	.size = sizeof(eha_check),
	.check = NULL,
};

static const eha_param shuttle_params[] = {
	{ "conductance", &EHA_DIM_LEAK, offsetof(eha_shuttle, conductance), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^3/(Pa s)", "laminar conductance of the open side to the reservoir" },
	/* 5 bar: a few times the reservoir pressure, well below working pressure */
	{ "dp_switch", &EHA_DIM_PRESSURE, offsetof(eha_shuttle, dp_switch), 5e5, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "pressure difference over which the shuttle shifts" },
};

const eha_component_desc eha_shuttle_desc = {
	.name = "valve.shuttle",
	.family = "valve",
	.doc = "shuttle valve connecting the low side to the reservoir",
	.params = shuttle_params,
	.nparams = EHA_NPARAMS(shuttle_params),
	.size = sizeof(eha_shuttle),
	.check = NULL,
};
