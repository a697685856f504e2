/*
** l_actuator.h -- the actuator userdata, shared by the model and study
** bindings.  The actuator holds its architecture struct, the arrays of its
** lookup tables (one malloc'd arena, freed by __gc) and, as user value 1, the
** normalised specification it was built from.
*/
#ifndef EHA_L_ACTUATOR_H
#define EHA_L_ACTUATOR_H

#include "lua/lx.h"
#include "system/hydrostatic.h"

typedef struct lx_actuator {
	eha_hydrostatic hyd;  /* fpvs, vpfs, vpvs */
	double *arena;        /* pump map arrays (also the mark of a live actuator) */
	double *extra;        /* viscosity table and motor curve arrays */
	int lua_control;      /* control.lua: spec.control.law is called at its sample rate */
} lx_actuator;

lx_actuator *lx_check_actuator(lua_State *L, int idx);
/* the actuator methods that run studies (l_study.c) */
extern const luaL_Reg lx_actuator_study_methods[];

#endif
