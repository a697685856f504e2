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
**
** A design (the Design screen): a field `design` (an eha.design result) of
** that table is the design of the table's field `actuator`, or of its only
** actuator; a table of actuators one level down carries its own,
**   return { actuator = d:actuator{...}, design = d }
**   return { sm = { actuator = a1, design = d1 }, sp = { actuator = a2, design = d2 } }
*/
#ifndef EHA_TUI_SESSION_H
#define EHA_TUI_SESSION_H

#include "core/err.h"
#include "lua/lx.h"
#include "study/freq.h"
#include "study/run.h"

#define TUI_MAX_ACTUATORS 16
#define TUI_LOG_LINES 400
#define TUI_LOG_WIDTH 240
/* a console line and a history entry: a log slot's 240 bytes cut longer
   lines, and Lua then saw an unfinished string; longer is refused aloud */
#define TUI_LINE_MAX 4096
#define TUI_HISTORY 100
#define TUI_MAX_PROCS 32

typedef struct tui_actuator {
	char name[64];          /* the field name in the script's table ("actuator", "damped") */
	int ref;                /* registry reference to the actuator userdata */
	int design_ref;         /* registry reference to its eha.design result, LUA_NOREF: none
	                           (tui_session_design, below) */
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
	double rise_max;        /* s, NAN: none (Frischemeier Fig 4 a: the band's lower edge reaches 0.9 there) */
	double overshoot_max;   /* % of the step, NAN: none (the band's upper edge) */
	int step_to_given;      /* step_to came from the script (else the default, per actuator) */
} tui_requirements;

/* what a console log line is, for its colour */
enum { TUI_LOG_TEXT = 0, TUI_LOG_INPUT, TUI_LOG_ERROR };

typedef struct tui_session tui_session;
struct tui_session {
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
	char history[TUI_HISTORY][TUI_LINE_MAX];
	int hist_count;
	/* the last error (load, edit, run) for the status line */
	char error[512];
	/* --- additions (session.c) --- */
	/* the UI's hook while a run goes: called every opts.progress_every s
	   (default 0.04 s) with s->run pointing at the partial result; non-zero
	   (or stop_request) stops the run, keeping what was computed.  The
	   session owns opts.progress, opts.print_fn and opts.ui_user. */
	int (*on_progress)(void *ui, tui_session *s);
	void *ui;
	/* the abort flag of the state: a SIGINT handler may set it (and call
	   eha_lua_interrupt(s->L)) to stop a runaway console line; the session
	   clears it when a load, run, edit or console line begins, and revives
	   a state that it stopped */
	volatile sig_atomic_t interrupt;
	unsigned char log_role[TUI_LOG_LINES];  /* TUI_LOG_* of each ring slot */
	/* procedures the script registered with ehalab.test (listed, not run) */
	char procs[TUI_MAX_PROCS][80];
	int nproc;
	/* copies of the paths the state's options point at */
	char script_dir[1024], lib_dir[1024], out_dir[1024];
	int loads;              /* successful loads so far */
	/* sandbox.c's count hook (the time limit and the abort flag) and its
	   count, taken from the session's first state: a limit or an interrupt
	   leaves a stopped state with an every-instruction hook (so that the
	   script cannot swallow the stop), and reviving it puts this one back */
	lua_Hook limit_hook;
	int limit_hook_count;
	int edits;              /* successful parameter edits so far (an actuator's identity: load, cur, edits) */
};

/* a new session with the CLI's options (trust, limits, out dir); 0 or -1 with err.
   The paths are copied; opts.print_fn, progress and ui_user are the
   session's own (ui_user is s: the session must not move after init);
   progress_every 0 means 0.04 s.  The time limit applies to each call into
   Lua (a load, a run, an edit, a console line), not to the whole session. */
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
** The selected actuator's system (its architecture, the components in it),
** NULL when none is loaded.  It lives in the actuator's userdata, which the
** session holds until a load (a new state), an edit (a rebuilt actuator)
** or the end of the session -- none of which happens during a run -- so it
** is valid until the session's next load or edit: a caller takes it again
** each time (no Lua runs, so this is safe while a run is going too).
*/
const eha_system *tui_session_system(const tui_session *s);

/*
** Run the step test of the requirements on the selected actuator (act:step
** { to = req.step_to, duration = req.step_duration, settling = req.band }):
** the current result becomes the previous one (the overlay); while it runs,
** s->running is set and every opts.progress_every s s->run points at the
** partial result (the userdata being filled, alive on the Lua stack) and
** s->on_progress(s->ui, s) is called -- the caller's live redraw, which may
** set stop_request.  The result is kept when stopped.  0 when the run
** finished, 1 when it was stopped or the solver failed (partial result kept,
** run_message says why), -1 on a script error (err, logged; run and prev
** are as before).  A summary line with the metrics goes to the log.
*/
int tui_session_run(tui_session *s, eha_err *err);

/*
** Parameters of the selected actuator, from its spec (act:spec()) and
** eha.describe: component slot (e.g. "cylinder"), kind ("cylinder"),
** parameter name, SI value, unit, doc.  Returns the count; fills at most max.
** Order: the architecture (read-only), then the components source to load
** (fluid, supply, motor, pump, lines, valves, reservoir, cylinder, damper,
** load, control).  A nested component is its own slot ("cylinder.friction"),
** as are LuGre parameter sets ("cylinder.friction.positive"); tables (pump
** maps) and functions are one read-only row each (editable 0, text
** "(table)").  0 rows while a run is in progress.
*/
typedef struct tui_param {
	char slot[32], kind[40], name[40], unit[24], doc[120];
	double value;           /* SI, NAN when not set (optional and absent) */
	/* additions */
	char range[64];         /* accepted range, "> 0 m^2" (eha.describe) */
	int editable;           /* 0: a table, a function or text, shown only */
	char text[48];          /* what a read-only row holds: "(table)", "(function)", "fpvs" */
} tui_param;
int tui_session_params(tui_session *s, tui_param *out, int max);

/*
** Edit one parameter: `text` is a value with units ("25 MPa") or a bare SI
** number.  The actuator is rebuilt from its spec with the new value; a wrong
** unit, an out-of-range value or a failed rebuild is refused with the reason
** (err) and nothing changes.  0 or -1.  slot is a tui_param slot
** ("cylinder", "cylinder.friction.positive", "actuator" for motor_speed).
** Values the spec derived from the edited one follow it: a symmetric
** cylinder's area_b follows area, x_min/x_max follow the stroke.  The
** default step target follows the stroke.  A valid value outside the
** parameter's plausible range (model/param.h: a density of 1.5e9 kg/m^3) is
** applied, and 1 is returned with the warning in err: 0, 1 or -1.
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

/* --- additions --- */

/* select actuator i (0 <= i < nact): the default step target follows its stroke; 0 or -1 */
int tui_session_select(tui_session *s, int i);
/* the role (TUI_LOG_*) of the k-th most recent log line */
int tui_session_log_role(const tui_session *s, int k);
/* append text as a line of the given role */
void tui_session_log_as(tui_session *s, int role, const char *text);
/* the k-th most recent history entry (k = 0 is the newest), NULL past the end */
const char *tui_session_history(const tui_session *s, int k);
/* the step metrics of the latest (0) or previous (1) result: NULL while it
   runs, when there is none, or when they could not be computed */
struct eha_stepinfo;
const struct eha_stepinfo *tui_session_stepinfo(const tui_session *s, int which);
/*
** What a frequency response of the selected actuator needs (the Frequency
** screen), so that the screens include nothing of lua/ or system/: its
** system (the prototype, valid as tui_session_system says), the copy a
** worker thread runs (NULL for a control.lua law, which calls Lua: its
** frequencies go one by one through tui_session_freq_point), and the
** cylinder's stroke.  0, or -1 with err (no actuator, no position loop).
*/
typedef struct tui_freq_target {
	eha_system *sys;
	eha_system *(*copy)(void *user, const eha_system *proto, void *storage, eha_err *err);
	size_t copy_size;
	void *copy_user;
	int lua_control;        /* a control.lua law: serial, and no linear model */
	double x_min, x_max, stroke;   /* m */
} tui_freq_target;
int tui_session_freq_target(tui_session *s, tui_freq_target *out, eha_err *err);

/*
** One frequency of a sine dwell through act:bode{ frequencies = { f },
** amplitude = amplitude, around = around } (the defaults of act:bode
** otherwise) in the session's state, for an actuator that calls Lua during
** a run.  The point is filled either way: 0, or -1 with p->failed and
** p->message (a Lua error, an interrupt, the time limit).
*/
int tui_session_freq_point(tui_session *s, double f, double amplitude, double around, eha_freq_point *p);

/* ---- the design of the selected actuator (the Design screen) ---- */

#define TUI_DESIGN_ROWS 80      /* sheet rows kept at most */
#define TUI_DESIGN_CURVE 32     /* points of a normalised motor curve kept at most */
#define TUI_DESIGN_MARGINS 8

typedef struct tui_design_row {
	char quantity[64], unit[16], from[160];
	double value;           /* in `unit`, as the sheet gives it (NAN: not a number) */
	char req[16];           /* the requirement the row states ("stall", "p_max", "op1.force",
	                           "op1.velocity", "op2.force", "op2.velocity", "settling.step",
	                           "settling.time"), "" for a sized value */
} tui_design_row;

/* a margin's verdict: limit / need - 1 >= 10 %, in [0, 10 %), below 0 */
enum { TUI_VERDICT_OK = 0, TUI_VERDICT_TIGHT, TUI_VERDICT_FAILS };
#define TUI_VERDICT_TIGHT_BELOW 0.10

typedef struct tui_design_margin {
	char what[32];          /* "OP1 torque / continuous" */
	double need, limit;     /* in `unit` */
	char unit[8];
	double margin;          /* limit / need - 1 */
	int verdict;            /* TUI_VERDICT_* */
} tui_design_margin;

typedef struct tui_design_op {
	double force, velocity, pressure, speed, torque;   /* N (with the damper), m/s, Pa, rad/s, N m */
} tui_design_op;

/*
** What the Design screen shows of a design, read out of its Lua table
** (lua/ehalab/design.lua) so that drawing calls no Lua: the sheet, the
** operating points, the motor's rating and curves, and the margins:
**   fpvs: the torques at OP1 and OP2 against the continuous rating
**         M_cont m_c(n/n_max), at OP0 against the peak rating M_peak
**         m_p(n0/n_max), the current at OP0 (M0 / the motor's k_m)
**         against the actuator's i_max;
**   vpfs: the torques at OP1 and OP2 against the break-down torque M_kipp
**         (past it the induction motor stalls; on its Kloss curve every
**         operating point is where the motor settles, so the curve itself
**         leaves no margin to show);
**   both: the load pressures at OP1 and OP2 against p_max.
** OP2 is left out of a margin when its value there is OP1's (no op2 stated).
*/
typedef struct tui_design {
	char architecture[8];   /* "fpvs", "vpfs" */
	tui_design_row rows[TUI_DESIGN_ROWS];
	int nrows;
	tui_design_op op[3];
	int op2_is_op1;         /* OP2 is OP1 on the force-velocity plane (no op2 stated) */
	int op2_is_op1_motor;   /* ... and on the motor's plane too (fpvs: one speed, one torque) */
	double p_max, area, displacement;          /* Pa, m^2, m^3/rad */
	/* vpfs: Kloss through s_k, n_syn (rad/s), M_k (N m) */
	double n_syn, s_k, M_k;
	/* fpvs: the ratings over normalised curves m(n / n_max) (none: 1 throughout) */
	double n_max, M_cont, M_peak;
	int ncont, npeak;
	double cont_x[TUI_DESIGN_CURVE], cont_y[TUI_DESIGN_CURVE];
	double peak_x[TUI_DESIGN_CURVE], peak_y[TUI_DESIGN_CURVE];
	/* the actuator's motor: k_m (N m/A) and i_max (A), NAN when it has none */
	double k_m, i_max;
	tui_design_margin margin[TUI_DESIGN_MARGINS];
	int nmargin;
} tui_design;

/* 1 with *out filled when the selected actuator has a design, 0 when it has
   none, -1 with err (a run in progress, a design table it cannot read) */
int tui_session_design(tui_session *s, tui_design *out, eha_err *err);

/*
** Re-size on an edited requirement: row is a sheet row with a requirement
** (row->req), text a value with units ("25 MPa") or a bare number in the
** row's unit.  d:with{ requirements = { ... } } sizes the design again,
** its :actuator() is built from the parts the first actuator was built from,
** and both replace the selected actuator and its design (an edit: s->edits
** counts it; parameter edits made since are replaced with it).  OP1 stated
** as a power stays a power (the load edited: power = F1 v1; the speed
** edited: F1 kept), and an edited OP2 speed keeps OP2's load.  A refusal
** (the units, the design's own error, a failed build) changes nothing: -1
** with the reason in err, logged.  0 on success, a line in the log.
*/
int tui_session_design_edit(tui_session *s, const tui_design_row *row, const char *text, eha_err *err);

/* the motor's torque limit at speed n (rad/s): vpfs Kloss M_k 2 s s_k /
   (s^2 + s_k^2), s = 1 - n/n_syn; fpvs the continuous (peak = 0) or peak
   (1) rating over its curve; NAN without a motor rating */
double tui_design_torque(const tui_design *d, int peak, double n);
/* the verdict of a margin (TUI_VERDICT_*; NAN fails) and its text mark:
   "ok", "tight", "FAILS" */
int tui_design_verdict(double margin);
const char *tui_design_verdict_text(int verdict);

/* a value in SI written for the Parameters screen in a readable unit of
   the parameter's SI unit (4.5e-3 "m^2" is "45 cm^2", which the units parser reads back); buf returned */
const char *tui_session_format(double value, const char *unit, char *buf, size_t n);

#endif
