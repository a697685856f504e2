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
#include <stdatomic.h>
#include <stdio.h>
#include <time.h>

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
	double start, last;        /* lx_now() at the first file, at the last testcase (JUnit time) */
	int nothing_to_test;       /* a file called test.nothing_to_test(reason) */
	char skip_reason[200];     /* ... its reason, for "1..0 # SKIP reason" */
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
	/* monotonic seconds, 0 = none; atomic because sandbox.c's watchdog
	   thread reads it while the script's thread moves it (the workbench) */
	_Atomic double deadline;
	int killed;                /* a limit tripped: keep raising until the script is out */
	int mem_refused;           /* the last growth request was refused (see count_alloc) */
	void *refused_ptr;         /* ... that request, to tell Lua's retry of it from a new one */
	size_t refused_size;
	const char *kill_reason;
	volatile sig_atomic_t *abort_flag;
	lua_State *main;           /* the state's main thread, for lx_kill from the allocator */
	/* for the watchdog (sandbox.c), which ends the process when C code or a
	   __gc finalizer -- where the hook never runs -- overstays a limit */
	atomic_int busy;           /* calls into the state in progress (eha_lua_pcall, close) */
	atomic_int closing;        /* in lua_close: only finalizers run, the hook cannot */
	const char *_Atomic cfunc; /* the long-running C function last entered ("string.find"), or NULL */
	atomic_ulong alloc_calls;  /* allocator calls: lua_close freeing is progress, a looping finalizer none */
	clockid_t cpu_clock;       /* the CPU clock of the thread that runs the state */
	int has_cpu_clock;
	/* the watchdog's own: when (wall, CPU s) it saw the limit tripped (0: not),
	   alloc_calls at its last look, the CPU time of the last progress */
	double wd_trip_wall, wd_trip_cpu, wd_progress_cpu;
	unsigned long wd_calls;
	struct eha_lua_ctx *wd_next;
	int gc_errors;             /* errors raised in __gc finalizers (a failed run) */
	char gc_error[512];        /* the first one */
	char warn_buf[512];        /* a warning being assembled from its pieces */
	size_t warn_len;
	/* the Lua callback of a running simulation being called ("command
	   function", "control.lua law"), or NULL: a simulation started from
	   one would replace the outer run's functions (lx_no_nested_run) */
	const char *in_sim_callback;
} eha_lua_ctx;

static inline eha_lua_ctx *lx_ctx(lua_State *L)
{
	return *(eha_lua_ctx **)lua_getextraspace(L);
}

/* raise an error located at the calling script line (level 1: the Lua caller of the running C function) */
int lx_error(lua_State *L, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* raise err->msg at the script line */
int lx_raise(lua_State *L, const eha_err *err);

/* the message handler of every protected call into a script: the message
   (its position added to an error value that is not a string; __tostring
   used) and a traceback (sandbox.c) */
int lx_msghandler(lua_State *L);
/*
** C memory a binding allocates for a script, sized by the script's input
** (a design, a list of times), is outside the Lua allocator's count; these
** bound it by what --memory-limit leaves.  lx_budget_left: the bytes left
** (SIZE_MAX without a limit).  lx_budget: raise at the script line, naming
** `what`, when `bytes` more would not fit.
*/
size_t lx_budget_left(lua_State *L);
void lx_budget(lua_State *L, double bytes, const char *what);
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
** Reading script values into C, one checked way each (issue 12: a string
** with an embedded NUL was cut short by C, 2^32 + 640 became 640 through an
** (int) cast, a float option at a stack index gave "bad argument #-1 to '?'").
** All raise at the script line with `what` (component, option) and the value.
*/
/* the string at idx (a string, or a number converted in place), refused when it
   holds a NUL byte: C would read only the part before it; *len may be NULL */
const char *lx_checkcstring(lua_State *L, int idx, const char *what, size_t *len);
/* the same for an optional value: def when nil or absent */
const char *lx_optcstring(lua_State *L, int idx, const char *def, const char *what);
/* a string key (the value at idx untouched: safe inside lua_next), refused with
   a NUL byte; NULL when the key is not a string */
const char *lx_tokey(lua_State *L, int idx, const char *what);
/* an integral number at idx (an integer, or a float with an integral value)
   in [lo, hi]; no wrap, no rounding, strings refused */
lua_Integer lx_checkint(lua_State *L, int idx, lua_Integer lo, lua_Integer hi, const char *what);
/* lx_checkint of an optional value: def when nil */
lua_Integer lx_optint(lua_State *L, int idx, lua_Integer def, lua_Integer lo, lua_Integer hi, const char *what);
/* a plain number at idx (finite, not subnormal), def when nil; a string (even
   with units) is refused: for factors and sizes that have no dimension */
double lx_optnum(lua_State *L, int idx, double def, const char *what);
/* a value a number may hold in SI: finite and not subnormal (a subnormal such
   as 5e-324 is no physical value, only an underflow or a typo) */
int lx_number_ok(double v);

/*
** Option and parameter tables are read with lua_getfield, which honours
** __index, while the unknown-key check walks them with lua_next, which does
** not: a key supplied through __index would be used but never checked, and
** __len would change a list's length.  Such tables are refused (a clear
** error) rather than read raw, because reading raw would silently ignore
** what the script meant to pass.  The component tables the constructors make
** carry a metatable with neither, and pass.
*/
void lx_check_plain(lua_State *L, int idx, const char *what);

/* the plausibility warning for the parameters of obj (constructor-made
   components only, so once per construction): every valid value outside its
   plausible range (model/param.h) is reported with the script line, through
   the workbench's print hook or stderr, once per state and message; only the
   parameters the table at src gives (not those derived from them) */
void lx_warn_implausible(lua_State *L, int src, const eha_component_desc *desc, const void *obj);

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

/* resolve an output path (len bytes, from lua_tolstring) under the output
   folder; refuses NUL and control characters; sandboxed scripts may not
   leave it (no absolute paths, no "..", no links: see plot/outfile.h, whose
   confinement it sets up).  Raises on error. */
const char *lx_output_path(lua_State *L, const char *path, size_t len, char *buf, size_t n);

/* a JUnit <testcase> with an <error> in tap->junit (nothing without a JUnit
   report): a procedure that raised, or a test file that failed outside any
   procedure -- so that the XML has one testcase for every TAP line */
void lx_junit_error(eha_tap *tap, const char *name, const char *what, const char *msg);

/*
** The TAP stream of `ehalab test` (l_test.c).  Every text that reaches a TAP
** line is escaped there: a description stays on its line ('#', '\' and
** control characters escaped), a diagnostic's every line starts with '#', so
** no check text, id or file name can forge "ok", "not ok" or "Bail out!".
*/
/* "# FILE": a test file starts (also resets the JUnit clock) */
void lx_tap_file(eha_tap *tap, const char *path);
/* "#   line" for each line of s (len bytes): a comment, print() under TAP */
void lx_tap_comment(FILE *f, const char *prefix, const char *s, size_t len);
/* "not ok N - FILE: the script failed" and its message as comments */
void lx_tap_file_failed(eha_tap *tap, const char *path, const char *msg);
/* the plan and summary; a run without any check is a failure (status 1)
   unless a file said test.nothing_to_test(reason).  Returns the new status. */
int lx_tap_finish(eha_tap *tap, int status);
/* the JUnit file from tap->junit, atomically; 0 or -1 with err */
int lx_junit_write(const char *path, eha_tap *tap, eha_err *err);
/*
** The unit of a number handed to a script (a metric, a channel's value):
** remembered by value, so that a check comparing it with a limit in another
** dimension (t:max(id, what, m.settling_time, "1 kg")) is refused.  Only
** finite non-integral values are noted (0, 1, 100 recur in any dimension);
** a value seen with two dimensions is forgotten.  source names it
** ("metrics.settling_time", "channel x").
*/
void lx_note_unit(lua_State *L, double v, const char *unit, const char *source);
/* at start: fill a closed fd 0, 1 or 2, so that no file we open lands on
   it; a closed stdout gets a descriptor that fails every write */
void lx_stdio_guard(void);
/* at exit: stdout flushed and closed; a failure is said on stderr and makes
   status 2 (the verdicts were lost) */
int lx_stdout_finish(int status);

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
