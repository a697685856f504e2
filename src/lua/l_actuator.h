/*
** l_actuator.h -- the actuator userdata, shared by the model and study
** bindings.  The actuator holds its architecture struct, the arrays of its
** lookup tables (one malloc'd arena, freed by __gc) and, as user value 1, the
** normalised specification it was built from.
*/
#ifndef EHA_L_ACTUATOR_H
#define EHA_L_ACTUATOR_H

#include "lua/lx.h"
#include "system/fpvs.h"

typedef struct lx_actuator {
	eha_fpvs fpvs;      /* the only architecture so far */
	double *arena;      /* table arrays */
} lx_actuator;

lx_actuator *lx_check_actuator(lua_State *L, int idx);
/* the actuator methods that run studies (l_study.c) */
extern const luaL_Reg lx_actuator_study_methods[];

#endif
