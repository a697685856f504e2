/*
** test_plot.c -- src/plot: gnuplot quoting and command stream, real gnuplot
** runs (dumb text, PNG, SVG), the injection test, atomic output files, CSV
** and JSON strings.  The gnuplot runs need gnuplot 5.4 (gnuplot-nox); the
** injection test first shows that the marker command really runs when text
** is double-quoted, so "the marker is absent" means something.
*/
#include <dirent.h>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot/csv.h"
#include "plot/gnuplot.h"
#include "plot/outfile.h"
#include "files.h"
#include "tap.h"

static char dir[64];

static char *path_in(const char *name)
{
	static char buf[8][512];
	static int k;
	char *b = buf[k++ % 8];
	snprintf(b, 512, "%s/%s", dir, name);
	return b;
}

static int exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}



static void rm_rf(const char *d)
{
	DIR *dp = opendir(d);
	struct dirent *de;
	char p[1024];
	struct stat st;
	if (dp == NULL)
		return;
	while ((de = readdir(dp)) != NULL) {
		if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
			continue;
		snprintf(p, sizeof p, "%s/%s", d, de->d_name);
		if (lstat(p, &st) == 0 && S_ISDIR(st.st_mode))
			rm_rf(p);
		else
			unlink(p);
	}
	closedir(dp);
	rmdir(d);
}

static void write_file(const char *path, const char *text, int mode)
{
	FILE *f = fopen(path, "w");
	if (f != NULL) {
		fputs(text, f);
		fclose(f);
	}
	chmod(path, mode);
}

/* the stream with every '...' string removed: what gnuplot would parse as commands */
static void strip_quoted(const char *s, char *out)
{
	int in = 0;
	for (; *s; s++) {
		if (*s == '\'')
			in = !in;	/* '' inside a string toggles twice: still inside */
		else if (!in)
			*out++ = *s;
	}
	*out = '\0';
}

/* like tap_contains, but without echoing a whole stream or plot */
static int has(const char *s, const char *frag, const char *name)
{
	return tap_ok(s != NULL && strstr(s, frag) != NULL, "%s", name);
}

static char *dump(const eha_plot *p, eha_err *err, int *rc)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	*rc = eha_plot_write(f, p, NULL, err);
	fclose(f);
	return buf;
}

static void test_quote(void)
{
	char q[128];
	eha_err err;

	tap_ok(eha_gp_quote("t [s]", q, sizeof q, &err) == 0 && !strcmp(q, "'t [s]'"), "quote plain: %s", q);
	tap_ok(eha_gp_quote("it's", q, sizeof q, &err) == 0 && !strcmp(q, "'it''s'"), "quote doubles ': %s", q);
	tap_ok(eha_gp_quote("`touch X`", q, sizeof q, &err) == 0 && !strcmp(q, "'`touch X`'"),
		"backquotes stay inside single quotes: %s", q);
	tap_ok(eha_gp_quote("system(\"touch X\")", q, sizeof q, &err) == 0 &&
		!strcmp(q, "'system(\"touch X\")'"), "system() stays verbatim: %s", q);
	tap_ok(eha_gp_quote("$(touch X) @m \\n", q, sizeof q, &err) == 0 &&
		!strcmp(q, "'$(touch X) @m \\n'"), "$(...), @macro, backslash verbatim: %s", q);
	tap_ok(eha_gp_quote(NULL, q, sizeof q, &err) == 0 && !strcmp(q, "''"), "NULL -> ''");
	tap_ok(eha_gp_quote("a\nplot 1", q, sizeof q, &err) == -1 && q[0] == '\0', "newline refused, out empty");
	tap_contains(err.msg, "control character (0x0a)", "newline message");
	tap_contains(err.msg, "\"a\"", "message shows the text up to the newline");
	tap_ok(eha_gp_quote("a\rb", q, sizeof q, &err) == -1, "CR refused");
	tap_ok(eha_gp_quote("a\tb", q, sizeof q, &err) == -1, "tab refused");
	tap_ok(eha_gp_quote("a\033[2Jb", q, sizeof q, &err) == -1, "ESC refused");
	tap_ok(eha_gp_quote("ab", q, 5, &err) == 0 && !strcmp(q, "'ab'"), "exact fit (5 bytes for 'ab')");
	tap_ok(eha_gp_quote("ab", q, 4, &err) == -1 && q[0] == '\0', "buffer one byte short refused");
	tap_contains(err.msg, "too long", "buffer message");
	tap_ok(eha_gp_quote("a'", q, 5, &err) == -1, "doubled quote counted in the size");
	tap_ok(eha_gp_quote("x", NULL, 0, NULL) == -1, "n = 0, err = NULL: refused without crashing");
}

static void test_stream(void)
{
	static const double x[] = { 0.1, 0.5, 1.0 }, y[] = { 1.0 / 3.0, 0.0 / 0.0, -2.5e-7 };
	eha_plot_series s1[] = { { "MARKp_1 it's", x, y, 3, EHA_PLOT_LINES }, { NULL, x, x, 3, EHA_PLOT_LINES } };
	eha_plot_series s2[] = { { "MARKq^2", x, y, 2, EHA_PLOT_LINES } };
	eha_plot_panel pa[] = { { .ylabel = "MARKy [Pa]", .nseries = 2, .series = s1 },
	                        { .ylabel = "MARKz", .nseries = 1, .series = s2 } };
	eha_plot p = { "MARK title `x` system('id')", "MARK t [s]", 2, pa, "out/step.png", 0, 0, 0 };
	eha_err err;
	char *s, *bare;
	int rc;

	s = dump(&p, &err, &rc);
	tap_ok(rc == 0, "stream written (%s)", rc ? err.msg : "ok");
	has(s, "set encoding utf8\n", "encoding");
	has(s, "set terminal pngcairo size 900,1200 }", "pngcairo, 600 px per panel");
	has(s, "else { set terminal png size 900,1200 }", "png fallback");
	has(s, "set output './out/step.png'\n", "relative output gets ./, quoted");
	has(s, "set termoption noenhanced\n", "termoption noenhanced");
	has(s, "$EHA_1 << EOD\n0.10000000000000001 0.33333333333333331\n0.5 NaN\n1 -2.4999999999999999e-07\nEOD\n",
		"datablock 1, %.17g, NaN");
	has(s, "$EHA_3 << EOD\n0.10000000000000001 0.33333333333333331\n0.5 NaN\nEOD\n", "datablock 3");
	has(s, "set multiplot layout 2,1 title 'MARK title `x` system(''id'')' noenhanced\n",
		"multiplot title quoted");
	has(s, "plot $EHA_1 using 1:2 with lines title 'MARKp_1 it''s' noenhanced, "
		"$EHA_2 using 1:2 with lines notitle\n", "panel 1 plot line");
	has(s, "set ylabel 'MARKy [Pa]' noenhanced\n", "ylabel quoted, noenhanced");
	has(s, "unset xlabel\n", "top panel has no xlabel");
	has(s, "set xlabel 'MARK t [s]' noenhanced\nset ylabel 'MARKz' noenhanced\nplot $EHA_3",
		"bottom panel has the xlabel");
	tap_ok(s && strlen(s) > 20 && !strcmp(s + strlen(s) - 29, "unset multiplot\nunset output\n"),
		"ends with unset multiplot / unset output");
	bare = calloc(1, s ? strlen(s) + 1 : 1);
	strip_quoted(s ? s : "", bare);
	tap_ok(strstr(bare, "MARK") == NULL && strchr(bare, '`') == NULL && strstr(bare, "system") == NULL,
		"no user text outside single quotes");
	free(bare);
	free(s);

	p.output = "|touch pwned.txt";
	s = dump(&p, &err, &rc);
	has(s, "set output './|touch pwned.txt'\n", "'|' output name cannot become a pipe");
	free(s);
	p.output = NULL;
	p.npanels = 1;
	s = dump(&p, &err, &rc);
	has(s, "if (GPVAL_TERM eq 'unknown')", "window: error when gnuplot has none");
	tap_ok(s && !strstr(s, "\nset output") && !strstr(s, "set terminal"), "window: no terminal, no output");
	has(s, "set title 'MARK title `x` system(''id'')' noenhanced\n", "single panel: set title");
	free(s);

	p.title = "ok\nset output '/tmp/x'";
	s = dump(&p, &err, &rc);
	tap_ok(rc == -1 && (s == NULL || s[0] == '\0'), "title with newline: fails, nothing written");
	tap_contains(err.msg, "control character", "title newline message");
	free(s);
	p.title = "fine";
	p.npanels = 2;
	s2[0].label = "bad\tlabel";
	s = dump(&p, &err, &rc);
	tap_ok(rc == -1 && (s == NULL || s[0] == '\0'), "legend with tab in panel 2: nothing written");
	free(s);
	s2[0].label = "ok";
	p.output = "x.pdf";
	s = dump(&p, &err, &rc);
	tap_ok(rc == -1, "unknown extension refused");
	tap_contains(err.msg, "'x.pdf': unknown file type", "extension message");
	free(s);
	p.output = "x.png";
	pa[1].nseries = 0;
	s = dump(&p, &err, &rc);
	tap_ok(rc == -1, "panel without series refused");
	tap_contains(err.msg, "plot panel 2: no series", "no-series message");
	free(s);
}

/*
** Bars: the box corners in the datablocks (values picked so that every
** corner is an exact double: gap 5, two series side by side -> width 2),
** stacking with both signs, the named tics, the settings put back after a
** bar panel of a multiplot, and what is refused.
*/
static void test_bars(void)
{
	static const double x[] = { 5, 10 }, y1[] = { 3, 4 }, y2[] = { 2, NAN }, ly[] = { 2.5, 2.5 };
	static const double sx[] = { 10, 20 }, a1[] = { 2, -1 }, a2[] = { 3, -2 }, a3[] = { -1, 4 };
	eha_plot_series s[] = { { "a", x, y1, 2, EHA_PLOT_BARS }, { "b", x, y2, 2, EHA_PLOT_BARS },
	                        { "bound", x, ly, 2, EHA_PLOT_LINES } };
	eha_plot_series ss[] = { { "s1", sx, a1, 2, EHA_PLOT_BARS }, { "s2", sx, a2, 2, EHA_PLOT_BARS },
	                         { "s3", sx, a3, 2, EHA_PLOT_BARS } };
	eha_plot_xtic t[] = { { 5, "MARK motor" }, { 10, "a'; system('touch pwned'); '" } };
	eha_plot_panel pa[] = { { .ylabel = "E [J]", .nseries = 3, .series = s, .nxtics = 2, .xtics = t },
	                        { .ylabel = "share", .nseries = 3, .series = ss, .stacked = 1 } };
	eha_plot p = { "losses", "component", 2, pa, "bars.svg", 0, 0, 0 };
	eha_err err;
	char *str, *bare;
	int rc;

	str = dump(&p, &err, &rc);
	tap_ok(rc == 0, "bar stream written (%s)", rc ? err.msg : "ok");
	has(str, "$EHA_1 << EOD\n4 3 3 5 0 3\n9 4 8 10 0 4\nEOD\n",
		"side by side, 1st of 2: centre x - 1, box [x-2, x] from 0 to y (x y xlow xhigh ylow yhigh)");
	has(str, "$EHA_2 << EOD\n6 2 5 7 0 2\n11 NaN 10 12 NaN NaN\nEOD\n",
		"2nd of 2: centre x + 1; a NaN y is a row without a box");
	has(str, "$EHA_3 << EOD\n5 2.5\n10 2.5\nEOD\n", "a line in a bar panel keeps its two columns");
	has(str, "$EHA_4 << EOD\n10 2 7 13 0 2\n20 -1 17 23 -1 0\nEOD\n", "stacked 1st: from 0, width 0.6 x gap (6)");
	has(str, "$EHA_5 << EOD\n10 5 7 13 2 5\n20 -3 17 23 -3 -1\nEOD\n",
		"stacked 2nd: positives on the positives (2..5), negatives under the negatives (-3..-1)");
	has(str, "$EHA_6 << EOD\n10 -1 7 13 -1 0\n20 4 17 23 0 4\nEOD\n",
		"stacked 3rd: a negative from 0 where nothing negative is below, a positive likewise");
	has(str, "set grid\nset style fill solid 0.8 border -1\n", "boxes filled, with a black border");
	has(str, "set xtics ('MARK motor' 5, 'a''; system(''touch pwned''); ''' 10) noenhanced\n",
		"category names as quoted tics");
	has(str, "set grid noxtics\nset xrange [2.5:12.5]\nset offsets 0, 0, graph 0.1, 0\nplot ",
		"bar panel: no grid through the bars, half a gap beyond the outer bars, room above");
	has(str, "plot $EHA_1 using 1:2:3:4:5:6 with boxxyerror title 'a' noenhanced, "
		"$EHA_2 using 1:2:3:4:5:6 with boxxyerror title 'b' noenhanced, "
		"$EHA_3 using 1:2 with lines title 'bound' noenhanced\n", "bars drawn as boxes, the line as a line");
	has(str, "noenhanced\nset xtics autofreq norotate autojustify\nset grid xtics\nset autoscale x\n"
		"set offsets 0, 0, 0, 0\nset xlabel 'component'", "the bar panel's settings put back before the next");
	has(str, "set xrange [5:25]\nset offsets 0, 0, graph 0.1, graph 0.1\nset xzeroaxis lt -1\nplot $EHA_4",
		"negative boxes: room below too, and a zero axis");
	tap_ok(str && !strcmp(str + strlen(str) - 29, "unset multiplot\nunset output\n"),
		"the last (bar) panel is not followed by resets");
	bare = calloc(1, str ? strlen(str) + 1 : 1);
	strip_quoted(str ? str : "", bare);
	tap_ok(strstr(bare, "MARK") == NULL && strstr(bare, "system") == NULL && strstr(bare, "pwned") == NULL,
		"no category text outside single quotes");
	free(bare);
	free(str);

	{	/* long names are slanted; one bar x: gap 1 */
		static const double one[] = { 1 }, v[] = { 7 };
		eha_plot_series b = { NULL, one, v, 1, EHA_PLOT_BARS };
		eha_plot_xtic lt[] = { { 1, "a very long category name that would run into the next one" },
		                       { 2, "and the next one, which is long as well" } };
		eha_plot_panel lp = { .nseries = 1, .series = &b, .nxtics = 2, .xtics = lt };
		eha_plot q = { NULL, NULL, 1, &lp, "long.txt", 0, 0, 0 };
		str = dump(&q, &err, &rc);
		has(str, "' 2) rotate by 30 right noenhanced\n", "long names: tics rotated");
		has(str, "$EHA_1 << EOD\n1 7 0.59999999999999998 1.3999999999999999 0 7\nEOD\n",
			"a single bar x: gap 1, width 0.8");
		has(str, "set xrange [0.5:2.5]", "the range covers the named tics as well as the bars");
		free(str);
	}

	/* refused before anything is written */
	s[0].style = 7;
	str = dump(&p, &err, &rc);
	tap_ok(rc == -1 && (str == NULL || !str[0]), "style 7 refused, nothing written");
	tap_contains(err.msg, "plot panel 1, series 1: style 7 (accepted: 0 lines, 1 points, 2 bars)", "style message");
	free(str);
	s[0].style = EHA_PLOT_BARS;
	p.logx = 1;
	str = dump(&p, &err, &rc);
	tap_contains(rc ? err.msg : "", "plot panel 1, series 1: bars on a logarithmic x axis", "bars with logx refused");
	free(str);
	p.logx = 0;
	s[1].x = y2;
	str = dump(&p, &err, &rc);
	tap_contains(rc ? err.msg : "", "plot panel 1, series 2: x[2] = nan: a bar needs a finite x",
		"a bar at x = NaN refused");
	free(str);
	s[1].x = x;
	t[1].at = INFINITY;
	str = dump(&p, &err, &rc);
	tap_contains(rc ? err.msg : "", "plot panel 1: x tic 2 at inf (must be finite)", "a tic at inf refused");
	free(str);
	t[1].at = 10;
	t[0].label = "two\nlines";
	str = dump(&p, &err, &rc);
	tap_ok(rc == -1 && (str == NULL || !str[0]), "a category name with a newline: nothing written");
	tap_contains(err.msg, "control character (0x0a)", "... and why");
	free(str);
	t[0].label = "motor";
	pa[0].stacked = 1;
	s[0].style = s[1].style = EHA_PLOT_LINES;
	str = dump(&p, &err, &rc);
	tap_contains(rc ? err.msg : "", "plot panel 1: stacked, but no series has the style bars",
		"stacked without bars refused");
	free(str);
}

/* a one-panel text plot of a sine, through a real gnuplot */
static int run_txt(const char *out, const char *title, const char *xlabel, const char *legend, eha_err *err)
{
	static double x[50], y[50];
	eha_plot_series s = { legend, x, y, 50, EHA_PLOT_LINES };
	eha_plot_panel pa = { .ylabel = "p [MPa]", .nseries = 1, .series = &s };
	eha_plot p = { title, xlabel, 1, &pa, out, 0, 0, 0 };
	for (int i = 0; i < 50; i++) {
		x[i] = i * 0.02;
		y[i] = sin(6.0 * x[i]);
	}
	return eha_plot_run(&p, NULL, err);
}

static void test_run(void)
{
	char marker[128], bq[128], ctl[128], title[512], xl[512], cmd[512];
	const char *txt;
	eha_err err;
	FILE *gp;
	int rc;

	/* the stream alone: dump mode never starts gnuplot */
	setenv("EHALAB_GNUPLOT", "/nonexistent/gnuplot", 1);
	{
		double x[2] = { 0, 1 };
		eha_plot_series s = { "a", x, x, 2, EHA_PLOT_LINES };
		eha_plot_panel pa = { .ylabel = NULL, .nseries = 1, .series = &s };
		eha_plot p = { "t", NULL, 1, &pa, path_in("never.png"), 0, 0, 0 };
		FILE *f = tmpfile();
		tap_ok(eha_plot_run(&p, f, &err) == 0 && ftell(f) > 0 && !exists(p.output),
			"dump: stream written, gnuplot not started, no file");
		fclose(f);
	}
	rc = run_txt(path_in("nf.png"), "t", NULL, "a", &err);
	tap_ok(rc == -1, "EHALAB_GNUPLOT=/nonexistent/gnuplot fails");
	tap_contains(err.msg, "gnuplot not found: install gnuplot-nox (Debian)", "not-found message");
	tap_ok(!exists(path_in("nf.png")) && count_tmp(dir) == 0, "not found: no output, no temp file");
	unsetenv("EHALAB_GNUPLOT");

	rc = run_txt(path_in("step.txt"), "EHA step response", "t [s]", "x_p it's", &err);
	tap_ok(rc == 0, "dumb run (%s)", rc ? err.msg : "ok");
	txt = slurp(path_in("step.txt"), NULL);
	has(txt, "EHA step response", "text plot has the title");
	has(txt, "x_p it's", "legend literal: _ not enhanced, ' undoubled");
	tap_ok(count_tmp(dir) == 0, "no temp file after the run");

	/* injection: positive control first -- double quotes DO run backquotes */
	snprintf(ctl, sizeof ctl, "/tmp/ehalab_ctl_%ld", (long)getpid());
	snprintf(marker, sizeof marker, "/tmp/ehalab_pwned_%ld", (long)getpid());
	snprintf(bq, sizeof bq, "/tmp/ehalab_pwned_bq_%ld", (long)getpid());
	unlink(ctl);
	unlink(marker);
	unlink(bq);
	snprintf(cmd, sizeof cmd, "gnuplot >/dev/null 2>&1");
	gp = popen(cmd, "w");
	if (gp != NULL) {
		fprintf(gp, "set title \"`touch %s`\"\n", ctl);
		pclose(gp);
	}
	tap_ok(exists(ctl), "control: gnuplot runs backquotes in double quotes (%s created)", ctl);
	unlink(ctl);

	snprintf(title, sizeof title, "x' . system('touch %s') . '", marker);
	snprintf(xl, sizeof xl, "`touch %s` $(touch %s) @x", bq, bq);
	rc = run_txt(path_in("inj.txt"), title, xl, "`touch ${HOME}`", &err);
	tap_ok(rc == 0, "injection plot runs (%s)", rc ? err.msg : "ok");
	tap_ok(!exists(marker), "system() in the title did not run (%s absent)", marker);
	tap_ok(!exists(bq), "backquotes / $() in the xlabel did not run (%s absent)", bq);
	txt = slurp(path_in("inj.txt"), NULL);
	has(txt, "system('touch", "title printed literally");
	has(txt, "`touch /tmp/ehalab_pwned_bq_", "xlabel printed literally");

	/* a real gnuplot error: nothing to plot */
	{
		eha_plot_series s = { "empty", NULL, NULL, 0, EHA_PLOT_LINES };
		eha_plot_panel pa = { .ylabel = NULL, .nseries = 1, .series = &s };
		eha_plot p = { "t", NULL, 1, &pa, path_in("empty.txt"), 0, 0, 0 };
		rc = eha_plot_run(&p, NULL, &err);
		tap_ok(rc == -1, "empty series: real gnuplot fails");
		tap_contains(err.msg, "gnuplot failed (exit status 1): line 1: x range is invalid",
			"its error, not its warning, in the message");
		tap_ok(!exists(p.output) && count_tmp(dir) == 0, "no output, no temp");
	}

	/* a window without a display: a clear error, not silence */
	if (getenv("DISPLAY") == NULL && getenv("WAYLAND_DISPLAY") == NULL) {
		rc = run_txt(NULL, "t", NULL, NULL, &err);
		tap_contains(rc ? err.msg : "", "gnuplot failed (exit status 3): gnuplot has no plot window here",
			"window without DISPLAY: error");
	} else {
		printf("ok %d # SKIP a display is set: would open a window\n", ++tap_count);
	}

	/* a relative "|cmd" output name is a file, not a pipe */
	{
		char cwd[1024];
		if (getcwd(cwd, sizeof cwd) != NULL && chdir(dir) == 0) {
			rc = run_txt("|touch pipe.txt", "t", NULL, NULL, &err);
			tap_ok(rc == 0 && exists("|touch pipe.txt"), "'|touch pipe.txt' written as a file (%s)",
				rc ? err.msg : "ok");
			tap_ok(!exists("pipe.txt") && count_tmp(".") == 0, "no command ran, no temp left");
			if (chdir(cwd) != 0)
				tap_ok(0, "chdir back");
		}
	}
}

static void test_png_svg(void)
{
	static double x[100], y[100];
	eha_plot_series s = { "Q [L/min]", x, y, 100, EHA_PLOT_LINES };
	eha_plot_panel pa[2] = { { .ylabel = "Q", .nseries = 1, .series = &s }, { .ylabel = "p", .nseries = 1, .series = &s } };
	eha_plot p = { "pump", "t [s]", 2, pa, NULL, 400, 300, 0 };
	char terms[4096] = "";
	size_t len;
	const char *data;
	eha_err err;
	FILE *gp;
	int rc;

	for (int i = 0; i < 100; i++) {
		x[i] = i;
		y[i] = i % 7 ? sqrt(i) : NAN;
	}
	gp = popen("gnuplot -e \"set print '-'; print GPVAL_TERMINALS\" 2>/dev/null", "r");
	if (gp != NULL) {
		if (fgets(terms, sizeof terms, gp) == NULL)
			terms[0] = '\0';
		pclose(gp);
	}
	if (!strstr(terms, " png") && !strstr(terms, "pngcairo")) {
		printf("ok %d # SKIP gnuplot has neither pngcairo nor png\n", ++tap_count);
	} else {
		p.output = path_in("pump.png");
		rc = eha_plot_run(&p, NULL, &err);
		data = slurp(p.output, &len);
		tap_ok(rc == 0 && len > 8 && !memcmp(data, "\x89PNG\r\n\x1a\n", 8),
			"PNG run: file starts with the PNG signature (%s, %zu bytes)", rc ? err.msg : "ok", len);
	}
	p.output = path_in("pump.svg");
	rc = eha_plot_run(&p, NULL, &err);
	data = slurp(p.output, &len);
	tap_ok(rc == 0 && strstr(data, "<svg") && strstr(data, "Q [L/min]"), "SVG run (%s)", rc ? err.msg : "ok");
	tap_ok(count_tmp(dir) == 0, "no temp files after PNG/SVG");
}

/*
** A bar chart through a real gnuplot: PNG (signature, and the size asked
** in the IHDR chunk), SVG (one well-formed document with the names in it),
** and a category name built to run a command, which must stay text.
*/
static void test_bars_run(void)
{
	static const double y1[] = { 41.5, 22.0, 9.25 }, y2[] = { 12.0, 30.5, -4.0 };
	char marker[128], hostile[256];
	eha_plot_series s[] = { { "FPVS losses", NULL, y1, 3, EHA_PLOT_BARS },
	                        { "VPFS losses", NULL, y2, 3, EHA_PLOT_BARS } };
	static const double at[] = { 1, 2, 3 };
	eha_plot_xtic t[3] = { { 1, "motor" }, { 2, "pump & valves <hydraulic>" }, { 3, NULL } };
	eha_plot_panel pa = { .ylabel = "energy [J]", .nseries = 2, .series = s, .nxtics = 3, .xtics = t, .stacked = 0 };
	eha_plot p = { "loss shares", NULL, 1, &pa, NULL, 640, 480, 0 };
	const unsigned char *u;
	const char *data;
	size_t len;
	eha_err err;
	int rc;

	s[0].x = s[1].x = at;
	snprintf(marker, sizeof marker, "/tmp/ehalab_bar_pwned_%ld", (long)getpid());
	unlink(marker);
	snprintf(hostile, sizeof hostile, "a'; system('touch %s'); '", marker);
	t[2].label = hostile;

	p.output = path_in("bars.png");
	rc = eha_plot_run(&p, NULL, &err);
	data = slurp(p.output, &len);
	u = (const unsigned char *)data;
	tap_ok(rc == 0 && len > 1000 && !memcmp(data, "\x89PNG\r\n\x1a\n", 8),
		"bar PNG: the PNG signature (%s, %zu bytes)", rc ? err.msg : "ok", len);
	tap_ok(len > 24 && !memcmp(data + 12, "IHDR", 4) &&
		((u[16] << 24) | (u[17] << 16) | (u[18] << 8) | u[19]) == 640 &&
		((u[20] << 24) | (u[21] << 16) | (u[22] << 8) | u[23]) == 480, "bar PNG: 640 x 480 as asked");

	p.output = path_in("bars.svg");
	pa.stacked = 1;
	rc = eha_plot_run(&p, NULL, &err);
	data = slurp(p.output, &len);
	{
		const char *end = data + len;
		int open_g = 0, close_g = 0;
		while (end > data && (end[-1] == '\n' || end[-1] == ' '))
			end--;
		for (const char *q = data; (q = strstr(q, "<g")) != NULL; q += 2)
			open_g += q[2] == ' ' || q[2] == '>';
		for (const char *q = data; (q = strstr(q, "</g>")) != NULL; q += 4)
			close_g++;
		tap_ok(rc == 0 && !strncmp(data, "<?xml", 5) && strstr(data, "<svg") &&
			end - data > 6 && !strncmp(end - 6, "</svg>", 6) && open_g > 0 && open_g == close_g,
			"stacked bar SVG: an XML document ending in </svg>, <g> balanced (%d/%d; %s)",
			open_g, close_g, rc ? err.msg : "ok");
		tap_ok(strstr(data, "width=\"640\"") && strstr(data, "height=\"480\""), "bar SVG: 640 x 480");
	}
	has(data, ">motor<", "SVG has the category 'motor'");
	has(data, "pump &amp; valves &lt;hydraulic", "SVG has the category with & and < escaped as XML");
	has(data, "FPVS losses", "SVG has the legend");
	has(data, "system(", "the hostile category is drawn as text");
	tap_ok(!exists(marker), "the hostile category ran nothing (%s absent)", marker);
	tap_ok(strstr(data, "<path") != NULL && count_tmp(dir) == 0, "boxes drawn; no temporary file left");

	/* the text terminal (which cannot slant text: short names): the names under the bars */
	t[2].label = "valve";
	p.output = path_in("bars.txt");
	rc = eha_plot_run(&p, NULL, &err);
	data = slurp(p.output, &len);
	tap_ok(rc == 0 && strstr(data, "motor") && strstr(data, "valve") && strstr(data, "loss shares") &&
		strstr(data, "######"), "bar chart on the dumb terminal: names, title, boxes (%s)",
		rc ? err.msg : "ok");
}

/* fake gnuplots: how failures are reported, and that no output is left */
static void test_fail(void)
{
	static double x[200000];
	eha_plot_series s = { "a", x, x, 200000, EHA_PLOT_LINES };
	eha_plot_panel pa = { .ylabel = NULL, .nseries = 1, .series = &s };
	eha_plot p = { "t", NULL, 1, &pa, NULL, 0, 0, 0 };
	char *stub = path_in("stub.sh");
	eha_err err;
	int saved, fd, rc;
	size_t len;

	write_file(stub, "#!/bin/sh\ncat >/dev/null\necho 'gnuplot> set foo' >&2\necho '         ^' >&2\n"
		"echo '         line 0: warning: first' >&2\necho '         line 0: boom happened' >&2\nexit 1\n", 0755);
	setenv("EHALAB_GNUPLOT", stub, 1);
	p.output = path_in("fail.txt");
	fflush(stderr);
	saved = dup(2);
	fd = open(path_in("stderr.log"), O_WRONLY | O_CREAT | O_TRUNC, 0644);
	dup2(fd, 2);
	close(fd);
	rc = eha_plot_run(&p, NULL, &err);
	fflush(stderr);
	dup2(saved, 2);
	close(saved);
	tap_ok(rc == -1, "gnuplot exit 1: error");
	tap_contains(err.msg, "gnuplot failed (exit status 1): line 0: boom happened", "its error line in the message");
	slurp(path_in("stderr.log"), &len);
	tap_ok(len == 0, "gnuplot's stderr did not reach ours (%zu bytes)", len);
	tap_ok(!exists(p.output) && count_tmp(dir) == 0, "failed run: no output, no temp");

	write_file(stub, "#!/bin/sh\nexit 0\n", 0755);
	rc = eha_plot_run(&p, NULL, &err);
	tap_ok(rc == -1, "gnuplot that stops reading (200000 points, SIGPIPE survived)");
	tap_ok(strstr(err.msg, "stopped reading") || strstr(err.msg, "wrote nothing"), "message: %s", err.msg);
	tap_ok(!exists(p.output) && count_tmp(dir) == 0, "no output, no temp");

	write_file(stub, "#!/bin/sh\ncat >/dev/null\n", 0755);
	rc = eha_plot_run(&p, NULL, &err);
	tap_contains(rc ? err.msg : "", "gnuplot wrote nothing to", "exit 0 but empty output is an error");
	tap_ok(!exists(p.output) && count_tmp(dir) == 0, "no output, no temp");
	unsetenv("EHALAB_GNUPLOT");
}

static void test_csv(void)
{
	const char *names[3] = { "t [s]", "x, m", "say \"hi\"" };
	const double data[6] = { 0, 0.1, NAN, 1, 1e300, -2.5 };
	const double c0[2] = { 0, 1 }, c1[2] = { 0.1, 1e300 }, c2[2] = { NAN, -2.5 };
	const double *cols[3] = { c0, c1, c2 };
	const char *want = "t [s],\"x, m\",\"say \"\"hi\"\"\"\n"
		"0,0.10000000000000001,nan\n"
		"1,1.0000000000000001e+300,-2.5\n";
	char *bad = path_in("nope/x.csv");
	eha_err err;
	char *buf = NULL;
	size_t len = 0;
	FILE *f;

	tap_ok(eha_csv_write(path_in("a.csv"), 3, names, data, 2, &err) == 0, "CSV row-major written");
	tap_ok(!strcmp(slurp(path_in("a.csv"), NULL), want), "CSV content exact (2 rows x 3 columns)");
	{	/* %.17g round-trips */
		const char *t = slurp(path_in("a.csv"), NULL), *l2 = strchr(t, '\n') + 1;
		char *end;
		tap_near(strtod(strchr(l2, ',') + 1, &end), 0.1, 0.0, "0.1 reads back exactly");
		tap_rel(strtod(strchr(strchr(l2, '\n') + 1, ',') + 1, &end), 1e300, 0.0, "1e300 reads back exactly");
	}
	tap_ok(eha_csv_write_cols(path_in("b.csv"), 3, names, cols, 2, &err) == 0 &&
		!strcmp(slurp(path_in("b.csv"), NULL), want), "CSV by columns: same content");
	tap_ok(eha_csv_write(bad, 3, names, data, 2, &err) == -1, "CSV into a missing folder fails");
	tap_contains(err.msg, bad, "message names the path");
	tap_contains(err.msg, "No such file or directory", "message has strerror");
	tap_ok(count_tmp(dir) == 0, "no .tmp. files after CSV success and failure");
	tap_ok(eha_csv_write(path_in("c.csv"), 0, names, data, 2, &err) == -1 && !exists(path_in("c.csv")),
		"0 columns refused, nothing written");

	f = open_memstream(&buf, &len);
	eha_json_string(f, "a\"b\\c\n\x01 \xc3\xa9");
	fputc(' ', f);
	eha_json_string(f, NULL);
	fclose(f);
	tap_ok(!strcmp(buf, "\"a\\\"b\\\\c\\u000a\\u0001 \xc3\xa9\" null"), "JSON string escaping: %s", buf);
	free(buf);
}

static void test_outfile(void)
{
	eha_outfile o;
	eha_err err;
	char tmp[4200];
	char *fin = path_in("report.txt");

	tap_ok(eha_outfile_open(&o, fin, &err) == 0 && o.fp != NULL, "outfile open");
	/* o.tmp is relative to the file's folder (renameat in one open folder) */
	snprintf(tmp, sizeof tmp, "%s/%s", dir, o.tmp);
	tap_ok(strstr(o.tmp, "report.txt.tmp.") != NULL && strchr(o.tmp, '/') == NULL && exists(tmp),
		"temp exists beside the file: %s", tmp);
	fputs("draft\n", o.fp);
	eha_outfile_abort(&o);
	tap_ok(!exists(tmp) && !exists(fin), "abort removes the temp, no final file");
	eha_outfile_abort(&o);
	tap_ok(o.fp == NULL && o.tmp[0] == '\0', "abort twice is safe");

	write_file(fin, "old\n", 0644);
	tap_ok(eha_outfile_open(&o, fin, &err) == 0, "open over an existing file");
	fputs("new\n", o.fp);
	fflush(o.fp);
	tap_ok(!strcmp(slurp(fin, NULL), "old\n"), "old content intact until commit");
	tap_ok(eha_outfile_commit(&o, &err) == 0, "commit");
	tap_ok(!strcmp(slurp(fin, NULL), "new\n"), "commit replaced the file");
	eha_outfile_abort(&o);
	tap_ok(exists(fin) && count_tmp(dir) == 0, "abort after commit keeps the file; no temp left");
	tap_ok(eha_outfile_commit(&o, &err) == -1, "commit twice is an error");

	tap_ok(eha_outfile_open(&o, path_in("no/such/dir/r.txt"), &err) == -1, "open in a missing folder fails");
	tap_contains(err.msg, "no/such/dir/r.txt", "message names the path");
	tap_ok(eha_mkdir_p(path_in("no/such/dir/"), &err) == 0 && eha_mkdir_p(path_in("no/such/dir"), &err) == 0,
		"mkdir -p creates parents, and again is fine");
	tap_ok(eha_outfile_open(&o, path_in("no/such/dir/r.txt"), &err) == 0 &&
		eha_outfile_commit(&o, &err) == 0 && exists(path_in("no/such/dir/r.txt")), "then the file can be written");
	tap_ok(eha_mkdir_p(path_in("report.txt/sub"), &err) == -1, "mkdir -p through a file fails");
	tap_contains(err.msg, "is not a folder", "not-a-folder message");

	/* confined: walked from the folder's descriptor, links refused, folders made */
	char root[200], outside[200], link[260], p[300];
	snprintf(root, sizeof root, "%s/conf", dir);
	snprintf(outside, sizeof outside, "%s/elsewhere", dir);
	snprintf(link, sizeof link, "%s/link", root);
	tap_ok(eha_mkdir_p(root, &err) == 0 && eha_mkdir_p(outside, &err) == 0 && symlink(outside, link) == 0,
		"confinement fixture: conf/link -> elsewhere");
	tap_ok(eha_outfile_confine(root, &err) == 0 && eha_outfile_root() && !strcmp(eha_outfile_root(), root),
		"eha_outfile_confine opens the folder");
	snprintf(p, sizeof p, "%s/link/x.txt", root);
	tap_ok(eha_outfile_open(&o, p, &err) == -1, "confined: a link as a folder component is refused");
	tap_contains(err.msg, "'link' is a symbolic link", "... the message names the link");
	snprintf(p, sizeof p, "%s/x.txt", outside);
	tap_ok(!exists(p), "... nothing written through it");
	snprintf(p, sizeof p, "%s/a/b/c.txt", root);
	tap_ok(eha_outfile_open(&o, p, &err) == 0 && eha_outfile_commit(&o, &err) == 0 && exists(p),
		"confined: missing folders are made by the walk");
	snprintf(p, sizeof p, "%s/a\nb.txt", root);
	tap_ok(eha_outfile_open(&o, p, &err) == -1, "a newline in a name is refused");
	tap_contains(err.msg, "control character", "... as a control character");
	tap_ok(eha_outfile_open(&o, path_in("free.txt"), &err) == 0 && eha_outfile_commit(&o, &err) == 0,
		"a path outside the confinement folder goes by name (a user's --junit)");
	tap_ok(eha_outfile_confine(NULL, &err) == 0 && eha_outfile_root() == NULL, "confinement lifted");
}

int main(void)
{
	strcpy(dir, "/tmp/ehalab_plot_XXXXXX");
	if (mkdtemp(dir) == NULL) {
		tap_ok(0, "mkdtemp");
		return tap_done();
	}
	test_quote();
	test_stream();
	test_bars();
	test_outfile();
	test_csv();
	test_run();
	test_png_svg();
	test_bars_run();
	test_fail();
	rm_rf(dir);
	return tap_done();
}
