/*
** controller.c -- controller parameter tables.
*/
#include "model/controller.h"

#include <math.h>

static const eha_param pi_params[] = {
	{ "kp", &EHA_DIM_NONE, offsetof(eha_pi, kp), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "", "proportional gain" },
	{ "ki", &EHA_DIM_FREQ, offsetof(eha_pi, ki), 0.0, 0, INFINITY,
	  0, "1/s", "integral gain" },
	{ "flow_gain", &EHA_DIM_FLOW_GAIN, offsetof(eha_pi, flow_gain), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^2/s", "flow demand per metre of controller output" },
	{ "anti_windup", &EHA_DIM_NONE, offsetof(eha_pi, anti_windup), 1.0, 0, 1,
	  0, "", "1: hold the integral while the motor command is limited" },
};

const eha_component_desc eha_pi_desc = {
	"control.pi", pi_params, EHA_NPARAMS(pi_params), sizeof(eha_pi), NULL
};
