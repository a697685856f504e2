/*
** test_canvas.c -- the character-cell plot canvas (src/tui/canvas.c),
** read back row by row without a terminal.
**
** Expected strings are worked out by hand from the layout rules in
** canvas.h: with no axis titles a 40 x 12 plot has a 10-row area (rows 0-9,
** axis on row 10, tick labels on row 11); a y range [0, 1] gets ticks at
** 0.2 steps whose labels are 3 wide, so the y axis is column 3 and the area
** starts at column 4 and is 36 cells wide.  ASCII: one dot per cell, so a
** display value v maps to column 4 + round(v * 35) and row round((1 - v) * 9).
** Braille code points are U+2800 + the dot mask (dots 1-8 = bits 0-7).
*/
#include "tap.h"

#include "tui/canvas.h"

#include <stdlib.h>

static char rowbuf[8][EHA_CANVAS_ROW_MAX(200)];
static int rowk;

/* row y of c as a string (a few kept alive at once for messages) */
static const char *row(const eha_canvas *c, int y)
{
	char *b = rowbuf[rowk++ % 8];
	if (eha_canvas_row(c, y, b, sizeof rowbuf[0]) < 0)
		strcpy(b, "(row error)");
	return b;
}

static int row_is(const eha_canvas *c, int y, const char *want, const char *name)
{
	const char *got = row(c, y);
	int ok = strcmp(got, want) == 0;
	tap_ok(ok, "%s", name);
	if (!ok)
		printf("#   got  \"%s\"\n#   want \"%s\"\n", got, want);
	return ok;
}

static int str_is(const char *got, const char *want, const char *name)
{
	int ok = got != NULL && strcmp(got, want) == 0;
	tap_ok(ok, "%s: \"%s\"", name, want);
	if (!ok)
		printf("#   got \"%s\"\n", got ? got : "(null)");
	return ok;
}

/* n copies of a glyph after a prefix */
static const char *rep(const char *prefix, const char *g, int n)
{
	static char buf[4][1024];
	static int k;
	char *b = buf[k++ % 4];
	strcpy(b, prefix);
	for (int i = 0; i < n; i++)
		strcat(b, g);
	return b;
}

static int blank_rows(const eha_canvas *c)
{
	for (int y = 0; y < c->h; y++)
		if (row(c, y)[0] != '\0')
			return 0;
	return 1;
}

/* (1) ASCII: y = x on [0, 1] with titles, axes, ticks and legend */
static void test_ascii_plot(void)
{
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(40, 12, EHA_PIX_ASCII, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xaxis(&p, "x [m]", 1.0);
	eha_chart_yaxis(&p, "y [m]", 1.0);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	tap_ok(eha_chart_layout(&p, &e) == 0, "ascii: layout of a 40x12 plot succeeds");
	/* titles take rows 0 and 11, the area 8 rows; y ticks 0.5 apart (target 4) */
	tap_ok(p.ax == 4 && p.ay == 1 && p.aw == 36 && p.ah == 8,
		"ascii: area at (4,1) 36x8 (got (%d,%d) %dx%d)", p.ax, p.ay, p.aw, p.ah);
	tap_near(p.y.step, 0.5, 1e-12, "ascii: y tick step for an 8-row area");
	tap_near(p.x.step, 0.2, 1e-12, "ascii: x tick step for a 36-column area");
	double x[2] = { 0.0, 1.0 };
	eha_chart_line(&p, x, x, 2, "y=x", 0);
	int corner = eha_chart_legend(&p, EHA_LEGEND_AUTO);
	tap_ok(corner == EHA_LEGEND_TL, "ascii: legend avoids the data (top left, got %d)", corner);

	row_is(c, 0, "y [m]", "ascii: y title on the top row");
	row_is(c, 1, "  1++--------+                       ***", "ascii: row 1 (tick 1, legend frame, diagonal end)");
	row_is(c, 2, "   || ** y=x |                  *****", "ascii: row 2 legend shows the series name");
	row_is(c, 3, "   |+--------+             *****", "ascii: row 3");
	row_is(c, 4, "   |                  *****", "ascii: row 4");
	row_is(c, 5, "0.5+             *****", "ascii: row 5 (tick 0.5)");
	row_is(c, 6, "   |        *****", "ascii: row 6");
	row_is(c, 7, "   |   *****", "ascii: row 7");
	row_is(c, 8, "  0+***", "ascii: row 8 (tick 0, diagonal starts in the corner cell)");
	row_is(c, 9, "   ++------+------+------+------+------+", "ascii: x axis with 6 ticks");
	row_is(c, 10, "    0     0.2    0.4    0.6    0.8     1", "ascii: x tick labels centred under the ticks");
	row_is(c, 11, "                   x [m]", "ascii: x title centred under the area");

	const eha_cell *bl = eha_canvas_cell(c, p.ax, p.ay + p.ah - 1);
	const eha_cell *tr = eha_canvas_cell(c, p.ax + p.aw - 1, p.ay);
	tap_ok(bl && strcmp(bl->g, "*") == 0 && bl->role == EHA_ROLE_SERIES(0),
		"ascii: diagonal passes the bottom-left area cell, series 0 role");
	tap_ok(tr && strcmp(tr->g, "*") == 0, "ascii: diagonal passes the top-right area cell");
	const eha_cell *lab = eha_canvas_cell(c, 2, 1);
	tap_ok(lab && lab->role == EHA_ROLE_LABEL, "ascii: tick label has the label role");
	const eha_cell *ax = eha_canvas_cell(c, 3, 4);
	tap_ok(ax && ax->role == EHA_ROLE_AXIS && strcmp(ax->g, "|") == 0, "ascii: y axis has the axis role");

	/* the diagonal the other way leaves the top right free */
	eha_canvas_clear(c);
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	double y[2] = { 1.0, 0.0 };
	eha_chart_line(&p, x, y, 2, "down", 1);
	tap_ok(eha_chart_legend(&p, EHA_LEGEND_AUTO) == EHA_LEGEND_TR, "ascii: legend top right when the data leave it free");
	row_is(c, 0, "  1+++                       +---------+", "ascii: legend frame at top right, line starts top left");
	row_is(c, 1, "   |  ++++                   | ++ down |", "ascii: second series glyph '+', legend sample of series 1");
	row_is(c, 2, "0.8+      ++++               +---------+", "ascii: legend frame bottom");
	eha_canvas_free(c);
}

/* (2) braille dots and lines; block quadrants */
static void test_dots(void)
{
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(5, 2, EHA_PIX_BRAILLE, &e);
	int dx, dy;
	eha_canvas_dotsize(c, &dx, &dy);
	tap_ok(dx == 2 && dy == 4, "braille: 2x4 dots per cell");
	/* dot (3, 6): cell (1, 1), column 1, row 2 of the cell: dot 6 = 0x20 */
	tap_ok(eha_canvas_dot(c, 3, 6, EHA_ROLE_SERIES(2)) == 1, "braille: dot inside the canvas is set");
	const eha_cell *k = eha_canvas_cell(c, 1, 1);
	str_is(k->g, "\xe2\xa0\xa0", "braille: dot (3,6) is U+2820 in cell (1,1)");
	tap_ok(k->dots == 0x20 && k->role == EHA_ROLE_SERIES(2), "braille: cell keeps mask 0x20 and the role");
	row_is(c, 1, " \xe2\xa0\xa0", "braille: row 1 reads \" \xe2\xa0\xa0\"");
	row_is(c, 0, "", "braille: row 0 stays empty");
	/* a second dot in the same cell merges: (2, 6) is dot 3 = 0x04 -> U+2824 */
	eha_canvas_dot(c, 2, 6, EHA_ROLE_SERIES(2));
	str_is(eha_canvas_cell(c, 1, 1)->g, "\xe2\xa0\xa4", "braille: two dots merge into U+2824");
	tap_ok(eha_canvas_dot(c, 10, 0, 0) == 0 && eha_canvas_dot(c, -1, 0, 0) == 0,
		"braille: dots outside the canvas are refused");

	/* horizontal line through dot row 1: every cell gets dots 2 and 5 (0x12) */
	eha_canvas_clear(c);
	eha_canvas_line(c, 0, 1, 9, 1, EHA_ROLE_GRID);
	row_is(c, 0, rep("", "\xe2\xa0\x92", 5), "braille: horizontal line fills row 0 with U+2812");
	/* vertical line through dot column 0, cell rows 0-1: dots 1,2,3,7 = 0x47 */
	eha_canvas_clear(c);
	eha_canvas_line(c, 0, 0, 0, 7, EHA_ROLE_GRID);
	row_is(c, 0, "\xe2\xa1\x87", "braille: vertical line is U+2847 in cell (0,0)");
	row_is(c, 1, "\xe2\xa1\x87", "braille: and in cell (0,1)");
	eha_canvas_free(c);

	/* block mode: 2x2 quadrants */
	c = eha_canvas_new(3, 1, EHA_PIX_BLOCK, &e);
	eha_canvas_dot(c, 1, 0, 0);           /* upper right of cell 0 */
	eha_canvas_dot(c, 2, 0, 0);           /* upper left of cell 1 */
	eha_canvas_dot(c, 3, 0, 0);           /* upper right of cell 1 */
	eha_canvas_line(c, 4, 0, 5, 1, 0);    /* diagonal in cell 2: UL + LR */
	row_is(c, 0, "\xe2\x96\x9d\xe2\x96\x80\xe2\x96\x9a", "block: quadrants \xe2\x96\x9d \xe2\x96\x80 \xe2\x96\x9a");
	eha_canvas_dot(c, 4, 1, 0);
	eha_canvas_dot(c, 5, 0, 0);
	str_is(eha_canvas_cell(c, 2, 0)->g, "\xe2\x96\x88", "block: all four quadrants give a full block");
	eha_canvas_free(c);

	/* plot mapping in braille: the range corners land on the corner dots */
	c = eha_canvas_new(40, 12, EHA_PIX_BRAILLE, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	tap_ok(p.nx == 2 * p.aw && p.ny == 4 * p.ah, "braille: plot area is %dx%d dots", p.nx, p.ny);
	double px[2] = { 0.0, 1.0 }, py[2] = { 1.0, 0.0 };
	eha_chart_points(&p, px, py, 2, NULL, 0);
	str_is(eha_canvas_cell(c, p.ax, p.ay)->g, "\xe2\xa0\x81",
		"braille: (x lo, y hi) is dot 1 (U+2801) of the top-left area cell");
	str_is(eha_canvas_cell(c, p.ax + p.aw - 1, p.ay + p.ah - 1)->g, "\xe2\xa2\x80",
		"braille: (x hi, y lo) is dot 8 (U+2880) of the bottom-right area cell");
	/* hline at y lo: the bottom dot row, dots 7 and 8 (U+28C0) in every area cell */
	eha_chart_hline(&p, 0.0, EHA_ROLE_GRID);
	const char *r = row(c, p.ay + p.ah - 1);
	tap_ok(strcmp(r, rep("  0\xe2\x94\xa4", "\xe2\xa3\x80", 36)) == 0,
		"braille: hline at y = 0 fills the bottom area row with U+28C0 (dot 8 merged)");
	/* hline at y hi: dots 1 and 4 (U+2809), merged with the dot already there */
	eha_chart_hline(&p, 1.0, EHA_ROLE_GRID);
	row_is(c, p.ay, rep("  1\xe2\x94\xa4", "\xe2\xa0\x89", 36), "braille: hline at y = 1 is U+2809 across");
	eha_canvas_free(c);
}

/* (3) NaN breaks a line; an isolated point is one dot */
static void test_nan(void)
{
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(40, 12, EHA_PIX_ASCII, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	/* y = 0.6 is row round(0.4 * 9) = 4; x = 0.2, 0.4, 0.6 are columns 11, 18, 25 */
	double x[6] = { 0.0, 0.2, 0.4, 0.6, 1.0, 0.9 };
	double y[6] = { 0.6, 0.6, NAN, 0.6, 0.6, NAN };
	eha_chart_line(&p, x, y, 6, NULL, 0);
	row_is(c, 4, "0.6+" "********" "             " "***************",
		"nan: the segment 0.2 .. 0.6 is missing");
	double ix[3] = { 0.5, 0.5, 0.5 }, iy[3] = { NAN, 0.2, INFINITY };
	eha_chart_line(&p, ix, iy, 3, NULL, 1);
	/* 0.5 -> column 4 + round(17.5) = 22; y 0.2 -> row round(7.2) = 7 */
	row_is(c, 7, "0.2+                  +", "nan: a point between NaN and inf is one dot");
	eha_canvas_free(c);

	/* braille: the gap of one NaN sample between two dot columns stays empty */
	c = eha_canvas_new(20, 12, EHA_PIX_BRAILLE, &e);
	eha_chart_init(&p, c, 0, 0, 20, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	double bx[4] = { 0.0, 0.3, 0.7, 1.0 }, by[4] = { 1.0, 1.0, NAN, 1.0 };
	eha_chart_line(&p, bx, by, 4, NULL, 0);
	int cx1, cy, cx2;
	eha_chart_cell(&p, 0.3, 1.0, &cx1, &cy);
	eha_chart_cell(&p, 1.0, 1.0, &cx2, &cy);
	int gap = 1;
	for (int k = cx1 + 1; k < cx2; k++)
		gap &= eha_canvas_cell(c, k, cy)->dots == 0;
	tap_ok(gap && eha_canvas_cell(c, cx1, cy)->dots != 0 && eha_canvas_cell(c, cx2, cy)->dots != 0,
		"nan: braille line stops at x = 0.3 and the last point stands alone");
	eha_canvas_free(c);
}

/* (4) nice steps, auto-range, tick labels, SI prefixes */
static void test_numbers(void)
{
	double lo = 0.013, hi = 0.987;
	double step = eha_nice_range(&lo, &hi, 5);
	tap_near(step, 0.2, 1e-15, "auto-range: [0.013, 0.987] for 5 ticks has step 0.2");
	tap_near(lo, 0.0, 1e-15, "auto-range: rounded down to 0");
	tap_near(hi, 1.0, 1e-15, "auto-range: rounded up to 1");
	tap_near(eha_nice_step(1.0, 5), 0.2, 1e-15, "nice step of 1 in 5");
	tap_near(eha_nice_step(10.0, 4), 5.0, 1e-15, "nice step of 10 in 4 is 5 (2.5 rounds up)");
	tap_near(eha_nice_step(7.0, 7), 1.0, 1e-15, "nice step of 7 in 7");
	tap_near(eha_nice_step(0.03, 3), 0.01, 1e-17, "nice step of 0.03 in 3");
	tap_near(eha_nice_step(1500.0, 3), 500.0, 1e-12, "nice step of 1500 in 3");
	tap_ok(eha_nice_step(0.0, 5) == 0.0 && eha_nice_step(NAN, 5) == 0.0, "nice step of an empty span is 0");
	lo = 0.15, hi = 0.95;
	step = eha_nice_range(&lo, &hi, 4);
	tap_ok(step == 0.5 && lo == 0.0 && hi == 1.0,
		"auto-range: [0.15, 0.95] in 4 widens to step 0.5 on [0, 1] (got %g on [%g, %g])", step, lo, hi);
	lo = hi = 3.0;
	step = eha_nice_range(&lo, &hi, 5);
	tap_ok(fabs(step - 0.2) < 1e-12 && fabs(lo - 2.6) < 1e-12 && fabs(hi - 3.4) < 1e-12,
		"auto-range: a flat 3 widens to [2.6, 3.4] step 0.2");
	lo = NAN, hi = 1.0;
	eha_nice_range(&lo, &hi, 5);
	tap_ok(lo == 0.0 && hi == 1.0, "auto-range: NaN gives [0, 1]");

	char b[32];
	eha_fmt_tick(b, sizeof b, 0.4, 0.2);
	str_is(b, "0.4", "tick label 0.4");
	eha_fmt_tick(b, sizeof b, 1.0, 0.2);
	str_is(b, "1", "tick label 1 drops its zeros");
	eha_fmt_tick(b, sizeof b, 3 * 0.2, 0.2);
	str_is(b, "0.6", "tick label 0.6000000000000001 -> 0.6");
	eha_fmt_tick(b, sizeof b, -0.25, 0.05);
	str_is(b, "-0.25", "tick label -0.25 at step 0.05");
	eha_fmt_tick(b, sizeof b, 15.0, 5.0);
	str_is(b, "15", "tick label 15");
	eha_fmt_tick(b, sizeof b, -1e-17, 0.1);
	str_is(b, "0", "tick label of a rounding residue is 0");
	eha_fmt_tick(b, sizeof b, 2.5e6, 5e5);
	str_is(b, "2.5e6", "tick label 2.5e6 with a short exponent");
	eha_fmt_tick(b, sizeof b, 1.5e-4, 5e-5);
	str_is(b, "1.5e-4", "tick label 1.5e-4");

	double s;
	str_is(eha_si_prefix(0.05, &s), "m", "SI prefix of 0.05");
	tap_near(s, 1e3, 1e-9, "SI scale of 0.05 is 1000 (m -> mm)");
	str_is(eha_si_prefix(2.4e4, &s), "k", "SI prefix of 24000");
	tap_near(s, 1e-3, 1e-18, "SI scale of 24000");
	str_is(eha_si_prefix(5.0, &s), "", "no prefix for 5");
	str_is(eha_si_prefix(3e-6, &s), "u", "SI prefix of 3e-6");

	/* a plot auto-ranges from its data: 10-row area, target 5 intervals */
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(40, 12, EHA_PIX_ASCII, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 40, 12);
	double x[2] = { 0.0, 1.0 }, y[2] = { 0.013, 0.987 };
	eha_chart_fit(&p, x, y, 2);
	eha_chart_layout(&p, &e);
	tap_ok(p.y.lo == 0.0 && p.y.hi == 1.0 && fabs(p.y.step - 0.2) < 1e-15 && p.y.nticks == 6,
		"plot auto-range: y on [0, 1] step 0.2, 6 ticks (got [%g, %g] %g, %d)",
		p.y.lo, p.y.hi, p.y.step, p.y.nticks);
	row_is(c, 0, "  1+", "plot auto-range: label 1 on the top area row");
	row_is(c, 2, "0.8+", "plot auto-range: label 0.8 on row 2");
	row_is(c, 9, "  0+", "plot auto-range: label 0 on the bottom area row");

	/* a scale shows metres as millimetres */
	eha_canvas_clear(c);
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_yaxis(&p, "x [mm]", 1000.0);
	double ym[2] = { 0.0, 0.05 };
	eha_chart_fit(&p, x, ym, 2);
	eha_chart_layout(&p, &e);
	row_is(c, 0, "x [mm]", "scale: y title");
	row_is(c, 1, "50+", "scale: 0.05 m shows as 50");
	row_is(c, 3, "40+", "scale: 10 mm steps");
	eha_canvas_free(c);
}

/* (5) a requirement band stays under the series */
static void test_band(void)
{
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(40, 12, EHA_PIX_ASCII, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	double x[2] = { 0.0, 1.0 }, y[2] = { 0.5, 0.5 };
	double lo[2] = { 0.25, 0.25 }, hi[2] = { 0.75, 0.75 };
	/* the series first: the band must not cover it even drawn after */
	eha_chart_line(&p, x, y, 2, NULL, 0);
	eha_chart_band(&p, x, lo, hi, 2, NULL);
	/* row r has its centre at 1 - r/9: rows 3..6 lie in [0.25, 0.75]; the line (4.5) is row 5 */
	row_is(c, 2, "0.8+", "band: row 2 is above the band");
	row_is(c, 3, rep("   |", ":", 36), "band: row 3 shaded");
	row_is(c, 4, rep("0.6+", ":", 36), "band: row 4 shaded");
	row_is(c, 5, rep("0.4+", "*", 36), "band: the series row keeps its glyphs");
	row_is(c, 6, rep("   |", ":", 36), "band: row 6 shaded");
	row_is(c, 7, "0.2+", "band: row 7 is below the band");
	tap_ok(eha_canvas_cell(c, 10, 3)->role == EHA_ROLE_BAND, "band: shading has the band role");

	/* a sloped band, only over its x range, in UTF-8 */
	eha_canvas_set_mode(c, EHA_PIX_BLOCK);
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	double bx[2] = { 0.5, 1.0 }, blo[2] = { 0.0, 0.0 }, bhi[2] = { 0.0, 1.0 };
	eha_chart_band(&p, bx, blo, bhi, 2, "req");
	int left = 1;
	for (int k = p.ax; k < p.ax + p.aw / 2 - 1; k++)
		for (int r = p.ay; r < p.ay + p.ah; r++)
			left &= eha_canvas_cell(c, k, r)->role != EHA_ROLE_BAND;
	tap_ok(left, "band: nothing shaded left of the band's first x");
	str_is(eha_canvas_cell(c, p.ax + p.aw - 1, p.ay + p.ah - 1)->g, "\xe2\x96\x91",
		"band: UTF-8 shading is \xe2\x96\x91");
	tap_ok(eha_canvas_cell(c, p.ax + p.aw - 1, p.ay)->role == EHA_ROLE_BAND
		&& eha_canvas_cell(c, p.ax + p.aw * 3 / 4, p.ay)->role != EHA_ROLE_BAND,
		"band: the top row is shaded only where hi(x) reaches it");
	eha_chart_legend(&p, EHA_LEGEND_TL);
	tap_contains(row(c, p.ay + 1), "\xe2\x96\x91\xe2\x96\x91 req", "band: legend entry with a shaded sample");
	eha_canvas_free(c);
}

/* (6) labelled markers */
static void test_marker(void)
{
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(40, 12, EHA_PIX_ASCII, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	/* (0.5, 0.4): column 4 + round(17.5) = 22, row round(5.4) = 5 */
	tap_ok(eha_chart_marker(&p, 0.5, 0.4, "OP1") == 0, "marker: inside the range is drawn");
	row_is(c, 5, "0.4+                  @OP1", "marker: glyph at the data cell, label right of it");
	tap_ok(eha_canvas_cell(c, 22, 5)->role == EHA_ROLE_MARKER, "marker: marker role");
	/* at the right edge the label goes left */
	eha_chart_marker(&p, 1.0, 0.6, "OP2");
	row_is(c, 4, "0.6+                                OP2@", "marker: label left of a marker at the right edge");
	tap_ok(eha_chart_marker(&p, 1.5, 0.5, "OUT") == -1, "marker: outside the range refused");
	int cx, cy;
	tap_ok(eha_chart_cell(&p, 0.5, 0.4, &cx, &cy) == 0 && cx == 22 && cy == 5, "marker: eha_chart_cell agrees");
	eha_chart_text(&p, 0.0, 1.0, "note", EHA_ROLE_TEXT);
	row_is(c, 0, "  1+note", "text: placed at the data point");
	eha_canvas_free(c);

	c = eha_canvas_new(40, 12, EHA_PIX_BRAILLE, &e);
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_layout(&p, &e);
	eha_chart_marker(&p, 0.0, 0.0, "OP0");
	str_is(row(c, p.ay + p.ah - 1), "  0\xe2\x94\xa4\xe2\x97\x8fOP0", "marker: UTF-8 glyph \xe2\x97\x8f");
	eha_canvas_free(c);
}

/* (7) the Power screen's bars */
static void test_bars(void)
{
	eha_err e = { "" };
	eha_bar bars[4] = {
		{ "motor_copper", 518.5, EHA_ROLE_SERIES(1) },
		{ "pump_leakage", 489.7, 0 },
		{ "friction", 100.0, 0 },
		{ "relief", NAN, EHA_ROLE_WARNING },
	};
	eha_barstyle st = { 0.0, "W", 1, 3041.6, 0 };
	eha_canvas *c = eha_canvas_new(39, 5, EHA_PIX_BRAILLE, &e);
	/* 12 + 2 + bar + 1 + "489.7 W" + 2 + "16.1 %" = 39: a 9-cell bar field;
	   489.7 / 518.5 * 72 eighths = 68.0 -> 8 blocks and 4/8; 100 -> 13.9 -> 1 and 6/8 */
	tap_ok(eha_barchart(c, 0, 0, 39, 5, bars, 4, &st, &e) == 4, "bars: four rows drawn");
	row_is(c, 0, "motor_copper  \xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88 518.5 W  17.0 %",
		"bars utf-8: the largest value fills the field");
	row_is(c, 1, "pump_leakage  \xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x88\xe2\x96\x8c 489.7 W  16.1 %",
		"bars utf-8: 8 blocks and a half block");
	row_is(c, 2, "friction      \xe2\x96\x88\xe2\x96\x8a        100.0 W   3.3 %",
		"bars utf-8: one block and 6/8, percent right-aligned");
	row_is(c, 3, "relief                    n/a W   n/a %", "bars: NaN shows n/a and no bar");
	tap_ok(eha_canvas_cell(c, 14, 0)->role == EHA_ROLE_SERIES(1) && eha_canvas_cell(c, 14, 1)->role == EHA_ROLE_SERIES0
		&& eha_canvas_cell(c, 0, 0)->role == EHA_ROLE_LABEL, "bars: bar and label roles");

	eha_canvas_set_mode(c, EHA_PIX_ASCII);
	eha_barchart(c, 0, 0, 39, 5, bars, 3, &st, &e);
	row_is(c, 0, "motor_copper  ######### 518.5 W  17.0 %", "bars ascii: full bar");
	row_is(c, 1, "pump_leakage  ######### 489.7 W  16.1 %", "bars ascii: 8.5 cells round to 9");
	row_is(c, 2, "friction      ##        100.0 W   3.3 %", "bars ascii: 1.7 cells round to 2");

	/* fixed full scale, no unit, no percent, labels cut to 6 */
	eha_canvas_clear(c);
	eha_barstyle st2 = { 1000.0, NULL, 0, 0.0, 6 };
	eha_barchart(c, 0, 0, 20, 2, bars, 2, &st2, &e);
	/* 6 + 2 + 8 + 1 + "518" = 20 (%.0f rounds the tie 518.5 to even);
	   518.5 / 1000 * 8 = 4.1 -> 4 cells */
	row_is(c, 0, "motor_  ####     518", "bars: fixed full scale, label cut to 6");

	/* too narrow: an error and nothing drawn */
	eha_canvas_clear(c);
	tap_ok(eha_barchart(c, 0, 0, 20, 3, bars, 3, &st, &e) == -1, "bars: 20 columns are too narrow with percent");
	tap_contains(e.msg, "bar chart needs", "bars: the message says so");
	tap_ok(blank_rows(c), "bars: nothing drawn when refused");
	eha_canvas_free(c);
}

/* (8) clipping: nothing outside the plot area changes */
static void test_clip(void)
{
	eha_err e = { "" };
	eha_canvas *ref = eha_canvas_new(40, 12, EHA_PIX_BRAILLE, &e);
	eha_canvas *c = eha_canvas_new(40, 12, EHA_PIX_BRAILLE, &e);
	eha_chart p, q;
	eha_chart_init(&q, ref, 0, 0, 40, 12);
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xaxis(&p, "t", 1.0);
	eha_chart_xaxis(&q, "t", 1.0);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	eha_chart_xrange(&q, 0.0, 1.0);
	eha_chart_yrange(&q, 0.0, 1.0);
	eha_chart_layout(&q, &e);
	eha_chart_layout(&p, &e);
	double x[6] = { -5.0, 5.0, 0.5, 0.5, -1e300, 1e300 };
	double y[6] = { -5.0, 5.0, 100.0, -100.0, 0.5, 0.5 };
	eha_chart_line(&p, x, y, 6, NULL, 0);
	double ox[3] = { 2.0, -1.0, 0.5 }, oy[3] = { 0.5, 0.5, 7.0 };
	eha_chart_points(&p, ox, oy, 3, NULL, 1);
	eha_chart_hline(&p, 3.0, EHA_ROLE_GRID);
	eha_chart_vline(&p, -3.0, EHA_ROLE_GRID);
	eha_chart_text(&p, 0.9, 0.5, "a long text that runs off", EHA_ROLE_TEXT);
	int same = 1, inside = 0;
	for (int r = 0; r < c->h; r++)
		for (int k = 0; k < c->w; k++) {
			int in = k >= p.ax && k < p.ax + p.aw && r >= p.ay && r < p.ay + p.ah;
			const eha_cell *a = eha_canvas_cell(c, k, r), *b = eha_canvas_cell(ref, k, r);
			if (in)
				inside += a->dots != 0;
			else if (strcmp(a->g, b->g) != 0 || a->role != b->role)
				same = 0;
		}
	tap_ok(same, "clip: every cell outside the plot area is as the axes left it");
	tap_ok(inside > 0, "clip: the clipped lines still cross the area (%d dot cells)", inside);
	/* the line (-5,-5)-(5,5) crosses the area corner to corner */
	tap_ok(eha_canvas_cell(c, p.ax, p.ay + p.ah - 1)->dots & 0x40, "clip: the clipped diagonal enters at the bottom-left dot");
	tap_ok(eha_canvas_cell(c, p.ax + p.aw - 1, p.ay)->dots & 0x08, "clip: and leaves at the top-right dot");
	/* raw canvas lines far outside and an explicit clip rectangle */
	eha_canvas_clear(c);
	eha_canvas_clip(c, 2, 1, 3, 1);
	eha_canvas_line(c, -1000000, 5, 1000000, 5, 0);
	eha_canvas_text(c, 0, 1, "abcdefg", 0);
	row_is(c, 1, "  cde", "clip: text keeps only the cells inside the clip rectangle");
	tap_ok(row(c, 0)[0] == '\0' && row(c, 2)[0] == '\0', "clip: rows outside the clip untouched");
	eha_canvas_noclip(c);
	eha_canvas_clear(c);
	eha_canvas_line(c, -1000000, 5, 1000000, 5, 0);
	/* dot row 5 is row 1 of cell row 1: dots 2 and 5, U+2812 */
	row_is(c, 1, rep("", "\xe2\xa0\x92", 40), "clip: a line from -1e6 to 1e6 fills exactly the canvas row");
	eha_canvas_free(c);
	eha_canvas_free(ref);
}

/* (9) too small: an error, not garbage; bad sizes; row buffer; text checks */
static void test_errors(void)
{
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(10, 4, EHA_PIX_ASCII, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 10, 4);
	eha_chart_xaxis(&p, "t [s]", 1.0);
	tap_ok(eha_chart_layout(&p, &e) == -1, "small: a 10x4 canvas refuses the plot");
	tap_contains(e.msg, "at least 8x3 cells inside its axes", "small: the message states the minimum");
	double x[2] = { 0.0, 1.0 };
	eha_chart_line(&p, x, x, 2, "y", 0);
	tap_ok(eha_chart_marker(&p, 0.5, 0.5, "M") == -1, "small: marker refused after a failed layout");
	tap_ok(eha_chart_legend(&p, EHA_LEGEND_AUTO) == EHA_LEGEND_NONE, "small: no legend");
	tap_ok(blank_rows(c), "small: nothing drawn");
	eha_canvas_free(c);

	c = eha_canvas_new(40, 12, EHA_PIX_ASCII, &e);
	eha_chart_init(&p, c, 30, 0, 20, 12);
	tap_ok(eha_chart_layout(&p, &e) == -1, "small: a plot rectangle past the canvas edge refused");
	tap_contains(e.msg, "outside the 40x12 canvas", "small: message names the canvas");
	tap_ok(eha_chart_xrange(&p, 1.0, 1.0) == -1 && eha_chart_yrange(&p, 0.0, NAN) == -1,
		"range: empty or NaN fixed ranges refused");

	/* the smallest accepted plot: 12 x 5 (area 8 x 3 with labels "0" and "1") */
	eha_chart_init(&p, c, 0, 0, 12, 5);
	eha_chart_xrange(&p, 0.0, 1.0);
	eha_chart_yrange(&p, 0.0, 1.0);
	tap_ok(eha_chart_layout(&p, &e) == 0 && p.aw >= EHA_CHART_MIN_AREA_W && p.ah == 3,
		"small: a 12x5 plot is accepted (area %dx%d)", p.aw, p.ah);

	tap_ok(eha_canvas_new(0, 5, EHA_PIX_ASCII, &e) == NULL, "canvas: width 0 refused");
	tap_contains(e.msg, "canvas size 0 x 5", "canvas: message names the size");

	char small[4];
	eha_canvas_clear(c);
	eha_canvas_text(c, 0, 0, "hello", 0);
	tap_ok(eha_canvas_row(c, 0, small, sizeof small) == -1 && small[0] == '\0',
		"row: a buffer too small is an error with an empty string");
	tap_ok(eha_canvas_row(c, 12, small, sizeof small) == -1, "row: a row past the end is an error");
	eha_canvas_clear(c);
	eha_canvas_text(c, 0, 0, "a\x1b[31m\xff" "b\xc3\xa9", 0);
	row_is(c, 0, "a?[31m?b\xc3\xa9", "text: escape and broken UTF-8 show as '?', valid UTF-8 kept");
	tap_ok(eha_text_cells("x [\xc2\xb5m]") == 6, "text: cells count characters, not bytes");
	eha_canvas_free(c);
	eha_canvas_free(NULL);
}

/* (10) a logarithmic x axis: positions by log10, decade ticks labelled with
   their values, 1-2-5 ticks when the area is wide enough, x <= 0 left out */
static void test_logx(void)
{
	eha_err e = { "" };
	eha_canvas *c = eha_canvas_new(40, 12, EHA_PIX_ASCII, &e);
	eha_chart p;
	eha_chart_init(&p, c, 0, 0, 40, 12);
	eha_chart_xlog(&p);
	tap_ok(eha_chart_xrange(&p, 0.0, 100.0) < 0, "logx: a range from 0 is refused");
	tap_ok(eha_chart_xrange(&p, 0.1, 100.0) == 0, "logx: a range 0.1 .. 100 is taken");
	eha_chart_yrange(&p, 0.0, 1.0);
	tap_ok(eha_chart_layout(&p, &e) == 0, "logx: layout (%s)", e.msg);
	/* three decades in a 36-cell area: the decades only (1-2-5 would be 9 intervals for a target of 7) */
	int decades = p.x.nticks == 4 && fabs(p.x.tick[0] + 1) < 1e-12 && fabs(p.x.tick[3] - 2) < 1e-12;
	tap_ok(decades, "logx: ticks at the decades 0.1, 1, 10, 100 (%d ticks)", p.x.nticks);
	tap_near(p.x.lo, -1.0, 1e-12, "logx: the drawn range starts at log10 0.1");
	const char *labels = row(c, 11);
	const char *a1 = strstr(labels, "0.1"), *a2 = a1 ? strstr(a1 + 3, " 1 ") : NULL;
	const char *a3 = a2 ? strstr(a2, "10") : NULL, *a4 = a3 ? strstr(a3 + 2, "100") : NULL;
	tap_ok(a1 && a2 && a3 && a4, "logx: labels 0.1, 1, 10, 100 in order: \"%s\"", labels);
	int cx = -1, cy = -1;
	/* ASCII: one dot a cell; the area is 35 cells (the last label's half
	   is the right margin), so 1 is round(34 / 3) = 11 along, 10 round(68 / 3) = 23 */
	int rc = eha_chart_cell(&p, 1.0, 0.5, &cx, &cy);
	tap_ok(p.aw == 35 && rc == 0 && cx == p.ax + 11, "logx: x = 1 lands a third along (col %d of %d)", cx - p.ax, p.aw);
	rc = eha_chart_cell(&p, 10.0, 0.5, &cx, &cy);
	tap_ok(rc == 0 && cx == p.ax + 23, "logx: x = 10 two thirds along (col %d)", cx - p.ax);
	tap_ok(eha_chart_cell(&p, 0.0, 0.5, &cx, &cy) < 0 && eha_chart_cell(&p, -1.0, 0.5, &cx, &cy) < 0,
	       "logx: x <= 0 has no cell");
	double x[3] = { -1.0, 1.0, 10.0 }, y[3] = { 0.5, 0.5, 0.5 };
	eha_chart_line(&p, x, y, 3, NULL, 0);
	const eha_cell *mid = eha_canvas_cell(c, p.ax + 18, cy);
	tap_ok(mid && strcmp(mid->g, "*") == 0, "logx: the line from 1 to 10 is drawn, the point at x = -1 left out");
	eha_canvas_free(c);

	/* an auto range out to whole decades, and 1-2-5 ticks in a wide area */
	c = eha_canvas_new(120, 12, EHA_PIX_ASCII, &e);
	eha_chart_init(&p, c, 0, 0, 120, 12);
	eha_chart_xlog(&p);
	double fx[3] = { 0.0, 0.3, 30.0 }, fy[3] = { 5.0, 0.0, 1.0 };
	eha_chart_fit(&p, fx, fy, 3);
	tap_ok(eha_chart_layout(&p, &e) == 0, "logx auto: layout (%s)", e.msg);
	tap_ok(fabs(p.x.lo + 1) < 1e-12 && fabs(p.x.hi - 2) < 1e-12, "logx auto: 0.3 .. 30 widened to 0.1 .. 100");
	tap_ok(p.y.hi < 5.0, "logx auto: the point at x = 0 does not count for y (y up to %g)", p.y.hi);
	tap_ok(p.x.nticks == 10, "logx auto: 1, 2, 5 of each decade: 10 ticks (got %d)", p.x.nticks);
	labels = row(c, 11);
	tap_ok(strstr(labels, "0.2") && strstr(labels, "0.5") && strstr(labels, "20") && strstr(labels, "50"),
	       "logx auto: labels 0.2 0.5 ... 20 50: \"%s\"", labels);
	eha_canvas_free(c);
}

int main(void)
{
	test_logx();
	test_ascii_plot();
	test_dots();
	test_nan();
	test_numbers();
	test_band();
	test_marker();
	test_bars();
	test_clip();
	test_errors();
	return tap_done();
}
