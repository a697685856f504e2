/*
** motor.c -- motor parameter tables.
*/
#include "model/motor.h"

#include <math.h>

static const eha_param lag2_params[] = {
	{ "wn", &EHA_DIM_FREQ, offsetof(eha_motor_lag2, wn), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "natural frequency of the speed response" },
	{ "zeta", &EHA_DIM_NONE, offsetof(eha_motor_lag2, zeta), 1.0, 0, INFINITY,
	  EHA_P_LO_OPEN, "", "damping ratio of the speed response" },
	{ "speed_max", &EHA_DIM_FREQ, offsetof(eha_motor_lag2, speed_max), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "speed limit (the command is clamped to +-speed_max)" },
};

const eha_component_desc eha_motor_lag2_desc = {
	"motor.lag2", lag2_params, EHA_NPARAMS(lag2_params), sizeof(eha_motor_lag2), NULL
};
