/*
** cylinder.c -- cylinder parameter table and the stroke consistency check.
**
** End stop defaults: 1e8 N/m is stiff enough that a 20 kN actuator
** penetrates 0.2 mm at full force, yet it keeps the contact eigenfrequency
** (1000 rad/s for 100 kg) within what BDF steps through cheaply; 1e5 N s/m
** damps that contact at zeta = 0.5 for 100 kg.
*/
#include "model/cylinder.h"

#include <math.h>

static int cylinder_check(void *obj, eha_err *err)
{
	eha_cylinder *c = obj;
	int have_min = !isnan(c->x_min), have_max = !isnan(c->x_max);
	if (have_min != have_max)
		return eha_err_set(err, "cylinder: give both 'x_min' and 'x_max', or neither");
	if (have_min) {
		if (!(c->x_min < c->x_max))
			return eha_err_set(err, "cylinder: stroke limits out of order: x_min = %g m must be < x_max = %g m",
			                   c->x_min, c->x_max);
		if (!isnan(c->stroke) && fabs((c->x_max - c->x_min) - c->stroke) > 1e-9 * c->stroke)
			return eha_err_set(err, "cylinder: 'stroke' = %g m disagrees with x_max - x_min = %g m",
			                   c->stroke, c->x_max - c->x_min);
		c->stroke = c->x_max - c->x_min;
	} else {
		if (isnan(c->stroke))
			return eha_err_set(err, "cylinder: parameter 'stroke' is required (in m), or give 'x_min' and 'x_max'");
		c->x_min = -0.5 * c->stroke;
		c->x_max = 0.5 * c->stroke;
	}
	if (isnan(c->area_b))
		c->area_b = c->area;
	if (c->dead_volume + c->line_volume <= 0.0)
		return eha_err_set(err, "cylinder: dead_volume + line_volume must be > 0 m^3 (a chamber at the end of stroke needs fluid)");
	return 0;
}

static const eha_param cylinder_params[] = {
	{ "area", &EHA_DIM_AREA, offsetof(eha_cylinder, area), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^2", "piston area of side A (each side when area_b is not given)" },
	{ "area_b", &EHA_DIM_AREA, offsetof(eha_cylinder, area_b), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^2", "piston area of side B: the annulus of a single-rod cylinder (default: area)" },
	{ "stroke", &EHA_DIM_LENGTH, offsetof(eha_cylinder, stroke), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m", "stop-to-stop stroke; x runs from -stroke/2 to +stroke/2" },
	{ "x_min", &EHA_DIM_LENGTH, offsetof(eha_cylinder, x_min), 0, -INFINITY, INFINITY,
	  EHA_P_OPTIONAL, "m", "lower stroke limit (instead of stroke)" },
	{ "x_max", &EHA_DIM_LENGTH, offsetof(eha_cylinder, x_max), 0, -INFINITY, INFINITY,
	  EHA_P_OPTIONAL, "m", "upper stroke limit (instead of stroke)" },
	{ "dead_volume", &EHA_DIM_VOLUME, offsetof(eha_cylinder, dead_volume), 0.0, 0, INFINITY,
	  0, "m^3", "dead volume of each chamber" },
	{ "line_volume", &EHA_DIM_VOLUME, offsetof(eha_cylinder, line_volume), 0.0, 0, INFINITY,
	  0, "m^3", "volume of the lines and pump port on each side" },
	{ "leakage", &EHA_DIM_LEAK, offsetof(eha_cylinder, leakage), 0.0, 0, INFINITY,
	  0, "m^3/(Pa s)", "internal (piston) leakage coefficient" },
	{ "external_leakage", &EHA_DIM_LEAK, offsetof(eha_cylinder, external_leakage), 0.0, 0, INFINITY,
	  0, "m^3/(Pa s)", "external (rod seal) leakage of each chamber to ambient" },
	{ "stop_stiffness", &EHA_DIM_STIFFNESS, offsetof(eha_cylinder, stop_stiffness), 1e8, 0, INFINITY,
	  EHA_P_LO_OPEN, "N/m", "end stop contact stiffness" },
	{ "stop_damping", &EHA_DIM_DAMPING, offsetof(eha_cylinder, stop_damping), 1e5, 0, INFINITY,
	  0, "N s/m", "end stop contact damping" },
};

const eha_component_desc eha_cylinder_desc = {
	.name = "cylinder",
	.family = "cylinder",
	.doc = "symmetric or single-rod cylinder with end stops, internal and external leakage",
	.params = cylinder_params,
	.nparams = EHA_NPARAMS(cylinder_params),
	.size = sizeof(eha_cylinder),
	.check = cylinder_check,
};

static const eha_dim DIM_QUADRATIC_DAMPING = { -1, 1, 0, 0, 0 };   /* N s^2/m^2 = kg/m */

static const eha_param damper_params[] = {
	{ "coefficient", &DIM_QUADRATIC_DAMPING, offsetof(eha_damper, coefficient), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "N s^2/m^2", "k_by of F = k_by v^2 (Frischemeier, damping mode)" },
};

const eha_component_desc eha_damper_desc = {
	.name = "damper",
	.family = "damper",
	.doc = "parallel damping cylinder, F = k_by v^2 (Frischemeier's damping mode)",
	.params = damper_params,
	.nparams = EHA_NPARAMS(damper_params),
	.size = sizeof(eha_damper),
	.check = NULL,
};
