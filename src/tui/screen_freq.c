/*
** screen_freq.c -- the Frequency screen: the sine-dwell frequency response
** of the selected actuator (study/freq.h), drawn point by point as the
** sweep goes, over the Bode of the linear model at the same operating point
** (study/linear.h), against the upper bound of Frischemeier's Fig. 8
** (study/bode_bound.h), with the derived figures, THD and explained share
** per point, and the linear model's eigenvalues.
**
** The sweep.  `r` starts it with the screen's options (by default Fig. 8's:
** 25 log-spaced frequencies from 0.1 to 30 Hz at 2 % of x_max, x_max the
** largest deflection from mid-stroke, half the stroke, around mid-stroke,
** no load: act:bode's defaults otherwise, so every point is the one act:bode
** gives for the same options).  It runs as a task of the frame (tui_task):
**   - an actuator that can be copied runs in the background on one thread
**     per core (study/freq_live.h), one frequency at a time each, so that a
**     point shows as soon as its run is done and every core stays busy (in
**     chunks of the worker count, a chunk would wait for its slowest run:
**     the 0.1 Hz one simulates 10.5 s, twenty times a 30 Hz one); the UI
**     thread only polls the keys (10 ms) and draws (50 ms), so it stays
**     responsive, and x or Esc stops the runs in progress within 16 solver
**     steps, keeping the points done;
**   - an actuator with a control.lua law calls Lua during its runs and has
**     one Lua state: its frequencies run one after the other on the UI
**     thread through act:bode (tui_session_freq_point), the keys read and a
**     frame drawn between two of them (a stop waits for the point running).
** The points stay when the actuator changes (an edit, a load): the screen
** says they are of an earlier state, and the linear model follows the
** actuator shown.
*/
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/gnuplot.h"
#include "study/bode_bound.h"
#include "study/freq.h"
#include "study/freq_live.h"
#include "study/linear.h"
#include "tui/canvas.h"
#include "tui/tui.h"

/* ---- the screen's choices, in one place ---------------------------------- */

/* the amplitude in % of x_max (half the stroke): Fig. 8 is at 2 % */
static const double amp_pct[] = { 0.5, 1.0, 2.0, 5.0, 10.0, 20.0 };
#define AMP_DEFAULT 2
#define NAMP ((int)(sizeof amp_pct / sizeof amp_pct[0]))
/* frequency ranges (Hz): Fig. 8's first */
static const struct { double lo, hi; } ranges[] = { { 0.1, 30.0 }, { 0.1, 100.0 }, { 1.0, 30.0 }, { 0.3, 10.0 } };
#define NRANGE ((int)(sizeof ranges / sizeof ranges[0]))
/* frequencies of a sweep: Fig. 8's 25 first */
static const int counts[] = { 25, 13, 7, 49 };
#define NCOUNT ((int)(sizeof counts / sizeof counts[0]))
/* the upper bound h_u of Fig. 8, as examples/frischemeier_bode.lua states it */
static const eha_bode_bound bound = { EHA_BOUND_FIG8_CORNER_HZ, EHA_BOUND_FIG8_SLOPE_DB, EHA_BOUND_FIG8_LEVEL_DB };
/* a point whose fundamental explains less of the output's variance than
   this is too nonlinear for a gain and a phase to describe it */
#define LINEAR_EXPLAINED 0.99

#define PANEL_W 44          /* the side panel's width (50 from 130 columns) */
#define WIDE_COLS 96        /* from here the panel stands beside the plots */

/* ---- helpers ------------------------------------------------------------------ */

static tui_act_key key_now(const tui_session *s)
{
	tui_act_key k = { s->L, s->loads, s->cur, s->edits };
	return k;
}

static int key_eq(tui_act_key a, tui_act_key b)
{
	return a.L == b.L && a.loads == b.loads && a.cur == b.cur && a.edits == b.edits;
}

/* the frequency list of n log-spaced frequencies, as act:bode's { from, to, n } makes it */
static void log_spaced(double lo, double hi, int n, double *f)
{
	for (int i = 0; i < n; i++)
		f[i] = lo * pow(hi / lo, (double)i / (double)(n - 1));
	f[n - 1] = hi;
}

static int done_ok(const tui_freq_screen *fs, int i)
{
	return fs->state[i] == EHA_LIVE_DONE && !fs->pt[i].failed;
}

static int too_nonlinear(const eha_freq_point *p)
{
	return !p->failed && p->explained < LINEAR_EXPLAINED;
}

/* the range the plots span: the sweep's, else the options' */
static void plot_range(const tui_freq_screen *fs, double *lo, double *hi)
{
	if (fs->n > 0) {
		*lo = fs->freq[0];
		*hi = fs->freq[fs->n - 1];
	} else {
		*lo = ranges[fs->range_k].lo;
		*hi = ranges[fs->range_k].hi;
	}
}

/* the verdict of the points done (failed ones fail, as in test.lua; the ones not run are left out) */
static int verdict_of(const tui_freq_screen *fs, eha_bode_verdict *v)
{
	double f[TUI_FREQ_MAX], g[TUI_FREQ_MAX];
	unsigned char skip[TUI_FREQ_MAX];
	for (int i = 0; i < fs->n; i++) {
		f[i] = fs->pt[i].freq;
		g[i] = fs->pt[i].failed ? NAN : fs->pt[i].gain_db;
		skip[i] = fs->state[i] != EHA_LIVE_DONE;
	}
	return eha_bode_upper_verdict(f, g, skip, fs->n, &bound, v);
}

/* a frequency in Hz as the panel shows it, or text when there is none */
static void fmt_hz(char *buf, size_t n, double f, const char *none)
{
	if (isfinite(f))
		snprintf(buf, n, "%.4g Hz", f);
	else
		snprintf(buf, n, "%s", none);
}

/* the peak's height (hz = 0) or frequency (hz = 1), "none" when no point rises above the reference */
static void fmt_peak(char *buf, size_t n, double db, double f, int hz)
{
	if (!(isfinite(f) && db > 0.0))
		snprintf(buf, n, hz ? "" : "none");
	else if (hz)
		snprintf(buf, n, "%.4g Hz", f);
	else
		snprintf(buf, n, "+%.2f dB", db);
}

/* ---- the linear model -------------------------------------------------------- */

/*
** The linear model of the actuator shown at mid-stroke (the sweep's
** operating point), sliding friction, and its Bode over the plots' range:
** computed again when the actuator or the range changed.  No Lua runs.
*/
static void ensure_linear(tui *t)
{
	tui_freq_screen *fs = &t->screens.freq;
	tui_session *s = t->s;
	tui_act_key k = key_now(s);
	if (fs->lin_tried && key_eq(k, fs->lin_key) && fs->lin_range == fs->range_k)
		return;
	fs->lin_tried = 1;
	fs->lin_key = k;
	fs->lin_range = fs->range_k;
	fs->lin_ok = 0;
	fs->lin_msg[0] = '\0';
	tui_freq_target tg;
	eha_err err = { "" };
	if (tui_session_freq_target(s, &tg, &err) < 0) {
		snprintf(fs->lin_msg, sizeof fs->lin_msg, "%s", err.msg);
		return;
	}
	if (tg.lua_control) {
		snprintf(fs->lin_msg, sizeof fs->lin_msg, "no linear model: a control.lua law (discrete, in Lua)");
		return;
	}
	eha_lin_opts lo;
	memset(&lo, 0, sizeof lo);
	lo.command = 0.5 * (tg.x_min + tg.x_max);
	lo.load = 0.0;
	lo.friction = EHA_LIN_SLIDING;
	if (eha_linearize(tg.sys, &lo, &fs->lin, &err) < 0) {
		snprintf(fs->lin_msg, sizeof fs->lin_msg, "no linear model: %s", err.msg);
		return;
	}
	double flo, fhi;
	plot_range(fs, &flo, &fhi);        /* a new sweep computes it again over its range */
	log_spaced(flo, fhi, TUI_FREQ_DENSE, fs->lin_f);
	double gain[TUI_FREQ_DENSE];
	if (eha_linear_bode(&fs->lin, EHA_LIN_COMMAND, 0, fs->lin_f, TUI_FREQ_DENSE, gain, fs->lin_db, fs->lin_ph,
	                    &err) < 0) {
		snprintf(fs->lin_msg, sizeof fs->lin_msg, "linear Bode: %s", err.msg);
		return;
	}
	/* the same derived figures as the sweep's, by the same definitions */
	for (int i = 0; i < TUI_FREQ_DENSE; i++) {
		eha_freq_point *p = &fs->lin_pt[i];
		memset(p, 0, sizeof *p);
		p->freq = fs->lin_f[i];
		p->gain = gain[i];
		p->phase = fs->lin_ph[i];
		p->failed = !(gain[i] > 0.0) || !isfinite(gain[i]);
	}
	memset(&fs->lin_res, 0, sizeof fs->lin_res);
	fs->lin_res.n = TUI_FREQ_DENSE;
	fs->lin_res.pt = fs->lin_pt;
	eha_freq_derive(&fs->lin_res);
	fs->lin_ok = 1;
}

/* ---- the sweep -------------------------------------------------------------- */

static void task_text(tui *t)
{
	tui_freq_screen *fs = &t->screens.freq;
	if (fs->serial)
		snprintf(t->task, sizeof t->task, "sweeping: %d of %d frequencies done, one by one (a Lua law; x or Esc stops "
		         "after the one running)", fs->ndone, fs->n);
	else
		snprintf(t->task, sizeof t->task, "sweeping: %d of %d frequencies done on %d worker%s (x or Esc stops)",
		         fs->ndone, fs->n, fs->workers, fs->workers == 1 ? "" : "s");
}

/* a point that failed since the last look: its message in the status line */
static void report_failures(tui *t)
{
	tui_freq_screen *fs = &t->screens.freq;
	int failed = 0;
	const char *last = NULL;
	for (int i = 0; i < fs->n; i++)
		if (fs->state[i] == EHA_LIVE_DONE && fs->pt[i].failed) {
			failed++;
			last = fs->pt[i].message;
		}
	if (failed > fs->shown_failed && last) {
		tui_status(t, 1, "failed %s", last);
		fs->shown_failed = failed;
	}
}

/* one step of the sweep (tui_task): 0 when it ended */
static int sweep_step(tui *t, void *user)
{
	(void)user;
	tui_freq_screen *fs = &t->screens.freq;
	tui_session *s = t->s;
	if (!fs->serial) {
		if (s->stop_request)
			eha_freq_live_stop(fs->live);
		int busy = eha_freq_live_busy(fs->live);
		fs->ndone = eha_freq_live_read(fs->live, &fs->res, fs->state);
		report_failures(t);
		if (!busy) {
			fs->wall = fs->res.wall_time;
			eha_freq_live_free(fs->live);
			fs->live = NULL;
			fs->running = 0;
			fs->stopped = fs->ndone < fs->n;
			return 0;
		}
		task_text(t);
		return 1;
	}
	/* serial: one frequency now, through act:bode in the session's state */
	if (s->stop_request || fs->next >= fs->n) {
		fs->running = 0;
		fs->stopped = fs->next < fs->n;
		fs->wall = tui_now() - fs->started;
		if (fs->next < fs->n)
			fs->state[fs->next] = EHA_LIVE_PENDING;
		return 0;
	}
	int i = fs->next;
	tui_session_freq_point(s, fs->freq[i], fs->amplitude, fs->around, &fs->pt[i]);
	fs->state[i] = EHA_LIVE_DONE;
	fs->next++;
	fs->ndone = fs->next;
	fs->res.nfailed = 0;
	for (int k = 0; k < fs->next; k++)
		fs->res.nfailed += fs->pt[k].failed;
	fs->res.wall_time = tui_now() - fs->started;
	eha_freq_derive(&fs->res);
	if (fs->next < fs->n)
		fs->state[fs->next] = EHA_LIVE_RUNNING;
	report_failures(t);
	task_text(t);
	return 1;
}

/* a line for the console's log: what `ehalab run` would print of the same act:bode */
static void log_summary(tui *t)
{
	tui_freq_screen *fs = &t->screens.freq;
	eha_bode_verdict v;
	char bw[32], f90[32], pk[48], vt[200], line[TUI_LOG_WIDTH * 2];
	fmt_hz(bw, sizeof bw, fs->res.bandwidth, "none");
	fmt_hz(f90, sizeof f90, fs->res.f_phase90, "none");
	fmt_peak(pk, sizeof pk, fs->res.peak_db, fs->res.peak_freq, 0);
	if (isfinite(fs->res.peak_freq) && fs->res.peak_db > 0.0) {
		size_t l = strlen(pk);
		snprintf(pk + l, sizeof pk - l, " at %.4g Hz", fs->res.peak_freq);
	}
	if (verdict_of(fs, &v) == 0)
		eha_bode_verdict_text(&v, &bound, vt, sizeof vt);
	else
		snprintf(vt, sizeof vt, "no verdict");
	snprintf(line, sizeof line, "bode %s at %.4g mm: %d of %d frequencies, -3 dB %s, -90 deg %s, peak %s; bound %s",
	         fs->act_name, 1e3 * fs->amplitude, fs->ndone, fs->n, bw, f90, pk, vt);
	tui_session_log(t->s, line);
}

static void start_sweep(tui *t)
{
	tui_freq_screen *fs = &t->screens.freq;
	tui_session *s = t->s;
	tui_freq_target tg;
	eha_err err = { "" };
	if (tui_session_freq_target(s, &tg, &err) < 0) {
		tui_status(t, 1, "sweep: %s", err.msg);
		return;
	}
	int n = counts[fs->count_k];
	double lo = ranges[fs->range_k].lo, hi = ranges[fs->range_k].hi;
	fs->x_half = 0.5 * tg.stroke;
	fs->amp_frac = amp_pct[fs->amp_k] / 100.0;
	fs->amplitude = fs->amp_frac * fs->x_half;
	fs->around = 0.5 * (tg.x_min + tg.x_max);
	fs->n = n;
	log_spaced(lo, hi, n, fs->freq);
	for (int i = 0; i < n; i++) {
		eha_freq_point_empty(&fs->pt[i], fs->freq[i], "not run yet");
		fs->state[i] = EHA_LIVE_PENDING;
	}
	memset(&fs->res, 0, sizeof fs->res);
	fs->res.pt = fs->pt;
	fs->res.n = n;
	fs->res.amplitude = fs->amplitude;
	fs->res.around = fs->around;
	eha_freq_derive(&fs->res);
	fs->key = key_now(s);
	snprintf(fs->act_name, sizeof fs->act_name, "%s", s->act[s->cur].name);
	fs->ndone = fs->next = fs->shown_failed = 0;
	fs->stopped = 0;
	fs->sel = fs->top = 0;
	fs->lin_tried = 0;                 /* the linear curve over the sweep's range */

	eha_freq_opts o;
	eha_freq_defaults(&o);
	o.n = n;
	o.freq = fs->freq;
	o.amplitude = fs->amplitude;
	o.around = fs->around;
	o.load = 0.0;
	fs->serial = tg.copy == NULL;
	if (!fs->serial) {
		o.copy = tg.copy;
		o.copy_size = tg.copy_size;
		o.copy_user = tg.copy_user;
		fs->live = eha_freq_live_start(tg.sys, &o, &err);
		if (fs->live == NULL) {
			fs->n = 0;
			tui_status(t, 1, "sweep: %s", err.msg);
			return;
		}
		fs->workers = eha_freq_live_workers(fs->live);
	} else {
		if (eha_freq_check(&o, &err) < 0) {
			fs->n = 0;
			tui_status(t, 1, "sweep: %s", err.msg);
			return;
		}
		fs->workers = 1;
		fs->state[0] = EHA_LIVE_RUNNING;
	}
	fs->running = 1;
	fs->started = tui_now();
	task_text(t);
	tui_status(t, 0, "sweeping %d frequencies %g-%g Hz at %.3g mm%s (x or Esc stops)", n, lo, hi,
	           1e3 * fs->amplitude, fs->serial ? ", one by one: the control law runs in Lua" : "");
	tui_task(t, sweep_step, NULL);
	fs->running = 0;
	if (fs->stopped)
		tui_status(t, 0, "sweep stopped: %d of %d frequencies kept (r sweeps again)", fs->ndone, fs->n);
	else if (fs->res.nfailed > 0) {
		const char *m = "";
		for (int i = 0; i < fs->n; i++)
			if (fs->pt[i].failed) {
				m = fs->pt[i].message;
				break;
			}
		tui_status(t, 1, "sweep done, %d of %d frequencies failed: %s", fs->res.nfailed, fs->n, m);
	} else
		tui_status(t, 0, "sweep done: %d frequencies in %.2f s on %d worker%s", fs->n, fs->wall, fs->workers,
		           fs->workers == 1 ? "" : "s");
	log_summary(t);
}

/* ---- drawing ----------------------------------------------------------------- */

/* the nonlinear points as marks: a failed one as a cross on the bottom of the area */
static void draw_marks(tui *t, eha_chart *c, int phase)
{
	const tui_freq_screen *fs = &t->screens.freq;
	const char *dot = t->utf8 ? "\u25cf" : "o", *sel = t->utf8 ? "\u25c6" : "#", *bad = t->utf8 ? "\u00d7" : "x";
	for (int i = 0; i < fs->n; i++) {
		const eha_freq_point *p = &fs->pt[i];
		if (fs->state[i] != EHA_LIVE_DONE)
			continue;
		if (p->failed) {
			eha_chart_text(c, p->freq, c->y.lo, bad, EHA_ROLE_WARNING);
			continue;
		}
		double y = phase ? p->phase : p->gain_db;
		int role = too_nonlinear(p) ? EHA_ROLE_WARNING : EHA_ROLE_SERIES(0);
		eha_chart_text(c, p->freq, y, i == fs->sel ? sel : dot, i == fs->sel ? EHA_ROLE_MARKER : role);
	}
}

/* the gain (phase = 0) or phase chart in the rectangle */
static void draw_chart(tui *t, eha_canvas *cv, int x, int y, int w, int h, int phase)
{
	tui_freq_screen *fs = &t->screens.freq;
	double flo, fhi;
	plot_range(fs, &flo, &fhi);
	eha_chart c;
	eha_chart_init(&c, cv, x, y, w, h);
	eha_chart_xaxis(&c, phase && h >= 9 ? "f [Hz]" : NULL, 1.0);   /* a low terminal: no x title */
	eha_chart_yaxis(&c, phase ? "phase [deg]" : "gain [dB]", 1.0);
	eha_chart_xlog(&c);
	eha_chart_xrange(&c, flo, fhi);
	double bf[TUI_FREQ_DENSE], bdb[TUI_FREQ_DENSE];
	log_spaced(flo, fhi, TUI_FREQ_DENSE, bf);
	for (int i = 0; i < TUI_FREQ_DENSE; i++)
		bdb[i] = eha_bode_upper_bound(bf[i], bound.corner_hz, bound.slope_db, bound.level_db);
	double vals[TUI_FREQ_MAX], fr[TUI_FREQ_MAX];
	int nv = 0;
	for (int i = 0; i < fs->n; i++)
		if (done_ok(fs, i)) {
			fr[nv] = fs->pt[i].freq;
			vals[nv++] = phase ? fs->pt[i].phase : fs->pt[i].gain_db;
		}
	eha_chart_fit(&c, fr, vals, nv);
	if (fs->lin_ok)
		eha_chart_fit(&c, fs->lin_f, phase ? fs->lin_ph : fs->lin_db, TUI_FREQ_DENSE);
	if (!phase)
		eha_chart_fit(&c, bf, bdb, TUI_FREQ_DENSE);
	else {
		double ref[2] = { 0.0, -90.0 };
		eha_chart_fit(&c, NULL, ref, 2);
	}
	eha_err err;
	if (eha_chart_layout(&c, &err) != 0) {
		eha_canvas_text(cv, x, y, err.msg, EHA_ROLE_WARNING);
		return;
	}
	if (phase)
		eha_chart_hline(&c, -90.0, EHA_ROLE_GRID);
	else if (fs->ndone > 0 && isfinite(fs->res.ref_db))
		eha_chart_hline(&c, fs->res.ref_db - 3.0, EHA_ROLE_GRID);   /* where the bandwidth is read */
	if (!phase)
		eha_chart_line(&c, bf, bdb, TUI_FREQ_DENSE, "upper bound", 3);
	if (fs->lin_ok)
		eha_chart_line(&c, fs->lin_f, phase ? fs->lin_ph : fs->lin_db, TUI_FREQ_DENSE,
		               phase ? NULL : "linear, sliding", 1);
	if (!phase)
		eha_chart_points(&c, NULL, NULL, 0, "sine dwell", 0);
	draw_marks(t, &c, phase);
	if (!phase && c.ah >= 8)             /* a low plot keeps its area for the data */
		eha_chart_legend(&c, EHA_LEGEND_AUTO);
}

/* "label   value   value" rows of the panel */
static void row3(tui *t, int y, int x, const char *label, const char *a, int role_a, const char *b)
{
	char buf[48];
	snprintf(buf, sizeof buf, " %-16s", label);
	tui_text(t, y, x, TUI_ROLE_NONE, buf);
	tui_text(t, y, x + 17, role_a, a);
	tui_text(t, y, x + 31, TUI_ROLE_DIM, b);
}

/* the points' table from row y, at most h rows; returns the rows used */
static int points_table(tui *t, int y, int x, int w, int h)
{
	tui_freq_screen *fs = &t->screens.freq;
	if (h < 3 || fs->n == 0)
		return 0;
	char buf[96];
	tui_text(t, y, x, TUI_ROLE_TITLE, "Points");
	tui_text(t, y, x + 7, TUI_ROLE_DIM, "(Up/Down; ! explained < 0.99)");
	tui_text(t, y + 1, x, TUI_ROLE_DIM, "  f [Hz]  gain dB   phase   THD %    expl.");
	int rows = h - 2;
	if (fs->sel < fs->top)
		fs->top = fs->sel;
	if (fs->sel >= fs->top + rows)
		fs->top = fs->sel - rows + 1;
	if (fs->top > fs->n - rows)
		fs->top = fs->n - rows > 0 ? fs->n - rows : 0;
	int used = 2;
	for (int i = fs->top; i < fs->n && used < h; i++, used++) {
		const eha_freq_point *p = &fs->pt[i];
		char mark = i == fs->sel ? '>' : ' ';
		int role = TUI_ROLE_NONE;
		if (fs->state[i] == EHA_LIVE_PENDING) {
			snprintf(buf, sizeof buf, "%c%7.3g  ...", mark, fs->freq[i]);
			role = TUI_ROLE_DIM;
		} else if (fs->state[i] == EHA_LIVE_RUNNING) {
			snprintf(buf, sizeof buf, "%c%7.3g  running", mark, fs->freq[i]);
			role = TUI_ROLE_DIM;
		} else if (p->failed) {
			snprintf(buf, sizeof buf, "%c%7.3g  failed", mark, fs->freq[i]);
			role = TUI_ROLE_BAD;
		} else {
			int nl = too_nonlinear(p);
			snprintf(buf, sizeof buf, "%c%7.3g %8.2f %7.1f %7.2f %8.5f%s", mark, p->freq, p->gain_db, p->phase,
			         100.0 * p->thd, p->explained, nl ? " !" : "");
			role = nl ? TUI_ROLE_BAD : TUI_ROLE_NONE;
		}
		if ((int)strlen(buf) > w)
			buf[w] = '\0';
		tui_text(t, y + used, x, i == fs->sel ? TUI_ROLE_SELECT : role, buf);
	}
	return used;
}

/* the eigenvalue table of the linear model; returns the rows used */
static int modes_table(tui *t, int y, int x, int w, int h)
{
	tui_freq_screen *fs = &t->screens.freq;
	char buf[128];
	if (h < 2)
		return 0;
	if (!fs->lin_ok) {
		tui_text(t, y, x, TUI_ROLE_TITLE, "Modes");
		snprintf(buf, sizeof buf, " %.*s", w - 1 > 0 ? w - 1 : 0, fs->lin_msg);
		tui_text(t, y + 1, x, TUI_ROLE_DIM, buf);
		return 2;
	}
	snprintf(buf, sizeof buf, "Modes (linear at %.4g mm, %s)", 1e3 * fs->lin.u0[EHA_LIN_COMMAND],
	         fs->lin.friction == EHA_LIN_SLIDING ? "sliding" : "as is");
	tui_text(t, y, x, TUI_ROLE_TITLE, buf);
	if (h < 3)
		return 1;
	tui_text(t, y + 1, x, TUI_ROLE_DIM, "  f [Hz]    zeta re [1/s] im[rad/s] state");
	int used = 2;
	for (int k = 0; k < fs->lin.n && used < h; k++) {
		const eha_lin_mode *e = &fs->lin.eig[k];
		if (e->im < 0.0)
			continue;                  /* the conjugate of the row before (the +- on im) */
		char zeta[16], num[24], im[32];
		if (isfinite(e->zeta) && e->wn > 1e-9)
			snprintf(zeta, sizeof zeta, "%7.4f", e->zeta);
		else
			snprintf(zeta, sizeof zeta, "%7s", "-");
		/* a pair as one row: +- its imaginary part, right-aligned in 9 cells */
		if (e->im > 0.0)
			snprintf(num, sizeof num, "%s%.4g", t->utf8 ? "\u00b1" : "+-", e->im);
		else
			snprintf(num, sizeof num, "0");
		int pad = 9 - eha_text_cells(num);
		snprintf(im, sizeof im, "%*s%s", pad > 0 ? pad : 0, "", num);
		/* a zero eigenvalue (a sealed circuit's mean pressure) is 0, not 1e-16 */
		int zero = !(e->wn > 1e-9);
		snprintf(buf, sizeof buf, "%8.4g %s %8.4g %s %s", zero ? 0.0 : e->f, zeta, zero ? 0.0 : e->re, im,
		         fs->lin.states[e->participant].name);
		tui_text(t, y + used++, x, TUI_ROLE_NONE, buf);
	}
	return used;
}

/* the selected point's detail, in up to two rows; returns the rows used */
static int point_detail(tui *t, int y, int x, int w, int h)
{
	tui_freq_screen *fs = &t->screens.freq;
	if (fs->n == 0 || h < 1 || fs->sel < 0 || fs->sel >= fs->n)
		return 0;
	const eha_freq_point *p = &fs->pt[fs->sel];
	char buf[EHA_ERR_MSG + 128];
	int role = TUI_ROLE_DIM;
	if (fs->state[fs->sel] != EHA_LIVE_DONE)
		snprintf(buf, sizeof buf, " %.4g Hz: not run yet", fs->freq[fs->sel]);
	else if (p->failed) {
		snprintf(buf, sizeof buf, " %s", p->message);
		role = TUI_ROLE_BAD;
	} else
		snprintf(buf, sizeof buf, " %.4g Hz: THD %.2f %%, explained %.5f%s; settled %.3g s, %d period%s, %d run%s, "
		         "%ld steps", p->freq, 100.0 * p->thd, p->explained, too_nonlinear(p) ? " (too nonlinear)" : "",
		         p->t_settle, p->periods, p->periods == 1 ? "" : "s", p->tries, p->tries == 1 ? "" : "s",
		         p->stats.steps);
	/* wrapped at spaces into the width */
	int used = 0, len = (int)strlen(buf), off = 0;
	while (off < len && used < h) {
		char line[256];
		int take = len - off;
		if (take > w) {
			take = w;
			while (take > w / 2 && buf[off + take] != ' ')
				take--;
			if (buf[off + take] != ' ')
				take = w;
		}
		snprintf(line, sizeof line, "%.*s", take, buf + off);
		tui_text(t, y + used++, x, role, line);
		off += take;
		while (buf[off] == ' ')
			off++;
	}
	return used;
}

/* the verdict, the derived figures and the sweep's state from row y; returns the next row */
static int summary(tui *t, int y, int x, int w, int ymax)
{
	tui_freq_screen *fs = &t->screens.freq;
	char buf[256], a[48], b[48];
	if (y < ymax) {
		snprintf(buf, sizeof buf, "Upper bound %+g dB, %g dB/decade from %g Hz", bound.level_db, bound.slope_db,
		         bound.corner_hz);
		tui_text(t, y++, x, TUI_ROLE_TITLE, buf);
	}
	eha_bode_verdict v;
	if (y < ymax) {
		if (fs->n > 0 && verdict_of(fs, &v) == 0) {
			snprintf(buf, sizeof buf, " %s  worst %.3g Hz: %.3g dB, limit %.3g dB", v.pass ? "PASS" : "FAIL", v.freq,
			         v.value, v.limit);
			tui_text(t, y++, x, v.pass ? TUI_ROLE_GOOD : TUI_ROLE_BAD, buf);
		} else
			tui_text(t, y++, x, TUI_ROLE_DIM, fs->running ? " ..." : " no sweep yet: r runs it");
	}
	if (y + 1 < ymax) {
		y++;
		tui_text(t, y, x, TUI_ROLE_TITLE, "Derived");
		tui_text(t, y, x + 17, TUI_ROLE_DIM, "sine dwell");
		tui_text(t, y++, x + 31, TUI_ROLE_DIM, "linear");
	}
	const eha_freq_result *r = &fs->res, *l = fs->lin_ok ? &fs->lin_res : NULL;
	int have = fs->ndone > 0;
	const char *more = fs->running ? "..." : "-";
	if (y < ymax) {
		fmt_hz(a, sizeof a, have ? r->bandwidth : NAN, have ? (fs->running ? "..." : "not reached") : more);
		fmt_hz(b, sizeof b, l ? l->bandwidth : NAN, l ? "not reached" : "-");
		row3(t, y++, x, "-3 dB bandwidth", a, TUI_ROLE_NONE, b);
	}
	if (y < ymax) {
		fmt_hz(a, sizeof a, have ? r->f_phase90 : NAN, have ? (fs->running ? "..." : "not reached") : more);
		fmt_hz(b, sizeof b, l ? l->f_phase90 : NAN, l ? "not reached" : "-");
		row3(t, y++, x, "-90 deg", a, TUI_ROLE_NONE, b);
	}
	for (int hz = 0; hz < 2 && y < ymax; hz++) {
		if (have)
			fmt_peak(a, sizeof a, r->peak_db, r->peak_freq, hz);
		else
			snprintf(a, sizeof a, "%s", hz ? "" : more);
		if (l)
			fmt_peak(b, sizeof b, l->peak_db, l->peak_freq, hz);
		else
			snprintf(b, sizeof b, "%s", hz ? "" : "-");
		if (hz && !a[0] && !b[0])
			break;                     /* no peak on either side: no frequency row */
		row3(t, y++, x, hz ? "  at" : "resonance peak", a, TUI_ROLE_NONE, b);
	}
	if (y < ymax && fs->n > 0) {
		if (fs->running)
			snprintf(buf, sizeof buf, " %d/%d done, %d failed, %d worker%s", fs->ndone, fs->n, r->nfailed,
			         fs->workers, fs->workers == 1 ? "" : "s");
		else
			snprintf(buf, sizeof buf, " %d/%d done, %d failed, %d worker%s, %.2f s%s", fs->ndone, fs->n, r->nfailed,
			         fs->workers, fs->workers == 1 ? "" : "s", fs->wall, fs->stopped ? ", stopped" : "");
		tui_text(t, y++, x, r->nfailed > 0 ? TUI_ROLE_BAD : TUI_ROLE_DIM, buf);
	}
	if (y < ymax && fs->n > 0 && !key_eq(fs->key, key_now(t->s))) {
		const tui_session *s = t->s;
		if (s->nact > 0 && strcmp(fs->act_name, s->act[s->cur].name) != 0)
			snprintf(buf, sizeof buf, " the points are %s's: r sweeps this one", fs->act_name);
		else
			snprintf(buf, sizeof buf, " the points are from before an edit or load: r again");
		tui_text(t, y++, x, TUI_ROLE_DIM, buf);
	}
	(void)w;
	return y;
}

static void draw(tui *t, int rows, int cols)
{
	tui_freq_screen *fs = &t->screens.freq;
	tui_session *s = t->s;
	ensure_linear(t);
	char title[256], sub[256];
	const char *act = s->nact > 0 ? s->act[s->cur].name : "no actuator";
	snprintf(title, sizeof title, "Frequency response: %s", act);
	tui_text(t, 0, 0, TUI_ROLE_TITLE, title);
	if (fs->n > 0)
		snprintf(sub, sizeof sub, "  a = %.3g mm (%g %% of x_max) around %.4g mm, %d frequencies %g-%g Hz",
		         1e3 * fs->amplitude, 100.0 * fs->amp_frac, 1e3 * fs->around, fs->n, fs->freq[0], fs->freq[fs->n - 1]);
	else
		snprintf(sub, sizeof sub, "  sine dwell, Frischemeier Fig. 8");
	int tl = eha_text_cells(title);
	if (tl + eha_text_cells(sub) < cols)
		tui_text(t, 0, tl, TUI_ROLE_DIM, sub);
	int wide = cols >= WIDE_COLS;
	int pw = wide ? (cols >= 130 ? 50 : PANEL_W) : 0;
	int plot_w = wide ? cols - pw - 1 : cols;
	int y0 = 2, foot = wide ? 0 : 3;       /* the narrow layout's summary rows */
	if (rows - y0 - foot < 16) {
		y0 = 1;                            /* a low terminal: no option line, the verdict alone */
		foot = wide ? 0 : 1;
	}
	if (y0 == 2) {
		snprintf(sub, sizeof sub, " next sweep: [ ] %g %% of x_max  f %g-%g Hz  n %d frequencies  e tables  r sweeps",
		         amp_pct[fs->amp_k], ranges[fs->range_k].lo, ranges[fs->range_k].hi, counts[fs->count_k]);
		tui_text(t, 1, 0, TUI_ROLE_DIM, sub);
	}
	if (s->nact == 0) {
		tui_text(t, y0 + 1, 0, TUI_ROLE_ERROR, "no actuator loaded: l loads the script again");
		return;
	}
	int plot_h = rows - y0 - foot;
	if (plot_w < 20 || plot_h < 12) {
		tui_text(t, y0 + 1, 0, TUI_ROLE_DIM, "the terminal is too small for the Bode plots");
		return;
	}
	eha_err err = { "" };
	eha_canvas *cv = eha_canvas_new(plot_w, plot_h, (eha_pixmode)tui_pixmode(t), &err);
	if (cv == NULL) {
		tui_text(t, 3, 0, TUI_ROLE_ERROR, err.msg);
		return;
	}
	int h1 = plot_h * 11 / 20;
	draw_chart(t, cv, 0, 0, plot_w, h1, 0);
	draw_chart(t, cv, 0, h1, plot_w, plot_h - h1, 1);
	tui_blit(t, cv, y0, 0);
	eha_canvas_free(cv);

	if (!wide) {
		/* the verdict and the figures in the bottom rows */
		int y = rows - foot;
		eha_bode_verdict v;
		char buf[256], a[48], b[48];
		if (fs->n > 0 && verdict_of(fs, &v) == 0) {
			snprintf(buf, sizeof buf, "%s  worst %.3g Hz: %.3g dB <= %.3g dB (%+g dB, %g dB/decade from %g Hz)",
			         v.pass ? "PASS" : "FAIL", v.freq, v.value, v.limit, bound.level_db, bound.slope_db, bound.corner_hz);
			tui_text(t, y, 0, v.pass ? TUI_ROLE_GOOD : TUI_ROLE_BAD, buf);
		} else
			tui_text(t, y, 0, TUI_ROLE_DIM, "no sweep yet: r runs it");
		if (foot < 3)
			return;
		fmt_hz(a, sizeof a, fs->ndone > 0 ? fs->res.bandwidth : NAN, "-");
		fmt_hz(b, sizeof b, fs->ndone > 0 ? fs->res.f_phase90 : NAN, "-");
		snprintf(buf, sizeof buf, "-3 dB %s, -90 deg %s, %d of %d done", a, b, fs->ndone, fs->n);
		tui_text(t, y + 1, 0, TUI_ROLE_NONE, buf);
		tui_text(t, y + 2, 0, TUI_ROLE_DIM, "(the points and modes tables from 96 columns)");
		return;
	}
	int x = plot_w + 1, y = y0;
	y = summary(t, y, x, pw, rows);
	y++;
	int left = rows - y - 2;                 /* the detail line(s) at the bottom */
	if (left > 2) {
		/* the modes take what they need (a handful of rows), the points,
		   which scroll, the rest: but at least 5 rows */
		int nm = 0;
		for (int k = 0; fs->lin_ok && k < fs->lin.n; k++)
			nm += fs->lin.eig[k].im >= 0.0;
		int need_modes = fs->lin_ok ? nm + 2 : 2, need_pts = fs->n > 0 ? fs->n + 2 : 0;
		int hm = need_modes, hp;
		if (fs->n > 0 && left - 1 - hm < 5)
			hm = left - 1 - 5;
		if (hm < 2)
			hm = 2;
		hp = left - 1 - hm;
		if (hp > need_pts)
			hp = need_pts;
		int h1t = fs->modes_first ? hm : hp;
		int u = fs->modes_first ? modes_table(t, y, x, pw, h1t) : points_table(t, y, x, pw, h1t);
		y += u;
		if (u > 0)
			y++;
		int h2 = rows - y - 2;
		if (h2 >= 2)
			y += fs->modes_first ? points_table(t, y, x, pw, h2) : modes_table(t, y, x, pw, h2);
	}
	point_detail(t, rows - 2, x, pw, 2);
}

/* ---- keys -------------------------------------------------------------------- */

static int on_key(tui *t, int ch)
{
	tui_freq_screen *fs = &t->screens.freq;
	switch (ch) {
	case 'r': case 'R':
		start_sweep(t);
		return 1;
	case 'e': case 'E':
		fs->modes_first = !fs->modes_first;
		tui_status(t, 0, "the %s table first", fs->modes_first ? "modes'" : "points'");
		return 1;
	case '[': case ']':
		fs->amp_k += ch == ']' ? 1 : -1;
		fs->amp_k = fs->amp_k < 0 ? 0 : fs->amp_k >= NAMP ? NAMP - 1 : fs->amp_k;
		tui_status(t, 0, "the next sweep at %g %% of x_max (r sweeps)", amp_pct[fs->amp_k]);
		return 1;
	case 'f': case 'F':
		fs->range_k = (fs->range_k + (ch == 'f' ? 1 : NRANGE - 1)) % NRANGE;
		tui_status(t, 0, "the next sweep from %g to %g Hz (r sweeps)", ranges[fs->range_k].lo, ranges[fs->range_k].hi);
		return 1;
	case 'n': case 'N':
		fs->count_k = (fs->count_k + (ch == 'n' ? 1 : NCOUNT - 1)) % NCOUNT;
		tui_status(t, 0, "the next sweep at %d frequencies (r sweeps)", counts[fs->count_k]);
		return 1;
	}
	if (fs->n == 0)
		return 0;
	int page = 10;
	switch (ch) {
	case KEY_UP:
		fs->sel--;
		break;
	case KEY_DOWN:
		fs->sel++;
		break;
	case KEY_PPAGE:
		fs->sel -= page;
		break;
	case KEY_NPAGE:
		fs->sel += page;
		break;
	case KEY_HOME:
		fs->sel = 0;
		break;
	case KEY_END:
		fs->sel = fs->n - 1;
		break;
	default:
		return 0;
	}
	fs->sel = fs->sel < 0 ? 0 : fs->sel >= fs->n ? fs->n - 1 : fs->sel;
	return 1;
}

static void init(tui *t)
{
	t->screens.freq.amp_k = AMP_DEFAULT;
}

/* ---- gnuplot ----------------------------------------------------------------- */

/*
** 'g': gain and phase, stacked, on a logarithmic frequency axis: the sine
** dwell's points as marks, the linear model's curve, and the bound.
*/
static int export_plot(tui *t, const char *path, eha_err *err)
{
	tui_freq_screen *fs = &t->screens.freq;
	tui_session *s = t->s;
	ensure_linear(t);
	double nf[TUI_FREQ_MAX], ndb[TUI_FREQ_MAX], nph[TUI_FREQ_MAX];
	int nn = 0;
	for (int i = 0; i < fs->n; i++)
		if (done_ok(fs, i)) {
			nf[nn] = fs->pt[i].freq;
			ndb[nn] = fs->pt[i].gain_db;
			nph[nn++] = fs->pt[i].phase;
		}
	if (nn == 0 && !fs->lin_ok)
		return eha_err_set(err, "nothing to plot yet (r sweeps)");
	double flo, fhi, bf[TUI_FREQ_DENSE], bdb[TUI_FREQ_DENSE];
	plot_range(fs, &flo, &fhi);
	log_spaced(flo, fhi, TUI_FREQ_DENSE, bf);
	for (int i = 0; i < TUI_FREQ_DENSE; i++)
		bdb[i] = eha_bode_upper_bound(bf[i], bound.corner_hz, bound.slope_db, bound.level_db);
	char lab_nl[96], lab_bound[96], lab_lin[96];
	snprintf(lab_nl, sizeof lab_nl, "sine dwell (nonlinear), %.3g mm", 1e3 * fs->amplitude);
	snprintf(lab_lin, sizeof lab_lin, "linearised at %.4g mm (sliding)", fs->lin_ok ? 1e3 * fs->lin.u0[EHA_LIN_COMMAND] : 0.0);
	snprintf(lab_bound, sizeof lab_bound, "upper bound: %+g dB, %g dB/decade from %g Hz", bound.level_db, bound.slope_db,
	         bound.corner_hz);
	eha_plot_series gs[3], ps[2];
	int ng = 0, np = 0;
	if (nn > 0) {
		gs[ng++] = (eha_plot_series){ lab_nl, nf, ndb, nn, EHA_PLOT_POINTS };
		ps[np++] = (eha_plot_series){ lab_nl, nf, nph, nn, EHA_PLOT_POINTS };
	}
	if (fs->lin_ok) {
		gs[ng++] = (eha_plot_series){ lab_lin, fs->lin_f, fs->lin_db, TUI_FREQ_DENSE, EHA_PLOT_LINES };
		ps[np++] = (eha_plot_series){ lab_lin, fs->lin_f, fs->lin_ph, TUI_FREQ_DENSE, EHA_PLOT_LINES };
	}
	gs[ng++] = (eha_plot_series){ lab_bound, bf, bdb, TUI_FREQ_DENSE, EHA_PLOT_LINES };
	eha_plot_panel panels[2] = { { .ylabel = "gain [dB]", .nseries = ng, .series = gs },
	                             { .ylabel = "phase [deg]", .nseries = np, .series = ps } };
	char title[256], vt[64] = "";
	eha_bode_verdict v;
	if (fs->n > 0 && verdict_of(fs, &v) == 0)
		snprintf(vt, sizeof vt, "; bound: %s", v.pass ? "PASS" : "FAIL");
	if (fs->n > 0)
		snprintf(title, sizeof title, "Frequency response: %s, sine dwell at %.3g mm (%g %% of x_max) around %.4g mm%s",
		         fs->act_name, 1e3 * fs->amplitude, 100.0 * fs->amp_frac, 1e3 * fs->around, vt);
	else
		snprintf(title, sizeof title, "Frequency response: %s, linear model", s->nact > 0 ? s->act[s->cur].name : "actuator");
	eha_plot gp = { .title = title, .xlabel = "f [Hz]", .npanels = np > 0 ? 2 : 1, .panels = panels, .output = path,
	                .logx = 1 };
	return eha_plot_run(&gp, NULL, err);
}

/* the status line's state: the sweep's, not the step run's */
static int state(tui *t, char *buf, size_t n)
{
	tui_freq_screen *fs = &t->screens.freq;
	eha_bode_verdict v;
	if (fs->n == 0)
		snprintf(buf, n, "no sweep yet (r sweeps)");
	else if (verdict_of(fs, &v) == 0)
		snprintf(buf, n, "sweep %s: %d/%d, %d failed, bound %s | %.2f s, %d worker%s", fs->stopped ? "stopped" : "done",
		         fs->ndone, fs->n, fs->res.nfailed, v.pass ? "PASS" : "FAIL", fs->wall, fs->workers,
		         fs->workers == 1 ? "" : "s");
	else
		snprintf(buf, n, "sweep %s: %d of %d frequencies", fs->stopped ? "stopped" : "done", fs->ndone, fs->n);
	return 1;
}

static const char help[] =
	"r          sweep: one sine per frequency (x or Esc stops, the points done stay)\n"
	"[ ]        the next sweep's amplitude: 0.5 ... 20 % of x_max (half the stroke)\n"
	"f F        the next sweep's range: 0.1-30, 0.1-100, 1-30, 0.3-10 Hz\n"
	"n N        the next sweep's frequencies: 25, 13, 7, 49 (log spaced)\n"
	"Up Down    select a point (PgUp PgDn Home End); its THD, explained share, runs\n"
	"e          the modes' (eigenvalues') table first, or the points'\n"
	"marks      the sine dwell's points; red: explained < 0.99 (too nonlinear), x: failed\n"
	"line       the linear model at the same point (friction sliding); green: the bound\n"
	"bound      +1 dB, then -12 dB/decade from 4 Hz (Frischemeier Fig. 8); PASS/FAIL\n"
	"           at the point with the least margin, as test.lua's bode_upper\n";

const tui_screen tui_screen_freq = { "Frequency", '6', help, draw, on_key, export_plot, init, state };
