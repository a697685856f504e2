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
	double *extra;        /* viscosity table arrays */
	double *parts;        /* arrays of a component's nested tables (a motor curve), NULL when none */
	int lua_control;      /* control.lua: spec.control.law is called at its sample rate */
} lx_actuator;

lx_actuator *lx_check_actuator(lua_State *L, int idx);

/* the parts every architecture has */
static inline eha_system *lx_actuator_system(lx_actuator *a) { return a->is_cva ? &a->cva.base : &a->hyd.base; }
static inline eha_rod *lx_actuator_rod(lx_actuator *a) { return a->is_cva ? &a->cva.rod : &a->hyd.rod; }
static inline eha_pid *lx_actuator_control(lx_actuator *a) { return a->is_cva ? &a->cva.ctrl : &a->hyd.ctrl; }
/* the actuator methods that run studies (l_study.c), linearise (l_linear.c)
   and take a frequency response (l_freq.c) */
extern const luaL_Reg lx_actuator_study_methods[];
extern const luaL_Reg lx_linear_methods[];
extern const luaL_Reg lx_freq_methods[];
extern const luaL_Reg lx_analytic_methods[];      /* l_analytic.c: Yang's power-element formulas */
extern const luaL_Reg lx_studies_methods[];       /* l_studies.c: load spectra, velocity steps, load holding */

/*
** l_law.c: an actuator's control.lua law, called at its sample rate while a
** study runs on the prototype (the law is Lua: one thread).  lx_law_push
** pushes the traceback handler and the law (two slots) and sets the
** system's sample period; set sys->sample_fn = lx_law_sample and
** sys->fn_user = law for the run, clear them after; law->failed and
** law->error say whether and why the law raised.
*/
typedef struct lx_law {
	lua_State *L;
	int msgh, law;                     /* stack slots */
	const eha_system_class *cls;
	int failed;
	char error[EHA_ERR_MSG];
} lx_law;
void lx_law_push(lua_State *L, int act, lx_actuator *a, lx_law *law);
int lx_law_sample(void *user, double t, const double *out, double *u);
/* raise when called from a Lua callback of a running simulation (a command
   or load function, a control.lua law): what ("act:step") would start a
   simulation inside it, replacing the outer run's command and law on the
   system they share, so every study method refuses first (l_law.c) */
void lx_no_nested_run(lua_State *L, const char *what);

/* l_model.c, for act:with and eha.fit: the parameter descriptors of a
   component kind (part 0 its own, part 1 the fluid's viscosity; NULL when
   none); the constructor and the builder as lua_CFunctions:
   (kind, table) -> component, (spec) -> actuator */
const eha_component_desc *lx_kind_desc(const char *kind, int part);
int lx_build_component(lua_State *L);
int lx_build_actuator(lua_State *L);

/* l_with.c: a parameter of an actuator named by its path, "cylinder.friction.coulomb" */
#define LX_PATH_DEPTH 4
typedef struct lx_path {
	char text[128];                    /* the path as written */
	char part[LX_PATH_DEPTH][48];      /* its names; the last is the parameter */
	int nparts;
	int comp;                          /* part[0..comp-1] lead to the component (0: a field of the actuator) */
	char kind[40];                     /* the component's kind, "" for a field of the actuator */
	int both_sets;                     /* friction.lugre: the parameter of both sets */
	const eha_component_desc *desc;    /* the descriptor the parameter belongs to */
	const eha_param *param;            /* the parameter: its dimension, range and unit */
	double value;                      /* its value in the actuator, SI (NAN when not set) */
} lx_path;

/* resolve path in the actuator at idx; raises (without a location) naming
   the unknown part and suggesting the nearest name */
void lx_resolve_path(lua_State *L, int idx, const char *path, lx_path *out);
/* lua_CFunction: (act, changes) -> a new actuator; raises without a location */
int lx_with_p(lua_State *L);
/* act:with{ ["slot.param"] = value, ... } */
int lx_actuator_with(lua_State *L);

#endif
