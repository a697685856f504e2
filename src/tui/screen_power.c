/*
** screen_power.c -- the Power screen (issue 4): the power flow of the
** latest run from the input through drive, motor, pump, lines and valves and
** cylinder to the mechanical output, every ledger term as its own bar, in
** watts and in % of the input, instantaneous at a time cursor and averaged
** over [0, t].  The numbers are powerflow.c's; this file only lays them out.
**
**   Power flow   t = 0.300 s (end)          i: emphasis   Left/Right: time
**                       instantaneous at 0.300 s        W       %   average 0..t
**   electrical -> drive  ████████████████  3059.2 W  100.0 %     1234.5 W 100.0 %
**   -- drive: in 3059.2 W, out 2967.1 W (97.0 %)
**     power_stage        █                   92.1 W    3.0 %       37.0 W   3.0 %
**   ...
**   load                 ███████████       2201.0 W   72.0 %      665.0 W  53.9 %
**   balance residual ...
**
** The emphasised mode (key i) draws the bars; the other is a text column.
** While a run is in progress the last sample is shown (live).
*/
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot/gnuplot.h"
#include "study/run.h"
#include "tui/canvas.h"
#include "study/powerflow.h"
#include "tui/tui.h"

enum { L_INPUT, L_STAGE, L_TERM, L_OUTPUT };

typedef struct line {
	int type;
	int stage, term;    /* indices into the powerflow */
} line;

#define MAX_LINES (EHA_MAX_POWER + EHA_PF_NSTAGES + 4)

/* the unit of a frame's values: mW, W or kW after the largest of them */
typedef struct unit { double scale; int dec; char name[8]; } unit;

static unit pick_unit(const eha_powerflow *pf, int m)
{
	double big = fabs(pf->input[m]);
	for (int i = 0; i < pf->nterm; i++)
		if (isfinite(pf->term[i].w[m]) && fabs(pf->term[i].w[m]) > big)
			big = fabs(pf->term[i].w[m]);
	unit u;
	const char *p = eha_si_prefix(isfinite(big) && big > 0 ? big : 1.0, &u.scale);
	snprintf(u.name, sizeof u.name, "%sW", p);
	/* three digits of the largest value: 6.73 kW, 61.2 W, 154.3 W */
	u.dec = isfinite(big) && big * u.scale < 10.0 ? 2 : 1;
	return u;
}

/* "1234.5 W" or "n/a" */
static void fmt_w(char *buf, size_t n, double w, const unit *u)
{
	if (isfinite(w))
		snprintf(buf, n, "%.*f %s", u->dec, w * u->scale, u->name);
	else
		snprintf(buf, n, "n/a");
}

static void fmt_pct(char *buf, size_t n, double p)
{
	if (isfinite(p))
		snprintf(buf, n, "%.1f %%", p);
	else if (n > 0)
		buf[0] = '\0';
}

static int negligible(const eha_pf_term *e)
{
	for (int m = 0; m < 2; m++)
		if (isfinite(e->w[m]) && fabs(e->w[m]) > 1e-9)
			return 0;
	return 1;
}

/* the lines in chain order; with `compact`, terms that carry nothing are left out */
static int build_lines(const eha_powerflow *pf, line *ln, int compact)
{
	int n = 0;
	for (int s = 0; s < EHA_PF_NSTAGES; s++)
		for (int j = 0; j < pf->stage[s].nterm; j++) {
			int i = pf->stage[s].term[j];
			if (pf->term[i].kind == EHA_PW_INPUT && !(compact && negligible(&pf->term[i])))
				ln[n++] = (line){ L_INPUT, s, i };
		}
	for (int s = 0; s < EHA_PF_OUTPUT; s++) {
		const eha_pf_stage *st = &pf->stage[s];
		int shown = 0;
		for (int j = 0; j < st->nterm; j++)
			if (pf->term[st->term[j]].kind != EHA_PW_INPUT)
				shown++;
		if (shown == 0 && st->nterm == 0)
			continue;
		ln[n++] = (line){ L_STAGE, s, -1 };
		for (int j = 0; j < st->nterm; j++) {
			int i = st->term[j];
			if (pf->term[i].kind == EHA_PW_INPUT || (compact && negligible(&pf->term[i])))
				continue;
			ln[n++] = (line){ L_TERM, s, i };
		}
	}
	const eha_pf_stage *out = &pf->stage[EHA_PF_OUTPUT];
	for (int j = 0; j < out->nterm; j++)
		if (pf->term[out->term[j]].kind != EHA_PW_INPUT)
			ln[n++] = (line){ L_OUTPUT, EHA_PF_OUTPUT, out->term[j] };
	return n;
}

static void label_of(const eha_powerflow *pf, const line *l, char *buf, size_t n)
{
	const eha_pf_term *e = &pf->term[l->term];
	switch (l->type) {
	case L_INPUT:
		snprintf(buf, n, "%s -> %s", e->name, eha_pf_stage_name(l->stage));
		break;
	case L_OUTPUT:
		snprintf(buf, n, "%s (output)", e->name);
		break;
	default:
		snprintf(buf, n, "  %s%s", e->name, e->kind == EHA_PW_STORED ? " (stored)" : "");
		break;
	}
}

static int bar_role(const eha_pf_term *e)
{
	switch (e->kind) {
	case EHA_PW_INPUT: return EHA_ROLE_SERIES(0);
	case EHA_PW_OUTPUT: return EHA_ROLE_SERIES(2);
	case EHA_PW_STORED: return EHA_ROLE_SERIES(3);
	default: return EHA_ROLE_SERIES(1);
	}
}

static void draw(tui *t, int rows, int cols)
{
	tui_power_screen *ps = &t->screens.power;
	const eha_result *r = tui_result(t, 0);
	if (r == NULL || r->n <= 0) {
		tui_text(t, 0, 0, TUI_ROLE_TITLE, "Power flow");
		tui_text(t, 2, 2, TUI_ROLE_DIM, "no run yet: press r to run the step test, then watch its power flow here");
		return;
	}
	eha_powerflow pf;
	int live = t->s->running;
	eha_powerflow_compute(&pf, r, live ? NAN : ps->cursor);
	int em = ps->emphasis, ot = 1 - ps->emphasis;
	unit ue = pick_unit(&pf, em), uo = pick_unit(&pf, ot), u1 = pick_unit(&pf, EHA_PF_INST);

	eha_err err;
	eha_canvas *cv = eha_canvas_new(cols, rows, (eha_pixmode)tui_pixmode(t), &err);
	if (cv == NULL) {
		tui_text(t, 0, 0, TUI_ROLE_ERROR, err.msg);
		return;
	}
	char buf[512], a[64], b[64];

	/* title: where the cursor is */
	snprintf(buf, sizeof buf, "Power flow   t = %.3f s%s", pf.t,
	         live ? " (live)" : pf.k == r->n - 1 ? " (end)" : "");
	eha_canvas_text(cv, 0, 0, buf, EHA_ROLE_LABEL);
	const char *hint = "i: instantaneous/average   Left/Right: time   Home/End";
	if (cols - eha_text_cells(hint) > eha_text_cells(buf) + 2)
		eha_canvas_text(cv, cols - eha_text_cells(hint), 0, hint, EHA_ROLE_GRID);

	/* the lines, compacted and scrolled when they do not fit */
	line ln[MAX_LINES];
	int body = rows - 3;
	int n = build_lines(&pf, ln, 0);
	if (n > body)
		n = build_lines(&pf, ln, 1);
	if (ps->top_line > n - body)
		ps->top_line = n - body;
	if (ps->top_line < 0)
		ps->top_line = 0;

	/* columns: the bar chart of the emphasised mode, then the other as text */
	int side = cols >= 72 ? 24 : 0;
	int bw = cols - side;
	int lw = 8;
	for (int i = 0; i < n; i++)
		if (ln[i].type != L_STAGE) {
			label_of(&pf, &ln[i], buf, sizeof buf);
			lw = lw > eha_text_cells(buf) ? lw : eha_text_cells(buf);
		}
	if (lw > bw / 3)
		lw = bw / 3;

	/* every bar in one chart (so the columns line up), rows copied between the stage lines */
	eha_bar bars[MAX_LINES];
	char labels[MAX_LINES][64];
	int nb = 0, bar_of[MAX_LINES];
	for (int i = 0; i < n; i++) {
		bar_of[i] = -1;
		if (ln[i].type == L_STAGE)
			continue;
		const eha_pf_term *e = &pf.term[ln[i].term];
		label_of(&pf, &ln[i], labels[nb], sizeof labels[nb]);
		bars[nb] = (eha_bar){ labels[nb], e->w[em] * ue.scale, bar_role(e) };
		bar_of[i] = nb++;
	}
	double input = pf.input[em];
	input *= ue.scale;
	eha_barstyle st = { input > 0 && isfinite(input) ? input : 0.0, ue.name, ue.dec,
	                    input > 0 && isfinite(input) ? input : 0.0, lw };
	eha_canvas *bc = eha_canvas_new(bw, nb > 0 ? nb : 1, cv->mode, &err);
	int drawn = bc ? eha_barchart(bc, 0, 0, bw, nb > 0 ? nb : 1, bars, nb, &st, &err) : -1;

	/* column heads */
	if (em == EHA_PF_INST)
		snprintf(buf, sizeof buf, "instantaneous at %.3f s", pf.t);
	else
		snprintf(buf, sizeof buf, "average over 0 .. %.3f s", pf.t);
	eha_canvas_text(cv, lw + 2, 1, buf, EHA_ROLE_LABEL);
	if (side) {
		snprintf(buf, sizeof buf, "%s", ot == EHA_PF_INST ? "instantaneous" : "average 0..t");
		eha_canvas_text(cv, cols - eha_text_cells(buf), 1, buf, EHA_ROLE_LABEL);
	}
	if (drawn < 0) {
		eha_canvas_text(cv, 0, 2, err.msg, EHA_ROLE_WARNING);
	} else {
		for (int i = ps->top_line, y = 2; i < n && y < rows - 1; i++, y++) {
			const line *l = &ln[i];
			if (l->type == L_STAGE) {
				const eha_pf_stage *sg = &pf.stage[l->stage];
				fmt_w(a, sizeof a, sg->in[em], &ue);
				fmt_w(b, sizeof b, sg->out[em], &ue);
				double eff = sg->in[em] > 0 ? 100.0 * sg->out[em] / sg->in[em] : NAN;
				if (isfinite(eff))
					snprintf(buf, sizeof buf, "-- %s: in %s, out %s (%.1f %%)", sg->name, a, b, eff);
				else
					snprintf(buf, sizeof buf, "-- %s: in %s, out %s", sg->name, a, b);
				eha_canvas_text(cv, 0, y, buf, EHA_ROLE_AXIS);
				continue;
			}
			for (int x = 0; x < bw; x++) {
				const eha_cell *c = eha_canvas_cell(bc, x, bar_of[i]);
				if (c)
					eha_canvas_put(cv, x, y, c->g, c->role);
			}
			if (side) {
				const eha_pf_term *e = &pf.term[l->term];
				char w[32], p[32];
				fmt_w(w, sizeof w, e->w[ot], &uo);
				fmt_pct(p, sizeof p, e->pct[ot]);
				snprintf(buf, sizeof buf, "%12s %8s", w, p);
				eha_canvas_text(cv, cols - eha_text_cells(buf), y, buf, EHA_ROLE_GRID);
			}
		}
		if (ps->top_line > 0)
			eha_canvas_text(cv, cols - 8, 2, "^ more", EHA_ROLE_GRID);
		if (ps->top_line + body < n)
			eha_canvas_text(cv, cols - 8, rows - 2, "v more", EHA_ROLE_GRID);
	}

	/* the balance: the chain's residual at the cursor, and the run's */
	fmt_w(a, sizeof a, pf.residual[EHA_PF_INST], &u1);
	fmt_w(b, sizeof b, pf.residual[EHA_PF_AVG], em == EHA_PF_AVG ? &ue : &uo);
	snprintf(buf, sizeof buf, "balance residual: %s now, %s average; run %.3g J of %.1f J input (%.2g)",
	         a, b, pf.balance.residual, pf.balance.input, pf.balance.relative);
	eha_canvas_text(cv, 0, rows - 1, buf, fabs(pf.balance.relative) > 0.005 ? EHA_ROLE_WARNING : EHA_ROLE_TEXT);

	tui_blit(t, cv, 0, 0);
	eha_canvas_free(bc);
	eha_canvas_free(cv);
}

static int on_key(tui *t, int ch)
{
	tui_power_screen *ps = &t->screens.power;
	const eha_result *r = tui_result(t, 0);
	double tend = r && r->n > 0 ? eha_result_series(r, 0)[r->n - 1] : 0.0;
	double step = tend / 100.0;
	switch (ch) {
	case 'i': case 'I':
		ps->emphasis = 1 - ps->emphasis;
		tui_status(t, 0, "Power: bars show the %s", ps->emphasis == EHA_PF_INST ? "instantaneous power" : "average over 0..t");
		return 1;
	case KEY_LEFT: case KEY_RIGHT: case KEY_SLEFT: case KEY_SRIGHT: case KEY_PPAGE: case KEY_NPAGE: {
		if (r == NULL || r->n <= 0)
			return 1;
		double big = ch == KEY_SLEFT || ch == KEY_SRIGHT || ch == KEY_PPAGE || ch == KEY_NPAGE ? 10.0 : 1.0;
		double dir = ch == KEY_LEFT || ch == KEY_SLEFT || ch == KEY_PPAGE ? -1.0 : 1.0;
		double now = isnan(ps->cursor) ? tend : ps->cursor;
		now += dir * big * step;
		ps->cursor = now >= tend ? NAN : now < 0.0 ? 0.0 : now;
		return 1;
	}
	case KEY_HOME:
		ps->cursor = 0.0;
		return 1;
	case KEY_END:
		ps->cursor = NAN;
		return 1;
	case KEY_UP:
		if (ps->top_line > 0)
			ps->top_line--;
		return 1;
	case KEY_DOWN:
		ps->top_line++;
		return 1;
	default:
		return 0;
	}
}

/*
** 'g': the power terms over the run to gnuplot, W against t: the inputs and
** the output in one panel, every loss in the other (the stored terms are
** the difference, and the balance residual is in the status line).
*/
static int export_plot(tui *t, const char *path, eha_err *err)
{
	const eha_result *r = tui_result(t, 0);
	if (r == NULL || r->n < 2)
		return eha_err_set(err, "no run to plot yet (r runs the step test)");
	const eha_system_class *cls = r->cls;
	eha_plot_series io[EHA_MAX_POWER], loss[EHA_MAX_POWER];
	int nio = 0, nloss = 0;
	const double *ts = eha_result_series(r, 0);
	for (int i = 0; i < cls->npower; i++) {
		const eha_power_term *pt = &cls->power[i];
		const double *y = eha_result_series(r, 1 + cls->noutputs + i);
		eha_plot_series sr = { pt->name, ts, y, r->n, EHA_PLOT_LINES };
		if (pt->kind == EHA_PW_LOSS)
			loss[nloss++] = sr;
		else if (pt->kind != EHA_PW_STORED)
			io[nio++] = sr;
	}
	eha_plot_panel panels[2] = { { .ylabel = "input, output [W]", .nseries = nio, .series = io },
	                             { .ylabel = "losses [W]", .nseries = nloss, .series = loss } };
	char title[160];
	snprintf(title, sizeof title, "Power flow: %s", t->s->nact > 0 ? t->s->act[t->s->cur].name : "actuator");
	eha_plot gp = { .title = title, .xlabel = "t [s]", .npanels = nloss > 0 ? 2 : 1, .panels = panels, .output = path };
	return eha_plot_run(&gp, NULL, err);
}

/* the bars show the instantaneous power, at the end of the run */
static void init(tui *t)
{
	tui_power_screen *ps = &t->screens.power;
	ps->emphasis = EHA_PF_INST;
	ps->cursor = NAN;
	ps->top_line = 0;
}

const tui_screen tui_screen_power = {
	"Power", '2',
	"i           bars: instantaneous / average over 0..t\n"
	"Left Right  move the time cursor by 1 % of the run (Shift, PgUp PgDn: 10 %)\n"
	"Home End    the start / the end of the run (the end follows a live run)\n"
	"Up Down     scroll the stages when they do not fit\n",
	draw, on_key, export_plot, init, NULL
};
