/*
** gnuplot.c -- building the gnuplot command stream and running gnuplot.
** The stream is made in memory first: a plot that cannot be expressed
** safely fails before gnuplot starts, and nothing half-written reaches it.
*/
#include "plot/gnuplot.h"

#include <errno.h>
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "plot/outfile.h"

/* room for a quoted output path (eha_outfile.tmp, every char a ') */
#define GP_QUOTE_MAX (2 * 4200 + 8)

int eha_gp_quote(const char *s, char *out, size_t n, eha_err *err)
{
	size_t i, j = 0;

	if (n > 0)
		out[0] = '\0';
	if (s == NULL)
		s = "";
	for (i = 0; s[i]; i++) {
		unsigned char ch = (unsigned char)s[i];
		if (ch < 0x20 || ch == 0x7f)
			return eha_err_set(err, "plot text \"%.*s\" contains a control character "
				"(0x%02x): newline, tab and other control characters are not "
				"allowed in titles, labels and file names",
				(int)(i < 60 ? i : 60), s, ch);
	}
	if (n < 3)
		goto too_long;
	out[j++] = '\'';
	for (i = 0; s[i]; i++) {
		if (j + (s[i] == '\'' ? 2 : 1) + 2 > n)
			goto too_long;
		if (s[i] == '\'')
			out[j++] = '\'';
		out[j++] = s[i];
	}
	out[j++] = '\'';
	out[j] = '\0';
	return 0;
too_long:
	if (n > 0)
		out[0] = '\0';
	return eha_err_set(err, "plot text \"%.60s%s\" is too long (%zu bytes, quoted text must fit in %zu)",
		s, strlen(s) > 60 ? "..." : "", strlen(s), n);
}

/* fputs the quoted s: the only way text enters the stream */
static int gp_text(FILE *f, const char *s, eha_err *err)
{
	char q[GP_QUOTE_MAX];

	if (eha_gp_quote(s, q, sizeof q, err) != 0)
		return -1;
	fputs(q, f);
	return 0;
}

/* "set xlabel '...' noenhanced", or "unset xlabel" for NULL */
static int gp_set_text(FILE *f, const char *what, const char *s, eha_err *err)
{
	if (s == NULL) {
		fprintf(f, "unset %s\n", what);
		return 0;
	}
	fprintf(f, "set %s ", what);
	if (gp_text(f, s, err) != 0)
		return -1;
	fputs(" noenhanced\n", f);
	return 0;
}

static void gp_number(FILE *f, double v)
{
	if (isfinite(v))
		fprintf(f, "%.17g", v);
	else
		fputs("NaN", f);	/* gnuplot skips it and breaks the line there */
}

static int has_ext(const char *path, const char *ext)
{
	size_t lp = strlen(path), le = strlen(ext);
	return lp > le && strcasecmp(path + lp - le, ext) == 0;
}

/*
** Terminal and output.  The file name gets "./" when it is relative:
** gnuplot opens a pipe for a name starting with '|' and expands a leading
** '~', and neither may happen to a file we named.  out "" (a real run): no
** file name at all, gnuplot writes to its standard output.
*/
static int gp_terminal(FILE *f, const eha_plot *p, const char *out, eha_err *err)
{
	const char *kind = p->output ? p->output : out;
	char path[4200 + 3];
	int w = p->width > 0 ? p->width : 900;
	int h = p->height > 0 ? p->height : 600 * p->npanels;

	if (kind == NULL) {
		/* a window: gnuplot-nox or no DISPLAY leaves "unknown", which
		** would silently plot nothing */
		fputs("if (GPVAL_TERM eq 'unknown') { print 'gnuplot has no plot window here "
			"(no DISPLAY, or gnuplot-nox): name an output file (.png, .svg or .txt)'; "
			"exit status 3 }\n", f);
		return 0;
	}
	if (has_ext(kind, ".png"))
		fprintf(f, "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) "
			"{ set terminal pngcairo size %d,%d } else { set terminal png size %d,%d }\n",
			w, h, w, h);
	else if (has_ext(kind, ".svg"))
		fprintf(f, "set terminal svg size %d,%d\n", w, h);
	else if (has_ext(kind, ".txt"))
		fprintf(f, "set terminal dumb size 100,%d\n", 40 * p->npanels);
	else
		return eha_err_set(err, "plot output '%s': unknown file type (use .png, .svg or .txt)", kind);
	if (out[0] == '\0') {
		/* eha_plot_run: the output is gnuplot's stdout, the temporary file */
		fputs("set output\n", f);
		return 0;
	}
	if (strlen(out) >= sizeof path - 2)
		return eha_err_set(err, "plot output '%.200s...': path too long", out);
	snprintf(path, sizeof path, "%s%s", out[0] == '/' ? "" : "./", out);
	fputs("set output ", f);
	if (gp_text(f, path, err) != 0)
		return -1;
	fputc('\n', f);
	return 0;
}

static int gp_check(const eha_plot *p, eha_err *err)
{
	int i, k;

	if (p == NULL || p->npanels < 1 || p->panels == NULL)
		return eha_err_set(err, "plot: no panels");
	if (p->width < 0 || p->height < 0)
		return eha_err_set(err, "plot: size %dx%d (need >= 0; 0 = default)", p->width, p->height);
	for (i = 0; i < p->npanels; i++) {
		const eha_plot_panel *pa = &p->panels[i];
		int bars = 0;
		if (pa->nseries < 1 || pa->series == NULL)
			return eha_err_set(err, "plot panel %d: no series", i + 1);
		for (k = 0; k < pa->nseries; k++) {
			const eha_plot_series *s = &pa->series[k];
			if (s->n < 0 || (s->n > 0 && (s->x == NULL || s->y == NULL)))
				return eha_err_set(err, "plot panel %d, series %d: %d points, x or y missing",
					i + 1, k + 1, s->n);
			if (s->style < EHA_PLOT_LINES || s->style > EHA_PLOT_BARS)
				return eha_err_set(err, "plot panel %d, series %d: style %d (accepted: %d lines, "
				                   "%d points, %d bars)", i + 1, k + 1, s->style,
				                   EHA_PLOT_LINES, EHA_PLOT_POINTS, EHA_PLOT_BARS);
			if (s->style == EHA_PLOT_BARS) {
				bars = 1;
				/* a box from 0 has no place on a log axis, where 0 is -infinity */
				if (p->logx)
					return eha_err_set(err, "plot panel %d, series %d: bars on a logarithmic x axis "
					                   "(bars need a linear x axis: no logx)", i + 1, k + 1);
				for (int j = 0; j < s->n; j++)
					if (!isfinite(s->x[j]))
						return eha_err_set(err, "plot panel %d, series %d: x[%d] = %g: "
						                   "a bar needs a finite x", i + 1, k + 1, j + 1, s->x[j]);
			}
			for (int j = 0; p->logx && j < s->n; j++)
				if (!(s->x[j] > 0.0))
					return eha_err_set(err, "plot panel %d, series %d: x[%d] = %g on a logarithmic axis "
					                   "(must be > 0)", i + 1, k + 1, j + 1, s->x[j]);
		}
		if (pa->stacked && !bars)
			return eha_err_set(err, "plot panel %d: stacked, but no series has the style bars", i + 1);
		if (pa->nxtics < 0 || (pa->nxtics > 0 && pa->xtics == NULL))
			return eha_err_set(err, "plot panel %d: %d x tics, list missing", i + 1, pa->nxtics);
		for (k = 0; k < pa->nxtics; k++) {
			double at = pa->xtics[k].at;
			if (!isfinite(at) || (p->logx && !(at > 0.0)))
				return eha_err_set(err, "plot panel %d: x tic %d at %g (must be finite%s)",
				                   i + 1, k + 1, at, p->logx ? " and > 0 on a logarithmic axis" : "");
		}
	}
	return 0;
}

/*
** Bar geometry of one panel.  The boxes are written as their corners
** (boxxyerror: x y xlow xhigh ylow yhigh), computed here rather than by
** gnuplot's histogram styles, so that side by side, stacked, numeric or
** named x and negative values are all one plain style.
*/
typedef struct gp_bars {
	int nbars, kbar;		/* bar series in the panel; the next one's index */
	double gap;			/* smallest gap between distinct bar x (1 with one) */
	double lo, hi;			/* x extent to show (bar centres +- gap/2, tics, lines) */
	double ymin, ymax;		/* box extent (0 included) */
	size_t nx;			/* distinct bar x, sorted, with the stacked sums */
	double *xs, *pos, *neg;
} gp_bars;

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

static void bars_free(gp_bars *b)
{
	free(b->xs);
	free(b->pos);
	free(b->neg);
	b->xs = b->pos = b->neg = NULL;
}

static int bars_init(const eha_plot_panel *pa, gp_bars *b, eha_err *err)
{
	size_t total = 0, n = 0;
	int k, j;

	memset(b, 0, sizeof *b);
	b->lo = INFINITY;
	b->hi = -INFINITY;
	b->gap = 1.0;
	for (k = 0; k < pa->nseries; k++)
		if (pa->series[k].style == EHA_PLOT_BARS) {
			b->nbars++;
			total += (size_t)pa->series[k].n;
		}
	if (b->nbars == 0 || total == 0)
		return 0;
	b->xs = malloc(total * sizeof *b->xs);
	if (b->xs == NULL)
		return eha_err_set(err, "plot: out of memory for %zu bars", total);
	for (k = 0; k < pa->nseries; k++)
		for (j = 0; pa->series[k].style == EHA_PLOT_BARS && j < pa->series[k].n; j++)
			b->xs[n++] = pa->series[k].x[j];
	qsort(b->xs, n, sizeof *b->xs, cmp_double);
	b->nx = 0;
	for (size_t i = 0; i < n; i++)
		if (b->nx == 0 || b->xs[i] != b->xs[b->nx - 1])
			b->xs[b->nx++] = b->xs[i];
	for (size_t i = 1; i < b->nx; i++)
		if (i == 1 || b->xs[i] - b->xs[i - 1] < b->gap)
			b->gap = b->xs[i] - b->xs[i - 1];
	b->pos = calloc(b->nx, sizeof *b->pos);
	b->neg = calloc(b->nx, sizeof *b->neg);
	if (b->pos == NULL || b->neg == NULL) {
		bars_free(b);
		return eha_err_set(err, "plot: out of memory for %zu bars", total);
	}
	b->lo = b->xs[0] - 0.5 * b->gap;
	b->hi = b->xs[b->nx - 1] + 0.5 * b->gap;
	return 0;
}

/* one bar series as a datablock of box corners; NaN y: a row gnuplot skips */
static void bars_block(FILE *f, const eha_plot_series *s, int stacked, gp_bars *b)
{
	double w = stacked ? 0.6 * b->gap : 0.8 * b->gap / b->nbars;
	double shift = stacked ? 0.0 : (b->kbar - 0.5 * (b->nbars - 1)) * w;

	b->kbar++;
	for (int j = 0; j < s->n; j++) {
		double c = s->x[j] + shift, y = s->y[j], y0 = 0.0, y1 = y;
		if (stacked && isfinite(y)) {
			double *xs = bsearch(&s->x[j], b->xs, b->nx, sizeof *b->xs, cmp_double);
			double *sum = y >= 0.0 ? &b->pos[xs - b->xs] : &b->neg[xs - b->xs];
			y0 = *sum;
			y1 = *sum += y;
		}
		if (isfinite(y)) {
			b->ymin = fmin(b->ymin, fmin(y0, y1));
			b->ymax = fmax(b->ymax, fmax(y0, y1));
		} else {
			y0 = y1 = NAN;
		}
		gp_number(f, c);
		fputc(' ', f);
		gp_number(f, y1);
		fputc(' ', f);
		gp_number(f, c - 0.5 * w);
		fputc(' ', f);
		gp_number(f, c + 0.5 * w);
		fputc(' ', f);
		gp_number(f, fmin(y0, y1));
		fputc(' ', f);
		gp_number(f, fmax(y0, y1));
		fputc('\n', f);
	}
}

/* "set xtics ('motor' 1, 'pump' 2) noenhanced": every label quoted */
static int gp_xtics(FILE *f, const eha_plot_panel *pa, eha_err *err)
{
	size_t chars = 0;

	fputs("set xtics (", f);
	for (int k = 0; k < pa->nxtics; k++) {
		const char *l = pa->xtics[k].label;
		if (k)
			fputs(", ", f);
		if (gp_text(f, l, err) != 0)
			return -1;
		fputc(' ', f);
		gp_number(f, pa->xtics[k].at);
		chars += (l ? strlen(l) : 0) + 2;
	}
	/* long names would run into each other: slant them */
	fprintf(f, ")%s noenhanced\n", chars > 70 ? " rotate by 30 right" : "");
	return 0;
}

/*
** The stream: encoding, terminal, data as $EHA_n datablocks (numbers only),
** then the panels.  Numbers are printed in the C locale: a curses front end
** calls setlocale(LC_ALL, ""), and "0,5" would be two columns to gnuplot.
** A bar panel changes the x tics, the x range, the offsets and the grid;
** in a multiplot those settings would carry over to the next panel, so
** they are put back after it.
*/
static int gp_stream(FILE *f, const eha_plot *p, const char *out, eha_err *err)
{
	int i, k, j, block = 0, anybars = 0, rc = -1;
	gp_bars *bars;

	if (gp_check(p, err) != 0)
		return -1;
	fputs("set encoding utf8\n", f);
	if (gp_terminal(f, p, out, err) != 0)
		return -1;
	fputs("set termoption noenhanced\n", f);
	bars = calloc((size_t)p->npanels, sizeof *bars);
	if (bars == NULL)
		return eha_err_set(err, "plot: out of memory");
	for (i = 0; i < p->npanels; i++) {
		const eha_plot_panel *pa = &p->panels[i];
		if (bars_init(pa, &bars[i], err) != 0)
			goto done;
		anybars |= bars[i].nbars > 0;
		for (k = 0; k < pa->nseries; k++) {
			const eha_plot_series *s = &pa->series[k];
			fprintf(f, "$EHA_%d << EOD\n", ++block);
			if (s->style == EHA_PLOT_BARS) {
				bars_block(f, s, pa->stacked, &bars[i]);
			} else {
				for (j = 0; j < s->n; j++) {
					gp_number(f, s->x[j]);
					fputc(' ', f);
					gp_number(f, s->y[j]);
					fputc('\n', f);
					if (bars[i].nbars > 0 && s->style != EHA_PLOT_BARS && isfinite(s->x[j])) {
						bars[i].lo = fmin(bars[i].lo, s->x[j]);
						bars[i].hi = fmax(bars[i].hi, s->x[j]);
					}
				}
			}
			fputs("EOD\n", f);
		}
		for (k = 0; bars[i].nbars > 0 && k < pa->nxtics; k++) {
			bars[i].lo = fmin(bars[i].lo, pa->xtics[k].at - 0.5 * bars[i].gap);
			bars[i].hi = fmax(bars[i].hi, pa->xtics[k].at + 0.5 * bars[i].gap);
		}
		bars_free(&bars[i]);
	}
	fputs("set grid\n", f);
	if (anybars)
		fputs("set style fill solid 0.8 border -1\n", f);
	if (p->logx)
		fputs("set logscale x\nset grid mxtics\n", f);
	if (p->npanels > 1) {
		fprintf(f, "set multiplot layout %d,1", p->npanels);
		if (p->title != NULL) {
			fputs(" title ", f);
			if (gp_text(f, p->title, err) != 0)
				goto done;
			fputs(" noenhanced", f);
		}
		fputc('\n', f);
	} else if (gp_set_text(f, "title", p->title, err) != 0) {
		goto done;
	}
	block = 0;
	for (i = 0; i < p->npanels; i++) {
		const eha_plot_panel *pa = &p->panels[i];
		const gp_bars *b = &bars[i];
		int last = i == p->npanels - 1;
		/* stacked panels share x: label only the bottom one, unless a
		   panel has its own x axis */
		const char *xl = pa->xlabel ? pa->xlabel : last ? p->xlabel : NULL;
		if (gp_set_text(f, "xlabel", xl, err) != 0 ||
		    gp_set_text(f, "ylabel", pa->ylabel, err) != 0)
			goto done;
		if (pa->nxtics > 0 && gp_xtics(f, pa, err) != 0)
			goto done;
		if (b->nbars > 0) {
			/* the range centres the outer bars; the offsets keep the
			   tallest box off the frame (and the legend) */
			fputs("set grid noxtics\nset xrange [", f);
			gp_number(f, b->lo < b->hi ? b->lo : -0.5);
			fputc(':', f);
			gp_number(f, b->lo < b->hi ? b->hi : 0.5);
			fprintf(f, "]\nset offsets 0, 0, %s, %s\n", b->ymax > 0.0 ? "graph 0.1" : "0",
			        b->ymin < 0.0 ? "graph 0.1" : "0");
			if (b->ymin < 0.0)
				fputs("set xzeroaxis lt -1\n", f);
		}
		fputs("plot ", f);
		for (k = 0; k < pa->nseries; k++) {
			static const char *const with[] = {
				"using 1:2 with lines",
				"using 1:2 with linespoints pointtype 7 pointsize 0.6",
				"using 1:2:3:4:5:6 with boxxyerror",
			};
			fprintf(f, "%s$EHA_%d %s ", k ? ", " : "", ++block, with[pa->series[k].style]);
			if (pa->series[k].label == NULL) {
				fputs("notitle", f);
				continue;
			}
			fputs("title ", f);
			if (gp_text(f, pa->series[k].label, err) != 0)
				goto done;
			fputs(" noenhanced", f);
		}
		fputc('\n', f);
		if (!last && pa->nxtics > 0)
			fputs("set xtics autofreq norotate autojustify\n", f);
		if (!last && b->nbars > 0)
			fprintf(f, "set grid xtics\nset autoscale x\nset offsets 0, 0, 0, 0\n%s",
			        b->ymin < 0.0 ? "unset xzeroaxis\n" : "");
	}
	if (p->npanels > 1)
		fputs("unset multiplot\n", f);
	fputs("unset output\n", f);
	rc = 0;
done:
	for (i = 0; i < p->npanels; i++)
		bars_free(&bars[i]);
	free(bars);
	return rc;
}

/* the whole stream in a malloc'ed buffer (*buf, *len); nothing on error */
static int gp_build(const eha_plot *p, const char *out, char **buf, size_t *len, eha_err *err)
{
	locale_t cloc, old;
	FILE *f;
	int rc;

	*buf = NULL;
	*len = 0;
	cloc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
	if (cloc == (locale_t)0)
		return eha_err_set(err, "plot: %s", strerror(errno));
	f = open_memstream(buf, len);
	if (f == NULL) {
		freelocale(cloc);
		return eha_err_set(err, "plot: %s", strerror(errno));
	}
	old = uselocale(cloc);
	rc = gp_stream(f, p, out, err);
	uselocale(old);
	freelocale(cloc);
	if (ferror(f) && rc == 0)
		rc = eha_err_set(err, "plot: out of memory building the gnuplot commands");
	if (fclose(f) != 0 && rc == 0)
		rc = eha_err_set(err, "plot: out of memory building the gnuplot commands");
	if (rc != 0) {
		free(*buf);
		*buf = NULL;
		*len = 0;
	}
	return rc;
}

int eha_plot_write(FILE *f, const eha_plot *p, const char *output_path, eha_err *err)
{
	char *buf;
	size_t len;
	int rc = 0;

	if (gp_build(p, output_path ? output_path : (p ? p->output : NULL), &buf, &len, err) != 0)
		return -1;
	if (fwrite(buf, 1, len, f) != len || fflush(f) != 0)
		rc = eha_err_set(err, "plot: cannot write the gnuplot commands: %s", strerror(errno));
	free(buf);
	return rc;
}

/*
** The most useful line of what gnuplot said on stderr: it echoes the failing
** command ("gnuplot> ...") and a caret line before "line 0: message", and
** may warn first.  Prefer a "line N:" message that is not a warning, else
** the first other non-blank line.  Control characters become spaces.
*/
static void gp_first_line(const char *cap, char *out, size_t n)
{
	const char *s, *e, *pick = NULL, *pick_end = NULL;
	size_t len;

	out[0] = '\0';
	for (s = cap; *s; s = *e ? e + 1 : e) {
		e = strchr(s, '\n');
		if (e == NULL)
			e = s + strlen(s);
		while (s < e && (*s == ' ' || *s == '\t' || *s == '\r'))
			s++;
		if (s == e || strncmp(s, "gnuplot>", 8) == 0 || strspn(s, "^ \t\r") == (size_t)(e - s))
			continue;
		if (pick == NULL || (strncmp(s, "line ", 5) == 0 && !strstr(s, "warning:"))) {
			pick = s;
			pick_end = e;
			if (strncmp(s, "line ", 5) == 0 && !strstr(s, "warning:"))
				break;
		}
	}
	if (pick == NULL)
		return;
	len = (size_t)(pick_end - pick);
	if (len > n - 1)
		len = n - 1;
	for (size_t i = 0; i < len; i++)
		out[i] = (unsigned char)pick[i] < 0x20 ? ' ' : pick[i];
	out[len] = '\0';
	while (len > 0 && out[len - 1] == ' ')
		out[--len] = '\0';
}

/* a pipe whose ends vanish at exec: only the dup2'ed copies reach gnuplot */
static int cloexec_pipe(int fd[2])
{
	if (pipe(fd) != 0)
		return -1;
	fcntl(fd[0], F_SETFD, FD_CLOEXEC);
	fcntl(fd[1], F_SETFD, FD_CLOEXEC);
	return 0;
}

/* child side: put from at to (clearing close-on-exec if already there) */
static void child_fd(int from, int to)
{
	if (from == to)
		fcntl(to, F_SETFD, 0);
	else
		dup2(from, to);
}

/*
** After fork only async-signal-safe calls.  An exec failure is reported
** through a close-on-exec pipe as the errno, so "not found" is told apart
** from gnuplot exiting with 127.
*/
static void gp_child(const char *prog, int persist, int in, int errw, int exw, int outfd)
{
	char *argv[3] = { (char *)prog, persist ? "-persist" : NULL, NULL };
	struct sigaction sa;
	int e;

	/* its own process group: a timeout kills gnuplot and whatever it started */
	setpgid(0, 0);
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = SIG_DFL;
	sigaction(SIGPIPE, &sa, NULL);
	child_fd(in, 0);
	child_fd(errw, 2);
	if (outfd >= 0)
		child_fd(outfd, 1);
	execvp(prog, argv);
	e = errno;
	if (write(exw, &e, sizeof e) < 0)
		e = 0;
	_exit(127);
}

/* read what the non-blocking fd has into cap (first capn-1 bytes kept) */
static int gp_drain(int fd, char *cap, size_t capn, size_t *used)
{
	char tmp[1024];
	ssize_t got;

	while ((got = read(fd, tmp, sizeof tmp)) > 0 || (got < 0 && errno == EINTR)) {
		size_t c = got < 0 ? 0 : (size_t)got;
		if (c > capn - 1 - *used)
			c = capn - 1 - *used;	/* keep the start, discard the rest */
		memcpy(cap + *used, tmp, c);
		*used += c;
	}
	return (got == 0 || errno != EAGAIN) ? -1 : 0;	/* -1: EOF or error */
}

/* the gnuplot being talked to (its process group), for eha_plot_kill_running */
static volatile sig_atomic_t gp_running;

void eha_plot_kill_running(void)
{
	pid_t pid = (pid_t)gp_running;
	if (pid > 0)
		kill(-pid, SIGKILL);
}

static double gp_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/*
** Feed buf to gnuplot's stdin while draining its stderr into cap, so that a
** chatty gnuplot cannot block us on a full pipe (nor we it).  Once the
** stream is sent, stderr is read until EOF -- or until gnuplot itself has
** exited, because a -persist window process keeps stderr open for as long as
** the window stays up.  Every wait is at most 100 ms, so the deadline and
** should_stop are seen however gnuplot behaves; past either, its process
** group is killed (*stopped: 1 deadline, 2 should_stop).  Returns bytes
** sent; *status is gnuplot's.
*/
static size_t gp_talk(pid_t pid, int in, int errfd, const char *buf, size_t len,
	char *cap, size_t capn, int *status, double deadline, const eha_plot_limits *lim, int *stopped)
{
	size_t off = 0, used = 0;
	int reaped = 0;

	*stopped = 0;
	fcntl(in, F_SETFL, fcntl(in, F_GETFL) | O_NONBLOCK);
	fcntl(errfd, F_SETFL, fcntl(errfd, F_GETFL) | O_NONBLOCK);
	while (!reaped) {
		struct pollfd pf[2];
		int np = 0, ii = -1, ie = -1, r, ms;
		double left = deadline - gp_now();

		if (left <= 0.0) {
			*stopped = 1;
			break;
		}
		if (lim != NULL && lim->should_stop != NULL && lim->should_stop(lim->user)) {
			*stopped = 2;
			break;
		}
		ms = left < 0.1 ? (int)(left * 1000.0) + 1 : 100;
		if (in >= 0) {
			ii = np;
			pf[np++] = (struct pollfd){ .fd = in, .events = POLLOUT };
		}
		if (errfd >= 0) {
			ie = np;
			pf[np++] = (struct pollfd){ .fd = errfd, .events = POLLIN };
		}
		r = poll(np > 0 ? pf : NULL, (nfds_t)np, ms);
		if (r < 0 && errno != EINTR)
			break;
		if (ii >= 0 && r > 0 && pf[ii].revents) {
			ssize_t w = write(in, buf + off, len - off);
			if (w > 0)
				off += (size_t)w;
			else if (w < 0 && errno != EAGAIN && errno != EINTR)
				len = off;	/* EPIPE: gnuplot stopped reading */
			if (off == len) {
				close(in);
				in = -1;
			}
		}
		if (ie >= 0 && r > 0 && pf[ie].revents && gp_drain(errfd, cap, capn, &used) != 0) {
			close(errfd);
			errfd = -1;
		}
		/* stderr drained first (it says why gnuplot failed), unless it stays open */
		if (in < 0 && (errfd < 0 || r == 0) && waitpid(pid, status, WNOHANG) == pid)
			reaped = 1;
	}
	if (!reaped) {
		kill(-pid, SIGKILL);
		kill(pid, SIGKILL);	/* if setpgid had not happened yet */
		while (waitpid(pid, status, 0) < 0 && errno == EINTR)
			;
	}
	if (in >= 0)
		close(in);
	if (errfd >= 0) {
		gp_drain(errfd, cap, capn, &used);	/* what came just before the exit */
		close(errfd);
	}
	cap[used] = '\0';
	return off;
}

/* the limit in s: lim's, else $EHALAB_GNUPLOT_TIMEOUT, else the default; -1 on a bad variable */
static double gp_timeout(const eha_plot_limits *lim, eha_err *err)
{
	const char *env = getenv("EHALAB_GNUPLOT_TIMEOUT");
	char *end;
	double t;

	if (lim != NULL && lim->timeout > 0.0)
		return lim->timeout;
	if (env == NULL || env[0] == '\0')
		return EHA_GNUPLOT_TIMEOUT;
	t = strtod(env, &end);
	if (end == env || *end != '\0' || !(t > 0.0) || !isfinite(t)) {
		eha_err_set(err, "EHALAB_GNUPLOT_TIMEOUT='%.40s': give the seconds gnuplot may take (a number > 0)", env);
		return -1.0;
	}
	return t;
}

/*
** Is what gnuplot wrote whole?  It exits 0 on a full disk (its fwrite
** errors are not checked), so the file must end as its format ends: a PNG
** starts with the signature and ends with the IEND chunk, an SVG with
** </svg>; a text plot must not be empty.
*/
static int gp_verify(int fd, const char *path, const char *line, eha_err *err)
{
	static const unsigned char sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
	static const unsigned char iend[12] = { 0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82 };
	unsigned char head[8], tail[64];
	struct stat st;
	size_t nt;

	if (fstat(fd, &st) != 0)
		return eha_err_set(err, "plot '%s': %s", path, strerror(errno));
	if (st.st_size == 0)
		return eha_err_set(err, "gnuplot wrote nothing to '%s'%s%s", path, line[0] ? ": " : "", line);
	nt = st.st_size < (off_t)sizeof tail ? (size_t)st.st_size : sizeof tail;
	if (pread(fd, head, sizeof head, 0) < 0 || pread(fd, tail, nt, st.st_size - (off_t)nt) != (ssize_t)nt)
		return eha_err_set(err, "plot '%s': cannot read back what gnuplot wrote: %s", path, strerror(errno));
	if (has_ext(path, ".png")) {
		if (st.st_size < 8 || memcmp(head, sig, sizeof sig) != 0)
			return eha_err_set(err, "plot '%s': gnuplot exited 0 but wrote no PNG (%lld bytes without the "
				"PNG signature)%s%s", path, (long long)st.st_size, line[0] ? ": " : "", line);
		if (st.st_size < 8 + 12 || memcmp(tail + nt - sizeof iend, iend, sizeof iend) != 0)
			return eha_err_set(err, "plot '%s': the PNG gnuplot wrote is incomplete (%lld bytes, no IEND "
				"end chunk: a full disk or a file size limit?)%s%s", path, (long long)st.st_size,
				line[0] ? ": " : "", line);
	} else if (has_ext(path, ".svg")) {
		while (nt > 0 && (tail[nt - 1] == '\n' || tail[nt - 1] == ' ' || tail[nt - 1] == '\r' || tail[nt - 1] == '\t'))
			nt--;
		if (nt < 6 || memcmp(tail + nt - 6, "</svg>", 6) != 0)
			return eha_err_set(err, "plot '%s': the SVG gnuplot wrote is incomplete (%lld bytes, no closing "
				"</svg>: a full disk or a file size limit?)%s%s", path, (long long)st.st_size,
				line[0] ? ": " : "", line);
	}
	return 0;
}

/*
** Output file: its temporary is created (exclusively, through the confined
** walk of outfile.c) before gnuplot starts and becomes gnuplot's standard
** output; it is renamed only after gnuplot exited 0 within its time and the
** file is whole (gp_verify).  Every failure path ends in eha_outfile_abort,
** which removes the temporary.
*/
int eha_plot_run_limited(const eha_plot *p, FILE *dump, const eha_plot_limits *lim, eha_err *err)
{
	eha_outfile o;
	const char *prog = getenv("EHALAB_GNUPLOT");
	char *buf = NULL, cap[4096], line[300];
	int in[2] = { -1, -1 }, ep[2] = { -1, -1 }, ex[2] = { -1, -1 };
	int status = -1, e = 0, rc = -1, stopped = 0;	/* -1: never waited for (ECHILD) is a failure */
	size_t len, sent;
	ssize_t n;
	double timeout;
	struct sigaction ign, old;
	pid_t pid;

	if (dump != NULL)
		return eha_plot_write(dump, p, NULL, err);
	memset(&o, 0, sizeof o);
	o.dirfd = -1;
	if (prog == NULL || prog[0] == '\0')
		prog = "gnuplot";
	if (gp_check(p, err) != 0)
		return -1;
	if ((timeout = gp_timeout(lim, err)) < 0.0)
		return -1;
	if (p->output != NULL && eha_outfile_open(&o, p->output, err) != 0)
		return -1;
	if (gp_build(p, p->output ? "" : NULL, &buf, &len, err) != 0)
		goto done;
	if (o.fp != NULL && fflush(o.fp) != 0) {
		eha_err_set(err, "cannot write '%s': %s", p->output, strerror(errno));
		goto done;
	}
	if (cloexec_pipe(in) != 0 || cloexec_pipe(ep) != 0 || cloexec_pipe(ex) != 0) {
		eha_err_set(err, "plot: cannot create a pipe: %s", strerror(errno));
		goto done;
	}
	pid = fork();
	if (pid < 0) {
		eha_err_set(err, "plot: cannot start gnuplot: %s", strerror(errno));
		goto done;
	}
	if (pid == 0)
		gp_child(prog, p->output == NULL, in[0], ep[1], ex[1], o.fp != NULL ? fileno(o.fp) : -1);
	setpgid(pid, pid);	/* also here: the group exists before any kill, whoever runs first */
	close(in[0]);
	close(ep[1]);
	close(ex[1]);
	in[0] = ep[1] = ex[1] = -1;
	while ((n = read(ex[0], &e, sizeof e)) < 0 && errno == EINTR)
		;
	if (n == (ssize_t)sizeof e) {	/* exec failed */
		while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
			;
		if (e == ENOENT && strcmp(prog, "gnuplot") == 0)
			eha_err_set(err, "gnuplot not found: install gnuplot-nox (Debian)");
		else if (e == ENOENT)
			eha_err_set(err, "gnuplot not found: install gnuplot-nox (Debian), "
				"or fix EHALAB_GNUPLOT ('%s')", prog);
		else
			eha_err_set(err, "cannot start gnuplot '%s': %s", prog, strerror(e));
		goto done;
	}

	memset(&ign, 0, sizeof ign);
	ign.sa_handler = SIG_IGN;
	sigaction(SIGPIPE, &ign, &old);
	gp_running = (sig_atomic_t)pid;
	sent = gp_talk(pid, in[1], ep[0], buf, len, cap, sizeof cap, &status, gp_now() + timeout, lim, &stopped);
	gp_running = 0;
	sigaction(SIGPIPE, &old, NULL);
	in[1] = ep[0] = -1;	/* closed by gp_talk */

	gp_first_line(cap, line, sizeof line);
	if (stopped == 1)
		eha_err_set(err, "gnuplot did not finish within %g s and was killed%s%s (the limit: "
			"EHALAB_GNUPLOT_TIMEOUT, default %g s)%s%s", timeout,
			p->output ? "; nothing written to " : "", p->output ? p->output : "",
			EHA_GNUPLOT_TIMEOUT, line[0] ? ": " : "", line);
	else if (stopped == 2)
		eha_err_set(err, "gnuplot was killed: the script was stopped (time limit or interrupt) while "
			"gnuplot ran%s%s", p->output ? "; nothing written to " : "", p->output ? p->output : "");
	else if (WIFSIGNALED(status))
		eha_err_set(err, "gnuplot killed by signal %d%s%s", WTERMSIG(status), line[0] ? ": " : "", line);
	else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
		eha_err_set(err, "gnuplot failed (exit status %d)%s%s",
			WIFEXITED(status) ? WEXITSTATUS(status) : -1, line[0] ? ": " : "", line);
	else if (sent < len)
		eha_err_set(err, "gnuplot stopped reading its commands%s%s", line[0] ? ": " : "", line);
	else if (p->output != NULL && gp_verify(fileno(o.fp), p->output, line, err) != 0)
		;
	else
		rc = p->output != NULL ? eha_outfile_commit(&o, err) : 0;
done:
	for (int i = 0; i < 2; i++) {
		if (in[i] >= 0)
			close(in[i]);
		if (ep[i] >= 0)
			close(ep[i]);
		if (ex[i] >= 0)
			close(ex[i]);
	}
	free(buf);
	eha_outfile_abort(&o);
	return rc;
}

int eha_plot_run(const eha_plot *p, FILE *dump, eha_err *err)
{
	return eha_plot_run_limited(p, dump, NULL, err);
}
