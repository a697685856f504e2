/*
** screen_design.c -- the Design screen (issue 11 item 10): the design of
** the selected actuator as eha.design sized it (lua/ehalab/design.lua), and
** its re-sizing from an edited requirement.
**
**   left    the design sheet: quantity, value, unit, and the equation each
**           value came from when there is room (cut at a word, the whole
**           of it on the detail line below); under it the margins, each
**           coloured by its verdict and marked "ok", "tight" or "FAILS" (so
**           that NO_COLOR and monochrome terminals show it too)
**   right   the operating points OP0, OP1, OP2 on the motor's torque-speed
**           curve (Kloss through M_kipp and s_k for vpfs; the continuous and
**           peak ratings over their curves for fpvs) and on the
**           force-velocity plane, with the requirement's envelope
**   bottom  the selected row in full, or the input line, and a hint
**
**   Up/Down, PgUp/PgDn, Home/End   select a row
**   e, Enter                       edit a requirement row (marked e)
**   in the input line: Enter re-sizes (tui_session_design_edit: d:with,
**   :actuator()) and runs the step test as r does, so that the Step screen
**   overlays the new run on the previous one; Esc cancels; Up fills in the
**   value.  A refusal (a wrong unit, the design's own error) leaves the
**   design as it was, the reason in the status line and the line open.
**
** What is drawn comes from the screen's cache of tui_session_design, read
** again when the actuator or its design changes and never while a run
** goes (the run plays on this screen after an edit): drawing calls no Lua.
*/
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/gnuplot.h"
#include "tui/canvas.h"
#include "tui/tui.h"

#define PI 3.14159265358979323846
#define RPM (60.0 / (2.0 * PI))
#define NCURVE 200          /* points of a motor curve drawn */
#define CHART_MIN_W 24      /* narrower than this the charts are left out */
#define EQ_MIN_W 24         /* the equation column is shown from this width */
#define CHART_W_EQ 40       /* the charts keep this much beside the equations */

static const char *const op_label[3] = { "OP0", "OP1", "OP2" };

/* ---- the cache --------------------------------------------------------- */

static void read_design(tui_design_screen *ds, tui_session *s, int force)
{
	int ref = s->nact > 0 ? s->act[s->cur].ref : -1;
	int dref = s->nact > 0 ? s->act[s->cur].design_ref : -1;
	if (s->running)
		return;
	int same_script = ds->key.L == s->L && ds->key.loads == s->loads && ds->key.cur == s->cur;
	if (!force && same_script && ds->key.ref == ref && ds->key.design_ref == dref)
		return;
	eha_err err = { "" };
	ds->has = tui_session_design(s, &ds->d, &err);
	snprintf(ds->msg, sizeof ds->msg, "%s", ds->has < 0 ? err.msg : "");
	ds->key.L = s->L;
	ds->key.loads = s->loads;
	ds->key.cur = s->cur;
	ds->key.ref = ref;
	ds->key.design_ref = dref;
	if (!same_script) {
		ds->sel = ds->top = 0;
		ds->editing = 0;
	}
	if (ds->sel >= ds->d.nrows)
		ds->sel = ds->d.nrows > 0 ? ds->d.nrows - 1 : 0;
}

/* ---- text -------------------------------------------------------------- */

/* bytes of the first `cells` characters of s */
static size_t cell_bytes(const char *s, int cells)
{
	size_t i = 0;
	while (s[i] && cells > 0) {
		i++;
		while (((unsigned char)s[i] & 0xC0) == 0x80)
			i++;
		cells--;
	}
	return i;
}

/*
** text in at most w cells: whole, or cut after a word with an ellipsis
** ("…" with UTF-8, "..." without); a single word longer than w is cut where
** it must be.  Into buf, which is returned.
*/
static const char *fit_words(const tui *t, const char *text, int w, char *buf, size_t n)
{
	if (w <= 0) {
		buf[0] = '\0';
		return buf;
	}
	if (eha_text_cells(text) <= w) {
		snprintf(buf, n, "%s", text);
		return buf;
	}
	const char *ell = t->utf8 ? "\xe2\x80\xa6" : "...";
	int ew = t->utf8 ? 1 : 3;
	int keep = w - ew;
	if (keep < 1) {
		snprintf(buf, n, "%.*s", (int)cell_bytes(text, w), text);
		return buf;
	}
	size_t b = cell_bytes(text, keep);
	/* back to the last space in what fits, and over the spaces and commas before it */
	size_t cut = b;
	while (cut > 0 && text[cut] != ' ')
		cut--;
	if (cut == 0)
		cut = b;
	while (cut > 0 && (text[cut - 1] == ' ' || text[cut - 1] == ',' || text[cut - 1] == ';' || text[cut - 1] == ':'))
		cut--;
	snprintf(buf, n, "%.*s%s", (int)cut, text, ell);
	return buf;
}

/* text in at most w cells, cut after a clause (before ": ", "; " or ", ") with an
   ellipsis, or after a word when no clause fits */
static const char *fit_clause(const tui *t, const char *text, int w, char *buf, size_t n)
{
	int ew = t->utf8 ? 1 : 3;
	size_t best = 0;
	for (size_t i = 1; text[i] && text[i + 1]; i++)
		if ((text[i] == ':' || text[i] == ';' || text[i] == ',') && text[i + 1] == ' ') {
			char head[512];
			snprintf(head, sizeof head, "%.*s", (int)i, text);
			if (eha_text_cells(head) + ew <= w)
				best = i;
		}
	if (best == 0)
		return fit_words(t, text, w, buf, n);
	snprintf(buf, n, "%.*s%s", (int)best, text, t->utf8 ? "\xe2\x80\xa6" : "...");
	return buf;
}

static void fmt_value(double v, char *buf, size_t n)
{
	/* the sheet's own precision (d:text) */
	if (isnan(v))
		snprintf(buf, n, "-");
	else if (fabs(v) >= 1e4 && fabs(v) < 1e7)
		snprintf(buf, n, "%.0f", v);          /* 10117 rpm, not 1.012e+04 */
	else
		snprintf(buf, n, "%.4g", v);
}

static int verdict_role(int v)
{
	return v == TUI_VERDICT_OK ? TUI_ROLE_GOOD : v == TUI_VERDICT_TIGHT ? TUI_ROLE_TIGHT : TUI_ROLE_BAD;
}

/* ---- the layout -------------------------------------------------------- */

typedef struct layout {
	int wq, wv, wu, weq;        /* column widths: quantity, value, unit, equation (0: none) */
	int xq, xv, xu, xeq;        /* their columns (the value's right edge is xv + wv) */
	int left_w;                 /* the sheet's width */
	int chart_x, chart_w;       /* the charts (chart_w 0: none) */
	int list_rows;              /* sheet rows shown */
	int margin_y;               /* the margins' first row */
} layout;

#define GUTTER 2                /* "e " before a requirement row */

static void lay_out(const tui_design *d, int rows, int cols, layout *l)
{
	memset(l, 0, sizeof *l);
	int maxeq = 0;
	l->wq = 8;                  /* "quantity" */
	l->wv = 5;                  /* "value" */
	l->wu = 4;                  /* "unit" */
	for (int i = 0; i < d->nrows; i++) {
		char v[32];
		fmt_value(d->rows[i].value, v, sizeof v);
		int q = eha_text_cells(d->rows[i].quantity), u = eha_text_cells(d->rows[i].unit);
		int e = eha_text_cells(d->rows[i].from), vl = (int)strlen(v);
		l->wq = q > l->wq ? q : l->wq;
		l->wv = vl > l->wv ? vl : l->wv;
		l->wu = u > l->wu ? u : l->wu;
		maxeq = e > maxeq ? e : maxeq;
	}
	if (l->wq > 40)
		l->wq = 40;
	int base = GUTTER + l->wq + 2 + l->wv + 1 + l->wu;
	int rest = cols - base - 1;
	if (rest >= CHART_W_EQ + 2 + EQ_MIN_W) {
		l->weq = rest - CHART_W_EQ - 2;
		if (l->weq > maxeq)
			l->weq = maxeq;
		l->chart_w = rest - l->weq - 2;
	} else if (rest >= CHART_MIN_W)
		l->chart_w = rest;
	l->xq = GUTTER;
	l->xv = l->xq + l->wq + 2;
	l->xu = l->xv + l->wv + 1;
	l->xeq = l->xu + l->wu + 2;
	l->left_w = l->chart_w > 0 ? cols - l->chart_w - 1 : cols;
	/* rows: the title, the header, the list, the margins (a title and a line
	   each), the detail and the hint */
	int mh = d->nmargin > 0 ? d->nmargin + 1 : 0;
	l->list_rows = rows - 2 - mh - 2;
	if (l->list_rows < 3) {
		/* a short terminal: the sheet before the margins */
		l->list_rows = rows - 4;
		mh = 0;
	}
	if (l->list_rows < 1)
		l->list_rows = 1;
	/* the margins right under the sheet's last row */
	l->margin_y = mh > 0 ? 2 + (d->nrows < l->list_rows ? d->nrows : l->list_rows) : -1;
	l->chart_x = l->left_w + 1;
}

/* ---- the sheet and the margins ----------------------------------------- */

static void draw_sheet(tui *t, tui_design_screen *ds, const layout *l)
{
	const tui_design *d = &ds->d;
	char buf[512], cut[512], v[32];
	tui_text(t, 1, l->xq, TUI_ROLE_DIM, "quantity");
	tui_text(t, 1, l->xv + l->wv - 5, TUI_ROLE_DIM, "value");
	tui_text(t, 1, l->xu, TUI_ROLE_DIM, "unit");
	if (l->weq > 0)
		tui_text(t, 1, l->xeq, TUI_ROLE_DIM, "from");
	int n = l->list_rows;
	if (ds->sel < ds->top)
		ds->top = ds->sel;
	if (ds->sel >= ds->top + n)
		ds->top = ds->sel - n + 1;
	if (ds->top > d->nrows - n)
		ds->top = d->nrows - n > 0 ? d->nrows - n : 0;
	for (int r = 0; r < n && ds->top + r < d->nrows; r++) {
		int i = ds->top + r, y = 2 + r, sel = i == ds->sel;
		const tui_design_row *row = &d->rows[i];
		int role = sel ? TUI_ROLE_SELECT : TUI_ROLE_NONE;
		if (sel) {
			snprintf(buf, sizeof buf, "%*s", l->left_w < (int)sizeof buf - 1 ? l->left_w : (int)sizeof buf - 1, "");
			tui_text(t, y, 0, TUI_ROLE_SELECT, buf);
		}
		if (row->req[0])
			tui_text(t, y, 0, sel ? TUI_ROLE_SELECT : TUI_ROLE_KEY, "e");
		tui_text(t, y, l->xq, role, fit_words(t, row->quantity, l->wq, cut, sizeof cut));
		fmt_value(row->value, v, sizeof v);
		snprintf(buf, sizeof buf, "%*s", l->wv, v);
		tui_text(t, y, l->xv, role, buf);
		tui_text(t, y, l->xu, role, row->unit);
		if (l->weq > 0)
			tui_text(t, y, l->xeq, sel ? TUI_ROLE_SELECT : TUI_ROLE_DIM, fit_words(t, row->from, l->weq, cut, sizeof cut));
	}
	if (l->margin_y < 0)
		return;
	int y = l->margin_y;
	tui_text(t, y++, 0, TUI_ROLE_TITLE, "margins: limit / need - 1");
	int ww = 0, wd = 0;
	for (int k = 0; k < d->nmargin; k++) {
		const tui_design_margin *m = &d->margin[k];
		int c = eha_text_cells(m->what);
		ww = c > ww ? c : ww;
		snprintf(buf, sizeof buf, "%.4g of %.4g %s", m->need, m->limit, m->unit);
		c = (int)strlen(buf);
		wd = c > wd ? c : wd;
	}
	/* what each compares, when the sheet's column has room for all of them */
	int detail = GUTTER + ww + 1 + 9 + 2 + 7 + wd <= l->left_w;
	for (int k = 0; k < d->nmargin; k++, y++) {
		const tui_design_margin *m = &d->margin[k];
		int role = verdict_role(m->verdict);
		tui_text(t, y, GUTTER, TUI_ROLE_NONE, m->what);
		snprintf(buf, sizeof buf, "%+7.1f %%", 100.0 * m->margin);
		tui_text(t, y, GUTTER + ww + 1, role, buf);
		int x = GUTTER + ww + 1 + (int)strlen(buf) + 2;
		tui_text(t, y, x, role, tui_design_verdict_text(m->verdict));
		x += 7;
		snprintf(buf, sizeof buf, "%.4g of %.4g %s", m->need, m->limit, m->unit);
		if (detail)
			tui_text(t, y, x, TUI_ROLE_DIM, buf);
	}
}

/* the input line at y: "quantity = text" with a reverse-video cursor */
static void draw_input(tui *t, const tui_design_screen *ds, int y, const char *label)
{
	char buf[TUI_LOG_WIDTH + 96];
	snprintf(buf, sizeof buf, "%s = ", label);
	tui_text(t, y, 0, TUI_ROLE_KEY, buf);
	int x = eha_text_cells(buf);
	const char *e = ds->edit;
	int pos = ds->edit_pos;
	/* the line scrolls so that the cursor stays visible */
	int width = t->cols - x - 1, first = 0;
	if (width < 4)
		width = 4;
	if (pos > width)
		first = pos - width;
	tui_text(t, y, x, TUI_ROLE_NONE, e + first);
	char cur[8] = " ";
	if (e[pos]) {
		int len = 1;
		while (((unsigned char)e[pos + len] & 0xC0) == 0x80 && len < 4)
			len++;
		memcpy(cur, e + pos, (size_t)len);
		cur[len] = '\0';
	}
	int cells = 0;
	for (int i = first; i < pos; i++)
		cells += ((unsigned char)e[i] & 0xC0) != 0x80;
	tui_text(t, y, x + cells, TUI_ROLE_SELECT, cur);
}

static void draw_bottom(tui *t, const tui_design_screen *ds, int rows, int cols)
{
	const tui_design *d = &ds->d;
	char buf[600], cut[600], v[32];
	if (d->nrows == 0)
		return;
	const tui_design_row *row = &d->rows[ds->sel];
	fmt_value(row->value, v, sizeof v);
	int y = rows - 2;
	if (ds->editing) {
		draw_input(t, ds, y, row->quantity);
		char unit[24] = "SI";
		if (row->unit[0])
			snprintf(unit, sizeof unit, "%s", row->unit);
		snprintf(buf, sizeof buf, "now %s %s; a bare number is in %s.  Enter re-sizes and runs the step, Esc "
		         "cancels, Up fills in the value", v, row->unit, unit);
		if (eha_text_cells(buf) > cols)     /* the same in 80 columns */
			snprintf(buf, sizeof buf, "now %s %s (bare number: %s); Enter re-sizes, runs; Esc cancels; Up: value", v,
			         row->unit, unit);
		if (ds->refused)
			snprintf(buf, sizeof buf, "refused, nothing changed (why: the bottom line, the Console's log): fix the "
			         "value and Enter, or Esc");
		tui_text(t, y + 1, 0, TUI_ROLE_DIM, fit_words(t, buf, cols, cut, sizeof cut));
		return;
	}
	snprintf(buf, sizeof buf, "%s = %s%s%s   from %s", row->quantity, v, row->unit[0] ? " " : "", row->unit,
	         row->from[0] ? row->from : "-");
	tui_text(t, y, 0, TUI_ROLE_NONE, fit_words(t, buf, cols, cut, sizeof cut));
	const char *hint = row->req[0]
		? "e: edit this requirement (units accepted): re-sized, rebuilt and run again"
		: "sized from the requirements: e edits the rows marked e";
	tui_text(t, y + 1, 0, TUI_ROLE_DIM, fit_words(t, hint, cols, cut, sizeof cut));
}

/* ---- the charts -------------------------------------------------------- */

/* the markers of the OPs: OP1 and OP2 as one when they coincide on the plane */
static void op_markers(eha_chart *p, int same, const double *x, const double *y)
{
	for (int k = 0; k < 3; k++) {
		if (k == 2 && same)
			continue;
		if (isfinite(x[k]) && isfinite(y[k]))
			eha_chart_marker(p, x[k], y[k], k == 1 && same ? "OP1,2" : op_label[k]);
	}
}

/* the motor's curve(s) for the chart: n (rad/s) and M into the arrays; the count */
static int motor_curve(const tui_design *d, int peak, double *n, double *m)
{
	int vpfs = strcmp(d->architecture, "vpfs") == 0;
	double top = vpfs ? d->n_syn : d->n_max;
	if (!(top > 0.0) || (vpfs && peak))
		return 0;
	for (int k = 0; k < NCURVE; k++) {
		n[k] = top * k / (NCURVE - 1);
		m[k] = tui_design_torque(d, peak, n[k]);
	}
	return NCURVE;
}

static void caption(eha_canvas *cv, const tui *t, int x, int y, int w, const char *text)
{
	char cut[256];
	eha_canvas_clip(cv, x, y, w, 1);
	eha_canvas_text(cv, x, y, fit_words(t, text, w, cut, sizeof cut), EHA_ROLE_LABEL);
	eha_canvas_noclip(cv);
}

static void motor_chart(tui *t, const tui_design *d, eha_canvas *cv, int x, int y, int w, int h)
{
	int vpfs = strcmp(d->architecture, "vpfs") == 0;
	char buf[160];
	/* the numbers first: a narrow chart keeps them and cuts the rest */
	if (vpfs)
		snprintf(buf, sizeof buf, "M_kipp %.3g N m, s_k %.3g, n_syn %.0f rpm (Kloss)", d->M_k, d->s_k, d->n_syn * RPM);
	else
		snprintf(buf, sizeof buf, "M_cont %.3g, M_peak %.3g N m, n_max %.0f rpm", d->M_cont, d->M_peak, d->n_max * RPM);
	caption(cv, t, x, y, w, buf);
	double cn[NCURVE], cm[NCURVE], pn[NCURVE], pm[NCURVE];
	int nc = motor_curve(d, 0, cn, cm), np = motor_curve(d, 1, pn, pm);
	double ox[3], oy[3];
	for (int k = 0; k < 3; k++)
		ox[k] = d->op[k].speed, oy[k] = d->op[k].torque;
	eha_chart p;
	eha_chart_init(&p, cv, x, y + 1, w, h - 1);
	eha_chart_xaxis(&p, "n [rpm]", RPM);
	eha_chart_yaxis(&p, "M [N m]", 1.0);
	/* from 0, with room right of the fastest point and over the highest (markers, labels) */
	double top = vpfs ? d->n_syn : d->n_max, mtop = vpfs ? d->M_k : fmax(d->M_cont, d->M_peak);
	/* not past the top speed: the axis would round up to the next ticks (10500 to 15000 rpm) */
	double fx[2] = { 0.0, top }, fy[2] = { 0.0, 1.1 * mtop };
	eha_chart_fit(&p, fx, fy, 2);
	eha_chart_fit(&p, cn, cm, nc);
	eha_chart_fit(&p, pn, pm, np);
	eha_chart_fit(&p, ox, oy, 3);
	eha_err err;
	if (eha_chart_layout(&p, &err) != 0) {
		eha_canvas_text(cv, x, y + 1, err.msg, EHA_ROLE_WARNING);
		return;
	}
	if (vpfs) {
		eha_chart_hline(&p, d->M_k, EHA_ROLE_GRID);
		eha_chart_line(&p, cn, cm, nc, "Kloss M(n)", 0);
	} else {
		eha_chart_vline(&p, d->n_max, EHA_ROLE_GRID);
		eha_chart_line(&p, pn, pm, np, "peak rating", 5);
		eha_chart_line(&p, cn, cm, nc, "continuous", 0);
	}
	op_markers(&p, d->op2_is_op1_motor, ox, oy);
	/* a legend only where it leaves the curves visible (flat ratings span the
	   whole width at the top): the caption names them otherwise */
	if (p.ah >= 12 && p.aw >= 30)
		eha_chart_legend(&p, EHA_LEGEND_AUTO);
}

/* the requirement's envelope through OP0, OP1, OP2 in velocity order, closed to F = 0 */
static int envelope(const tui_design *d, double *ev, double *ef)
{
	int ne = 0;
	for (int k = 0; k < 3; k++) {
		if (!isfinite(d->op[k].velocity) || !isfinite(d->op[k].force))
			continue;
		ev[ne] = d->op[k].velocity;
		ef[ne++] = d->op[k].force;
	}
	for (int i = 1; i < ne; i++)
		for (int j = i; j > 0 && ev[j] < ev[j - 1]; j--) {
			double a = ev[j], b = ef[j];
			ev[j] = ev[j - 1], ef[j] = ef[j - 1];
			ev[j - 1] = a, ef[j - 1] = b;
		}
	if (ne > 0 && ef[ne - 1] != 0.0) {
		ev[ne] = ev[ne - 1];
		ef[ne++] = 0.0;
	}
	return ne;
}

static void force_chart(tui *t, const tui_design *d, eha_canvas *cv, int x, int y, int w, int h)
{
	char buf[160];
	snprintf(buf, sizeof buf, "A %.4g cm^2, p_max %.4g MPa (force-velocity)", d->area * 1e4, d->p_max * 1e-6);
	caption(cv, t, x, y, w, buf);
	double ev[4], ef[4], ox[3], oy[3];
	int ne = envelope(d, ev, ef);
	for (int k = 0; k < 3; k++)
		ox[k] = d->op[k].velocity, oy[k] = d->op[k].force;
	eha_chart p;
	eha_chart_init(&p, cv, x, y + 1, w, h - 1);
	eha_chart_xaxis(&p, "v [mm/s]", 1e3);
	eha_chart_yaxis(&p, "F [kN]", 1e-3);
	double vmax = 0.0, fmaxv = 0.0;
	for (int k = 0; k < ne; k++)
		vmax = fmax(vmax, ev[k]), fmaxv = fmax(fmaxv, ef[k]);
	double fx[2] = { 0.0, 1.1 * vmax }, fy[2] = { 0.0, 1.1 * fmaxv };
	eha_chart_fit(&p, fx, fy, 2);
	eha_err err;
	if (eha_chart_layout(&p, &err) != 0) {
		eha_canvas_text(cv, x, y + 1, err.msg, EHA_ROLE_WARNING);
		return;
	}
	if (ne > 1)
		eha_chart_line(&p, ev, ef, ne, "requirement", 1);
	op_markers(&p, d->op2_is_op1, ox, oy);
	if (p.ah >= 8 && p.aw >= 30)
		eha_chart_legend(&p, EHA_LEGEND_AUTO);
}

static void draw_charts(tui *t, const tui_design *d, const layout *l, int rows)
{
	int h = rows - 3;            /* rows 1 .. rows - 3: under the title, over the detail */
	if (l->chart_w <= 0 || h < 8)
		return;
	eha_err err;
	eha_canvas *cv = eha_canvas_new(l->chart_w, h, (eha_pixmode)tui_pixmode(t), &err);
	if (cv == NULL) {
		tui_text(t, 1, l->chart_x, TUI_ROLE_ERROR, err.msg);
		return;
	}
	int h1 = h / 2;
	motor_chart(t, d, cv, 0, 0, l->chart_w, h1);
	force_chart(t, d, cv, 0, h1, l->chart_w, h - h1);
	tui_blit(t, cv, 1, l->chart_x);
	eha_canvas_free(cv);
}

/* ---- the frame --------------------------------------------------------- */

static void draw(tui *t, int rows, int cols)
{
	tui_session *s = t->s;
	tui_design_screen *ds = &t->screens.design;
	char buf[256], cut[256];
	read_design(ds, s, 0);
	if (s->nact == 0) {
		tui_text(t, 0, 0, TUI_ROLE_TITLE, "Design");
		tui_text(t, 2, 2, TUI_ROLE_DIM, "No actuator is loaded: the script did not load (see the Console, key 5).");
		return;
	}
	if (ds->has <= 0) {
		snprintf(buf, sizeof buf, "Design of %s", s->act[s->cur].name);
		tui_text(t, 0, 0, TUI_ROLE_TITLE, buf);
		if (ds->has < 0)
			tui_text(t, 2, 2, TUI_ROLE_ERROR, fit_words(t, ds->msg, cols - 2, cut, sizeof cut));
		else
			tui_text(t, 2, 2, TUI_ROLE_DIM,
			         fit_words(t, "no design: the script returns { actuator = d:actuator{...}, design = d }",
			                   cols - 2, cut, sizeof cut));
		return;
	}
	const tui_design *d = &ds->d;
	layout l;
	lay_out(d, rows, cols, &l);
	draw_sheet(t, ds, &l);
	/* the title, and which rows of the sheet are shown at its right end */
	char rows_shown[48] = "";
	if (d->nrows > l.list_rows)
		snprintf(rows_shown, sizeof rows_shown, "[%d-%d of %d]", ds->top + 1,
		         ds->top + l.list_rows < d->nrows ? ds->top + l.list_rows : d->nrows, d->nrows);
	int rw = (int)strlen(rows_shown);
	int tw = rw ? cols - rw - 2 : cols;
	snprintf(buf, sizeof buf, "Design of %s: %s, sized by eha.design", s->act[s->cur].name,
	         strcmp(d->architecture, "vpfs") == 0 ? "EHA-SP (vpfs)" : strcmp(d->architecture, "fpvs") == 0 ?
	         "EHA-SM (fpvs)" : d->architecture);
	/* the hint for the next actuator only when it fits whole */
	if (s->nact > 1 && eha_text_cells(buf) + 20 <= tw)
		snprintf(buf + strlen(buf), sizeof buf - strlen(buf), "  (a: next actuator)");
	tui_text(t, 0, 0, TUI_ROLE_TITLE, fit_words(t, buf, tw, cut, sizeof cut));
	if (rw)
		tui_text(t, 0, cols - rw - 1, TUI_ROLE_DIM, rows_shown);
	draw_charts(t, d, &l, rows);
	draw_bottom(t, ds, rows, cols);
}

/* ---- keys ---------------------------------------------------------------- */

static void apply(tui *t, tui_design_screen *ds)
{
	tui_session *s = t->s;
	/* a copy: the cache is read again below */
	tui_design_row row = ds->d.rows[ds->sel];
	char text[sizeof ds->edit];
	memcpy(text, ds->edit, sizeof text);
	eha_err err = { "" };
	if (tui_session_design_edit(s, &row, text, &err) < 0) {
		/* nothing changed; the line stays for a fix, the hint under it says
		   so, and the reason goes to the status line: whole when it fits,
		   else without "refused: " and cut after a clause (all of it is in
		   the Console's log) */
		char buf[sizeof err.msg + 16];
		snprintf(buf, sizeof buf, "refused: %s", err.msg);
		if (eha_text_cells(buf) > t->cols)
			fit_clause(t, err.msg, t->cols, buf, sizeof buf);
		tui_status(t, 1, "%s", buf);
		ds->refused = 1;
		return;
	}
	ds->editing = 0;
	read_design(ds, s, 1);
	for (int i = 0; i < ds->d.nrows; i++)
		if (strcmp(ds->d.rows[i].quantity, row.quantity) == 0) {
			ds->sel = i;
			break;
		}
	/* short: the run's message follows it on the line */
	char done[300];
	snprintf(done, sizeof done, "re-sized: A %.4g cm^2", ds->d.area * 1e4);
	tui_status(t, 0, "%s (%s = %s); running the step test", done, row.quantity, text);
	tui_run(t);
	/* the run's own message (run done, stopped, failed) after what led to it */
	if (!t->status_error) {
		char run[sizeof t->status];
		memcpy(run, t->status, sizeof run);
		tui_status(t, 0, "%s; %s", done, run);
	}
}

static int move_sel(tui_design_screen *ds, int by)
{
	int i = ds->sel + by;
	if (i >= ds->d.nrows)
		i = ds->d.nrows - 1;
	ds->sel = i < 0 ? 0 : i;
	return 1;
}

static int on_key(tui *t, int ch)
{
	tui_design_screen *ds = &t->screens.design;
	read_design(ds, t->s, 0);
	if (ds->has <= 0 || ds->d.nrows == 0)
		return 0;
	if (ds->editing) {
		if (ch == KEY_RESIZE)
			return 0;
		if (ch == 27) {
			ds->editing = 0;
			tui_status(t, 0, "edit cancelled: the design is as it was");
			return 1;
		}
		if (ch == '\r' || ch == '\n' || ch == KEY_ENTER) {
			apply(t, ds);
			return 1;
		}
		if (ch == KEY_UP) {
			/* the value with its unit, to change rather than retype */
			const tui_design_row *r = &ds->d.rows[ds->sel];
			snprintf(ds->edit, sizeof ds->edit, "%.6g%s%s", r->value, r->unit[0] ? " " : "", r->unit);
			ds->edit_pos = (int)strlen(ds->edit);
			return 1;
		}
		if (tui_line_key(ds->edit, sizeof ds->edit, &ds->edit_pos, ch))
			ds->refused = 0;              /* being fixed */
		return 1;                         /* every key belongs to the line */
	}
	layout l;
	lay_out(&ds->d, t->rows - 2, t->cols, &l);
	switch (ch) {
	case KEY_UP: case 'k':
		return move_sel(ds, -1);
	case KEY_DOWN: case 'j':
		return move_sel(ds, 1);
	case KEY_PPAGE:
		return move_sel(ds, -l.list_rows);
	case KEY_NPAGE: case ' ':
		return move_sel(ds, l.list_rows);
	case KEY_HOME:
		return move_sel(ds, -TUI_DESIGN_ROWS);
	case KEY_END:
		return move_sel(ds, TUI_DESIGN_ROWS);
	case '\r': case '\n': case KEY_ENTER: case 'e': {
		const tui_design_row *r = &ds->d.rows[ds->sel];
		if (!r->req[0]) {
			tui_status(t, 1, "%s is sized (%s): edit a requirement row, marked e", r->quantity,
			           r->from[0] ? r->from : "from the requirements");
			return 1;
		}
		if (t->s->running)
			return 1;
		ds->editing = 1;
		ds->refused = 0;
		ds->edit[0] = '\0';
		ds->edit_pos = 0;
		return 1;
	}
	}
	return 0;
}

/* ---- gnuplot ------------------------------------------------------------- */

/*
** 'g': the motor's torque-speed plane (its curve or ratings, the OPs) and
** the force-velocity plane (the requirement's envelope, the OPs), one
** panel each with its own x axis.  The OPs are points with gaps between
** them (a non-finite point separates the strokes).
*/
static int export_plot(tui *t, const char *path, eha_err *err)
{
	tui_design_screen *ds = &t->screens.design;
	read_design(ds, t->s, 0);
	if (ds->has <= 0)
		return eha_err_set(err, "%s", ds->has < 0 ? ds->msg : "no design to plot (the script returns none)");
	const tui_design *d = &ds->d;
	int vpfs = strcmp(d->architecture, "vpfs") == 0;
	double cn[NCURVE], cm[NCURVE], pn[NCURVE], pm[NCURVE];     /* 6 kB on the stack, as the Operating points screen */
	int nc = motor_curve(d, 0, cn, cm), np = motor_curve(d, 1, pn, pm);
	for (int k = 0; k < nc; k++)
		cn[k] *= RPM;
	for (int k = 0; k < np; k++)
		pn[k] *= RPM;
	double mx[5], my[5], fx[5], fy[5], ev[4], ef[4];
	int no = 0;
	for (int k = 0; k < 3; k++) {
		if (no > 0) {
			mx[no] = my[no] = fx[no] = fy[no] = NAN;
			no++;
		}
		mx[no] = d->op[k].speed * RPM;
		my[no] = d->op[k].torque;
		fx[no] = d->op[k].velocity * 1e3;
		fy[no] = d->op[k].force * 1e-3;
		no++;
	}
	int ne = envelope(d, ev, ef);
	for (int k = 0; k < ne; k++)
		ev[k] *= 1e3, ef[k] *= 1e-3;
	eha_plot_series ms[3], fs[2];
	int nm = 0;
	ms[nm++] = (eha_plot_series){ vpfs ? "Kloss M(n), M_kipp" : "continuous rating", cn, cm, nc, EHA_PLOT_LINES };
	if (np > 0)
		ms[nm++] = (eha_plot_series){ "peak rating", pn, pm, np, EHA_PLOT_LINES };
	ms[nm++] = (eha_plot_series){ "OP0, OP1, OP2", mx, my, no, EHA_PLOT_POINTS };
	fs[0] = (eha_plot_series){ "requirement envelope", ev, ef, ne, EHA_PLOT_LINES };
	fs[1] = (eha_plot_series){ "OP0, OP1, OP2", fx, fy, no, EHA_PLOT_POINTS };
	eha_plot_panel panels[2] = {
		{ .ylabel = "M [N m]", .nseries = nm, .series = ms, .xlabel = "n [rpm]" },
		{ .ylabel = "F [kN]", .nseries = 2, .series = fs, .xlabel = "v [mm/s]" },
	};
	char title[160];
	snprintf(title, sizeof title, "Design: %s (%s), A %.4g cm^2, p_max %.4g MPa", t->s->act[t->s->cur].name,
	         d->architecture, d->area * 1e4, d->p_max * 1e-6);
	eha_plot gp = { .title = title, .npanels = 2, .panels = panels, .output = path };
	return eha_plot_run(&gp, NULL, err);
}

/* nothing read yet: the first frame reads the design */
static void init(tui *t)
{
	tui_design_screen *ds = &t->screens.design;
	ds->key.L = NULL;
	ds->key.loads = ds->key.cur = ds->key.ref = ds->key.design_ref = -1;
}

const tui_screen tui_screen_design = {
	"Design", '7',
	"Up/Down    select a row of the sheet (PgUp/PgDn, Home/End)\n"
	"e Enter    edit a requirement row (marked e): units accepted (\"25 MPa\"),\n"
	"           a bare number is in the row's unit; Enter re-sizes the design,\n"
	"           rebuilds the actuator and runs the step; Esc cancels, Up: value\n"
	"g          plot the motor curve and the force-velocity plane with the OPs\n",
	draw, on_key, export_plot, init, NULL
};
