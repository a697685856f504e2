/*
** canvas.h -- the character-cell plot canvas of the workbench.
**
** The canvas is the model; curses is only one way to show it (tmux's
** grid.c / tty.c split).  It renders into a plain W x H array of cells, each
** holding one UTF-8 glyph and a colour *role*; a screen maps roles to curses
** colour pairs (or to nothing under NO_COLOR or on a monochrome terminal) and
** writes the cells out.  Nothing here includes curses, so the tests read the
** rows back as strings without a terminal.
**
** Three pixel modes, chosen by the caller (the TUI decides from the locale):
**   EHA_PIX_BRAILLE  2 x 4 dots per cell, U+2800..U+28FF        (UTF-8)
**   EHA_PIX_BLOCK    2 x 2 dots per cell, quadrant blocks ▘▝▀▖▌...█ (UTF-8)
**   EHA_PIX_ASCII    1 dot per cell, one glyph per series "*+ox#%&="
**
** Every glyph is taken to be one column wide: pass labels in ASCII or in
** narrow Unicode (no CJK, no combining marks).  Control bytes and broken
** UTF-8 in text are shown as '?'.
**
** Memory: eha_canvas_new allocates once; nothing else allocates.  An
** eha_chart is a plain struct (put it on the stack) that draws into a
** rectangle of a canvas, so one canvas can hold several plots and a bar
** chart.  To resize, free the canvas and create a new one.
**
** Typical screen code:
**
**   eha_canvas *cv = eha_canvas_new(COLS, LINES - 2, EHA_PIX_BRAILLE, &err);
**   ...
**   eha_canvas_clear(cv);
**   eha_chart p;
**   eha_chart_init(&p, cv, 0, 0, cv->w, cv->h);
**   eha_chart_xaxis(&p, "t [s]", 1.0);
**   eha_chart_yaxis(&p, "x [mm]", 1000.0);      // data in m, shown in mm
**   eha_chart_xrange(&p, 0.0, 10.0);            // fixed; y auto-ranges
**   eha_chart_fit(&p, t, x, n);  eha_chart_fit(&p, t, cmd, n);
**   if (eha_chart_layout(&p, &err) != 0) { show err.msg; return; }
**   eha_chart_band(&p, bt, blo, bhi, bn, "requirement");
**   eha_chart_line(&p, t, cmd, n, "command", 1);
**   eha_chart_line(&p, t, x, n, "position", 0);
**   eha_chart_legend(&p, EHA_LEGEND_AUTO);
**   for each row y, cell x: attron(pair[cv->cells[y*cv->w+x].role]); addstr(glyph)
*/
#ifndef EHA_CANVAS_H
#define EHA_CANVAS_H

#include <stddef.h>
#include <stdio.h>

#include "core/err.h"

/* Colour roles.  A screen keeps one attribute per role (htop's
   CRT_colorSchemes[scheme][element]); EHA_ROLE_NONE is the default colour.
   EHA_ROLE_COUNT is 16 and stays 16: tui.h numbers its own roles after it. */
enum {
	EHA_ROLE_NONE = 0,
	EHA_ROLE_AXIS,    /* axis lines, tick marks, legend frame */
	EHA_ROLE_GRID,    /* grid dots, reference lines */
	EHA_ROLE_LABEL,   /* tick labels, axis titles, bar labels */
	EHA_ROLE_TEXT,    /* legend names, free text, bar values */
	EHA_ROLE_BAND,    /* requirement band shading */
	EHA_ROLE_MARKER,  /* labelled markers (OP1 ...) */
	EHA_ROLE_WARNING, /* limit violations, "too small" messages */
	EHA_ROLE_SERIES0, /* series 0..7 follow */
	EHA_ROLE_COUNT = EHA_ROLE_SERIES0 + 8
};
#define EHA_SERIES_MAX 8
#define EHA_ROLE_SERIES(i) (EHA_ROLE_SERIES0 + ((i) & 7))

typedef enum eha_pixmode {
	EHA_PIX_BRAILLE = 0,
	EHA_PIX_BLOCK,
	EHA_PIX_ASCII
} eha_pixmode;

/* one cell: a NUL-terminated UTF-8 glyph (" " when blank), its role, and the
   dot mask it was made from (0 when the glyph is text, not dots) */
typedef struct eha_cell {
	char g[5];
	unsigned char role;
	unsigned char dots;
} eha_cell;

/* Fields are read-only outside canvas.c: cells[y * w + x], y = 0 at the top.
   The clip rectangle (cells) bounds every write; eha_chart sets it to its
   plot area while it draws data and restores it after. */
typedef struct eha_canvas {
	int w, h;
	eha_pixmode mode;
	eha_cell *cells;
	int clip_x0, clip_y0, clip_x1, clip_y1; /* half-open: x0 <= x < x1 */
} eha_canvas;

/* bytes a row can take as UTF-8, with its NUL */
#define EHA_CANVAS_ROW_MAX(w) ((size_t)(w) * 4 + 1)

/* w, h >= 1 (and at most 4096); NULL with a message otherwise or when out of memory */
eha_canvas *eha_canvas_new(int w, int h, eha_pixmode mode, eha_err *err);
void eha_canvas_free(eha_canvas *c); /* NULL is fine */
/* all cells blank, role NONE; the clip rectangle back to the whole canvas */
void eha_canvas_clear(eha_canvas *c);
/* changes the pixel mode and clears */
void eha_canvas_set_mode(eha_canvas *c, eha_pixmode mode);
/* 1 for braille and block (UTF-8 glyphs), 0 for ASCII */
int eha_canvas_utf8(const eha_canvas *c);

/* Clip rectangle in cells, intersected with the canvas; noclip: whole canvas. */
void eha_canvas_clip(eha_canvas *c, int x, int y, int w, int h);
void eha_canvas_noclip(eha_canvas *c);

/* the cell at (x, y), NULL outside the canvas */
const eha_cell *eha_canvas_cell(const eha_canvas *c, int x, int y);

/* One glyph (the first UTF-8 character of glyph) at (x, y).  Returns 1 when
   written, 0 when clipped. */
int eha_canvas_put(eha_canvas *c, int x, int y, const char *glyph, int role);
/* A string from (x, y) to the right, one cell per character, clipped (a
   string starting left of the clip keeps its visible tail).  Returns the
   number of cells written. */
int eha_canvas_text(eha_canvas *c, int x, int y, const char *s, int role);
/* number of cells (characters) s takes */
int eha_text_cells(const char *s);

/* Dots: the canvas is also a grid of (w * dx) x (h * dy) dots, dx, dy from
   eha_canvas_dotsize (2x4 braille, 2x2 block, 1x1 ASCII).  Setting a dot in
   a cell that holds dots adds to them (the cell takes the new role); in a
   cell that holds text it replaces the text.  In ASCII mode a dot is the
   role's glyph (series i: "*+ox#%&="[i], band ':', grid '.', others '*'). */
void eha_canvas_dotsize(const eha_canvas *c, int *dx, int *dy);
int eha_canvas_dot(eha_canvas *c, int x, int y, int role);
/* Bresenham between two dots, both ends included, clipped dot by dot */
void eha_canvas_line(eha_canvas *c, int x0, int y0, int x1, int y1, int role);
/* the glyph ASCII mode uses for a role's dots */
char eha_ascii_glyph(int role);

/* Row y as UTF-8 into buf (n bytes, EHA_CANVAS_ROW_MAX(w) always suffices),
   trailing blanks trimmed, NUL-terminated.  Returns the length in bytes, or
   -1 when y is outside the canvas or buf is too small (buf then holds "" when
   n > 0). */
int eha_canvas_row(const eha_canvas *c, int y, char *buf, size_t n);
/* every row, trimmed, each followed by '\n'; returns 0 or -1 on a write error */
int eha_canvas_dump(const eha_canvas *c, FILE *f);

/* ---- numbers --------------------------------------------------------- */

/* The smallest step of the form {1, 2, 5} x 10^k with span / step <= target
   intervals (target >= 1).  0 for a span that is not finite and > 0. */
double eha_nice_step(double span, int target);
/* Rounds [*lo, *hi] outward to multiples of a nice step for about target
   intervals and returns the step.  A degenerate range (lo == hi) is widened
   first (by 1, or 10 % of |lo|); non-finite input gives [0, 1]. */
double eha_nice_range(double *lo, double *hi, int target);
/* A tick label: v with as many decimals as the step needs (step 0.2: "0.4",
   step 5: "15"), trailing zeros dropped, "-0" shown as "0"; %g-style with a
   short exponent ("1.5e6") for |v| >= 1e6 or steps below 1e-4.  Returns
   the length. */
int eha_fmt_tick(char *buf, size_t n, double v, double step);
/* An SI prefix for values up to maxabs (display = data * *scale in
   [1, 1000)): 0.05 -> "m", 1000; 2.4e4 -> "k", 1e-3; 1..999 -> "", 1.
   Prefixes from p (1e-12) to G (1e9); "u" for micro. */
const char *eha_si_prefix(double maxabs, double *scale);

/* ---- plots ------------------------------------------------------------ */

/* the smallest plot area (cells, inside the axes) eha_chart_layout accepts */
#define EHA_CHART_MIN_AREA_W 8
#define EHA_CHART_MIN_AREA_H 3
#define EHA_CHART_LEGEND_MAX 12
#define EHA_CHART_TICKS_MAX 32

typedef struct eha_chart_axis {
	const char *title; /* "t [s]"; NULL or "": none.  Kept as a pointer */
	double scale;      /* display value = data value * scale (default 1) */
	int fixed;         /* range set by eha_chart_?range, not auto */
	int log;           /* logarithmic (eha_chart_xlog): display = log10(data * scale) */
	double flo, fhi;   /* that fixed range, data units */
	double dlo, dhi;   /* data extent seen by eha_chart_fit, data units */
	double lo, hi;     /* after layout: the drawn range, display units */
	int seen;          /* eha_chart_fit found finite data */
	double step;       /* tick step after layout (display units) */
	int nticks;
	double tick[EHA_CHART_TICKS_MAX];  /* display units (log10 on a log axis) */
} eha_chart_axis;

typedef struct eha_legend_entry {
	const char *name;
	int role;
	int kind; /* 0 line, 1 points, 2 band, 3 marker */
} eha_legend_entry;

typedef struct eha_chart {
	eha_canvas *cv;
	int x0, y0, w, h;   /* the plot's rectangle on the canvas, cells */
	eha_chart_axis x, y;
	int grid;           /* 1: grid dots at tick crossings (set before layout) */
	int ready;          /* layout done: data calls draw */
	int ax, ay, aw, ah; /* plot area (inside the axes), cells */
	int nx, ny;         /* plot area in dots */
	int nlegend;
	eha_legend_entry legend[EHA_CHART_LEGEND_MAX];
} eha_chart;

/* A plot in the rectangle (x, y, w, h) of cv; both axes auto-range, scale 1. */
void eha_chart_init(eha_chart *p, eha_canvas *cv, int x, int y, int w, int h);
/* axis title (pointer kept) and data-to-display scale (<= 0 or NaN means 1) */
void eha_chart_xaxis(eha_chart *p, const char *title, double scale);
void eha_chart_yaxis(eha_chart *p, const char *title, double scale);
/* A logarithmic x axis (a Bode plot's frequency): every position is
   log10(x * scale) (lo, hi, tick[] hold those logarithms), points with
   x <= 0 are left out like non-finite ones, an auto range is widened to
   whole decades, and the ticks are the decades (1, 2, 5 of each decade when
   they fit) labelled with their value, "0.1", "2", "10".  Before layout. */
void eha_chart_xlog(eha_chart *p);
/* Fixed ranges in data units (lo < hi, finite); layout keeps them as given
   and places ticks at the nice multiples inside.  Returns -1 if invalid. */
int eha_chart_xrange(eha_chart *p, double lo, double hi);
int eha_chart_yrange(eha_chart *p, double lo, double hi);
/* Extends the auto-range extents by the finite points of (x[i], y[i]); either
   array may be NULL to fit only the other axis.  Before layout. */
void eha_chart_fit(eha_chart *p, const double *x, const double *y, int n);

/* Lays out the plot: rounds auto ranges to nice ticks, places the area inset
   by the y tick labels (left), the x axis, its tick labels and title
   (bottom) and the y title (top row), and draws axes, ticks, labels, titles
   (and grid).  Rows: [y title] area... axis, x tick labels, [x title].
   Returns 0, or -1 with a message and nothing drawn when the rectangle is
   outside the canvas or leaves less than EHA_CHART_MIN_AREA_W x _H. */
int eha_chart_layout(eha_chart *p, eha_err *err);

/* Data to cell: 0 and the cell when (x, y) (data units) is inside the plot
   range, -1 otherwise (then the cell is not set).  After layout. */
int eha_chart_cell(const eha_chart *p, double x, double y, int *cx, int *cy);

/* All drawing below happens after layout, clipped to the plot area, in
   painter's order (later calls overwrite earlier ones), except the band,
   which only shades blank cells and so always stays under the data.
   A non-NULL name adds a legend entry.  Calls before a successful layout
   draw nothing. */

/* Consecutive finite points joined by Bresenham lines on the dot grid; a
   point with a NaN (or inf) coordinate breaks the line; an isolated point is
   one dot.  series 0..7 picks the role (and the ASCII glyph). */
void eha_chart_line(eha_chart *p, const double *x, const double *y, int n,
	const char *name, int series);
/* unconnected dots */
void eha_chart_points(eha_chart *p, const double *x, const double *y, int n,
	const char *name, int series);
/* Shades every blank area cell whose centre lies between lo(x) and hi(x),
   both interpolated linearly in x between the n given points (x ascending;
   outside [x[0], x[n-1]] nothing is shaded; a NaN gap leaves a gap).  '░' in
   UTF-8 modes, ':' in ASCII, role EHA_ROLE_BAND. */
void eha_chart_band(eha_chart *p, const double *x, const double *lo, const double *hi,
	int n, const char *name);
/* horizontal / vertical reference lines across the area (dots; '-' and '|'
   in ASCII) */
void eha_chart_hline(eha_chart *p, double y, int role);
void eha_chart_vline(eha_chart *p, double x, int role);
/* A marker glyph ('●', ASCII '@') at (x, y) with its label right of it (left
   of it when it would not fit), role EHA_ROLE_MARKER.  Returns 0, or -1 when
   the point is outside the range (nothing drawn). */
int eha_chart_marker(eha_chart *p, double x, double y, const char *label);
/* text whose first character lands at the data point; returns cells written */
int eha_chart_text(eha_chart *p, double x, double y, const char *s, int role);

/* Legend corner.  AUTO picks the corner where the box covers the fewest
   data cells (series, markers, text), preferring TR, TL, BR, BL on ties. */
enum { EHA_LEGEND_AUTO = 0, EHA_LEGEND_TR, EHA_LEGEND_TL, EHA_LEGEND_BR,
	EHA_LEGEND_BL, EHA_LEGEND_NONE };
/* Draws the legend box (framed when the area has room, else bare lines) at a
   corner of the area: one line per entry, sample glyph, space, name.  Draw
   it last.  Returns the corner used, EHA_LEGEND_NONE when nothing fit or
   there are no entries. */
int eha_chart_legend(eha_chart *p, int corner);

/* ---- horizontal bar chart (Power screen) ------------------------------- */

typedef struct eha_bar {
	const char *label;
	double value; /* the bar is |value|; NaN draws no bar and "n/a" */
	int role;     /* role of the bar cells (0: EHA_ROLE_SERIES0) */
} eha_bar;

typedef struct eha_barstyle {
	double full;     /* value of a bar across the whole field; <= 0: largest |value| */
	const char *unit;/* after the value ("W"); NULL: none */
	int decimals;    /* of the value (%.*f); < 0 means 1 */
	double total;    /* > 0: a percent column, 100 * value / total, 1 decimal */
	int label_w;     /* > 0: label column width (longer labels cut); 0: widest */
} eha_barstyle;

/* One row per bar from (x, y), w cells wide, at most h rows:
     label (left-aligned)  2 spaces  bar field  space  value unit  2 spaces  pct %
   Values and percents are right-aligned in their columns; the bar field takes
   what is left.  Bars: full blocks '█' and the eighths ▏▎▍▌▋▊▉ in UTF-8
   modes, '#' per cell in ASCII, lengths rounded to the nearest eighth (cell).
   Returns the number of rows drawn, or -1 with a message (nothing drawn)
   when the bar field would be narrower than 4 cells even with labels cut to
   6, or the rectangle is outside the canvas. */
int eha_barchart(eha_canvas *c, int x, int y, int w, int h, const eha_bar *bars,
	int n, const eha_barstyle *st, eha_err *err);

#endif
