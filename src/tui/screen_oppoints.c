/*
** screen_oppoints.c -- the Operating points screen (issue 4).
**
** Two planes, side by side (stacked when the terminal is narrow):
**   the motor's torque over speed: the run's trajectory (T_motor, or the
**   shaft torque of a speed-source motor, over w), the motor's envelope as
**   its kind's operations compute it (study/envelope.h: the peak limit
**   curves, a stationary curve, or a speed source's speed limit), and the
**   operating points OP0..OP2 of the script's requirements mapped through the
**   pump and the cylinder (T = D F/A, w = A v/D);
**   the actuator's force over velocity: the trajectory (F_load, v) and the
**   requirement envelope (0, F0) - (v1, F1) - (v2, F2) - (v2, 0) through the
**   points the script states, Frischemeier Fig. 3 b).
** Both trajectories grow while a run goes; the previous run is drawn too.
** The models carry no thermal rating, so no continuous curve is drawn: the
** caption says "continuous: not rated".
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/gnuplot.h"
#include "study/envelope.h"
#include "tui/canvas.h"
#include "tui/tui.h"

#define PI 3.14159265358979323846
#define RPM (60.0 / (2.0 * PI))
#define NCURVE 400

/*
** The envelope of the selected actuator into os (env_ok, or env_msg says
** why not), from the system the session holds.  The envelope points into
** that actuator, which an edit or a load replaces between frames: every
** frame and every export calls this first, and nothing keeps the envelope
** across them.  While a run goes, the actuator running is the selected one,
** and the session refuses edits and loads until it ends.
*/
static void read_envelope(tui_oppoints_screen *os, const tui_session *s)
{
	os->env_ok = 0;
	os->env_msg[0] = '\0';
	const eha_system *sys = tui_session_system(s);
	eha_err err;
	if (eha_envelope_from_system(&os->env, sys, &err) == 0)
		os->env_ok = 1;
	else
		snprintf(os->env_msg, sizeof os->env_msg, "%s", sys ? err.msg : "no actuator loaded");
}

/* the channel named, else the other one */
static const double *series2(const eha_result *r, const char *a, const char *b, int *n)
{
	const double *y = r ? tui_series(r, a, n) : NULL;
	if (y == NULL && r && b)
		y = tui_series(r, b, n);
	return y;
}

static const char *const op_label[3] = { "OP0", "OP1", "OP2" };

/* the motor plane in the rectangle; returns 0 or -1 (message drawn) */
static void motor_plane(tui *t, const tui_oppoints_screen *os, eha_canvas *cv, int x, int y, int w, int h)
{
	const tui_session *s = t->s;
	const eha_result *r = tui_result(t, 0), *pr = tui_result(t, 1);
	char buf[EHA_ERR_MSG + 64];
	int caption = 1;
	eha_canvas_clip(cv, x, y, w, h);
	if (os->env_ok) {
		eha_envelope_describe(&os->env, buf, sizeof buf);
		size_t l = strlen(buf);
		/* no model carries a thermal rating (os->env.continuous is 0): say so rather than draw one */
		const char *cont = "continuous: not rated";
		if ((int)(l + 2 + strlen(cont)) <= w) {
			snprintf(buf + l, sizeof buf - l, "; %s", cont);
		} else {
			/* a second caption row rather than a cut */
			eha_canvas_text(cv, x, y + 1, cont, EHA_ROLE_LABEL);
			caption = 2;
		}
	} else {
		snprintf(buf, sizeof buf, "motor limits: %s", os->env_msg);
	}
	eha_canvas_text(cv, x, y, buf, os->env_ok ? EHA_ROLE_LABEL : EHA_ROLE_WARNING);
	eha_canvas_noclip(cv);
	y += caption - 1;
	h -= caption - 1;

	int n = 0, nt = 0, pn = 0, pnt = 0;
	const double *ws = r ? tui_series(r, "w", &n) : NULL;
	const double *ts = series2(r, "T_motor", "T_shaft", &nt);
	const double *pws = pr ? tui_series(pr, "w", &pn) : NULL;
	const double *pts = series2(pr, "T_motor", "T_shaft", &pnt);
	if (nt < n)
		n = nt;
	if (pnt < pn)
		pn = pnt;
	if (!os->env_ok && ws == NULL && r != NULL) {
		eha_canvas_text(cv, x, y + 2, "this architecture has no motor: nothing to show in the torque-speed plane",
		                EHA_ROLE_TEXT);
		return;
	}

	eha_chart p;
	eha_chart_init(&p, cv, x, y + 1, w, h - 1);
	eha_chart_xaxis(&p, "n [rpm]", RPM);
	eha_chart_yaxis(&p, "T [N m]", 1.0);
	/* the range: the trajectory, the OPs, and the motor's reach on the sides the trajectory uses */
	double wmin = 0.0, tmin = 0.0;
	if (ws && ts) {
		eha_chart_fit(&p, ws, ts, n);
		for (int k = 0; k < n; k++) {
			if (ws[k] < wmin) wmin = ws[k];
			if (ts[k] < tmin) tmin = ts[k];
		}
	}
	if (pws && pts)
		eha_chart_fit(&p, pws, pts, pn);
	double opT[3], opW[3];
	int opn = 0;
	for (int i = 0; i < 3; i++) {
		opT[i] = opW[i] = NAN;
		if (s->req.op[i].given && os->env_ok &&
		    eha_envelope_op_motor(&os->env, s->req.op[i].force, s->req.op[i].velocity, &opT[i], &opW[i]) == 0)
			opn++;
	}
	eha_chart_fit(&p, opW, opT, 3);
	if (os->env_ok) {
		double wm = eha_envelope_speed_max(&os->env), tp = eha_envelope_peak_torque(&os->env);
		double fx[4] = { 0.0, isfinite(wm) ? 1.05 * wm : 0.0, wmin < 0 && isfinite(wm) ? -1.05 * wm : 0.0, 0.0 };
		double fy[4] = { 0.0, isfinite(tp) ? 1.1 * tp : 0.0, tmin < 0 && isfinite(tp) ? -1.1 * tp : 0.0, 0.0 };
		eha_chart_fit(&p, fx, fy, 4);
	}
	eha_err err;
	if (eha_chart_layout(&p, &err) != 0) {
		eha_canvas_text(cv, x, y + 1, err.msg, EHA_ROLE_WARNING);
		return;
	}

	if (os->env_ok) {
		/* the curves across the drawn speed range (display rpm back to rad/s);
		   10 kB on the stack, and the chart draws them at once (it keeps no pointer) */
		double cw[NCURVE], clo[NCURVE], chi[NCURVE];
		double w0 = p.x.lo / RPM, w1 = p.x.hi / RPM;
		for (int k = 0; k < NCURVE; k++) {
			cw[k] = w0 + (w1 - w0) * k / (NCURVE - 1);
			int rc = eha_envelope_torque_range(&os->env, cw[k], &clo[k], &chi[k]);
			if (rc != 0 || !isfinite(clo[k]) || !isfinite(chi[k]))
				clo[k] = chi[k] = NAN;
		}
		if (os->env.shape == EHA_ENV_CURVE) {
			/* one torque per speed (lo = hi); which curve (Kloss's or the
			   script's) the caption says, and its peak is the break-down torque */
			eha_chart_line(&p, cw, chi, NCURVE, "stationary M(n)", 1);
			double mk = eha_envelope_peak_torque(&os->env);
			eha_chart_hline(&p, mk, EHA_ROLE_GRID);
			eha_chart_text(&p, p.x.lo / RPM, mk, "M_k", EHA_ROLE_LABEL);
		} else if (os->env.shape == EHA_ENV_SPEED) {
			/* a speed source takes any torque: only its speed limit bounds it */
			double wl = eha_envelope_speed_max(&os->env);
			eha_chart_vline(&p, wl, EHA_ROLE_WARNING);
			eha_chart_vline(&p, -wl, EHA_ROLE_WARNING);
			eha_chart_text(&p, wl, p.y.hi, "speed limit", EHA_ROLE_WARNING);
		} else {
			eha_chart_line(&p, cw, chi, NCURVE, "peak limit", 1);
			eha_chart_line(&p, cw, clo, NCURVE, NULL, 1);
		}
	}
	if (pws && pts)
		eha_chart_line(&p, pws, pts, pn, "previous run", 3);
	if (ws && ts)
		eha_chart_line(&p, ws, ts, n, "trajectory", 0);
	for (int i = 0; i < 3; i++)
		if (isfinite(opT[i]))
			eha_chart_marker(&p, opW[i], opT[i], op_label[i]);
	eha_chart_legend(&p, EHA_LEGEND_AUTO);
}

static void force_plane(tui *t, eha_canvas *cv, int x, int y, int w, int h)
{
	const tui_session *s = t->s;
	const eha_result *r = tui_result(t, 0), *pr = tui_result(t, 1);
	char buf[256];
	int nop = 0;
	size_t l = 0;
	buf[0] = '\0';
	for (int i = 0; i < 3; i++)
		if (s->req.op[i].given) {
			l += (size_t)snprintf(buf + l, sizeof buf - l, "%s%s %.4g kN at %.4g mm/s", nop ? ", " : "requirement: ",
			                      op_label[i], s->req.op[i].force / 1e3, s->req.op[i].velocity * 1e3);
			nop++;
			if (l >= sizeof buf)
				break;
		}
	if (nop == 0)
		snprintf(buf, sizeof buf, "no operating points stated (requirements.op0 .. op2)");
	eha_canvas_clip(cv, x, y, w, 1);
	eha_canvas_text(cv, x, y, buf, EHA_ROLE_LABEL);
	eha_canvas_noclip(cv);

	int n = 0, nf = 0, pn = 0, pnf = 0;
	const double *vs = r ? tui_series(r, "v", &n) : NULL;
	const double *fs = r ? tui_series(r, "F_load", &nf) : NULL;
	const double *pvs = pr ? tui_series(pr, "v", &pn) : NULL;
	const double *pfs = pr ? tui_series(pr, "F_load", &pnf) : NULL;
	if (nf < n)
		n = nf;
	if (pnf < pn)
		pn = pnf;

	/* the envelope through the stated points in velocity order, closed down to F = 0 */
	double ev[5], ef[5];
	int ne = 0;
	for (int i = 0; i < 3; i++)
		if (s->req.op[i].given) {
			if (ne == 0 && s->req.op[i].velocity > 0.0) {
				ev[ne] = 0.0;
				ef[ne++] = s->req.op[i].force;
			}
			ev[ne] = s->req.op[i].velocity;
			ef[ne++] = s->req.op[i].force;
		}
	if (ne > 0 && ef[ne - 1] != 0.0) {
		ev[ne] = ev[ne - 1];
		ef[ne++] = 0.0;
	}

	eha_chart p;
	eha_chart_init(&p, cv, x, y + 1, w, h - 1);
	eha_chart_xaxis(&p, "v [mm/s]", 1e3);
	eha_chart_yaxis(&p, "F [kN]", 1e-3);
	if (vs && fs)
		eha_chart_fit(&p, vs, fs, n);
	if (pvs && pfs)
		eha_chart_fit(&p, pvs, pfs, pn);
	double zero[2] = { 0.0, 0.0 };
	eha_chart_fit(&p, zero, zero, 1);
	eha_chart_fit(&p, ev, ef, ne);
	eha_err err;
	if (eha_chart_layout(&p, &err) != 0) {
		eha_canvas_text(cv, x, y + 1, err.msg, EHA_ROLE_WARNING);
		return;
	}
	if (ne > 1)
		eha_chart_line(&p, ev, ef, ne, "requirement", 1);
	if (pvs && pfs)
		eha_chart_line(&p, pvs, pfs, pn, "previous run", 3);
	if (vs && fs)
		eha_chart_line(&p, vs, fs, n, "trajectory", 0);
	for (int i = 0; i < 3; i++)
		if (s->req.op[i].given)
			eha_chart_marker(&p, s->req.op[i].velocity, s->req.op[i].force, op_label[i]);
	eha_chart_legend(&p, EHA_LEGEND_AUTO);
}

static void draw(tui *t, int rows, int cols)
{
	tui_oppoints_screen *os = &t->screens.oppoints;
	read_envelope(os, t->s);
	eha_err err;
	eha_canvas *cv = eha_canvas_new(cols, rows, (eha_pixmode)tui_pixmode(t), &err);
	if (cv == NULL) {
		tui_text(t, 0, 0, TUI_ROLE_ERROR, err.msg);
		return;
	}
	if (tui_result(t, 0) == NULL)
		eha_canvas_text(cv, 0, rows - 1, "no run yet: press r to run the step test and draw its trajectory",
		                EHA_ROLE_GRID);
	int body = tui_result(t, 0) == NULL ? rows - 1 : rows;
	if (cols >= 110) {
		int w1 = cols / 2;
		motor_plane(t, os, cv, 0, 0, w1 - 1, body);
		force_plane(t, cv, w1 + 1, 0, cols - w1 - 1, body);
	} else {
		int h1 = body / 2;
		motor_plane(t, os, cv, 0, 0, cols, h1);
		force_plane(t, cv, 0, h1, cols, body - h1);
	}
	tui_blit(t, cv, 0, 0);
	eha_canvas_free(cv);
}

/*
** 'g': both planes to gnuplot, one panel each with its own x axis: torque
** over speed (trajectory, peak limit or stationary curve, OP points) and
** force over velocity (trajectory, the requirement envelope).
*/
static int export_plot(tui *t, const char *path, eha_err *err)
{
	const tui_session *s = t->s;
	tui_oppoints_screen *os = &t->screens.oppoints;
	read_envelope(os, s);
	const eha_result *r = tui_result(t, 0);
	int n = 0, nt = 0, nf = 0;
	const double *ws = r ? tui_series(r, "w", &n) : NULL;
	const double *ts = series2(r, "T_motor", "T_shaft", &nt);
	const double *vs = r ? tui_series(r, "v", &nf) : NULL;
	const double *fs = r ? tui_series(r, "F_load", &nf) : NULL;
	if (r == NULL || vs == NULL || fs == NULL)
		return eha_err_set(err, "no run to plot yet (r runs the step test)");
	if (nt < n)
		n = nt;
	double *buf = malloc(sizeof(double) * (size_t)(2 * n + 2 * nf + 4 * NCURVE + 64));
	if (buf == NULL)
		return eha_err_set(err, "out of memory for the plot");
	double *rpm = buf, *tq = buf + n, *vmm = buf + 2 * n, *fkn = vmm + nf, *cw = fkn + nf, *chi = cw + NCURVE,
	       *clo = chi + NCURVE, *ex = clo + NCURVE, *ey = ex + 8, *ox = ey + 8, *oy = ox + 4, *cx = oy + 4, *cy = cx + 15;
	for (int k = 0; ws && ts && k < n; k++) {
		rpm[k] = ws[k] * RPM;
		tq[k] = ts[k];
	}
	for (int k = 0; k < nf; k++) {
		vmm[k] = vs[k] * 1e3;
		fkn[k] = fs[k] / 1e3;
	}
	eha_plot_series ms[4], fsr[3];
	int nm = 0, nfs = 0;
	if (ws && ts)
		ms[nm++] = (eha_plot_series){ "trajectory", rpm, tq, n, EHA_PLOT_LINES };
	if (os->env_ok) {
		double wm = eha_envelope_speed_max(&os->env);
		if (!isfinite(wm))
			wm = 1.2 * (n ? fabs(ws[n - 1]) : 1.0);
		for (int k = 0; k < NCURVE; k++) {
			double w = -wm + 2.0 * wm * k / (NCURVE - 1), lo, hi;
			cw[k] = w * RPM;
			if (eha_envelope_torque_range(&os->env, w, &lo, &hi) != 0 || !isfinite(lo) || !isfinite(hi))
				lo = hi = NAN;
			chi[k] = hi;
			clo[k] = lo;
		}
		int curve = os->env.shape == EHA_ENV_CURVE;   /* one torque per speed: no lower line */
		ms[nm++] = (eha_plot_series){ curve ? "stationary curve" : "peak limit", cw, chi, NCURVE, EHA_PLOT_LINES };
		if (!curve)
			ms[nm++] = (eha_plot_series){ NULL, cw, clo, NCURVE, EHA_PLOT_LINES };
	}
	fsr[nfs++] = (eha_plot_series){ "trajectory", vmm, fkn, nf, EHA_PLOT_LINES };
	/* the envelope through the stated points, in velocity order, closed to F = 0 */
	int ne = 0, no = 0;
	for (int i = 0; i < 3; i++)
		if (s->req.op[i].given) {
			ex[ne] = s->req.op[i].velocity * 1e3;
			ey[ne++] = s->req.op[i].force / 1e3;
			if (os->env_ok && eha_envelope_op_motor(&os->env, s->req.op[i].force, s->req.op[i].velocity, &oy[no], &ox[no]) == 0)
				ox[no] *= RPM, no++;
		}
	for (int i = 1; i < ne; i++)
		for (int j = i; j > 0 && ex[j] < ex[j - 1]; j--) {
			double a = ex[j], b = ey[j];
			ex[j] = ex[j - 1], ey[j] = ey[j - 1];
			ex[j - 1] = a, ey[j - 1] = b;
		}
	if (ne > 0) {
		ex[ne] = ex[ne - 1];
		ey[ne++] = 0.0;
		fsr[nfs++] = (eha_plot_series){ "requirement envelope (OP0-OP2)", ex, ey, ne, EHA_PLOT_LINES };
	}
	/* each operating point as a small cross (the writer draws lines; a
	   non-finite point separates the strokes) */
	if (no > 0) {
		double dx = 0.02 * (fabs(ox[0]) + 1000.0), dy = 0.03 * (fabs(oy[0]) + 1.0);
		int m = 0;
		for (int i = 0; i < no; i++) {
			double px[5] = { ox[i] - dx, ox[i] + dx, NAN, ox[i], ox[i] };
			double py[5] = { oy[i], oy[i], NAN, oy[i] - dy, oy[i] + dy };
			for (int k = 0; k < 5; k++, m++) {
				cx[m] = px[k];
				cy[m] = py[k];
			}
		}
		ms[nm++] = (eha_plot_series){ "OP0-OP2 through the pump (T = D F/A, n = A v/D)", cx, cy, m, EHA_PLOT_LINES };
	}
	eha_plot_panel panels[2] = {
		{ .ylabel = "T [N m]", .nseries = nm, .series = ms, .xlabel = "n [rpm]" },
		{ .ylabel = "F [kN]", .nseries = nfs, .series = fsr, .xlabel = "v [mm/s]" },
	};
	char title[160];
	snprintf(title, sizeof title, "Operating points: %s", s->nact > 0 ? s->act[s->cur].name : "actuator");
	eha_plot gp = { .title = title, .npanels = nm > 0 ? 2 : 1, .panels = nm > 0 ? panels : panels + 1, .output = path };
	int rc = eha_plot_run(&gp, NULL, err);
	free(buf);
	return rc;
}

const tui_screen tui_screen_oppoints = {
	"Operating points", '3',
	NULL,   /* no keys of its own: r runs, and the trajectories grow while it runs */
	draw, NULL, export_plot, NULL, NULL
};
