/*
** tui.c -- the workbench's frame: curses (init and done, colours by role,
** the status line, the help overlay), the key loop, the screens table, runs
** drawn live, and restoring the terminal on every way out.
**
** Shape (htop's ScreenManager/CRT split): tui.c owns the terminal and the
** common keys; a screen only draws its area and answers its own keys.  The
** loop redraws only when something changed (a key, a resize, a run's frame).
**
** Runs.  A simulation of this program takes milliseconds, so a run is
** *played* at a chosen speed (simulated seconds per wall second, 1x by
** default; '+'/'-' change it, "max" plays as fast as it computes): the
** progress callback, called after every output sample, waits until the wall
** clock catches up with the simulated time, and meanwhile polls the keys and
** draws a frame every 50 ms.  The partial result is the callback's
** argument; screens read it through tui_result(t, 0).  A stop key sets
** s->stop_request and the callback returns non-zero: the run stops and what
** was computed is kept (the session's business).
**
** Limits.  The CLI's --time-limit would kill a long interactive session if
** it counted from the start, so here it applies to each action separately:
** the deadline of the session's Lua state is re-armed before every key is
** handled and every frame is drawn, and a run's deadline is moved on by the
** time it spent waiting for the display (so it bounds computing, not
** watching).  --memory-limit applies to the session's state as a whole.
**
** Exit paths.  'q' and the end of the loop call crt_done (endwin, stderr
** replayed).  SIGINT/SIGTERM set a flag that the loop and the run callback
** poll (and interrupt a running script); a second one, or a crash (SIGSEGV,
** SIGBUS, SIGFPE, SIGILL, SIGABRT), restores the terminal in the handler and
** re-raises with the default action.  stderr goes to a temporary file while
** curses owns the screen (htop's redirectStderr) and is replayed at the end;
** not under AddressSanitizer, whose reports must stay visible.
*/
#include "tui/tui.h"

#include <errno.h>
#include <fcntl.h>
#include <langinfo.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <curses.h>

#include "lua/sandbox.h"
#include "plot/outfile.h"
#include "plot/tmpreg.h"
#include "study/run.h"
#include "tui/canvas.h"

#if defined(__SANITIZE_ADDRESS__)
#define TUI_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TUI_ASAN 1
#endif
#endif

_Static_assert((int)TUI_ROLE_TITLE == (int)EHA_ROLE_COUNT, "tui.h's roles follow the canvas roles");

const tui_screen *const tui_screens[] = {
	&tui_screen_step, &tui_screen_power, &tui_screen_oppoints, &tui_screen_params, &tui_screen_console,
	&tui_screen_freq, &tui_screen_design, NULL
};

/* playback speeds ('+' and '-'); 0 is "max" */
static const double speeds[] = { 0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0, 0.0 };
#define NSPEEDS ((int)(sizeof speeds / sizeof speeds[0]))
#define FRAME_S 0.05        /* a frame every 50 ms while a run plays: 20 frames/s */
#define POLL_S 0.01         /* keys polled at least every 10 ms while a run plays */

static const char common_help[] =
	"1-7        show a screen: Step, Power, Operating points, Parameters, Console,\n"
	"           Frequency, Design\n"
	"F2-F8      the same, also while the Console's prompt takes the printable keys\n"
	"Tab S-Tab  next / previous screen\n"
	"r          run the step test of the selected actuator (again; Frequency: the sweep)\n"
	"x Esc      stop the run in progress (what was computed is kept), or the sweep\n"
	"+ -        faster / slower playback of runs (0.1x ... 100x, max)\n"
	"a A        next / previous actuator of the script\n"
	"l          load the script again (after editing it)\n"
	"g          plot this screen with gnuplot (a window with a display, else a PNG in --out)\n"
	"?  F1      this help (any key closes it)\n"
	"q  C-c     quit\n";

/* ---- curses and signals ------------------------------------------------ */

/*
** The workbench's state is the tui struct (tui.h), passed to everything
** below.  What stays at file level is what the signal handlers use: a
** handler gets only the signal number, so it can reach nothing but
** file-level data.  on_quit reads g_signal and g_s (to interrupt a runaway
** script); on_fatal, the crash handler, reads g_curses and restores stderr
** through g_saved_stderr and g_err_fd (stderr_restore).  The flags the loop
** polls are volatile sig_atomic_t; the descriptors are plain ints, which
** on_fatal uses only on its way to the default action.
*/
static volatile sig_atomic_t g_signal;      /* SIGINT or SIGTERM received */
static volatile sig_atomic_t g_curses;      /* curses is active: restore on a crash */
static tui_session *volatile g_s;           /* the session, for interrupting its script */
static int g_saved_stderr = -1;             /* the real stderr while curses runs */
static int g_err_fd = -1;                   /* the temporary file stderr goes to */

_Static_assert(sizeof(chtype) <= sizeof(unsigned long), "tui.h keeps chtype attributes as unsigned long");

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* stderr back to the terminal and what was written meanwhile onto it;
   only async-signal-safe calls, since crash handlers use it */
static void stderr_restore(void)
{
	if (g_saved_stderr < 0)
		return;
	dup2(g_saved_stderr, STDERR_FILENO);
	close(g_saved_stderr);
	g_saved_stderr = -1;
	if (g_err_fd >= 0) {
		char buf[4096];
		ssize_t n;
		lseek(g_err_fd, 0, SEEK_SET);
		while ((n = read(g_err_fd, buf, sizeof buf)) > 0)
			if (write(STDERR_FILENO, buf, (size_t)n) < 0)
				break;
		close(g_err_fd);
		g_err_fd = -1;
	}
}

static void stderr_capture(void)
{
#ifndef TUI_ASAN
	char path[] = "/tmp/ehalab-stderr-XXXXXX";
	int fd = mkstemp(path);
	if (fd < 0)
		return;
	unlink(path);
	fflush(stderr);
	g_saved_stderr = dup(STDERR_FILENO);
	if (g_saved_stderr < 0 || dup2(fd, STDERR_FILENO) < 0) {
		close(fd);
		if (g_saved_stderr >= 0)
			close(g_saved_stderr);
		g_saved_stderr = -1;
		return;
	}
	g_err_fd = fd;
#endif
}

static void crt_done(void)
{
	if (g_curses) {
		g_curses = 0;
		curs_set(1);
		endwin();
	}
	fflush(stderr);
	stderr_restore();
}

/* a crash: the terminal back first, then the default action (a core dump) */
static void on_fatal(int sig)
{
	eha_tmpreg_unlink_all();            /* nothing half-written stays in --out */
	if (g_curses) {
		g_curses = 0;
		endwin();
	}
	stderr_restore();
	signal(sig, SIG_DFL);
	raise(sig);
}

/*
** A console line or an action stuck past --time-limit (or Ctrl-C) in C code
** or a __gc finalizer, where nothing can interrupt it (sandbox.c's watchdog,
** on its own thread, after removing the temporaries of outputs): the
** terminal back, the message, the end.  Abandoning only the line is not
** sound -- a longjmp out of the stuck C function leaves the Lua state
** inconsistent, and the session's state cannot be given up to a thread that
** keeps running.  endwin() from this thread is safe enough: the stuck
** thread is in the script's C function, not in curses.
*/
static void on_hard_stop(const char *msg, int status)
{
	if (g_curses) {
		g_curses = 0;
		endwin();
	}
	stderr_restore();
	char line[800];
	int n = snprintf(line, sizeof line, "ehalab: %s\n(the workbench could not abandon the action and ended; "
	                 "start it again to go on)\n", msg);
	if (n > 0 && write(STDERR_FILENO, line, (size_t)n < sizeof line ? (size_t)n : sizeof line - 1) < 0)
		status = 2;
	_exit(status);
}

/* SIGINT, SIGTERM: ask the loop to end; the second one ends it now */
static void on_quit(int sig)
{
	if (g_signal)
		on_fatal(sig);
	g_signal = sig;
	/* a run stops through the progress callback, which polls g_signal; a
	   runaway console line or script is interrupted */
	tui_session *s = g_s;
	if (s != NULL && !s->running && s->L != NULL) {
		s->interrupt = 1;
		eha_lua_interrupt(s->L);
	}
}

static void signals_install(void)
{
	eha_lua_on_hard_stop(on_hard_stop);
	struct sigaction sa = { 0 };
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_quit;
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sa.sa_handler = on_fatal;
	sa.sa_flags = SA_RESETHAND;
	static const int fatal[] = { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT };
	for (size_t i = 0; i < sizeof fatal / sizeof fatal[0]; i++)
		sigaction(fatal[i], &sa, NULL);
	/* gnuplot may go away while we write to it: an error, not a death */
	signal(SIGPIPE, SIG_IGN);
}

/* one colour pair per role; attributes alone without colours (monochrome, NO_COLOR) */
static void colours_init(tui *t)
{
	const char *nc = getenv("NO_COLOR");
	t->color = has_colors() && !(nc != NULL && nc[0] != '\0');
	static const struct { short fg, bg; chtype mono, extra; } scheme[TUI_ROLE_COUNT] = {
		[EHA_ROLE_NONE] = { -1, -1, A_NORMAL, A_NORMAL },
		[EHA_ROLE_AXIS] = { -1, -1, A_NORMAL, A_NORMAL },
		[EHA_ROLE_GRID] = { -1, -1, A_DIM, A_DIM },
		[EHA_ROLE_LABEL] = { -1, -1, A_NORMAL, A_NORMAL },
		[EHA_ROLE_TEXT] = { -1, -1, A_NORMAL, A_NORMAL },
		[EHA_ROLE_BAND] = { COLOR_GREEN, -1, A_DIM, A_NORMAL },
		[EHA_ROLE_MARKER] = { COLOR_MAGENTA, -1, A_BOLD, A_BOLD },
		[EHA_ROLE_WARNING] = { COLOR_RED, -1, A_BOLD, A_BOLD },
		[EHA_ROLE_SERIES0 + 0] = { COLOR_CYAN, -1, A_BOLD, A_BOLD },
		[EHA_ROLE_SERIES0 + 1] = { COLOR_YELLOW, -1, A_NORMAL, A_NORMAL },
		[EHA_ROLE_SERIES0 + 2] = { COLOR_MAGENTA, -1, A_DIM, A_NORMAL },
		[EHA_ROLE_SERIES0 + 3] = { COLOR_GREEN, -1, A_NORMAL, A_NORMAL },
		[EHA_ROLE_SERIES0 + 4] = { COLOR_BLUE, -1, A_BOLD, A_BOLD },
		[EHA_ROLE_SERIES0 + 5] = { COLOR_RED, -1, A_NORMAL, A_NORMAL },
		[EHA_ROLE_SERIES0 + 6] = { COLOR_WHITE, -1, A_DIM, A_NORMAL },
		[EHA_ROLE_SERIES0 + 7] = { COLOR_CYAN, -1, A_NORMAL, A_NORMAL },
		[TUI_ROLE_TITLE] = { -1, -1, A_BOLD, A_BOLD },
		[TUI_ROLE_STATUS] = { COLOR_BLACK, COLOR_CYAN, A_REVERSE, A_NORMAL },
		[TUI_ROLE_ERROR] = { COLOR_WHITE, COLOR_RED, A_REVERSE | A_BOLD, A_BOLD },
		[TUI_ROLE_KEY] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD },
		[TUI_ROLE_DIM] = { -1, -1, A_DIM, A_DIM },
		[TUI_ROLE_GOOD] = { COLOR_GREEN, -1, A_NORMAL, A_BOLD },
		[TUI_ROLE_BAD] = { COLOR_RED, -1, A_BOLD | A_UNDERLINE, A_BOLD },
		[TUI_ROLE_SELECT] = { -1, -1, A_REVERSE, A_REVERSE },
		[TUI_ROLE_TIGHT] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD },
	};
	if (t->color) {
		start_color();
		int defaults = use_default_colors() == OK;
		for (int r = 0; r < TUI_ROLE_COUNT; r++) {
			short fg = scheme[r].fg, bg = scheme[r].bg;
			if (!defaults) {
				fg = fg < 0 ? COLOR_WHITE : fg;
				bg = bg < 0 ? COLOR_BLACK : bg;
			}
			if (r + 1 < COLOR_PAIRS && init_pair((short)(r + 1), fg, bg) == OK)
				t->attr[r] = COLOR_PAIR(r + 1) | scheme[r].extra;
			else
				t->attr[r] = scheme[r].mono;
		}
		/* the default role keeps the terminal's own colours */
		t->attr[EHA_ROLE_NONE] = A_NORMAL;
	} else {
		for (int r = 0; r < TUI_ROLE_COUNT; r++)
			t->attr[r] = scheme[r].mono;
	}
}

#if defined(__SANITIZE_ADDRESS__)
/*
** A failed newterm() leaves ncurses' "pre-screen" (new_prescr, libtinfo)
** allocated, with no call to free it; LeakSanitizer would turn the clear
** "unknown terminal" exit 2 into exit 1.  Not ehalab's leak: suppressed by
** name, in sanitizer builds only.
*/
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
	return "leak:new_prescr\n";
}
#endif

/*
** initscr() does not return on an unknown terminal: it prints "Error
** opening terminal" and exits 1 -- into the captured stderr, so the user saw
** nothing.  newterm() returns NULL instead, and the reason is said here.
** Returns -1 with the message printed.
*/
static int crt_init(tui *t)
{
	const char *term = getenv("TERM");
	if (term == NULL || term[0] == '\0') {
		fprintf(stderr, "ehalab: TERM is not set: the workbench needs to know the terminal type "
		        "(e.g. TERM=xterm-256color); use 'ehalab run' or 'ehalab test' for batch work\n");
		return -1;
	}
	/* ESC alone must stop a run at once, not after the default second */
	if (getenv("ESCDELAY") == NULL)
		setenv("ESCDELAY", "25", 1);
	stderr_capture();
	SCREEN *scr = newterm(NULL, stdout, stdin);
	if (scr == NULL) {
		stderr_restore();
		fprintf(stderr, "ehalab: cannot initialise the terminal: TERM=%s is not a terminal type this system "
		        "knows (no terminfo entry; try TERM=xterm-256color); use 'ehalab run' or 'ehalab test' for "
		        "batch work\n", term);
		return -1;
	}
	/* a terminal that cannot move the cursor (TERM=dumb) would scroll garbage */
	char *cup = tigetstr("cup");
	if (cup == NULL || cup == (char *)-1) {
		endwin();
		delscreen(scr);
		stderr_restore();
		fprintf(stderr, "ehalab: cannot use the terminal: TERM=%s cannot move the cursor, which the workbench "
		        "draws with (try TERM=xterm-256color); use 'ehalab run' or 'ehalab test' for batch work\n", term);
		return -1;
	}
	g_curses = 1;
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	curs_set(0);
	timeout(50);
	colours_init(t);
	t->rows = LINES;
	t->cols = COLS;
	return 0;
}

/* ---- drawing helpers for the screens ----------------------------------- */

static chtype role_attr(const tui *t, int role)
{
	return role >= 0 && role < TUI_ROLE_COUNT ? (chtype)t->attr[role] : A_NORMAL;
}

/* bytes of the first `cells` characters of s (one cell each, as the canvas assumes) */
static size_t utf8_prefix(const char *s, int cells)
{
	size_t i = 0;
	while (s[i] && cells > 0) {
		i++;
		while ((s[i] & 0xC0) == 0x80)
			i++;
		cells--;
	}
	return i;
}

void tui_text(tui *t, int y, int x, int role, const char *text)
{
	if (text == NULL || y < 0 || y >= t->rows || x >= t->cols)
		return;
	if (x < 0) {
		text += utf8_prefix(text, -x);
		x = 0;
	}
	char line[1024];
	size_t n = utf8_prefix(text, t->cols - x);
	if (n >= sizeof line)
		n = utf8_prefix(text, (int)(sizeof line / 4));
	memcpy(line, text, n);
	line[n] = '\0';
	/* control bytes would move the cursor: show them as '?' */
	for (size_t i = 0; i < n; i++)
		if ((unsigned char)line[i] < 0x20 || line[i] == 0x7f)
			line[i] = '?';
	attrset(role_attr(t, role));
	mvaddstr(y, x, line);
	attrset(A_NORMAL);
}

void tui_blit(tui *t, const struct eha_canvas *c, int y, int x)
{
	if (c == NULL)
		return;
	char run[4096];
	for (int r = 0; r < c->h; r++) {
		int yy = y + r;
		if (yy < 0 || yy >= t->rows)
			continue;
		int cx = 0;
		while (cx < c->w) {
			/* a run of cells with one role goes out in one addstr */
			int role = c->cells[(size_t)r * (size_t)c->w + (size_t)cx].role;
			int x0 = cx;
			size_t len = 0;
			while (cx < c->w && c->cells[(size_t)r * (size_t)c->w + (size_t)cx].role == role &&
			       len + 5 < sizeof run) {
				const char *g = c->cells[(size_t)r * (size_t)c->w + (size_t)cx].g;
				size_t gl = strlen(g);
				if (gl == 0) {
					g = " ";
					gl = 1;
				}
				memcpy(run + len, g, gl);
				len += gl;
				cx++;
			}
			run[len] = '\0';
			int xx = x + x0;
			if (xx >= t->cols)
				break;
			const char *p = run;
			if (xx < 0) {
				p += utf8_prefix(run, -xx);
				xx = 0;
			}
			size_t keep = utf8_prefix(p, t->cols - xx);
			char save = p[keep];
			((char *)p)[keep] = '\0';
			attrset(role_attr(t, role));
			mvaddstr(yy, xx, p);
			((char *)p)[keep] = save;
		}
	}
	attrset(A_NORMAL);
}

void tui_status(tui *t, int error, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(t->status, sizeof t->status, fmt, ap);
	va_end(ap);
	/* one line: a multi-line Lua message shows its first line */
	char *nl = strchr(t->status, '\n');
	if (nl)
		*nl = '\0';
	t->status_error = error;
	t->redraw = 1;
}

int tui_pixmode(const tui *t)
{
	return t->utf8 ? EHA_PIX_BRAILLE : EHA_PIX_ASCII;
}

const struct eha_result *tui_result(const tui *t, int which)
{
	const tui_session *s = t->s;
	if (s == NULL)
		return NULL;
	if (s->running && t->live) {
		if (which == 0)
			return t->live;
		/* the session may not have moved the latest result to prev yet */
		return s->run && s->run != t->live ? s->run : s->prev;
	}
	return which == 0 ? s->run : s->prev;
}

const double *tui_series(const struct eha_result *r, const char *channel, int *n)
{
	if (r == NULL || r->cls == NULL)
		return NULL;
	int c = eha_result_find(r->cls, channel);
	if (c < 0)
		return NULL;
	if (n)
		*n = r->n;
	return eha_result_series(r, c);
}

/* ---- the frame: screen, status line, help, too small -------------------- */

static const tui_screen *current(const tui *t)
{
	return tui_screens[t->screen];
}

static int nscreens(void)
{
	int n = 0;
	while (tui_screens[n])
		n++;
	return n;
}

static void fill_row(tui *t, int y, int role)
{
	attrset(role_attr(t, role));
	mvhline(y, 0, ' ', t->cols);
	attrset(A_NORMAL);
}

static void format_speed(const tui *t, char *buf, size_t n)
{
	if (t->speed <= 0.0)
		snprintf(buf, n, "max");
	else
		snprintf(buf, n, "%gx", t->speed);
}

/* the two bottom rows: the state bar and the message line */
static void draw_status(tui *t)
{
	tui_session *s = t->s;
	int y = t->rows - 2;
	char buf[512], st[200], spd[16];
	const eha_result *r = tui_result(t, 0);
	format_speed(t, spd, sizeof spd);
	int own = 0;
	if (t->task[0])
		snprintf(st, sizeof st, "%s", t->task), own = 1;
	else if (!s->running && current(t)->state && current(t)->state(t, st, sizeof st))
		own = 1;
	else if (s->running)
		snprintf(st, sizeof st, "running t = %.3f s (%s)", r && r->n > 0 ? eha_result_series(r, 0)[r->n - 1] : 0.0, spd);
	else if (r == NULL)
		snprintf(st, sizeof st, "no run yet (r runs, %s)", spd);
	else if (s->run_message[0] && r->status == EHA_ODE_STOPPED)
		snprintf(st, sizeof st, "stopped at t = %.3f s", r->n > 0 ? eha_result_series(r, 0)[r->n - 1] : 0.0);
	else if (s->run_message[0])
		snprintf(st, sizeof st, "failed: %.150s", s->run_message);
	else
		snprintf(st, sizeof st, "done");
	const char *act = s->nact > 0 ? s->act[s->cur].name : "no actuator";
	int len = snprintf(buf, sizeof buf, " %s | %s | %s", current(t)->name, act, st);
	if (r && !s->running && !own && len > 0 && (size_t)len < sizeof buf) {
		double solve = s->run_wall - t->run_waited;
		snprintf(buf + len, sizeof buf - (size_t)len, " | %ld steps, %ld RHS, %ld events | wall %.2f s, solver %.1f ms",
		         r->stats.steps, r->stats.rhs_calls, r->stats.events, s->run_wall,
		         1e3 * (solve > 0.0 ? solve : r->wall_time));
	}
	fill_row(t, y, TUI_ROLE_STATUS);
	tui_text(t, y, 0, TUI_ROLE_STATUS, buf);
	const char *hint = " ?:help ";
	if ((int)strlen(buf) + 9 < t->cols)
		tui_text(t, y, t->cols - 8, TUI_ROLE_STATUS, hint);
	move(t->rows - 1, 0);
	clrtoeol();
	if (t->status[0])
		tui_text(t, t->rows - 1, 0, t->status_error ? TUI_ROLE_ERROR : TUI_ROLE_NONE, t->status);
	else if (s->error[0])
		tui_text(t, t->rows - 1, 0, TUI_ROLE_ERROR, s->error);
}

/* the help overlay: a framed box over the screen */
static void draw_help(tui *t)
{
	const char *sh = current(t)->help;
	const char *parts[2] = { common_help, sh };
	int lines = 0, width = 0;
	for (int k = 0; k < 2; k++) {
		const char *p = parts[k];
		while (p && *p) {
			const char *e = strchr(p, '\n');
			int l = (int)(e ? e - p : (long)strlen(p));
			char tmp[256];
			snprintf(tmp, sizeof tmp, "%.*s", l, p);
			int cells = eha_text_cells(tmp);
			if (cells > width)
				width = cells;
			lines++;
			p = e ? e + 1 : p + l;
		}
	}
	int h = lines + 5, w = width + 4;
	if (w > t->cols)
		w = t->cols;
	if (h > t->rows - 2)
		h = t->rows - 2;
	int y0 = (t->rows - 2 - h) / 2, x0 = (t->cols - w) / 2;
	if (y0 < 0)
		y0 = 0;
	for (int y = y0; y < y0 + h; y++) {
		move(y, x0);
		attrset(A_NORMAL);
		for (int x = 0; x < w; x++)
			addch(' ');
	}
	attrset(role_attr(t, EHA_ROLE_AXIS));
	mvhline(y0, x0, ACS_HLINE, w);
	mvhline(y0 + h - 1, x0, ACS_HLINE, w);
	mvvline(y0, x0, ACS_VLINE, h);
	mvvline(y0, x0 + w - 1, ACS_VLINE, h);
	mvaddch(y0, x0, ACS_ULCORNER);
	mvaddch(y0, x0 + w - 1, ACS_URCORNER);
	mvaddch(y0 + h - 1, x0, ACS_LLCORNER);
	mvaddch(y0 + h - 1, x0 + w - 1, ACS_LRCORNER);
	char title[96];
	snprintf(title, sizeof title, " Help: keys (%s screen) ", current(t)->name);
	tui_text(t, y0, x0 + 2, TUI_ROLE_TITLE, title);
	int y = y0 + 1;
	for (int k = 0; k < 2 && y < y0 + h - 1; k++) {
		const char *p = parts[k];
		if (k == 1) {
			if (!p || !*p)
				break;
			y++;
			char sub[96];
			snprintf(sub, sizeof sub, "%s screen:", current(t)->name);
			tui_text(t, y++, x0 + 2, TUI_ROLE_TITLE, sub);
		} else
			tui_text(t, y++, x0 + 2, TUI_ROLE_TITLE, "Everywhere:");
		while (p && *p && y < y0 + h - 1) {
			const char *e = strchr(p, '\n');
			int l = (int)(e ? e - p : (long)strlen(p));
			char tmp[256];
			snprintf(tmp, sizeof tmp, "%.*s", l, p);
			/* the key column (up to the first double space) highlighted */
			char *gap = strstr(tmp, "  ");
			char keypart[64] = "";
			if (gap && gap - tmp < (long)sizeof keypart) {
				snprintf(keypart, sizeof keypart, "%.*s", (int)(gap - tmp), tmp);
				tui_text(t, y, x0 + 2, TUI_ROLE_NONE, tmp);
				if (x0 + 2 + w - 4 < t->cols)
					tui_text(t, y, x0 + 2, TUI_ROLE_KEY, keypart);
			} else
				tui_text(t, y, x0 + 2, TUI_ROLE_NONE, tmp);
			/* keep the frame when a line is cut */
			attrset(role_attr(t, EHA_ROLE_AXIS));
			mvaddch(y, x0 + w - 1, ACS_VLINE);
			attrset(A_NORMAL);
			y++;
			p = e ? e + 1 : p + l;
		}
	}
}

/* The whole frame.  The screen gets rows - 2 rows; the last two are the status. */
static void draw_frame(tui *t)
{
	t->rows = LINES;
	t->cols = COLS;
	erase();
	if (t->rows < t->min_rows || t->cols < t->min_cols) {
		char msg[160];
		snprintf(msg, sizeof msg, "terminal too small: %dx%d, the workbench needs at least %dx%d (q quits)",
		         t->cols, t->rows, t->min_cols, t->min_rows);
		/* word-wrapped into what there is, nothing else */
		int y = t->rows / 2 - 1, len = (int)strlen(msg), p = 0;
		if (y < 0)
			y = 0;
		while (p < len && y < t->rows) {
			int take = len - p < t->cols ? len - p : t->cols;
			if (p + take < len) {
				int b = take;
				while (b > 0 && msg[p + b] != ' ')
					b--;
				if (b > 0)
					take = b;
			}
			char line[160];
			snprintf(line, sizeof line, "%.*s", take, msg + p);
			tui_text(t, y++, 0, EHA_ROLE_WARNING, line);
			p += take;
			while (msg[p] == ' ')
				p++;
		}
		refresh();
		return;
	}
	current(t)->draw(t, t->rows - 2, t->cols);
	draw_status(t);
	if (t->help)
		draw_help(t);
	refresh();
	t->redraw = 0;
}

/* ---- actions ------------------------------------------------------------ */

/* the session re-arms its state's deadline before every call into Lua
   (session.c); what is left here is the state a signal interrupts */
static void arm_limit(tui *t)
{
	g_s = t->s;
}

static void set_speed(tui *t, int dir)
{
	int k = 0;
	while (k < NSPEEDS - 1 && speeds[k] != t->speed)
		k++;
	k += dir;
	if (k < 0)
		k = 0;
	if (k >= NSPEEDS)
		k = NSPEEDS - 1;
	t->speed = speeds[k];
	if (t->s->running && t->live && t->live->n > 0) {
		t->anchor_wall = now_s();
		t->anchor_sim = eha_result_series(t->live, 0)[t->live->n - 1];
	}
	char spd[16];
	format_speed(t, spd, sizeof spd);
	tui_status(t, 0, "playback speed %s%s", spd, t->speed > 0 ? " (simulated s per wall s)" : " (as fast as it computes)");
}

static void show_screen(tui *t, int k)
{
	if (k >= 0 && k < nscreens() && k != t->screen) {
		t->screen = k;
		t->help = 0;
	}
	t->redraw = 1;
}

/* the keys that act the same whether a run plays or not: playback speed,
   help, and the screens; 1 when ch was one of them */
static int view_key(tui *t, int ch)
{
	switch (ch) {
	case '+': case '=':
		set_speed(t, 1);
		return 1;
	case '-': case '_':
		set_speed(t, -1);
		return 1;
	case '?': case KEY_F(1):
		t->help = 1;
		return 1;
	case '\t':
		show_screen(t, (t->screen + 1) % nscreens());
		return 1;
	case KEY_BTAB:
		show_screen(t, (t->screen + nscreens() - 1) % nscreens());
		return 1;
	}
	for (int k = 0; tui_screens[k]; k++)
		if (ch == tui_screens[k]->key || ch == KEY_F(2 + k)) {
			show_screen(t, k);
			return 1;
		}
	return 0;
}

/* keys while a run plays: screens, help, speed, resize, stop, quit */
static void run_key(tui *t, int ch)
{
	tui_session *s = t->s;
	if (ch == KEY_RESIZE) {
		t->redraw = 1;
		return;
	}
	if (t->help) {
		t->help = 0;
		t->redraw = 1;
		return;
	}
	switch (ch) {
	case 'x': case 'X': case 27:
		s->stop_request = 1;
		break;
	case 'q': case 'Q':
		s->stop_request = 1;
		t->quit = 1;
		break;
	default:
		view_key(t, ch);
		break;
	}
	t->redraw = 1;
}


/* one frame of a playing run, timed for the bench */
static void run_frame(tui *t)
{
	double a = now_s();
	draw_frame(t);
	t->draw_time += now_s() - a;
	t->frames_drawn++;
}

/*
** The run hook (s->on_progress, called by the session after every output sample):
** wait until the wall clock reaches the sample's time at the chosen speed,
** polling keys every 10 ms and drawing every 50 ms; non-zero stops the run.
** Everything spent here is "waited", not solver time.
*/
static int on_progress(void *user, tui_session *s)
{
	tui *t = user;
	const eha_result *r = s->run;
	double enter = now_s();
	if (r == NULL)
		return s->stop_request;
	t->live = r;
	double tsim = r->n > 0 ? eha_result_series(r, 0)[r->n - 1] : 0.0;
	int waiting = 0;
	for (;;) {
		double w = now_s();
		if (w - t->last_poll >= POLL_S) {
			t->last_poll = w;
			int ch;
			while ((ch = getch()) != ERR)
				run_key(t, ch);
		}
		if (g_signal)
			s->stop_request = 1, t->quit = 1;
		if (s->stop_request)
			break;
		if (w - t->last_frame >= FRAME_S) {
			t->last_frame = w;
			run_frame(t);
		}
		if (t->speed <= 0.0)
			break;
		/* the sample is due when the play clock reaches it */
		double due = t->anchor_wall + (tsim - t->anchor_sim) / t->speed;
		double left = due - now_s();
		/* the solver may run ahead by up to a frame: waking it for every
		   sample would cost more than the solving (cold caches) */
		if (left <= (waiting ? 0.0 : FRAME_S))
			break;
		waiting = 1;
		double nap = left < POLL_S ? left : POLL_S;
		double to_frame = t->last_frame + FRAME_S - now_s();
		if (to_frame > 0.0 && to_frame < nap)
			nap = to_frame;
		struct timespec ts = { 0, (long)(nap * 1e9) };
		nanosleep(&ts, NULL);
	}
	double spent = now_s() - enter;
	t->run_waited += spent;
	/* the time limit bounds computing, not watching */
	if (s->L) {
		eha_lua_ctx *c = lx_ctx(s->L);
		if (c && c->deadline > 0.0)
			c->deadline = c->deadline + spent;   /* atomic: load, store (no += on an atomic double) */
	}
	return s->stop_request ? 1 : 0;
}

static void do_run(tui *t)
{
	tui_session *s = t->s;
	if (s->nact == 0) {
		tui_status(t, 1, "no actuator to run: the script did not load (l loads it again)");
		return;
	}
	eha_err err = { "" };
	arm_limit(t);
	s->stop_request = 0;
	t->live = NULL;
	t->run_waited = 0.0;
	t->draw_time = 0.0;
	t->frames_drawn = 0;
	t->run_start = now_s();
	t->anchor_wall = t->run_start;
	t->anchor_sim = 0.0;
	t->last_frame = t->last_poll = 0.0;
	tui_status(t, 0, "running the step test (x or Esc stops it)");
	nodelay(stdscr, TRUE);
	int rc = tui_session_run(s, &err);
	t->live = NULL;
	timeout(50);
	double wall = now_s() - t->run_start;
	t->frames = t->frames_drawn;
	t->frame_time = t->frames_drawn > 0 ? wall / (double)t->frames_drawn : 0.0;
	if (rc < 0)
		tui_status(t, 1, "run failed: %s", err.msg[0] ? err.msg : s->error);
	else if (rc > 0)
		tui_status(t, s->stop_request ? 0 : 1, "%s", s->run_message[0] ? s->run_message : "the run stopped");
	else
		tui_status(t, 0, "run done: %ld frames in %.2f s (%.1f frames/s)", t->frames_drawn, wall,
		           wall > 0 ? (double)t->frames_drawn / wall : 0.0);
	s->stop_request = 0;
	t->redraw = 1;
}

double tui_now(void)
{
	return now_s();
}

void tui_run(tui *t)
{
	do_run(t);
}

/*
** A screen's task (tui.h): the frame's keys (run_key) every POLL_S, a
** frame every FRAME_S, step in between.  The loop naps POLL_S when step
** did not take that long itself, so that a task that only waits for its
** threads costs no CPU.
*/
void tui_task(tui *t, int (*step)(tui *t, void *user), void *user)
{
	tui_session *s = t->s;
	s->stop_request = 0;
	nodelay(stdscr, TRUE);
	double last_frame = 0.0, last_poll = 0.0;
	for (;;) {
		double a = now_s();
		if (!step(t, user))
			break;
		double w = now_s();
		if (w - last_poll >= POLL_S) {
			last_poll = w;
			int ch;
			while ((ch = getch()) != ERR)
				run_key(t, ch);
		}
		if (g_signal)
			s->stop_request = 1, t->quit = 1;
		if (w - last_frame >= FRAME_S) {
			last_frame = w;
			arm_limit(t);
			draw_frame(t);
		}
		double took = now_s() - a;
		if (took < POLL_S && !s->stop_request) {
			struct timespec ts = { 0, (long)((POLL_S - took) * 1e9) };
			nanosleep(&ts, NULL);
		}
	}
	timeout(50);
	t->task[0] = '\0';
	s->stop_request = 0;
	t->redraw = 1;
}

static void do_load(tui *t, const char *path)
{
	tui_session *s = t->s;
	eha_err err = { "" };
	tui_status(t, 0, "loading %s ...", path);
	draw_frame(t);
	if (tui_session_load(s, path, &err) < 0)
		tui_status(t, 1, "%s", err.msg[0] ? err.msg : "the script did not load (see the Console)");
	else
		tui_status(t, 0, "loaded %s: %d actuator%s", path, s->nact, s->nact == 1 ? "" : "s");
	arm_limit(t);
}

/* gnuplot from PATH (or $EHALAB_GNUPLOT) can be run */
static int have_gnuplot(void)
{
	const char *prog = getenv("EHALAB_GNUPLOT");
	if (prog == NULL || !*prog)
		prog = "gnuplot";
	if (strchr(prog, '/'))
		return access(prog, X_OK) == 0;
	const char *path = getenv("PATH");
	if (path == NULL)
		return 0;
	char buf[PATH_MAX];
	for (const char *p = path; *p;) {
		const char *e = strchr(p, ':');
		size_t l = e ? (size_t)(e - p) : strlen(p);
		snprintf(buf, sizeof buf, "%.*s/%s", (int)l, l ? p : ".", prog);
		if (access(buf, X_OK) == 0)
			return 1;
		p = e ? e + 1 : p + l;
	}
	return 0;
}

/* 'g': a window when there is a display, else a new PNG in the output folder */
static void do_export(tui *t)
{
	const tui_screen *sc = current(t);
	if (sc->export_plot == NULL) {
		tui_status(t, 1, "the %s screen has no plot to export", sc->name);
		return;
	}
	eha_err err = { "" };
	const char *display = getenv("DISPLAY");
	const char *wayland = getenv("WAYLAND_DISPLAY");
	int window = ((display && *display) || (wayland && *wayland)) && have_gnuplot();
	char path[PATH_MAX];
	if (!window) {
		const char *dir = t->s->opts.out_dir ? t->s->opts.out_dir : ".";
		if (eha_mkdir_p(dir, &err) < 0) {
			tui_status(t, 1, "%s", err.msg);
			return;
		}
		/* a screen name as a file name: lower case, spaces to '-' */
		char base[64];
		size_t k = 0;
		for (const char *p = sc->name; *p && k + 1 < sizeof base; p++)
			base[k++] = *p == ' ' ? '-' : (char)((*p >= 'A' && *p <= 'Z') ? *p - 'A' + 'a' : *p);
		base[k] = '\0';
		struct stat st;
		for (int n = 1; n < 10000; n++) {
			snprintf(path, sizeof path, "%s/ehalab-%s-%d.png", dir, base, n);
			if (stat(path, &st) != 0)
				break;
		}
	}
	arm_limit(t);
	tui_status(t, 0, "plotting ...");
	draw_frame(t);
	if (sc->export_plot(t, window ? NULL : path, &err) < 0)
		tui_status(t, 1, "plot: %s", err.msg[0] ? err.msg : "failed");
	else if (window)
		tui_status(t, 0, "plot: sent to a gnuplot window");
	else {
		char full[PATH_MAX];
		tui_status(t, 0, "plot written to %s", realpath(path, full) ? full : path);
	}
}

static void next_actuator(tui *t, int dir)
{
	tui_session *s = t->s;
	if (s->nact <= 1) {
		tui_status(t, 0, s->nact == 1 ? "the script defines one actuator" : "no actuator");
		return;
	}
	tui_session_select(s, (s->cur + dir + s->nact) % s->nact);
	tui_status(t, 0, "actuator %d of %d: %s (r runs it)", s->cur + 1, s->nact, s->act[s->cur].name);
}

/* a key outside a run: the screen first, then the common keys */
static void on_key(tui *t, int ch)
{
	if (ch == KEY_RESIZE) {
		t->redraw = 1;
		return;
	}
	/* an error stays highlighted until the next key */
	if (t->status_error) {
		t->status_error = 0;
		t->redraw = 1;
	}
	if (t->help) {
		t->help = 0;
		t->redraw = 1;
		if (ch != 'q')
			return;
	}
	if (t->rows < t->min_rows || t->cols < t->min_cols) {
		if (ch == 'q' || ch == 'Q')
			t->quit = 1;
		return;
	}
	const tui_screen *sc = current(t);
	arm_limit(t);
	if (sc->on_key && sc->on_key(t, ch)) {
		t->redraw = 1;
		return;
	}
	t->redraw = 1;
	switch (ch) {
	case 'q': case 'Q':
		t->quit = 1;
		break;
	case 'r': case 'R':
		do_run(t);
		break;
	case 'x': case 'X': case 27:
		tui_status(t, 0, "no run in progress");
		break;
	case 'a':
		next_actuator(t, 1);
		break;
	case 'A':
		next_actuator(t, -1);
		break;
	case 'l': case 'L':
		if (t->s->script[0]) {
			char path[sizeof t->s->script];
			memcpy(path, t->s->script, sizeof path);
			do_load(t, path);
		} else
			tui_status(t, 1, "no script to load again");
		break;
	case 'g': case 'G':
		do_export(t);
		break;
	default:
		if (view_key(t, ch))
			return;
		if (ch >= 0x20 && ch < 0x7f)
			tui_status(t, 0, "key '%c' does nothing here (? lists the keys)", ch);
		break;
	}
}

/* ---- the bench (EHALAB_TUI_BENCH=FILE) ------------------------------------ */

/* one 10 s step on the Step screen, played at 1x; frames per second to FILE */
static void bench(tui *t, const char *file)
{
	t->s->req.step_duration = 10.0;
	t->speed = 1.0;
	t->screen = 0;
	do_run(t);
	double wall = t->s->run_wall > 0 ? t->s->run_wall : t->frame_time * (double)t->frames_drawn;
	FILE *f = fopen(file, "w");
	if (f == NULL)
		return;
	double played = t->frames_drawn > 0 ? t->frame_time * (double)t->frames_drawn : 0.0;
	fprintf(f, "step screen: %ld frames in %.2f s of a 10 s run played at 1x: %.1f fps; "
	        "drawing %.2f ms per frame (%.0f fps possible); solver %.1f ms%s%s\n",
	        t->frames_drawn, played, played > 0 ? (double)t->frames_drawn / played : 0.0,
	        t->frames_drawn > 0 ? 1e3 * t->draw_time / (double)t->frames_drawn : 0.0,
	        t->draw_time > 0 ? (double)t->frames_drawn / t->draw_time : 0.0,
	        1e3 * (wall - t->run_waited), t->status_error ? "; " : "", t->status_error ? t->status : "");
	fclose(f);
}

/* ---- the loop -------------------------------------------------------------- */

int tui_main(const tui_opts *o)
{
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
		fprintf(stderr, "ehalab: the workbench needs a terminal (standard input and output are not one);\n"
		        "  use 'ehalab run' or 'ehalab test' for batch work\n");
		return 2;
	}
	setlocale(LC_ALL, "");
	/* the characters (UTF-8 line drawing) from the environment, the numbers
	   never: strtod, printf and Lua's own tonumber/tostring follow LC_NUMERIC,
	   and a German one would read "0.5" as 0 and print "0,5" -- every example
	   failed under LC_ALL=de_DE.UTF-8 while `ehalab run` worked */
	setlocale(LC_NUMERIC, "C");
	const char *cs = nl_langinfo(CODESET);
	/* on the heap: the screens' state (the Parameters rows) is some 200 kB */
	tui *t = calloc(1, sizeof *t);
	tui_session *s = calloc(1, sizeof *s);
	if (t == NULL || s == NULL) {
		fprintf(stderr, "ehalab: out of memory\n");
		free(t);
		free(s);
		return 2;
	}
	t->utf8 = cs && (strcmp(cs, "UTF-8") == 0 || strcmp(cs, "utf8") == 0);
	t->speed = 1.0;
	t->min_rows = TUI_MIN_ROWS;
	t->min_cols = TUI_MIN_COLS;
	for (int k = 0; tui_screens[k]; k++)
		if (tui_screens[k]->init)
			tui_screens[k]->init(t);
	eha_err err = { "" };
	/* every sample reaches on_progress, which paces and throttles itself */
	eha_lua_opts lo = o->lua;
	lo.progress_every = 1e-9;
	if (tui_session_init(s, &lo, &err) < 0) {
		fprintf(stderr, "ehalab: %s\n", err.msg);
		free(s);
		free(t);
		return 2;
	}
	t->s = s;
	g_s = s;
	s->on_progress = on_progress;
	s->ui = t;

	signals_install();
	if (crt_init(t) < 0) {              /* it said why */
		g_s = NULL;           /* before the session goes: a late SIGINT must not reach it */
		tui_session_free(s);
		free(s);
		free(t);
		return 2;
	}
	if (o->script)
		do_load(t, o->script);
	else
		tui_status(t, 1, "no script given");
	const char *bench_file = getenv("EHALAB_TUI_BENCH");
	if (bench_file && *bench_file) {
		bench(t, bench_file);
		t->quit = 1;
	}
	t->redraw = 1;
	while (!t->quit && !g_signal) {
		if (t->redraw || LINES != t->rows || COLS != t->cols) {
			arm_limit(t);
			draw_frame(t);
		}
		int ch = getch();
		if (ch == ERR)
			continue;
		on_key(t, ch);
	}
	int sig = g_signal;
	crt_done();
	g_s = NULL;
	tui_session_free(s);
	free(s);
	free(t);
	return sig == SIGINT ? 130 : sig == SIGTERM ? 143 : 0;
}
