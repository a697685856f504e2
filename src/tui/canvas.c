/*
** canvas.c -- the character-cell plot canvas (see canvas.h).
**
** Everything is drawn into the cell array; no call here allocates except
** eha_canvas_new.  Dots are kept per cell as a bit mask so that two lines
** crossing one braille cell merge into one glyph instead of the later one
** wiping the earlier.  Lines are clipped in floating point (Liang-Barsky)
** before they are rasterised, so a data point at 1e300 costs no more than
** one inside the range and can never write outside the clip rectangle.
*/
#include "tui/canvas.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CANVAS_MAX 4096

/* tui.h starts its own roles at 16 */
_Static_assert(EHA_ROLE_COUNT == 16, "canvas roles must end at 16");

/* UTF-8 glyphs used by the drawing functions */
#define G_VLINE   "\xe2\x94\x82" /* │ */
#define G_HLINE   "\xe2\x94\x80" /* ─ */
#define G_CORNER  "\xe2\x94\x94" /* └ */
#define G_YTICK   "\xe2\x94\xa4" /* ┤ */
#define G_XTICK   "\xe2\x94\xac" /* ┬ */
#define G_TL      "\xe2\x94\x8c" /* ┌ */
#define G_TR      "\xe2\x94\x90" /* ┐ */
#define G_BR      "\xe2\x94\x98" /* ┘ */
#define G_SHADE   "\xe2\x96\x91" /* ░ */
#define G_MARKER  "\xe2\x97\x8f" /* ● */
#define G_BULLET  "\xe2\x80\xa2" /* • */
#define G_GRID    "\xc2\xb7"     /* · */
#define G_FULL    "\xe2\x96\x88" /* █ */

/* quadrant blocks by mask: 1 upper left, 2 upper right, 4 lower left, 8 lower right */
static const char *const quadrant[16] = {
	" ", "\xe2\x96\x98", "\xe2\x96\x9d", "\xe2\x96\x80",
	"\xe2\x96\x96", "\xe2\x96\x8c", "\xe2\x96\x9e", "\xe2\x96\x9b",
	"\xe2\x96\x97", "\xe2\x96\x9a", "\xe2\x96\x90", "\xe2\x96\x9c",
	"\xe2\x96\x84", "\xe2\x96\x99", "\xe2\x96\x9f", "\xe2\x96\x88",
};
/* braille dot bits by [row][column] of the 2 x 4 cell */
static const unsigned char braille_bit[4][2] = {
	{ 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 },
};
/* left eighths 1/8 .. 7/8: ▏▎▍▌▋▊▉ */
static const char *const eighth[8] = {
	"", "\xe2\x96\x8f", "\xe2\x96\x8e", "\xe2\x96\x8d",
	"\xe2\x96\x8c", "\xe2\x96\x8b", "\xe2\x96\x8a", "\xe2\x96\x89",
};
static const char series_ascii[EHA_SERIES_MAX + 1] = "*+ox#%&=";

/* ---- cells ------------------------------------------------------------ */

static void cell_blank(eha_cell *e)
{
	e->g[0] = ' ';
	e->g[1] = '\0';
	e->role = EHA_ROLE_NONE;
	e->dots = 0;
}

static int cell_is_blank(const eha_cell *e)
{
	return e->dots == 0 && e->g[0] == ' ' && e->g[1] == '\0';
}

eha_canvas *eha_canvas_new(int w, int h, eha_pixmode mode, eha_err *err)
{
	if (w < 1 || h < 1 || w > CANVAS_MAX || h > CANVAS_MAX) {
		eha_err_set(err, "canvas size %d x %d out of range (1 to %d cells each way)",
			w, h, CANVAS_MAX);
		return NULL;
	}
	eha_canvas *c = malloc(sizeof *c);
	eha_cell *cells = malloc((size_t)w * (size_t)h * sizeof *cells);
	if (c == NULL || cells == NULL) {
		free(c);
		free(cells);
		eha_err_set(err, "out of memory for a %d x %d canvas", w, h);
		return NULL;
	}
	c->w = w;
	c->h = h;
	c->mode = mode;
	c->cells = cells;
	eha_canvas_clear(c);
	return c;
}

void eha_canvas_free(eha_canvas *c)
{
	if (c == NULL)
		return;
	free(c->cells);
	free(c);
}

void eha_canvas_noclip(eha_canvas *c)
{
	c->clip_x0 = 0;
	c->clip_y0 = 0;
	c->clip_x1 = c->w;
	c->clip_y1 = c->h;
}

void eha_canvas_clear(eha_canvas *c)
{
	for (int i = 0; i < c->w * c->h; i++)
		cell_blank(&c->cells[i]);
	eha_canvas_noclip(c);
}

void eha_canvas_set_mode(eha_canvas *c, eha_pixmode mode)
{
	c->mode = mode;
	eha_canvas_clear(c);
}

int eha_canvas_utf8(const eha_canvas *c)
{
	return c->mode != EHA_PIX_ASCII;
}

static int imax(int a, int b) { return a > b ? a : b; }
static int imin(int a, int b) { return a < b ? a : b; }

void eha_canvas_clip(eha_canvas *c, int x, int y, int w, int h)
{
	c->clip_x0 = imax(0, x);
	c->clip_y0 = imax(0, y);
	c->clip_x1 = imin(c->w, x + imax(0, w));
	c->clip_y1 = imin(c->h, y + imax(0, h));
	if (c->clip_x1 < c->clip_x0)
		c->clip_x1 = c->clip_x0;
	if (c->clip_y1 < c->clip_y0)
		c->clip_y1 = c->clip_y0;
}

const eha_cell *eha_canvas_cell(const eha_canvas *c, int x, int y)
{
	if (x < 0 || y < 0 || x >= c->w || y >= c->h)
		return NULL;
	return &c->cells[y * c->w + x];
}

static eha_cell *cell_at(eha_canvas *c, int x, int y)
{
	if (x < c->clip_x0 || x >= c->clip_x1 || y < c->clip_y0 || y >= c->clip_y1)
		return NULL;
	return &c->cells[y * c->w + x];
}

/*
** Length of the UTF-8 character at s (1..4), or 0 when it is broken or a
** control character; the caller shows '?' and skips one byte.  Overlong
** forms and surrogates are accepted as the terminal would show them anyway.
*/
static int utf8_len(const unsigned char *s)
{
	int n;
	if (s[0] < 0x20 || s[0] == 0x7f)
		return 0;
	if (s[0] < 0x80)
		return 1;
	else if ((s[0] & 0xe0) == 0xc0)
		n = 2;
	else if ((s[0] & 0xf0) == 0xe0)
		n = 3;
	else if ((s[0] & 0xf8) == 0xf0)
		n = 4;
	else
		return 0;
	for (int i = 1; i < n; i++)
		if ((s[i] & 0xc0) != 0x80)
			return 0;
	/* C1 controls (U+0080..U+009F) move terminals about too */
	if (n == 2 && s[0] == 0xc2 && s[1] < 0xa0)
		return 0;
	return n;
}

/* copies one character of s into e->g; returns the bytes consumed (>= 1) */
static int cell_set_char(eha_cell *e, const char *s, int role)
{
	int n = utf8_len((const unsigned char *)s);
	if (e != NULL) {
		if (n == 0) {
			e->g[0] = '?';
			e->g[1] = '\0';
		} else {
			memcpy(e->g, s, (size_t)n);
			e->g[n] = '\0';
		}
		e->role = (unsigned char)role;
		e->dots = 0;
	}
	return n == 0 ? 1 : n;
}

int eha_canvas_put(eha_canvas *c, int x, int y, const char *glyph, int role)
{
	eha_cell *e = cell_at(c, x, y);
	if (e == NULL || glyph == NULL || glyph[0] == '\0')
		return 0;
	cell_set_char(e, glyph, role);
	return 1;
}

int eha_canvas_text(eha_canvas *c, int x, int y, const char *s, int role)
{
	int written = 0;
	if (s == NULL)
		return 0;
	while (*s != '\0') {
		eha_cell *e = cell_at(c, x, y);
		s += cell_set_char(e, s, role);
		written += e != NULL;
		x++;
	}
	return written;
}

int eha_text_cells(const char *s)
{
	int n = 0;
	if (s == NULL)
		return 0;
	while (*s != '\0') {
		int k = utf8_len((const unsigned char *)s);
		s += k == 0 ? 1 : k;
		n++;
	}
	return n;
}

/* at most maxcells characters of s from (x, y) */
static int text_n(eha_canvas *c, int x, int y, const char *s, int maxcells, int role)
{
	int written = 0;
	if (s == NULL)
		return 0;
	for (int i = 0; i < maxcells && *s != '\0'; i++) {
		eha_cell *e = cell_at(c, x + i, y);
		s += cell_set_char(e, s, role);
		written += e != NULL;
	}
	return written;
}

/* ---- dots ------------------------------------------------------------- */

void eha_canvas_dotsize(const eha_canvas *c, int *dx, int *dy)
{
	switch (c->mode) {
	case EHA_PIX_BRAILLE: *dx = 2; *dy = 4; break;
	case EHA_PIX_BLOCK:   *dx = 2; *dy = 2; break;
	default:              *dx = 1; *dy = 1; break;
	}
}

char eha_ascii_glyph(int role)
{
	if (role >= EHA_ROLE_SERIES0 && role < EHA_ROLE_COUNT)
		return series_ascii[role - EHA_ROLE_SERIES0];
	if (role == EHA_ROLE_BAND)
		return ':';
	if (role == EHA_ROLE_GRID)
		return '.';
	if (role == EHA_ROLE_MARKER)
		return '@';
	return '*';
}

int eha_canvas_dot(eha_canvas *c, int x, int y, int role)
{
	int dx, dy;
	if (x < 0 || y < 0)
		return 0;
	eha_canvas_dotsize(c, &dx, &dy);
	eha_cell *e = cell_at(c, x / dx, y / dy);
	if (e == NULL)
		return 0;
	unsigned mask = e->dots;
	switch (c->mode) {
	case EHA_PIX_BRAILLE:
		mask |= braille_bit[y % 4][x % 2];
		/* U+2800 + mask */
		e->g[0] = (char)0xe2;
		e->g[1] = (char)(0xa0 | (mask >> 6));
		e->g[2] = (char)(0x80 | (mask & 0x3f));
		e->g[3] = '\0';
		break;
	case EHA_PIX_BLOCK:
		mask |= 1u << ((y % 2) * 2 + x % 2);
		strcpy(e->g, quadrant[mask]);
		break;
	default:
		mask = 1;
		e->g[0] = eha_ascii_glyph(role);
		e->g[1] = '\0';
		break;
	}
	e->dots = (unsigned char)mask;
	e->role = (unsigned char)role;
	return 1;
}

/*
** Liang-Barsky: clips the segment to [xmin, xmax] x [ymin, ymax] in place.
** Returns 0 when nothing of it is inside.  NaN ends never get here.
*/
static int clip_segment(double *x0, double *y0, double *x1, double *y1,
	double xmin, double xmax, double ymin, double ymax)
{
	double t0 = 0.0, t1 = 1.0;
	double dx = *x1 - *x0, dy = *y1 - *y0;
	double pp[4] = { -dx, dx, -dy, dy };
	double qq[4] = { *x0 - xmin, xmax - *x0, *y0 - ymin, ymax - *y0 };
	for (int i = 0; i < 4; i++) {
		if (pp[i] == 0.0) {
			if (qq[i] < 0.0)
				return 0;
		} else {
			double r = qq[i] / pp[i];
			if (pp[i] < 0.0) {
				if (r > t1)
					return 0;
				if (r > t0)
					t0 = r;
			} else {
				if (r < t0)
					return 0;
				if (r < t1)
					t1 = r;
			}
		}
	}
	double ox = *x0, oy = *y0;
	*x0 = ox + t0 * dx;
	*y0 = oy + t0 * dy;
	*x1 = ox + t1 * dx;
	*y1 = oy + t1 * dy;
	return 1;
}

static int round_clamp(double v, int lo, int hi)
{
	double r = floor(v + 0.5);
	if (r < lo)
		return lo;
	if (r > hi)
		return hi;
	return (int)r;
}

/* Bresenham between two dots already known to lie in the clip rectangle */
static void bresenham(eha_canvas *c, int x0, int y0, int x1, int y1, int role)
{
	int dx = abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
	int dy = -abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
	int e = dx + dy;
	for (;;) {
		eha_canvas_dot(c, x0, y0, role);
		if (x0 == x1 && y0 == y1)
			break;
		int e2 = 2 * e;
		if (e2 >= dy) {
			e += dy;
			x0 += sx;
		}
		if (e2 <= dx) {
			e += dx;
			y0 += sy;
		}
	}
}

/* a segment between dot positions (real numbers), clipped to the clip rectangle */
static void line_real(eha_canvas *c, double x0, double y0, double x1, double y1, int role)
{
	int dx, dy;
	eha_canvas_dotsize(c, &dx, &dy);
	int xmin = c->clip_x0 * dx, xmax = c->clip_x1 * dx - 1;
	int ymin = c->clip_y0 * dy, ymax = c->clip_y1 * dy - 1;
	if (xmax < xmin || ymax < ymin)
		return;
	if (!clip_segment(&x0, &y0, &x1, &y1, xmin - 0.5, xmax + 0.5, ymin - 0.5, ymax + 0.5))
		return;
	bresenham(c, round_clamp(x0, xmin, xmax), round_clamp(y0, ymin, ymax),
		round_clamp(x1, xmin, xmax), round_clamp(y1, ymin, ymax), role);
}

void eha_canvas_line(eha_canvas *c, int x0, int y0, int x1, int y1, int role)
{
	line_real(c, x0, y0, x1, y1, role);
}

/* ---- output ----------------------------------------------------------- */

int eha_canvas_row(const eha_canvas *c, int y, char *buf, size_t n)
{
	if (n > 0)
		buf[0] = '\0';
	if (y < 0 || y >= c->h)
		return -1;
	size_t len = 0, keep = 0;
	for (int x = 0; x < c->w; x++) {
		const eha_cell *e = &c->cells[y * c->w + x];
		size_t k = strlen(e->g);
		if (len + k + 1 > n) {
			/* only a problem if something non-blank still follows */
			for (int r = x; r < c->w; r++)
				if (!cell_is_blank(&c->cells[y * c->w + r])) {
					if (n > 0)
						buf[0] = '\0';
					return -1;
				}
			break;
		}
		memcpy(buf + len, e->g, k);
		len += k;
		if (!cell_is_blank(e))
			keep = len;
	}
	buf[keep] = '\0';
	return (int)keep;
}

int eha_canvas_dump(const eha_canvas *c, FILE *f)
{
	char buf[EHA_CANVAS_ROW_MAX(CANVAS_MAX)];
	for (int y = 0; y < c->h; y++) {
		eha_canvas_row(c, y, buf, sizeof buf);
		if (fputs(buf, f) == EOF || fputc('\n', f) == EOF)
			return -1;
	}
	return ferror(f) ? -1 : 0;
}

/* ---- numbers ---------------------------------------------------------- */

double eha_nice_step(double span, int target)
{
	if (!(span > 0.0) || !isfinite(span))
		return 0.0;
	if (target < 1)
		target = 1;
	double raw = span / target;
	double b = pow(10.0, floor(log10(raw)));
	double f = raw / b;
	/* the tolerance keeps 1/5 = 0.2 from becoming 0.5 by a rounding bit */
	double m = f <= 1.0 + 1e-9 ? 1.0 : f <= 2.0 + 1e-9 ? 2.0 : f <= 5.0 + 1e-9 ? 5.0 : 10.0;
	return m * b;
}

/* the next nice step above step */
static double nice_next(double step)
{
	double b = pow(10.0, floor(log10(step) + 1e-9));
	double f = step / b;
	if (f < 1.5)
		return 2.0 * b;
	if (f < 3.5)
		return 5.0 * b;
	return 10.0 * b;
}

double eha_nice_range(double *lo, double *hi, int target)
{
	double a = *lo, b = *hi;
	if (!isfinite(a) || !isfinite(b)) {
		a = 0.0;
		b = 1.0;
	}
	if (a > b) {
		double t = a;
		a = b;
		b = t;
	}
	if (b - a <= 1e-12 * fmax(fabs(a), fabs(b)) || b == a) {
		double d = a == 0.0 ? 1.0 : 0.1 * fabs(a);
		a -= d;
		b += d;
	}
	if (target < 1)
		target = 1;
	double step = eha_nice_step(b - a, target);
	double nlo = a, nhi = b;
	/* rounding outward can add an interval at each end: widen the step until
	   the rounded range fits the target too */
	for (int i = 0; i < 8; i++) {
		nlo = floor(a / step + 1e-9) * step;
		nhi = ceil(b / step - 1e-9) * step;
		if ((nhi - nlo) / step <= target + 1e-9)
			break;
		step = nice_next(step);
	}
	*lo = nlo;
	*hi = nhi;
	return step;
}

/* drops trailing zeros after a decimal point in s (up to the end or an 'e') */
static void strip_zeros(char *s)
{
	char *dot = strchr(s, '.');
	if (dot == NULL)
		return;
	char *e = strchr(dot, 'e');
	char *end = e != NULL ? e : dot + strlen(dot);
	char *q = end;
	while (q > dot + 1 && q[-1] == '0')
		q--;
	if (q == dot + 1)
		q = dot;
	memmove(q, end, strlen(end) + 1);
}

int eha_fmt_tick(char *buf, size_t n, double v, double step)
{
	char tmp[64];
	if (n == 0)
		return 0;
	step = fabs(step);
	if (!isfinite(v)) {
		snprintf(tmp, sizeof tmp, "%s", isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
	} else if (v == 0.0 || (step > 0.0 && fabs(v) < step * 1e-9)) {
		strcpy(tmp, "0");
	} else if (fabs(v) >= 1e6 || (step > 0.0 && step < 1e-4) || !(step > 0.0)) {
		int sig = step > 0.0 ? (int)(floor(log10(fabs(v))) - floor(log10(step)) + 1) : 6;
		sig = imin(imax(sig, 1), 15);
		snprintf(tmp, sizeof tmp, "%.*e", sig - 1, v);
		strip_zeros(tmp);
		/* e+06 -> e6, e-05 -> e-5 */
		char *e = strchr(tmp, 'e');
		if (e != NULL) {
			char *d = e + 1, *src = d;
			if (*src == '+')
				src++;
			else if (*src == '-')
				d++, src++;
			while (*src == '0' && src[1] != '\0')
				src++;
			memmove(d, src, strlen(src) + 1);
		}
	} else {
		int dec = 0;
		double s = step;
		while (dec < 10 && fabs(s - floor(s + 0.5)) > 1e-6 * s) {
			s *= 10.0;
			dec++;
		}
		snprintf(tmp, sizeof tmp, "%.*f", dec, v);
		strip_zeros(tmp);
		if (strcmp(tmp, "-0") == 0)
			strcpy(tmp, "0");
	}
	snprintf(buf, n, "%s", tmp);
	return (int)strlen(buf);
}

const char *eha_si_prefix(double maxabs, double *scale)
{
	static const char *const prefix[] = { "p", "n", "u", "m", "", "k", "M", "G" };
	maxabs = fabs(maxabs);
	if (!(maxabs > 0.0) || !isfinite(maxabs)) {
		*scale = 1.0;
		return "";
	}
	int e = (int)floor(log10(maxabs) / 3.0 + 1e-12);
	e = imin(imax(e, -4), 3);
	*scale = pow(10.0, -3.0 * e);
	return prefix[e + 4];
}

/* ---- plots ------------------------------------------------------------ */

static void axis_init(eha_chart_axis *a)
{
	memset(a, 0, sizeof *a);
	a->scale = 1.0;
	a->dlo = INFINITY;
	a->dhi = -INFINITY;
}

void eha_chart_init(eha_chart *p, eha_canvas *cv, int x, int y, int w, int h)
{
	memset(p, 0, sizeof *p);
	p->cv = cv;
	p->x0 = x;
	p->y0 = y;
	p->w = w;
	p->h = h;
	axis_init(&p->x);
	axis_init(&p->y);
}

static void axis_set(eha_chart_axis *a, const char *title, double scale)
{
	a->title = title;
	a->scale = scale > 0.0 && isfinite(scale) ? scale : 1.0;
}

void eha_chart_xaxis(eha_chart *p, const char *title, double scale) { axis_set(&p->x, title, scale); }
void eha_chart_xlog(eha_chart *p) { p->x.log = 1; }
void eha_chart_yaxis(eha_chart *p, const char *title, double scale) { axis_set(&p->y, title, scale); }

static int axis_range(eha_chart_axis *a, double lo, double hi)
{
	if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || (a->log && !(lo > 0.0)))
		return -1;
	a->fixed = 1;
	a->flo = lo;
	a->fhi = hi;
	return 0;
}

int eha_chart_xrange(eha_chart *p, double lo, double hi) { return axis_range(&p->x, lo, hi); }
int eha_chart_yrange(eha_chart *p, double lo, double hi) { return axis_range(&p->y, lo, hi); }

/* a data value as the axis shows it: times the scale, its log10 on a log
   axis (NAN for a value <= 0 there) */
static double disp(const eha_chart_axis *a, double v)
{
	double d = v * a->scale;
	if (!a->log)
		return d;
	return d > 0.0 && isfinite(d) ? log10(d) : NAN;
}

/* a display value back to data units */
static double undisp(const eha_chart_axis *a, double d)
{
	return (a->log ? pow(10.0, d) : d) / a->scale;
}

static void axis_fit(eha_chart_axis *a, double v)
{
	a->dlo = fmin(a->dlo, v);
	a->dhi = fmax(a->dhi, v);
	a->seen = 1;
}

void eha_chart_fit(eha_chart *p, const double *x, const double *y, int n)
{
	for (int i = 0; i < n; i++) {
		/* a point counts only when both of its coordinates are finite
		   (and positive on a log axis) */
		if ((x != NULL && !isfinite(disp(&p->x, x[i]))) || (y != NULL && !isfinite(disp(&p->y, y[i]))))
			continue;
		if (x != NULL)
			axis_fit(&p->x, x[i]);
		if (y != NULL)
			axis_fit(&p->y, y[i]);
	}
}

/*
** A log axis: the range in log10 (an auto range out to whole decades), ticks
** at 1, 2 and 5 of every decade when three a decade fit the target, else at
** the decades (every k-th when even those are too many).  step is 1 (a
** decade), which only the labels' width estimate reads.
*/
static void log_ticks(eha_chart_axis *a, int target)
{
	static const double mant[3] = { 1.0, 2.0, 5.0 };
	double lo = 0.0, hi = 1.0;
	if (a->fixed) {
		lo = log10(a->flo * a->scale);
		hi = log10(a->fhi * a->scale);
	} else if (a->seen) {
		lo = floor(log10(a->dlo * a->scale) + 1e-9);
		hi = ceil(log10(a->dhi * a->scale) - 1e-9);
		if (!(hi > lo))
			hi = lo + 1.0;
	}
	a->lo = lo;
	a->hi = hi;
	a->step = 1.0;
	a->nticks = 0;
	if (!isfinite(lo) || !isfinite(hi))
		return;
	double decades = hi - lo;
	int per = 3.0 * decades <= target + 1e-9 ? 3 : 1, every = 1;
	while (per == 1 && decades / every > target && every < 1000)
		every++;
	for (int k = (int)floor(lo); k <= (int)ceil(hi) && a->nticks < EHA_CHART_TICKS_MAX; k++) {
		if (((k % every) + every) % every != 0)
			continue;
		for (int m = 0; m < per && a->nticks < EHA_CHART_TICKS_MAX; m++) {
			double v = k + log10(mant[m]);
			if (v >= lo - 1e-9 && v <= hi + 1e-9)
				a->tick[a->nticks++] = v;
		}
	}
}

/* range, step and ticks of an axis for about target intervals */
static void axis_ticks(eha_chart_axis *a, int target)
{
	double lo, hi;
	if (a->log) {
		log_ticks(a, target);
		return;
	}
	if (a->fixed) {
		lo = a->flo * a->scale;
		hi = a->fhi * a->scale;
		a->step = eha_nice_step(hi - lo, target);
	} else {
		lo = a->seen ? a->dlo * a->scale : 0.0;
		hi = a->seen ? a->dhi * a->scale : 1.0;
		a->step = eha_nice_range(&lo, &hi, target);
	}
	a->lo = lo;
	a->hi = hi;
	a->nticks = 0;
	if (!(a->step > 0.0))
		return;
	double k0 = ceil(lo / a->step - 1e-9), k1 = floor(hi / a->step + 1e-9);
	for (double k = k0; k <= k1 && a->nticks < EHA_CHART_TICKS_MAX; k++) {
		double v = k * a->step;
		if (fabs(v) < a->step * 1e-9)
			v = 0.0;
		a->tick[a->nticks++] = v;
	}
}

/* the label of tick i: its value; on a log axis the value of the
   logarithm, with 3 digits ("0.2", "10", "1e4") */
static int axis_label(const eha_chart_axis *a, int i, char *buf, size_t n)
{
	if (!a->log)
		return eha_fmt_tick(buf, n, a->tick[i], a->step);
	double v = pow(10.0, a->tick[i]);
	if (v >= 1e-3 && v < 1e5)
		snprintf(buf, n, "%.3g", v);
	else
		snprintf(buf, n, "%.0fe%d", v / pow(10.0, floor(a->tick[i] + 1e-9)), (int)floor(a->tick[i] + 1e-9));
	return (int)strlen(buf);
}

/* widest tick label of an axis */
static int axis_label_w(const eha_chart_axis *a)
{
	char buf[64];
	int w = 0;
	for (int i = 0; i < a->nticks; i++)
		w = imax(w, axis_label(a, i, buf, sizeof buf));
	return w;
}

static int has_text(const char *s) { return s != NULL && s[0] != '\0'; }

/* display value to dot position inside the area (real, may be outside) */
static double map_x(const eha_chart *p, double v)
{
	double d = (v - p->x.lo) / (p->x.hi - p->x.lo) * (p->nx - 1);
	return fmax(-1e9, fmin(1e9, d));
}

static double map_y(const eha_chart *p, double v)
{
	double d = (p->y.hi - v) / (p->y.hi - p->y.lo) * (p->ny - 1);
	return fmax(-1e9, fmin(1e9, d));
}

static int dot_round(double d) { return (int)floor(d + 0.5); }

/* the x dot of a display value as a canvas column */
static int col_of(const eha_chart *p, double v)
{
	int dx, dy;
	eha_canvas_dotsize(p->cv, &dx, &dy);
	return p->ax + dot_round(map_x(p, v)) / dx;
}

static int row_of(const eha_chart *p, double v)
{
	int dx, dy;
	eha_canvas_dotsize(p->cv, &dx, &dy);
	return p->ay + dot_round(map_y(p, v)) / dy;
}

/*
** Layout: the y ticks depend on the area height only; the area width
** depends on the y labels, and the x ticks on the width, so x is settled in
** two passes (the second knows the real label width and the right margin
** the last label needs).
*/
int eha_chart_layout(eha_chart *p, eha_err *err)
{
	eha_canvas *c = p->cv;
	int dx, dy;
	p->ready = 0;
	if (c == NULL)
		return eha_err_set(err, "plot has no canvas");
	int utf = eha_canvas_utf8(c);
	if (p->x0 < 0 || p->y0 < 0 || p->w < 1 || p->h < 1 || p->x0 + p->w > c->w
	    || p->y0 + p->h > c->h)
		return eha_err_set(err, "plot rectangle %dx%d at (%d,%d) is outside the %dx%d canvas",
			p->w, p->h, p->x0, p->y0, c->w, c->h);
	eha_canvas_dotsize(c, &dx, &dy);
	int top = has_text(p->y.title) ? 1 : 0;
	int bottom = 2 + (has_text(p->x.title) ? 1 : 0);
	int ah = p->h - top - bottom;
	int aw = 0, lw = 0;
	if (ah >= EHA_CHART_MIN_AREA_H) {
		axis_ticks(&p->y, imax(1, (ah + 1) / 2));
		lw = axis_label_w(&p->y);
		aw = p->w - lw - 1;
		int xw = 3, rmargin = 0;
		for (int pass = 0; pass < 2 && aw >= EHA_CHART_MIN_AREA_W; pass++) {
			axis_ticks(&p->x, imax(1, aw / (xw + 2)));
			xw = imax(1, axis_label_w(&p->x));
			if (pass == 0) {
				char buf[64];
				int last = p->x.nticks > 0 ? axis_label(&p->x, p->x.nticks - 1, buf, sizeof buf) : 0;
				rmargin = last / 2;
				aw = p->w - lw - 1 - rmargin;
			}
		}
	}
	if (ah < EHA_CHART_MIN_AREA_H || aw < EHA_CHART_MIN_AREA_W)
		return eha_err_set(err, "plot needs at least %dx%d cells inside its axes, "
			"%dx%d cells leave %dx%d", EHA_CHART_MIN_AREA_W, EHA_CHART_MIN_AREA_H,
			p->w, p->h, imax(aw, 0), imax(ah, 0));
	p->ax = p->x0 + lw + 1;
	p->ay = p->y0 + top;
	p->aw = aw;
	p->ah = ah;
	p->nx = aw * dx;
	p->ny = ah * dy;

	int sx0 = c->clip_x0, sy0 = c->clip_y0, sx1 = c->clip_x1, sy1 = c->clip_y1;
	eha_canvas_clip(c, p->x0, p->y0, p->w, p->h);
	char buf[64];
	/* y axis: line, ticks, labels right-aligned against the axis */
	int axc = p->ax - 1, axr = p->ay + ah;
	for (int r = p->ay; r < axr; r++)
		eha_canvas_put(c, axc, r, utf ? G_VLINE : "|", EHA_ROLE_AXIS);
	int lastrow = -1;
	for (int i = 0; i < p->y.nticks; i++) {
		int r = row_of(p, p->y.tick[i]);
		eha_canvas_put(c, axc, r, utf ? G_YTICK : "+", EHA_ROLE_AXIS);
		if (r == lastrow)
			continue;
		int n = axis_label(&p->y, i, buf, sizeof buf);
		eha_canvas_text(c, axc - n, r, buf, EHA_ROLE_LABEL);
		lastrow = r;
	}
	/* x axis: line, ticks, labels centred under their ticks */
	eha_canvas_put(c, axc, axr, utf ? G_CORNER : "+", EHA_ROLE_AXIS);
	for (int k = p->ax; k < p->ax + aw; k++)
		eha_canvas_put(c, k, axr, utf ? G_HLINE : "-", EHA_ROLE_AXIS);
	int lastend = p->x0 - 1;
	for (int i = 0; i < p->x.nticks; i++) {
		int k = col_of(p, p->x.tick[i]);
		eha_canvas_put(c, k, axr, utf ? G_XTICK : "+", EHA_ROLE_AXIS);
		int n = axis_label(&p->x, i, buf, sizeof buf);
		int s = k - (n - 1) / 2;
		s = imin(s, p->x0 + p->w - n);
		s = imax(s, p->x0);
		if (s <= lastend + 1 && i > 0)
			continue; /* would touch the previous label */
		eha_canvas_text(c, s, axr + 1, buf, EHA_ROLE_LABEL);
		lastend = s + n - 1;
	}
	if (top)
		eha_canvas_text(c, p->x0, p->y0, p->y.title, EHA_ROLE_LABEL);
	if (has_text(p->x.title)) {
		int n = eha_text_cells(p->x.title);
		int s = imax(p->x0, p->ax + (aw - n) / 2);
		eha_canvas_text(c, s, axr + 2, p->x.title, EHA_ROLE_LABEL);
	}
	if (p->grid)
		for (int i = 0; i < p->x.nticks; i++)
			for (int j = 0; j < p->y.nticks; j++)
				eha_canvas_put(c, col_of(p, p->x.tick[i]), row_of(p, p->y.tick[j]),
					utf ? G_GRID : ".", EHA_ROLE_GRID);
	c->clip_x0 = sx0, c->clip_y0 = sy0, c->clip_x1 = sx1, c->clip_y1 = sy1;
	p->ready = 1;
	return 0;
}

int eha_chart_cell(const eha_chart *p, double x, double y, int *cx, int *cy)
{
	if (!p->ready || !isfinite(x) || !isfinite(y))
		return -1;
	double fx = map_x(p, disp(&p->x, x)), fy = map_y(p, disp(&p->y, y));
	if (!isfinite(fx) || !isfinite(fy) || fx < -0.5 || fx >= p->nx - 0.5 || fy < -0.5 || fy >= p->ny - 0.5)
		return -1;
	int dx, dy;
	eha_canvas_dotsize(p->cv, &dx, &dy);
	*cx = p->ax + dot_round(fx) / dx;
	*cy = p->ay + dot_round(fy) / dy;
	return 0;
}

/* Clip the canvas to the area for the duration of one drawing call */
typedef struct clip_save { int x0, y0, x1, y1; } clip_save;

static clip_save area_clip(eha_chart *p)
{
	eha_canvas *c = p->cv;
	clip_save s = { c->clip_x0, c->clip_y0, c->clip_x1, c->clip_y1 };
	eha_canvas_clip(c, p->ax, p->ay, p->aw, p->ah);
	return s;
}

static void clip_restore(eha_canvas *c, clip_save s)
{
	c->clip_x0 = s.x0, c->clip_y0 = s.y0, c->clip_x1 = s.x1, c->clip_y1 = s.y1;
}

static void legend_add(eha_chart *p, const char *name, int role, int kind)
{
	if (name == NULL || p->nlegend >= EHA_CHART_LEGEND_MAX)
		return;
	eha_legend_entry *e = &p->legend[p->nlegend++];
	e->name = name;
	e->role = role;
	e->kind = kind;
}

/* the absolute dot position of a data point */
static void data_dot(const eha_chart *p, double x, double y, double *fx, double *fy)
{
	int dx, dy;
	eha_canvas_dotsize(p->cv, &dx, &dy);
	*fx = p->ax * dx + map_x(p, disp(&p->x, x));
	*fy = p->ay * dy + map_y(p, disp(&p->y, y));
}

/* a point that has a place on the chart: finite, and > 0 on a log axis */
static int drawable(const eha_chart *p, double x, double y)
{
	return isfinite(disp(&p->x, x)) && isfinite(disp(&p->y, y));
}

static void series(eha_chart *p, const double *x, const double *y, int n,
	const char *name, int ser, int connect)
{
	int role = EHA_ROLE_SERIES(ser);
	legend_add(p, name, role, connect ? 0 : 1);
	if (!p->ready || x == NULL || y == NULL)
		return;
	clip_save s = area_clip(p);
	for (int i = 0; i < n; i++) {
		if (!drawable(p, x[i], y[i]))
			continue;
		double fx, fy;
		data_dot(p, x[i], y[i], &fx, &fy);
		int next = connect && i + 1 < n && drawable(p, x[i + 1], y[i + 1]);
		int prev = connect && i > 0 && drawable(p, x[i - 1], y[i - 1]);
		if (next) {
			double gx, gy;
			data_dot(p, x[i + 1], y[i + 1], &gx, &gy);
			line_real(p->cv, fx, fy, gx, gy, role);
		} else if (!prev) {
			/* isolated point: a dot when inside */
			line_real(p->cv, fx, fy, fx, fy, role);
		}
	}
	clip_restore(p->cv, s);
}

void eha_chart_line(eha_chart *p, const double *x, const double *y, int n,
	const char *name, int ser)
{
	series(p, x, y, n, name, ser, 1);
}

void eha_chart_points(eha_chart *p, const double *x, const double *y, int n,
	const char *name, int ser)
{
	series(p, x, y, n, name, ser, 0);
}

void eha_chart_band(eha_chart *p, const double *x, const double *lo, const double *hi,
	int n, const char *name)
{
	legend_add(p, name, EHA_ROLE_BAND, 2);
	if (!p->ready || x == NULL || lo == NULL || hi == NULL || n < 1)
		return;
	eha_canvas *c = p->cv;
	const char *g = eha_canvas_utf8(c) ? G_SHADE : ":";
	int dx, dy;
	eha_canvas_dotsize(c, &dx, &dy);
	int i = 0;
	for (int k = 0; k < p->aw; k++) {
		/* data x at the centre of the column */
		double dc = k * dx + (dx - 1) / 2.0;
		double xv = undisp(&p->x, p->x.lo + dc / (p->nx - 1) * (p->x.hi - p->x.lo));
		while (i + 1 < n && x[i + 1] < xv)
			i++;
		double l, h;
		if (n == 1 || xv <= x[i]) {
			if (!(xv == x[i]))
				continue;
			l = lo[i];
			h = hi[i];
		} else {
			if (i + 1 >= n || xv > x[i + 1])
				continue;
			double t = (xv - x[i]) / (x[i + 1] - x[i]);
			l = lo[i] + t * (lo[i + 1] - lo[i]);
			h = hi[i] + t * (hi[i + 1] - hi[i]);
		}
		if (!isfinite(l) || !isfinite(h))
			continue;
		l = disp(&p->y, l);
		h = disp(&p->y, h);
		if (l > h) {
			double t = l;
			l = h;
			h = t;
		}
		for (int r = 0; r < p->ah; r++) {
			double rc = r * dy + (dy - 1) / 2.0;
			double yv = p->y.hi - rc / (p->ny - 1) * (p->y.hi - p->y.lo);
			eha_cell *e = &c->cells[(p->ay + r) * c->w + p->ax + k];
			if (yv >= l && yv <= h && cell_is_blank(e))
				cell_set_char(e, g, EHA_ROLE_BAND);
		}
	}
}

void eha_chart_hline(eha_chart *p, double y, int role)
{
	int dx, dy;
	if (!p->ready || !isfinite(y))
		return;
	double fy = map_y(p, disp(&p->y, y));
	if (!isfinite(fy) || fy < -0.5 || fy >= p->ny - 0.5)
		return;
	clip_save s = area_clip(p);
	eha_canvas_dotsize(p->cv, &dx, &dy);
	if (p->cv->mode == EHA_PIX_ASCII) {
		for (int k = 0; k < p->aw; k++)
			eha_canvas_put(p->cv, p->ax + k, p->ay + dot_round(fy), "-", role);
	} else {
		double ry = p->ay * dy + fy;
		line_real(p->cv, p->ax * dx, ry, (p->ax + p->aw) * dx - 1, ry, role);
	}
	clip_restore(p->cv, s);
}

void eha_chart_vline(eha_chart *p, double x, int role)
{
	int dx, dy;
	if (!p->ready || !isfinite(x))
		return;
	double fx = map_x(p, disp(&p->x, x));
	if (!isfinite(fx) || fx < -0.5 || fx >= p->nx - 0.5)
		return;
	clip_save s = area_clip(p);
	eha_canvas_dotsize(p->cv, &dx, &dy);
	if (p->cv->mode == EHA_PIX_ASCII) {
		for (int r = 0; r < p->ah; r++)
			eha_canvas_put(p->cv, p->ax + dot_round(fx), p->ay + r, "|", role);
	} else {
		double rx = p->ax * dx + fx;
		line_real(p->cv, rx, p->ay * dy, rx, (p->ay + p->ah) * dy - 1, role);
	}
	clip_restore(p->cv, s);
}

int eha_chart_marker(eha_chart *p, double x, double y, const char *label)
{
	int cx, cy;
	if (eha_chart_cell(p, x, y, &cx, &cy) != 0)
		return -1;
	clip_save s = area_clip(p);
	eha_canvas_put(p->cv, cx, cy, eha_canvas_utf8(p->cv) ? G_MARKER : "@", EHA_ROLE_MARKER);
	if (has_text(label)) {
		int n = eha_text_cells(label);
		int at = cx + 1;
		if (at + n > p->ax + p->aw && cx - n >= p->ax)
			at = cx - n;
		eha_canvas_text(p->cv, at, cy, label, EHA_ROLE_MARKER);
	}
	clip_restore(p->cv, s);
	return 0;
}

int eha_chart_text(eha_chart *p, double x, double y, const char *s, int role)
{
	int cx, cy;
	if (eha_chart_cell(p, x, y, &cx, &cy) != 0)
		return 0;
	clip_save sv = area_clip(p);
	int n = eha_canvas_text(p->cv, cx, cy, s, role);
	clip_restore(p->cv, sv);
	return n;
}

/* data cells (series, markers, text) a box at (x, y, w, h) would cover */
static int covered(const eha_canvas *c, int x, int y, int w, int h)
{
	int n = 0;
	for (int r = y; r < y + h; r++)
		for (int k = x; k < x + w; k++) {
			int role = c->cells[r * c->w + k].role;
			n += role >= EHA_ROLE_SERIES0 || role == EHA_ROLE_MARKER
				|| role == EHA_ROLE_TEXT || role == EHA_ROLE_WARNING;
		}
	return n;
}

/* the two-cell sample of a legend entry */
static void legend_sample(eha_canvas *c, int x, int y, const eha_legend_entry *e)
{
	int utf = eha_canvas_utf8(c);
	char a[2] = { eha_ascii_glyph(e->role), '\0' };
	const char *g0, *g1;
	switch (e->kind) {
	case 0:  g0 = g1 = utf ? G_HLINE : a; break;
	case 1:  g0 = utf ? G_BULLET : a; g1 = " "; break;
	case 2:  g0 = g1 = utf ? G_SHADE : ":"; break;
	default: g0 = utf ? G_MARKER : "@"; g1 = " "; break;
	}
	eha_canvas_put(c, x, y, g0, e->role);
	eha_canvas_put(c, x + 1, y, g1, e->role);
}

int eha_chart_legend(eha_chart *p, int corner)
{
	if (!p->ready || p->nlegend == 0 || corner == EHA_LEGEND_NONE)
		return EHA_LEGEND_NONE;
	eha_canvas *c = p->cv;
	int utf = eha_canvas_utf8(c);
	int nw = 0;
	for (int i = 0; i < p->nlegend; i++)
		nw = imax(nw, eha_text_cells(p->legend[i].name));
	/* framed: "│ ── name │"; bare: "── name" */
	int framed = 1;
	int bw = nw + 7, bh = p->nlegend + 2;
	if (bw > p->aw || bh > p->ah) {
		framed = 0;
		bw = imin(nw + 3, p->aw);
		bh = imin(p->nlegend, p->ah);
	}
	int xs[4] = { p->ax + p->aw - bw, p->ax, p->ax + p->aw - bw, p->ax };
	int ys[4] = { p->ay, p->ay, p->ay + p->ah - bh, p->ay + p->ah - bh };
	int pick = corner - EHA_LEGEND_TR;
	if (corner == EHA_LEGEND_AUTO || pick < 0 || pick > 3) {
		int best = -1;
		for (int k = 0; k < 4; k++) {
			int n = covered(c, xs[k], ys[k], bw, bh);
			if (best < 0 || n < best) {
				best = n;
				pick = k;
			}
		}
	}
	int x = xs[pick], y = ys[pick];
	clip_save s = area_clip(p);
	if (framed) {
		for (int r = 0; r < bh; r++)
			for (int k = 0; k < bw; k++) {
				const char *g = " ";
				int edge_r = r == 0 || r == bh - 1, edge_k = k == 0 || k == bw - 1;
				if (edge_r && edge_k)
					g = !utf ? "+" : r == 0 ? (k == 0 ? G_TL : G_TR) : (k == 0 ? G_CORNER : G_BR);
				else if (edge_r)
					g = utf ? G_HLINE : "-";
				else if (edge_k)
					g = utf ? G_VLINE : "|";
				eha_canvas_put(c, x + k, y + r, g, g[0] == ' ' ? EHA_ROLE_NONE : EHA_ROLE_AXIS);
			}
		for (int i = 0; i < p->nlegend; i++) {
			legend_sample(c, x + 2, y + 1 + i, &p->legend[i]);
			eha_canvas_text(c, x + 5, y + 1 + i, p->legend[i].name, EHA_ROLE_TEXT);
		}
	} else {
		for (int i = 0; i < bh; i++) {
			legend_sample(c, x, y + i, &p->legend[i]);
			eha_canvas_put(c, x + 2, y + i, " ", EHA_ROLE_NONE);
			text_n(c, x + 3, y + i, p->legend[i].name, bw - 3, EHA_ROLE_TEXT);
		}
	}
	clip_restore(c, s);
	return pick + EHA_LEGEND_TR;
}

/* ---- bar chart -------------------------------------------------------- */

static void fmt_value(char *buf, size_t n, double v, int decimals)
{
	if (isnan(v))
		snprintf(buf, n, "n/a");
	else
		snprintf(buf, n, "%.*f", decimals, v);
}

int eha_barchart(eha_canvas *c, int x, int y, int w, int h, const eha_bar *bars,
	int n, const eha_barstyle *st, eha_err *err)
{
	static const eha_barstyle defaults = { 0.0, NULL, 1, 0.0, 0 };
	if (st == NULL)
		st = &defaults;
	if (x < 0 || y < 0 || w < 1 || h < 1 || x + w > c->w || y + h > c->h)
		return eha_err_set(err, "bar chart rectangle %dx%d at (%d,%d) is outside the %dx%d canvas",
			w, h, x, y, c->w, c->h);
	if (n < 0 || (n > 0 && bars == NULL))
		return eha_err_set(err, "bar chart: no bars");
	int dec = st->decimals < 0 ? 1 : imin(st->decimals, 9);
	int pct = st->total > 0.0 && isfinite(st->total);
	char buf[64];
	int vw = 0, pw = 0, lw = 0;
	double full = st->full;
	for (int i = 0; i < n; i++) {
		fmt_value(buf, sizeof buf, bars[i].value, dec);
		vw = imax(vw, (int)strlen(buf));
		if (pct) {
			fmt_value(buf, sizeof buf, 100.0 * bars[i].value / st->total, 1);
			pw = imax(pw, (int)strlen(buf));
		}
		lw = imax(lw, eha_text_cells(bars[i].label));
		if (!(st->full > 0.0) && isfinite(bars[i].value))
			full = fmax(full, fabs(bars[i].value));
	}
	if (st->label_w > 0)
		lw = st->label_w;
	int uw = has_text(st->unit) ? 1 + eha_text_cells(st->unit) : 0;
	int textw = vw + uw + (pct ? 2 + pw + 2 : 0);
	int bw = w - lw - 2 - 1 - textw;
	if (bw < 4 && lw > 6) {
		lw = imax(6, lw - (4 - bw));
		bw = w - lw - 2 - 1 - textw;
	}
	if (bw < 4)
		return eha_err_set(err, "bar chart needs %d columns, has %d",
			imin(lw, 6) + 2 + 4 + 1 + textw, w);
	int utf = eha_canvas_utf8(c);
	int rows = imin(n, h);
	clip_save s = { c->clip_x0, c->clip_y0, c->clip_x1, c->clip_y1 };
	eha_canvas_clip(c, x, y, w, h);
	for (int i = 0; i < rows; i++) {
		const eha_bar *b = &bars[i];
		int r = y + i, bx = x + lw + 2;
		int role = b->role > 0 ? b->role : EHA_ROLE_SERIES0;
		for (int k = x; k < x + w; k++)
			eha_canvas_put(c, k, r, " ", EHA_ROLE_NONE);
		text_n(c, x, r, b->label, lw, EHA_ROLE_LABEL);
		double frac = full > 0.0 && isfinite(b->value) ? fmin(1.0, fabs(b->value) / full) : 0.0;
		if (utf) {
			int e8 = (int)floor(frac * bw * 8 + 0.5);
			int k = 0;
			for (; k < e8 / 8; k++)
				eha_canvas_put(c, bx + k, r, G_FULL, role);
			if (e8 % 8)
				eha_canvas_put(c, bx + k, r, eighth[e8 % 8], role);
		} else {
			int cells = (int)floor(frac * bw + 0.5);
			for (int k = 0; k < cells; k++)
				eha_canvas_put(c, bx + k, r, "#", role);
		}
		int vx = bx + bw + 1;
		int len = (fmt_value(buf, sizeof buf, b->value, dec), (int)strlen(buf));
		eha_canvas_text(c, vx + vw - len, r, buf, EHA_ROLE_TEXT);
		vx += vw;
		if (uw) {
			eha_canvas_text(c, vx + 1, r, st->unit, EHA_ROLE_TEXT);
			vx += uw;
		}
		if (pct) {
			fmt_value(buf, sizeof buf, 100.0 * b->value / st->total, 1);
			len = (int)strlen(buf);
			eha_canvas_text(c, vx + 2 + pw - len, r, buf, EHA_ROLE_TEXT);
			eha_canvas_text(c, vx + 2 + pw + 1, r, "%", EHA_ROLE_TEXT);
		}
	}
	clip_restore(c, s);
	return rows;
}
