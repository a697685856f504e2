/*
** gnuplot.h -- plots through an external gnuplot.  The command stream is
** built in memory from a plain description (panels of x/y series), data go
** inline as numeric datablocks, and every piece of text (titles, labels,
** legend entries, the output file name) goes through eha_gp_quote: gnuplot
** runs backquotes, system() and "|cmd" output names, so user text is never
** emitted anywhere but inside single quotes.
*/
#ifndef EHA_GNUPLOT_H
#define EHA_GNUPLOT_H

#include <stddef.h>
#include <stdio.h>

#include "core/err.h"

/* how a series is drawn (eha_plot_series.style) */
enum {
	EHA_PLOT_LINES = 0,		/* a line through the points */
	EHA_PLOT_POINTS = 1,		/* a line and a mark at each point (measured points) */
	EHA_PLOT_BARS = 2		/* a filled box from 0 to each y, centred on its x (see the panel) */
};

typedef struct eha_plot_series {
	const char *label;		/* legend entry; NULL: none */
	const double *x, *y;		/* n points; non-finite values leave a gap (bars: no box) */
	int n;
	int style;			/* EHA_PLOT_LINES, EHA_PLOT_POINTS or EHA_PLOT_BARS */
} eha_plot_series;

/* a named tic on the x axis: a category of a bar chart */
typedef struct eha_plot_xtic {
	double at;			/* position on the x axis */
	const char *label;		/* NULL: '' */
} eha_plot_xtic;

/*
** Bars of one panel share the width: 0.8 of the smallest gap between the
** x values of its bar series (1 when there is one x).  Side by side
** (stacked = 0), the k-th of m bar series gets 1/m of it, shifted so the
** group is centred on x; stacked, every bar series gets 0.6 of the gap and
** starts where the previous ones ended at the same x (positives up from the
** sum of the positive values below, negatives down from the negative sum),
** for a breakdown (losses per component).  Bars need a linear x axis.
*/
typedef struct eha_plot_panel {
	const char *ylabel;		/* NULL: none */
	int nseries;			/* >= 1 */
	const eha_plot_series *series;
	const char *xlabel;		/* a panel with its own x axis (NULL: the figure's, on the bottom panel) */
	int nxtics;			/* > 0: these named tics replace the numbers of the x axis */
	const eha_plot_xtic *xtics;
	int stacked;			/* 1: bar series stacked (needs a bar series) */
} eha_plot_panel;

typedef struct eha_plot {
	const char *title, *xlabel;	/* NULL: none */
	int npanels;			/* >= 1; > 1: stacked, `set multiplot layout N,1` */
	const eha_plot_panel *panels;
	/* NULL: an interactive window (gnuplot picks qt/wxt/x11; an error if it
	** has none).  Else a file; the extension picks the terminal:
	** .png -> pngcairo (png if gnuplot lacks cairo), .svg -> svg,
	** .txt -> dumb, 100 columns x 40 lines per panel. */
	const char *output;
	int width, height;		/* pixels; 0: 900 wide, 600 high per panel */
	int logx;			/* 1: a logarithmic x axis (a Bode plot); every x must be > 0 */
} eha_plot;

/*
** s as a gnuplot single-quoted string into out[n]: '...' with every '
** doubled.  Inside single quotes gnuplot substitutes nothing (no backquotes,
** no @macros, no escapes), so this is safe for any text without control
** characters; those (newline, CR, tab, ESC, DEL...) are refused, since a
** newline would end the command.  Too small a buffer is an error too.
** NULL is quoted as ''.  On error out is "".
*/
int eha_gp_quote(const char *s, char *out, size_t n, eha_err *err);

/*
** The complete command stream for p, written to f only once it is complete
** and valid (a bad label writes nothing).  output_path is the file gnuplot
** writes (eha_plot_run passes a temporary name); NULL: p->output.
*/
int eha_plot_write(FILE *f, const eha_plot *p, const char *output_path, eha_err *err);

/*
** dump != NULL: write the stream there and start nothing (--plot-dump).
** Otherwise run gnuplot ($EHALAB_GNUPLOT, or "gnuplot" from PATH), feed it
** the stream, wait for it; a named output file appears atomically, and only
** if gnuplot exited 0 and the file is whole: gnuplot writes it to its
** standard output, which is the temporary file (outfile.h: created through
** the confined walk, so gnuplot never opens a path of ours), and the file
** must end as its format ends -- a PNG with its IEND chunk, an SVG with
** </svg> -- since gnuplot exits 0 even when the disk filled up.  gnuplot's stderr never reaches the terminal: its
** first error line goes into err when it fails.
*/
int eha_plot_run(const eha_plot *p, FILE *dump, eha_err *err);

/*
** How long gnuplot may take.  A gnuplot that does not finish (a hung
** EHALAB_GNUPLOT, a stuck font lookup) is killed -- SIGKILL to its process
** group, which it leads -- after timeout seconds (0: $EHALAB_GNUPLOT_TIMEOUT,
** else EHA_GNUPLOT_TIMEOUT), or as soon as should_stop(user) says so (the
** script's --time-limit, an interrupt); the temporary output is removed and
** the message says which limit it was.
*/
#define EHA_GNUPLOT_TIMEOUT 60.0
typedef struct eha_plot_limits {
	double timeout;
	int (*should_stop)(void *user);
	void *user;
} eha_plot_limits;
/* kill the process group of a gnuplot running now, if any: async-signal-safe,
   for a process that is about to end abruptly (SIGTERM) */
void eha_plot_kill_running(void);
/* eha_plot_run with limits (NULL: the default timeout only) */
int eha_plot_run_limited(const eha_plot *p, FILE *dump, const eha_plot_limits *lim, eha_err *err);

#endif
