/*
** l_result.h -- the result userdata: one block holding the run record and
** its samples, so the garbage collector (and the memory budget) see all of it.
*/
#ifndef EHA_L_RESULT_H
#define EHA_L_RESULT_H

#include "core/metrics.h"
#include "lua/lx.h"
#include "study/run.h"

typedef struct lx_result {
	eha_result r;
	int has_step;               /* a step test: the metrics below are valid */
	eha_stepinfo step;          /* relative to the command: what requirements read */
	eha_stepinfo stepinfo;      /* MATLAB stepinfo, relative to the last sample (metrics.stepinfo) */
	double step_from, step_to, step_at;
	eha_stepinfo_opts step_opts;
	char step_error[EHA_ERR_MSG];   /* why the metrics could not be computed */
	/* the run's layout, copied: an actuator's class lives in the actuator,
	   which may be collected while its results are still read */
	eha_system_class cls;
	eha_channel outputs[EHA_MAX_OUTPUTS];
	eha_power_term power[EHA_MAX_POWER];
	double data[];
} lx_result;

/* a new result userdata sized for the run, pushed on the stack; res->r.cls
   points at its own copy of cls (call lx_result_own_class after eha_run,
   which sets r.cls to the system's) */
lx_result *lx_new_result(lua_State *L, const eha_system_class *cls, const eha_run_opts *o);
lx_result *lx_check_lresult(lua_State *L, int idx);
void lx_result_own_class(lx_result *res);

#endif
