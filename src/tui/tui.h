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
*/
#ifndef EHA_TUI_H
#define EHA_TUI_H

#include "lua/lx.h"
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
} tui_screen;

/* the table of screens, in key order, NULL-terminated (tui.c) */
extern const tui_screen *const tui_screens[];
/* the screens (one file each) */
extern const tui_screen tui_screen_step, tui_screen_power, tui_screen_oppoints, tui_screen_params,
	tui_screen_console;

struct tui {
	tui_session *s;
	int screen;                /* index into tui_screens */
	int rows, cols;            /* the terminal */
	int color;                 /* colours in use (not NO_COLOR, has_colors) */
	int utf8;                  /* the locale is UTF-8: braille and block glyphs */
	int help;                  /* the help overlay is shown */
	int quit;
	/* per-screen state the screens keep between frames */
	int param_sel, param_top;          /* Parameters: selected row, first row shown */
	char edit[TUI_LOG_WIDTH];          /* a line being edited (Parameters value, Console input) */
	int editing, edit_pos;
	int hist_pos;                      /* Console: position while browsing the history */
	int console_scroll;
	char status[256];                  /* the status line's message (errors in red) */
	int status_error;
	/* live drawing and its rate */
	double frame_time;                 /* s per frame of the last run (the bench's fps) */
	long frames;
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
void tui_status(tui *t, int error, const char *fmt, ...);

#endif
