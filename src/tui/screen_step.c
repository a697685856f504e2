/*
** screen_step.c -- the Step screen: the position against the command of
** the latest run (drawn live while it plays), the previous run overlaid,
** the settling requirement as a band, and the step metrics in a side panel.
**
** The metrics are those of act:step (src/core/metrics.h, MATLAB stepinfo
** conventions) on the run's t and x series: the step starts where the
** command x_ref first changes (at its first sample when it is a step at
** t = 0), from the position measured there, to the command's final value;
** the settling band is the requirement's fraction (2 % by default) of the
** step.  While a run plays, the final value is not known yet, so the
** metrics are taken against the command: the rise time is shown once the
** response has passed 90 %, overshoot and peak "so far" with a trailing
** ellipsis, the settling time only while the response is inside the band
** (with an ellipsis: it may leave again), the steady-state error only at the
** end.  A finished (or stopped) run gives the values `ehalab run` prints.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/gnuplot.h"

#include "core/metrics.h"
#include "study/run.h"
#include "tui/canvas.h"
#include "tui/tui.h"

#define PANEL_W 30

/* what a result says about the step */
typedef struct step_view {
	const double *t, *x, *xr;
	int n;
	double t_step, to, t_end;
} step_view;

static int view_of(const eha_result *r, step_view *v)
{
	memset(v, 0, sizeof *v);
	int n1 = 0, n2 = 0, n3 = 0;
	v->t = tui_series(r, "t", &n1);
	v->x = tui_series(r, "x", &n2);
	v->xr = tui_series(r, "x_ref", &n3);
	if (!v->t || !v->x || !v->xr || n1 < 1)
		return -1;
	v->n = n1;
	int k = 1;
	while (k < v->n && v->xr[k] == v->xr[0])
		k++;
	v->t_step = k < v->n ? v->t[k - 1] : v->t[0];
	v->to = v->xr[v->n - 1];
	v->t_end = v->t[v->n - 1];
	return 0;
}

/* step metrics: against the command while the run plays (final = 0), else
   against the last sample as act:step does; 0 when they could be computed */
static int metrics_of(const tui *t, const step_view *v, int final, eha_stepinfo *si)
{
	if (v->n < 2 || !(v->t_end > v->t_step))
		return -1;
	eha_stepinfo_opts o;
	eha_stepinfo_defaults(&o);
	double band = t->s->req.band;
	if (band > 0.0 && band < 1.0)
		o.settle_frac = band;
	eha_err err;
	return eha_stepinfo_compute(v->t, v->x, v->n, v->t_step, NAN, final ? NAN : v->to, v->to, &o, si, &err);
}

static const char *ellipsis(const tui *t)
{
	return t->utf8 ? "\u2026" : "...";
}

/* one "label  value" row of the panel */
static void row(tui *t, int y, int x, int w, const char *label, const char *value, int role)
{
	char buf[128];
	snprintf(buf, sizeof buf, " %-14s", label);
	tui_text(t, y, x, TUI_ROLE_NONE, buf);
	int vx = x + 16;
	if (vx < x + w)
		tui_text(t, y, vx, role, value);
}

/* the metric rows of one result; returns the next free row */
static int panel_metrics(tui *t, int y, int x, int w, int ymax, const eha_result *r, int which, int live,
	const char *head)
{
	step_view v;
	eha_stepinfo si;
	const char *more = ellipsis(t);
	char val[64];
	if (y >= ymax)
		return y;
	tui_text(t, y++, x, TUI_ROLE_TITLE, head);
	int have = 0;
	if (r && view_of(r, &v) == 0) {
		/* a finished run: the metrics act:step computed (identical to `ehalab run`) */
		const eha_stepinfo *ss = live ? NULL : tui_session_stepinfo(t->s, which);
		if (ss) {
			si = *ss;
			have = 1;
		} else
			have = metrics_of(t, &v, !live, &si) == 0;
	}
	double step = have ? v.to - si.initial_value : NAN;
	/* rise time */
	if (have && si.rose)
		snprintf(val, sizeof val, "%.3f s", si.rise_time);
	else
		snprintf(val, sizeof val, "%s", more);
	if (y < ymax)
		row(t, y++, x, w, "rise time", val, have && si.rose ? TUI_ROLE_NONE : TUI_ROLE_DIM);
	/* overshoot */
	if (have && si.rose)
		snprintf(val, sizeof val, "%.2f %%%s", si.overshoot, live ? more : "");
	else
		snprintf(val, sizeof val, "%s", more);
	if (y < ymax)
		row(t, y++, x, w, "overshoot", val, have && si.rose && !live ? TUI_ROLE_NONE : TUI_ROLE_DIM);
	/* settling time */
	int settled = have && si.settled;
	if (settled)
		snprintf(val, sizeof val, "%.3f s%s", si.settling_time, live ? more : "");
	else if (have && !live)
		snprintf(val, sizeof val, "not settled");
	else
		snprintf(val, sizeof val, "%s", more);
	int role = settled && !live ? TUI_ROLE_NONE : TUI_ROLE_DIM;
	double smax = t->s->req.settling_max;
	if (have && !live && isfinite(smax))
		role = settled && si.settling_time <= smax ? TUI_ROLE_GOOD : TUI_ROLE_BAD;
	if (y < ymax)
		row(t, y++, x, w, "settling time", val, role);
	/* steady-state error */
	if (have && !live)
		snprintf(val, sizeof val, "%.4f mm", 1e3 * si.steady_state_error);
	else
		snprintf(val, sizeof val, "%s", more);
	if (y < ymax)
		row(t, y++, x, w, "steady-state", val, have && !live ? TUI_ROLE_NONE : TUI_ROLE_DIM);
	/* peak */
	if (have)
		snprintf(val, sizeof val, "%.3f mm%s", 1e3 * si.peak, live ? more : "");
	else
		snprintf(val, sizeof val, "%s", more);
	if (y < ymax)
		row(t, y++, x, w, "peak", val, have && !live ? TUI_ROLE_NONE : TUI_ROLE_DIM);
	if (have && y < ymax) {
		snprintf(val, sizeof val, "%.3f mm", 1e3 * step);
		row(t, y++, x, w, "step", val, TUI_ROLE_DIM);
	}
	if (r && !live && r->status == EHA_ODE_STOPPED && y < ymax) {
		char b[64];
		snprintf(b, sizeof b, " (stopped at t = %.3f s)", have ? v.t_end : 0.0);
		tui_text(t, y++, x, TUI_ROLE_DIM, b);
	}
	return y;
}

static void draw_panel(tui *t, int y0, int x, int w, int ymax)
{
	tui_session *s = t->s;
	const eha_result *r = tui_result(t, 0), *p = tui_result(t, 1);
	int y = panel_metrics(t, y0, x, w, ymax, r, 0, s->running, s->running ? "Metrics (running)" : "Metrics");
	char buf[96];
	if (isfinite(s->req.settling_max) && y + 1 < ymax) {
		y++;
		tui_text(t, y++, x, TUI_ROLE_TITLE, "Requirement");
		snprintf(buf, sizeof buf, " settling <= %.3f s", s->req.settling_max);
		tui_text(t, y++, x, TUI_ROLE_NONE, buf);
		if (y < ymax) {
			snprintf(buf, sizeof buf, " band +-%g %% of the step", 100.0 * (s->req.band > 0 ? s->req.band : 0.02));
			tui_text(t, y++, x, TUI_ROLE_DIM, buf);
		}
	}
	/* the step band's other limits (Frischemeier Fig 4 a) */
	if (isfinite(s->req.rise_max) && y < ymax) {
		snprintf(buf, sizeof buf, " rise <= %.3f s", s->req.rise_max);
		tui_text(t, y++, x, TUI_ROLE_NONE, buf);
	}
	if (isfinite(s->req.overshoot_max) && y < ymax) {
		snprintf(buf, sizeof buf, " overshoot <= %.3g %%", s->req.overshoot_max);
		tui_text(t, y++, x, TUI_ROLE_NONE, buf);
	}
	if (p && y + 2 < ymax)
		y = panel_metrics(t, y + 1, x, w, ymax, p, 1, 0, "Previous run");
	if (!r && y + 2 < ymax) {
		y++;
		tui_text(t, y++, x, TUI_ROLE_DIM, " press r to run the step");
	}
}

/*
** The edges of the step band (Frischemeier Fig 4 a) in the plot's units,
** from the start x0 to the target, when the requirement has a rise or an
** overshoot limit: the lower edge 0 until the rise time, 0.9 of the step
** until the settling time, 1 - band after; the upper edge 1 + overshoot
** until the settling time, 1 + the smaller of band and overshoot after
** (test.step_band draws the same).  0 without such limits.
*/
static int step_band_edges(const tui_session *s, double target, double x0, double t_end, double *t, double *lo,
                           double *hi)
{
	const tui_requirements *q = &s->req;
	if (isnan(q->rise_max) && isnan(q->overshoot_max))
		return 0;
	double band = q->band > 0 ? q->band : 0.02, os = isnan(q->overshoot_max) ? 100.0 * band : q->overshoot_max;
	double tr = isnan(q->rise_max) ? 0.0 : fmin(q->rise_max, t_end);
	double ts = isnan(q->settling_max) ? t_end : fmin(q->settling_max, t_end);
	const double nt[6] = { 0.0, tr, tr, ts, ts, t_end };
	const double nlo[6] = { 0.0, 0.0, isnan(q->rise_max) ? 0.0 : 0.9, isnan(q->rise_max) ? 0.0 : 0.9,
	                        isnan(q->settling_max) ? 0.9 : 1.0 - band, isnan(q->settling_max) ? 0.9 : 1.0 - band };
	const double up = 1.0 + os / 100.0, after = isnan(q->settling_max) ? up : 1.0 + fmin(band, os / 100.0);
	const double nhi[6] = { up, up, up, up, after, after };
	for (int k = 0; k < 6; k++) {
		t[k] = nt[k];
		lo[k] = x0 + nlo[k] * (target - x0);
		hi[k] = x0 + nhi[k] * (target - x0);
	}
	return 1;
}

static void draw(tui *t, int rows, int cols)
{
	tui_session *s = t->s;
	const eha_result *r = tui_result(t, 0), *p = tui_result(t, 1);
	char title[256];
	const char *act = s->nact > 0 ? s->act[s->cur].name : "no actuator";
	snprintf(title, sizeof title, "Step response: %s", act);
	tui_text(t, 0, 0, TUI_ROLE_TITLE, title);
	if (isfinite(s->req.step_to) && s->req.step_duration > 0) {
		char sub[128];
		snprintf(sub, sizeof sub, "  step to %.3g mm, %g s", 1e3 * s->req.step_to, s->req.step_duration);
		int tl = eha_text_cells(title);
		if (tl + eha_text_cells(sub) < cols)
			tui_text(t, 0, tl, TUI_ROLE_DIM, sub);
	}
	int pw = cols >= 100 ? PANEL_W + 4 : PANEL_W;
	int plot_w = cols - pw - 1, plot_h = rows - 1;
	if (plot_w < 20 || plot_h < 6)
		return;
	eha_err err = { "" };
	eha_canvas *cv = eha_canvas_new(plot_w, plot_h, (eha_pixmode)tui_pixmode(t), &err);
	if (cv == NULL) {
		tui_text(t, 2, 0, TUI_ROLE_ERROR, err.msg);
		return;
	}
	eha_chart pl;
	eha_chart_init(&pl, cv, 0, 0, plot_w, plot_h);
	eha_chart_xaxis(&pl, "t [s]", 1.0);
	eha_chart_yaxis(&pl, "x [mm]", 1000.0);
	step_view v = { 0 }, pv = { 0 };
	int hv = r && view_of(r, &v) == 0 && v.n > 0;
	int hp = p && view_of(p, &pv) == 0 && pv.n > 0;
	/* a fixed time axis so that a playing run fills it from the left */
	double t_end = s->req.step_duration > 0 ? s->req.step_duration : 1.0;
	if (hv && v.t_end > t_end && !s->running)
		t_end = v.t_end;
	if (hp && pv.t_end > t_end)
		t_end = pv.t_end;
	eha_chart_xrange(&pl, 0.0, t_end);
	double zero = 0.0, to = isfinite(s->req.step_to) ? s->req.step_to : (hv ? v.to : 0.01);
	eha_chart_fit(&pl, NULL, &zero, 1);
	eha_chart_fit(&pl, NULL, &to, 1);
	if (hv) {
		eha_chart_fit(&pl, v.t, v.x, v.n);
		eha_chart_fit(&pl, v.t, v.xr, v.n);
	}
	if (hp)
		eha_chart_fit(&pl, pv.t, pv.x, pv.n);
	/* the settling requirement: the band around the final command after the settling time */
	double bt[2], blo[2], bhi[2];
	int band = 0;
	double frac = s->req.band > 0 ? s->req.band : 0.02;
	if (isfinite(s->req.settling_max) && s->req.settling_max < t_end) {
		double target = hv ? v.to : to;
		double x0 = hv && v.n > 0 ? v.x[0] : 0.0;
		double half = frac * fabs(target - x0);
		if (half > 0) {
			bt[0] = s->req.settling_max;
			bt[1] = t_end;
			blo[0] = blo[1] = target - half;
			bhi[0] = bhi[1] = target + half;
			band = 1;
			eha_chart_fit(&pl, NULL, blo, 1);
			eha_chart_fit(&pl, NULL, bhi, 1);
		}
	}
	/* Frischemeier's step band (Fig 4 a) with rise and overshoot limits: its edges as lines */
	double et[6], elo[6], ehi[6];
	int edges = step_band_edges(s, hv ? v.to : to, hv && v.n > 0 ? v.x[0] : 0.0, t_end, et, elo, ehi);
	if (edges) {
		eha_chart_fit(&pl, NULL, elo, 6);
		eha_chart_fit(&pl, NULL, ehi, 6);
	}
	if (eha_chart_layout(&pl, &err) != 0) {
		eha_canvas_free(cv);
		tui_text(t, 2, 0, TUI_ROLE_ERROR, err.msg);
		return;
	}
	if (band)
		eha_chart_band(&pl, bt, blo, bhi, 2, "requirement");
	if (edges) {
		eha_chart_line(&pl, et, elo, 6, "band edges", 3);
		eha_chart_line(&pl, et, ehi, 6, NULL, 3);
	}
	if (hp)
		eha_chart_line(&pl, pv.t, pv.x, pv.n, "previous", 2);
	if (hv) {
		eha_chart_line(&pl, v.t, v.xr, v.n, "command", 1);
		eha_chart_line(&pl, v.t, v.x, v.n, "position", 0);
	}
	eha_chart_legend(&pl, EHA_LEGEND_AUTO);
	tui_blit(t, cv, 1, 0);
	eha_canvas_free(cv);
	draw_panel(t, 1, plot_w + 1, pw, rows);
}

/* the same plot through gnuplot: command, position, previous, the band's edges */
static int export_plot(tui *t, const char *path, eha_err *err)
{
	tui_session *s = t->s;
	const eha_result *r = tui_result(t, 0), *p = tui_result(t, 1);
	step_view v, pv;
	if (!r || view_of(r, &v) != 0 || v.n < 2)
		return eha_err_set(err, "no run to plot yet (r runs the step test)");
	int hp = p && view_of(p, &pv) == 0 && pv.n >= 2;
	int n = v.n, np = hp ? pv.n : 0;
	double *buf = malloc(sizeof(double) * (size_t)(2 * n + np + 8 + 18));
	if (buf == NULL)
		return eha_err_set(err, "out of memory for the plot");
	double *xmm = buf, *xrmm = buf + n, *pmm = buf + 2 * n, *band = buf + 2 * n + np;
	for (int k = 0; k < n; k++) {
		xmm[k] = 1e3 * v.x[k];
		xrmm[k] = 1e3 * v.xr[k];
	}
	for (int k = 0; k < np; k++)
		pmm[k] = 1e3 * pv.x[k];
	eha_plot_series ser[7];
	int ns = 0;
	ser[ns++] = (eha_plot_series){ "command", v.t, xrmm, n, EHA_PLOT_LINES };
	ser[ns++] = (eha_plot_series){ "position", v.t, xmm, n, EHA_PLOT_LINES };
	if (hp)
		ser[ns++] = (eha_plot_series){ "previous", pv.t, pmm, np, EHA_PLOT_LINES };
	double frac = s->req.band > 0 ? s->req.band : 0.02;
	double t_end = v.t_end > s->req.step_duration ? v.t_end : s->req.step_duration;
	if (hp && pv.t_end > t_end)
		t_end = pv.t_end;
	if (isfinite(s->req.settling_max) && s->req.settling_max < t_end) {
		double half = frac * fabs(v.to - v.x[0]);
		double *bt = band, *lo = band + 2, *hi = band + 4;
		bt[0] = s->req.settling_max;
		bt[1] = t_end;
		lo[0] = lo[1] = 1e3 * (v.to - half);
		hi[0] = hi[1] = 1e3 * (v.to + half);
		ser[ns++] = (eha_plot_series){ "requirement band", bt, lo, 2, EHA_PLOT_LINES };
		ser[ns++] = (eha_plot_series){ NULL, bt, hi, 2, EHA_PLOT_LINES };
	}
	double *et = band + 8, *elo = band + 14, *ehi = band + 20;
	if (step_band_edges(s, v.to, v.x[0], t_end, et, elo, ehi)) {
		for (int k = 0; k < 6; k++) {
			elo[k] *= 1e3;
			ehi[k] *= 1e3;
		}
		ser[ns++] = (eha_plot_series){ "band edges", et, elo, 6, EHA_PLOT_LINES };
		ser[ns++] = (eha_plot_series){ NULL, et, ehi, 6, EHA_PLOT_LINES };
	}
	eha_plot_panel panel = { .ylabel = "x [mm]", .nseries = ns, .series = ser };
	char title[160];
	snprintf(title, sizeof title, "Step response: %s", s->nact > 0 ? s->act[s->cur].name : "actuator");
	eha_plot gp = { .title = title, .xlabel = "t [s]", .npanels = 1, .panels = &panel, .output = path };
	int rc = eha_plot_run(&gp, NULL, err);
	free(buf);
	return rc;
}

static const char help[] =
	"(r runs, x stops; the plot draws while the run plays)\n"
	"position   the rod position x [mm] of the latest run\n"
	"command    the position command x_ref [mm]\n"
	"previous   the position of the run before (after an edit: compare)\n"
	"band       the settling requirement: +-band of the step after the settling time;\n"
	"           with rise and overshoot limits, the edges of Frischemeier's step band\n"
	"metrics    MATLAB stepinfo: rise 10-90 %, overshoot % of the step,\n"
	"           settling into 2 % of the step, steady-state error = command - final\n"
	"...        not known yet (the run is still playing)\n";

const tui_screen tui_screen_step = { "Step", '1', help, draw, NULL, export_plot, NULL, NULL };
