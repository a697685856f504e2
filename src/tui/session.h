/*
** session.h -- what the workbench works on, without curses: the Lua state
** of the loaded script, the actuators it defines, the step test being run,
** the latest and the previous result (for the overlay), the console's log
** and history, and parameter edits.  The screens (src/tui/screen_*.c) read
** it; tui.c drives it.  Everything here is testable without a terminal.
**
** A script defines its actuators the way the examples do: it returns an
** actuator, or a table whose fields are actuators (or tables of them, one
** level), e.g. { actuator = act, damped = act2, requirements = {...} }.
** The optional `requirements` field of that table is read for the screens:
**   requirements = {
**     op0 = { force = "102 kN", velocity = 0 },          -- stall
**     op1 = { force = "48.75 kN", velocity = "80 mm/s" }, -- max power
**     op2 = { force = 0, velocity = "100 mm/s" },         -- max speed
**     step = { to = "12.5 mm", duration = "1 s", settling = "0.35 s", band = 0.02 },
**   }
** Procedures the script registers with ehalab.test are listed (not run).
*/
#ifndef EHA_TUI_SESSION_H
#define EHA_TUI_SESSION_H

#include "core/err.h"
#include "lua/lx.h"
#include "study/run.h"

#define TUI_MAX_ACTUATORS 16
#define TUI_LOG_LINES 400
#define TUI_LOG_WIDTH 240
#define TUI_HISTORY 100

typedef struct tui_actuator {
	char name[64];          /* the field name in the script's table ("actuator", "damped") */
	int ref;                /* registry reference to the actuator userdata */
} tui_actuator;

typedef struct tui_op {
	int given;              /* the script states it */
	double force, velocity; /* N, m/s */
} tui_op;

typedef struct tui_requirements {
	tui_op op[3];           /* OP0 stall, OP1 max power, OP2 max speed (Frischemeier Fig. 3) */
	double step_to;         /* m (default: 10 % of the stroke above its middle) */
	double step_duration;   /* s (default 1 s) */
	double settling_max;    /* s, NAN: no requirement */
	double band;            /* settling band fraction (default 0.02) */
} tui_requirements;

typedef struct tui_session {
	lua_State *L;           /* the script's state (sandboxed unless trusted) */
	eha_lua_opts opts;      /* limits, out dir, the print and progress hooks */
	char script[1024];      /* path of the loaded script ("" before one is loaded) */
	tui_actuator act[TUI_MAX_ACTUATORS];
	int nact, cur;          /* actuators and the selected one */
	tui_requirements req;
	/* results: registry refs to the result userdata; NULL when none */
	int run_ref, prev_ref;
	const eha_result *run, *prev;
	int running;            /* a run is in progress (progress callbacks arrive) */
	int stop_request;       /* a key asked to stop the run */
	double run_wall;        /* s, the last run's wall time */
	char run_message[512];  /* why the last run did not finish ("" when it did) */
	/* the console */
	char log[TUI_LOG_LINES][TUI_LOG_WIDTH];
	int log_head, log_count;            /* a ring of lines */
	char history[TUI_HISTORY][TUI_LOG_WIDTH];
	int hist_count;
	/* the last error (load, edit, run) for the status line */
	char error[512];
} tui_session;

/* a new session with the CLI's options (trust, limits, out dir); 0 or -1 with err */
int tui_session_init(tui_session *s, const eha_lua_opts *opts, eha_err *err);
void tui_session_free(tui_session *s);

/*
** Load a script: a fresh Lua state runs it, and the actuators it returns
** are collected.  On failure (syntax, runtime, no actuator) the message with
** file:line goes to the console log and err, and the previous state (if any)
** is kept.  0 or -1.
*/
int tui_session_load(tui_session *s, const char *path, eha_err *err);

/* the selected actuator pushed on the Lua stack, or nil */
void tui_session_push_actuator(tui_session *s);

/*
** Run the step test of the requirements on the selected actuator: the
** current result becomes the previous one (the overlay), the new one is
** reported through opts.progress while it runs (the caller's live redraw,
** which may set stop_request), and is kept when stopped.  0 when the run
** finished, 1 when it was stopped or the solver failed (partial result kept,
** run_message says why), -1 on a script error (err, logged).
*/
int tui_session_run(tui_session *s, eha_err *err);

/*
** Parameters of the selected actuator, from its spec (act:spec()) and
** eha.describe: component slot (e.g. "cylinder"), kind ("cylinder"),
** parameter name, SI value, unit, doc.  Returns the count; fills at most max.
*/
typedef struct tui_param {
	char slot[32], kind[40], name[40], unit[24], doc[120];
	double value;           /* SI, NAN when not set (optional and absent) */
} tui_param;
int tui_session_params(tui_session *s, tui_param *out, int max);

/*
** Edit one parameter: `text` is a value with units ("25 MPa") or a bare SI
** number.  The actuator is rebuilt from its spec with the new value; a wrong
** unit, an out-of-range value or a failed rebuild is refused with the reason
** (err) and nothing changes.  0 or -1.
*/
int tui_session_edit(tui_session *s, const char *slot, const char *name, const char *text, eha_err *err);

/* Evaluate a console line in the session's state ("return expr" first, then
   the statement); results and errors go to the log; the line to the history. */
void tui_session_eval(tui_session *s, const char *line);

/* append text to the console log (split at newlines) */
void tui_session_log(tui_session *s, const char *text);
/* the k-th most recent log line (k = 0 is the newest), NULL past the end */
const char *tui_session_log_line(const tui_session *s, int k);

/* series of the latest (which = 0) or previous (1) result by channel name, NULL if absent */
const double *tui_session_series(const tui_session *s, int which, const char *channel, int *n);

#endif
