/*
** lx.h -- what the Lua binding files share: the per-state context, error
** helpers that blame the script line, and reading parameters with units.
**
** The context lives in the state's extra space (lua_getextraspace), so any
** C function can reach it without a registry lookup.
*/
#ifndef EHA_LX_H
#define EHA_LX_H

#include <signal.h>
#include <stdio.h>

#include <lauxlib.h>
#include <lua.h>

#include "core/err.h"
#include "core/units.h"
#include "model/param.h"

/* the TAP report of `ehalab test`, shared by the states of all test files */
typedef struct eha_tap {
	int count, failed, errors;
	int file_checks;           /* checks in the current file */
	const char *file;          /* the test file being run */
	FILE *junit;               /* <testcase> elements collect here (tmpfile), or NULL */
	double file_start;         /* for the JUnit time attribute */
} eha_tap;

struct eha_result;

typedef struct eha_lua_opts {
	int trust;                 /* full standard library, no sandbox */
	double time_limit;         /* s of wall time, 0 = none */
	size_t memory_limit;       /* bytes, 0 = none */
	const char *out_dir;       /* where relative output paths go */
	int plot_dump;             /* write gnuplot streams to stdout instead of running gnuplot */
	const char *lib_dir;       /* ehalab's Lua library */
	const char *script_dir;    /* folder of the main script (for require) */
	eha_tap *tap;              /* test mode: TAP report; print() lines become TAP comments */
	int *sim_failures;         /* counts simulations the solver could not finish (may be NULL) */
	/* the workbench: print() lines go to print_fn; runs report their
	   partial result to progress every progress_every s (non-zero: stop) */
	void (*print_fn)(void *user, const char *line);
	int (*progress)(void *user, const struct eha_result *r);
	void *ui_user;
	double progress_every;
	int shard_k, shard_n;      /* --shard K/N: eha.sweep evaluates only its share (0, 0: all) */
} eha_lua_opts;

typedef struct eha_lua_ctx {
	eha_lua_opts opts;
	size_t mem_used, mem_peak;
	double deadline;           /* monotonic seconds, 0 = none */
	int killed;                /* a limit tripped: keep raising until the script is out */
	int mem_refused;           /* the last growth request was refused (see count_alloc) */
	void *refused_ptr;         /* ... that request, to tell Lua's retry of it from a new one */
	size_t refused_size;
	const char *kill_reason;
	volatile sig_atomic_t *abort_flag;
	lua_State *main;           /* the state's main thread, for lx_kill from the allocator */
} eha_lua_ctx;

static inline eha_lua_ctx *lx_ctx(lua_State *L)
{
	return *(eha_lua_ctx **)lua_getextraspace(L);
}

/* raise an error located at the calling script line (level 1: the Lua caller of the running C function) */
int lx_error(lua_State *L, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* raise err->msg at the script line */
int lx_raise(lua_State *L, const eha_err *err);

/* monotonic clock, s */
double lx_now(void);
/* deadline or abort reached (also polled by long simulations) */
int lx_should_stop(void *ctx);
/* mark the state killed (a limit tripped; reason "time limit exceeded",
   "memory limit exceeded" or "interrupted") and make the next instruction of
   L and of the main thread raise; async-safe like lua_sethook */
void lx_kill(lua_State *L, const char *reason);

/* value at idx (number in SI, or a string with units) converted to the dimension;
   `what` names it in the message ("cylinder: parameter 'area'") */
int lx_quantity(lua_State *L, int idx, const eha_dim *dim, int angular, const char *what, double *out, eha_err *err);
/* optional whole-number field of the table at t in [lo, hi] (a count of `unit`, or NULL), def when absent */
int lx_opt_count(lua_State *L, int t, const char *field, int def, int lo, int hi, const char *what, const char *unit);
/* optional field of the table at t: a quantity, or def when absent */
double lx_opt_field(lua_State *L, int t, const char *field, const eha_dim *dim, double def, const char *what);
/* a number (SI) or a string with units of any dimension at idx, finite: SI into *v;
   1 and *dim when units were given, 0 for a plain number; raises naming `what` */
int lx_quantity_any(lua_State *L, int idx, const char *what, double *v, eha_dim *dim);
/* t[k] = v for the table at the top */
void lx_set_number(lua_State *L, const char *k, double v);

/*
** Read the parameters of a component from the table at idx into obj
** (defaults first).  Every key must be a parameter of desc or one of the
** extra names (NULL-terminated, handled by the caller); an unknown key is an
** error that suggests the nearest name.  Values are checked for dimension,
** finiteness and range.  Raises on error.
*/
void lx_read_params(lua_State *L, int idx, const eha_component_desc *desc, void *obj, const char *const *extra);
/* push the parameters of obj as a table of SI numbers (for inspection and the workbench) */
void lx_push_params(lua_State *L, const eha_component_desc *desc, const void *obj);

/* refuse a key of the table at t that is not in known (NULL-terminated),
   suggesting the nearest; integer keys 1..npos are positional fields */
void lx_check_keys(lua_State *L, int t, const char *what, const char *const *known, int npos);

/* a path a sandboxed script may not use: absolute, or with a ".." component */
int lx_leaves_folder(const char *p);

/* resolve an output path under the output folder; sandboxed scripts may not
   leave it (no absolute paths, no ".."). Creates the folders. Raises on error. */
const char *lx_output_path(lua_State *L, const char *path, char *buf, size_t n);

/* a JUnit <testcase> with an <error> in tap->junit (nothing without a JUnit
   report): a procedure that raised, or a test file that failed outside any
   procedure -- so that the XML has one testcase for every TAP line */
void lx_junit_error(eha_tap *tap, const char *name, const char *what, const char *msg);

/* the module pieces, registered by luaopen_ehalab_core */
void lx_open_units(lua_State *L);        /* core.units */
void lx_open_model(lua_State *L);        /* core.motor, core.pump, ..., core.actuator */
void lx_open_result(lua_State *L);       /* the Result metatable */
void lx_open_signal(lua_State *L);       /* core.signal */
void lx_open_test(lua_State *L);         /* core._report, core._error, core._traceback */
void lx_open_output(lua_State *L);       /* core.write_text, write_json, json_encode, json_array, json_null */
void lx_open_input(lua_State *L);        /* core.read_csv */
void lx_open_fit(lua_State *L);          /* core.fit and the Fit metatable */
void lx_open_sensitivity(lua_State *L);  /* core.sensitivity */
void lx_open_design(lua_State *L);       /* core._rate, core._kloss, core._kloss_slip (lua/ehalab/design.lua) */
void lx_open_weight(lua_State *L);       /* core._weight, core._weight_forms (lua/ehalab/weight.lua) */
void lx_open_thermal(lua_State *L);      /* core._thermal (lua/ehalab/thermal.lua) */
void lx_open_sweep(lua_State *L);        /* core.sweep and the Sweep metatable */

/* push the columns of a CSV file read as eha.read_csv does (the script's
   folder, then the current folder; sandboxed: no absolute path, no "..");
   `what` starts the messages.  Raises on error. */
void lx_push_csv(lua_State *L, const char *path, const char *what);

int luaopen_ehalab_core(lua_State *L);

/* the result userdata, created by a run */
struct eha_result;
struct eha_result *lx_check_result(lua_State *L, int idx);
#define LX_RESULT "ehalab.Result"
#define LX_ACTUATOR "ehalab.Actuator"
#define LX_COMPONENT "ehalab.Component"
#define LX_FIT "ehalab.Fit"

#endif
