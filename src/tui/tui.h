/*
** tui.h -- the interactive workbench (issue 4).  src/tui owns curses: no
** other directory includes it.  main.c calls tui_main(); everything else
** goes through the session (session.h) and the screens.
**
** A screen is one file src/tui/screen_<name>.c defining a tui_screen and
** one line in the table in tui.c.  It draws into the area above the status
** line, rows x cols, usually by rendering a canvas (canvas.h: no curses)
** and blitting it with tui_blit, which maps the canvas's colour roles to
** curses colour pairs (or to attributes only, monochrome and NO_COLOR).
**
** What a screen keeps between frames is its own struct below (htop's
** Panel), one of each in the workbench's t->screens; a screen reads and
** writes only its own, and no screen has file-level state.
*/
#ifndef EHA_TUI_H
#define EHA_TUI_H

#include "lua/lx.h"
#include "study/envelope.h"
#include "study/freq.h"
#include "study/linear.h"
#include "tui/session.h"

struct eha_canvas;
typedef struct tui tui;

typedef struct tui_screen {
	const char *name;          /* the title, "Step" */
	int key;                   /* the key that shows it ('1'...) */
	const char *help;          /* its keys for the help overlay, "key  what\n..." (may be NULL) */
	/* draw the screen's area: rows x cols starting at the top-left of the terminal */
	void (*draw)(tui *t, int rows, int cols);
	/* a key while the screen is shown: 1 if it used it (the common keys are tui.c's) */
	int (*on_key)(tui *t, int ch);
	/* data for gnuplot (the 'g' key): write a plot of what the screen shows to
	   the gnuplot writer (plot/gnuplot.h) into `path` (a .png or .svg, or an
	   interactive window when path is NULL); 0 or -1 with err.  May be NULL. */
	int (*export_plot)(tui *t, const char *path, eha_err *err);
	/* set the screen's state (in t->screens) to what it is before the
	   first frame: it starts zeroed, so only what is not zero.  May be NULL. */
	void (*init)(tui *t);
	/* the state of the screen's own study for the status line, in place of
	   the step run's (the Frequency screen's sweep): 1 with the text in
	   buf, 0 to show the run's.  May be NULL. */
	int (*state)(tui *t, char *buf, size_t n);
} tui_screen;

/* the table of screens, in key order, NULL-terminated (tui.c) */
extern const tui_screen *const tui_screens[];
/* the screens (one file each) */
extern const tui_screen tui_screen_step, tui_screen_power, tui_screen_oppoints, tui_screen_params,
	tui_screen_console, tui_screen_freq, tui_screen_design;

/* extra colour roles of the workbench, after the canvas roles (canvas.h
   EHA_ROLE_COUNT = 16); tui_text takes either kind */
enum {
	TUI_ROLE_TITLE = 16,               /* screen titles, bold */
	TUI_ROLE_STATUS,                   /* the status bar */
	TUI_ROLE_ERROR,                    /* error messages */
	TUI_ROLE_KEY,                      /* key names in help texts */
	TUI_ROLE_DIM,                      /* values not yet known, hints */
	TUI_ROLE_GOOD,                     /* a requirement that holds */
	TUI_ROLE_BAD,                      /* a requirement that fails */
	TUI_ROLE_SELECT,                   /* a selected row (reverse) */
	TUI_ROLE_TIGHT,                    /* a margin that holds, but by less than 10 % */
	TUI_ROLE_COUNT
};
#define TUI_ROLE_NONE 0                /* the terminal's own colours (EHA_ROLE_NONE) */
#define TUI_MIN_ROWS 16
#define TUI_MIN_COLS 60

/* ---- the screens' state (each used by its screen_<name>.c only) ---- */

/* Power (screen_power.c) */
typedef struct tui_power_screen {
	int emphasis;              /* which value the bars show: EHA_PF_INST or EHA_PF_AVG (powerflow.h) */
	double cursor;             /* s; NAN: the end of the run (follows a live run) */
	int top_line;              /* first line shown when they do not fit */
} tui_power_screen;

/* Operating points (screen_oppoints.c): the motor's envelope of the
   selected actuator.  It points into the actuator (study/envelope.h), which
   the session may replace between frames (an edit, a load), so it is built
   again at the start of every frame and every export, never used across */
typedef struct tui_oppoints_screen {
	eha_envelope env;
	int env_ok;                /* the motor's curves are known */
	char env_msg[EHA_ERR_MSG]; /* why not */
} tui_oppoints_screen;

#define TUI_PARAM_ROWS 512     /* parameters listed at most */
#define TUI_PARAM_EDITED 64    /* edited parameters marked at most */

/* Parameters (screen_params.c): the rows are a cache of
   tui_session_params, read again when `key` no longer matches */
typedef struct tui_params_screen {
	tui_param rows[TUI_PARAM_ROWS];
	int n;
	struct {
		const lua_State *L;
		int loads, cur, ref;
	} key;                             /* the state, load, actuator the rows were read for */
	char edited[TUI_PARAM_EDITED][80]; /* edited since the script was loaded, "slot.name", marked '*' */
	int nedited;
	int sel, top;                      /* selected row, first row shown */
	char edit[TUI_LOG_WIDTH];          /* the value being edited */
	int editing, edit_pos;
} tui_params_screen;

/* Console (screen_console.c) */
typedef struct tui_console_screen {
	char line[TUI_LINE_MAX];   /* the prompt's line */
	char saved[TUI_LINE_MAX];  /* the line typed, kept while the history is browsed */
	int pos;                   /* the cursor: a byte offset into line */
	int focus;                 /* the prompt takes the keys (Esc leaves it) */
	int browsing;              /* the history entry shown (0 the newest), -1 the line typed */
	int scroll;                /* log lines scrolled back */
} tui_console_screen;

#define TUI_FREQ_MAX 64        /* frequencies of a sweep at most */
#define TUI_FREQ_DENSE 121     /* frequencies of the linear model's curve */

/* which actuator something was computed for: the state, its load, the
   selected actuator and the edits so far (an edit rebuilds it) */
typedef struct tui_act_key {
	const lua_State *L;
	int loads, cur, edits;
} tui_act_key;

/*
** Frequency (screen_freq.c): the sine-dwell sweep of the selected actuator
** as its points complete (study/freq_live.h runs it in the background; a
** control.lua law runs point by point through the session), the linear
** model at the same operating point, and the screen's options.  The points
** stay when the actuator changes (marked as of an earlier one); the linear
** model is computed again for the actuator shown.
*/
typedef struct tui_freq_screen {
	/* options: indexes into the screen's tables of amplitudes, ranges, counts */
	int amp_k, range_k, count_k;
	/* the sweep */
	int n;                             /* frequencies (0: none started yet) */
	double freq[TUI_FREQ_MAX];
	eha_freq_point pt[TUI_FREQ_MAX];   /* as done so far (not done: failed, "not run yet") */
	unsigned char state[TUI_FREQ_MAX]; /* EHA_LIVE_PENDING, _RUNNING, _DONE (freq_live.h) */
	eha_freq_result res;               /* pt's derived figures */
	int ndone, workers, serial, running, stopped, next;
	double amplitude, around, x_half;  /* m, as swept */
	double amp_frac;                   /* the amplitude over x_half */
	double started, wall;              /* monotonic s at the start; s it took */
	struct eha_freq_live *live;        /* the background sweep while it runs */
	tui_act_key key;                   /* the actuator swept */
	char act_name[64];
	int shown_failed;                  /* failed points already reported in the status line */
	/* the linear model at the sweep's operating point, for lin_key */
	tui_act_key lin_key;
	int lin_range;                     /* range_k it was computed over */
	int lin_tried, lin_ok;
	char lin_msg[EHA_ERR_MSG + 64];
	eha_linear lin;
	double lin_f[TUI_FREQ_DENSE], lin_db[TUI_FREQ_DENSE], lin_ph[TUI_FREQ_DENSE];
	eha_freq_point lin_pt[TUI_FREQ_DENSE];   /* the curve as points, for eha_freq_derive */
	eha_freq_result lin_res;
	/* the panel */
	int sel, top;                      /* the selected point, the first row shown */
	int modes_first;                   /* e: the modes' table before the points' */
} tui_freq_screen;

/* Design (screen_design.c): d is a cache of tui_session_design, read
   again when `key` no longer matches (a load, a selection, an edit) */
typedef struct tui_design_screen {
	tui_design d;
	int has;                           /* 1: d holds the design, 0: none, -1: msg says why */
	char msg[EHA_ERR_MSG];
	struct {
		const lua_State *L;
		int loads, cur, ref, design_ref;
	} key;
	int sel, top;                      /* selected sheet row, first row shown */
	char edit[TUI_LOG_WIDTH];          /* the requirement being edited */
	int editing, edit_pos;
	int refused;                       /* the last Enter was refused (the reason is in the status line) */
} tui_design_screen;

/* one of each; the Step screen keeps nothing between frames */
typedef struct tui_screen_states {
	tui_power_screen power;
	tui_oppoints_screen oppoints;
	tui_params_screen params;
	tui_console_screen console;
	tui_freq_screen freq;
	tui_design_screen design;
} tui_screen_states;

struct tui {
	tui_session *s;
	int screen;                /* index into tui_screens */
	int rows, cols;            /* the terminal */
	int color;                 /* colours in use (not NO_COLOR, has_colors) */
	int utf8;                  /* the locale is UTF-8: braille and block glyphs */
	int help;                  /* the help overlay is shown */
	int quit;
	tui_screen_states screens;         /* what each screen keeps between frames (some 200 kB:
	                                      tui_main allocates the tui) */
	char status[256];                  /* the status line's message (errors in red) */
	int status_error;
	/* live drawing and its rate */
	double frame_time;                 /* s per frame of the last run (the bench's fps) */
	long frames;
	/* added by tui.c: the partial result while a run is in progress (the
	   progress callback's argument; valid only while s->running), else NULL.
	   Screens read results through tui_result(). */
	const struct eha_result *live;
	double speed;                      /* playback: simulated s per wall s (0: as fast as it computes) */
	double run_start;                  /* monotonic s when the run began */
	double run_waited;                 /* s of the run spent pacing and drawing (not solving) */
	double draw_time;                  /* s spent drawing frames during the last run */
	long frames_drawn;                 /* frames of the last run */
	int redraw;                        /* something changed: draw the next frame */
	int min_rows, min_cols;            /* the smallest usable terminal */
	/* the play clock of a run (tui.c): simulated time anchor_sim is shown
	   at wall time anchor_wall, later samples at the speed from there;
	   monotonic s of the last frame drawn and of the last key poll */
	double anchor_wall, anchor_sim, last_frame, last_poll;
	/* the curses attributes of each colour role (colours_init): chtype
	   values, kept as unsigned long so that only tui.c includes curses */
	unsigned long attr[TUI_ROLE_COUNT];
	/* a screen's task in progress (tui_task): what the status line shows
	   instead of the run's state, "" when none */
	char task[160];
};

/* options of `ehalab tui FILE`, or of `ehalab` with no command */
typedef struct tui_opts {
	const char *script;        /* the script to load; NULL: the default example */
	eha_lua_opts lua;          /* trust, limits, out dir */
} tui_opts;

/* run the workbench until 'q'; the terminal is restored on every exit path.
   Returns the process exit status (0, or 2 when the terminal cannot be used). */
int tui_main(const tui_opts *o);

/* draw a canvas at (y, x) with the colour roles of the canvas */
void tui_blit(tui *t, const struct eha_canvas *c, int y, int x);
/* text at (y, x) in a colour role (canvas.h roles), clipped to the terminal */
void tui_text(tui *t, int y, int x, int role, const char *text);
/* the status line message (error: shown as an error until the next key) */
void tui_status(tui *t, int error, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/*
** A long task of a screen (the Frequency screen's sweep), run from its key
** handler as a run is: step(t, user) is called again and again until it
** returns 0.  In between, the keys are polled every 10 ms -- only the
** frame's: screens, help, resize, x and Esc (they set s->stop_request,
** which step must look at and end the task for), q (stops and quits) -- and
** a frame is drawn every 50 ms.  step should return within a few ms (it
** may block for one unit of work); it keeps t->task, the status line's
** text, up to date.  t->task is cleared at the end.
*/
void tui_task(tui *t, int (*step)(tui *t, void *user), void *user);
/* monotonic seconds */
double tui_now(void);
/* run the step test as the key r does (played live, the status line says
   how it ended): for a screen that changed the actuator (the Design screen) */
void tui_run(tui *t);

/* a key for a line being edited (Parameters value, Console prompt; screen_params.c):
   1 when it was a line-editing key; bytes >= 0x20 are inserted */
int tui_line_key(char *e, size_t cap, int *pos, int ch);

/* added by tui.c: the latest result (which = 0; while a run is in progress,
   the partial result that grows as it runs) or the previous one (which = 1,
   the overlay); NULL when there is none */
const struct eha_result *tui_result(const tui *t, int which);
/* the samples of a channel of a result ("x", "x_ref", "P_shaft"), NULL if absent */
const double *tui_series(const struct eha_result *r, const char *channel, int *n);
/* the canvas pixel mode for this terminal: braille with UTF-8, else ASCII */
int tui_pixmode(const tui *t);

#endif
