/*
** fpvs.h -- the fixed-pump variable-speed EHA (EHA-SM in Frischemeier's
** words), as in the 20 kN EHA study: a speed-controlled motor drives a
** fixed-displacement pump connected to a symmetric cylinder; two cross-port
** relief valves, two check valves from a pressurised reservoir, the pump case
** drained to the reservoir; a PI position controller with a flow gain and the
** pump's inverse speed map.
*/
#ifndef EHA_FPVS_H
#define EHA_FPVS_H

#include "model/controller.h"
#include "model/cylinder.h"
#include "model/fluid.h"
#include "model/friction.h"
#include "model/load.h"
#include "model/motor.h"
#include "model/pump.h"
#include "model/supply.h"
#include "model/valve.h"
#include "system/system.h"

typedef struct eha_fpvs {
	eha_system base;
	eha_fluid fluid;
	eha_motor_lag2 motor;
	eha_pump_map pump;
	eha_cylinder cyl;
	eha_lugre fric;
	int has_friction;
	eha_load load;
	eha_relief relief;
	int has_relief;
	eha_check check;
	int has_check;
	eha_reservoir res;
	eha_pi ctrl;
	int stop;              /* end stop mode: -1 at x_min, +1 at x_max, 0 free */
} eha_fpvs;

extern const eha_system_class eha_fpvs_class;

/* state indices */
enum { EHA_FPVS_X, EHA_FPVS_V, EHA_FPVS_PA, EHA_FPVS_PB, EHA_FPVS_Z, EHA_FPVS_W, EHA_FPVS_WD, EHA_FPVS_XI, EHA_FPVS_NSTATES };

#endif
