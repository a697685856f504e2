/*
** l_actuator.h -- the actuator userdata, shared by the model and study
** bindings.  The actuator holds its architecture struct, the arrays of its
** lookup tables (one malloc'd arena, freed by __gc) and, as user value 1, the
** normalised specification it was built from.
*/
#ifndef EHA_L_ACTUATOR_H
#define EHA_L_ACTUATOR_H

#include "lua/lx.h"
#include "system/cva.h"
#include "system/hydrostatic.h"

typedef struct lx_actuator {
	int is_cva;           /* which of the two systems below is the actuator */
	eha_hydrostatic hyd;  /* fpvs, vpfs, vpvs */
	eha_cva cva;          /* the valve-controlled actuator */
	double *arena;        /* pump map arrays (also the mark of a live actuator) */
	double *extra;        /* viscosity table and motor curve arrays */
	int lua_control;      /* control.lua: spec.control.law is called at its sample rate */
} lx_actuator;

lx_actuator *lx_check_actuator(lua_State *L, int idx);

/* the parts every architecture has */
static inline eha_system *lx_actuator_system(lx_actuator *a) { return a->is_cva ? &a->cva.base : &a->hyd.base; }
static inline eha_rod *lx_actuator_rod(lx_actuator *a) { return a->is_cva ? &a->cva.rod : &a->hyd.rod; }
static inline eha_pid *lx_actuator_control(lx_actuator *a) { return a->is_cva ? &a->cva.ctrl : &a->hyd.ctrl; }
/* the actuator methods that run studies (l_study.c) */
extern const luaL_Reg lx_actuator_study_methods[];

#endif
