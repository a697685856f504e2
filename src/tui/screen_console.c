/*
** screen_console.c -- the Console screen: a Lua prompt in the session's
** state, with the loaded actuators in scope (by their names, and `act` for
** the selected one), the log above it, history, and errors that stay.
**
**   at the prompt: Enter evaluates ("return <line>" first, then the line as
**   a statement: tui_session_eval), Left/Right/Home/End/Backspace/Delete
**   edit, Ctrl-U clears, Up/Down walk the history, PgUp/PgDn scroll the log,
**   Esc leaves the prompt (then q quits and 1-7 switch screens; Enter or i
**   comes back); Tab and the F keys switch screens from the prompt too, and
**   ? on an empty line shows the help.
**
** The log is the session's ring (print() of the script, results, errors in
** red, the lines typed); it is drawn newest at the bottom, wrapped to the
** width, tabs expanded.
*/
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "tui/canvas.h"
#include "tui/tui.h"

/* one log line with tabs expanded (8-column stops) into out; its cells */
static int expand(const char *in, char *out, size_t n)
{
	size_t k = 0;
	int cells = 0;
	for (const char *p = in; *p && k + 9 < n; p++) {
		if (*p == '\t') {
			do {
				out[k++] = ' ';
				cells++;
			} while (cells % 8 != 0 && k + 1 < n);
		} else {
			if (((unsigned char)*p & 0xC0) != 0x80)
				cells++;
			out[k++] = *p;
		}
	}
	out[k] = '\0';
	return cells;
}

/* byte offset of the cell `cell` of s */
static size_t cell_offset(const char *s, int cell)
{
	size_t i = 0;
	while (s[i] && cell > 0) {
		i++;
		while (((unsigned char)s[i] & 0xC0) == 0x80)
			i++;
		cell--;
	}
	return i;
}

static int log_role(int kind)
{
	return kind == TUI_LOG_ERROR ? EHA_ROLE_WARNING : kind == TUI_LOG_INPUT ? TUI_ROLE_KEY : TUI_ROLE_NONE;
}

static void draw(tui *t, int rows, int cols)
{
	tui_session *s = t->s;
	tui_console_screen *cs = &t->screens.console;
	char buf[TUI_LOG_WIDTH * 2 + 64];
	int k = snprintf(buf, sizeof buf, "Console  Lua %s.%s", LUA_VERSION_MAJOR, LUA_VERSION_MINOR);
	for (int i = 0; i < s->nact && k < (int)sizeof buf - 80; i++)
		k += snprintf(buf + k, sizeof buf - (size_t)k, "%s%s", i ? ", " : "   in scope: ", s->act[i].name);
	if (s->nact > 0 && k < (int)sizeof buf - 80)
		snprintf(buf + k, sizeof buf - (size_t)k, "; act = %s", s->act[s->cur].name);
	tui_text(t, 0, 0, TUI_ROLE_TITLE, buf);

	/* the log: rows 1 .. rows - 2, newest at the bottom, scrolled back by console_scroll lines */
	int bottom = rows - 2, top = 1;
	if (cs->scroll > s->log_count - 1)
		cs->scroll = s->log_count > 0 ? s->log_count - 1 : 0;
	if (cs->scroll < 0)
		cs->scroll = 0;
	int y = bottom;
	for (int i = cs->scroll; y >= top; i++) {
		const char *line = tui_session_log_line(s, i);
		if (line == NULL)
			break;
		int cells = expand(line, buf, sizeof buf);
		int parts = cols > 0 ? (cells + cols - 1) / cols : 1;
		if (parts < 1)
			parts = 1;
		int role = log_role(tui_session_log_role(s, i));
		for (int p = parts - 1; p >= 0 && y >= top; p--, y--) {
			size_t from = cell_offset(buf, p * cols), to = cell_offset(buf, (p + 1) * cols);
			char piece[TUI_LOG_WIDTH * 2 + 8];
			snprintf(piece, sizeof piece, "%.*s", (int)(to - from), buf + from);
			tui_text(t, y, 0, role, piece);
		}
	}
	if (s->log_count == 0)
		tui_text(t, bottom, 0, TUI_ROLE_DIM, "Type Lua at the prompt: act:spec().cylinder.area, act:step{ to = \"5 mm\" }.metrics ...");
	if (cs->scroll > 0) {
		snprintf(buf, sizeof buf, "[%d lines back: PgDn]", cs->scroll);
		tui_text(t, top, cols - (int)strlen(buf) - 1, TUI_ROLE_DIM, buf);
	}

	/* the prompt */
	int yp = rows - 1;
	if (!cs->focus) {
		/* the start of the line: no screen is wider than the buffer */
		snprintf(buf, sizeof buf, "(prompt left: Enter or i returns to it; q quits, 1-7 switch screens)  %.400s", cs->line);
		tui_text(t, yp, 0, TUI_ROLE_DIM, buf);
		return;
	}
	tui_text(t, yp, 0, TUI_ROLE_KEY, "> ");
	int x = 2, width = cols - x - 1, first = 0;
	int cells = 0;
	for (int i = 0; i < cs->pos; i++)
		cells += ((unsigned char)cs->line[i] & 0xC0) != 0x80;
	if (width < 4)
		width = 4;
	if (cells > width)
		first = (int)cell_offset(cs->line, cells - width);
	tui_text(t, yp, x, TUI_ROLE_NONE, cs->line + first);
	char cur[8] = " ";
	if (cs->line[cs->pos]) {
		int len = 1;
		while (((unsigned char)cs->line[cs->pos + len] & 0xC0) == 0x80 && len < 4)
			len++;
		memcpy(cur, cs->line + cs->pos, (size_t)len);
		cur[len] = '\0';
	}
	int before = 0;
	for (int i = first; i < cs->pos; i++)
		before += ((unsigned char)cs->line[i] & 0xC0) != 0x80;
	tui_text(t, yp, x + before, TUI_ROLE_SELECT, cur);
}

/* history: k = 0 the newest entry, -1 the line being typed */
static void browse(tui_console_screen *cs, const tui_session *s, int dir)
{
	int k = cs->browsing + dir;
	if (k >= s->hist_count || k < -1)
		return;
	if (cs->browsing == -1)
		memcpy(cs->saved, cs->line, sizeof cs->saved);
	cs->browsing = k;
	snprintf(cs->line, sizeof cs->line, "%s", k < 0 ? cs->saved : tui_session_history(s, k));
	cs->pos = (int)strlen(cs->line);
}

static int on_key(tui *t, int ch)
{
	tui_session *s = t->s;
	tui_console_screen *cs = &t->screens.console;
	int page = t->rows - 5 > 1 ? t->rows - 5 : 1;
	/* the log scrolls with or without the prompt */
	if (ch == KEY_PPAGE) {
		cs->scroll += page;
		return 1;
	}
	if (ch == KEY_NPAGE) {
		cs->scroll = cs->scroll > page ? cs->scroll - page : 0;
		return 1;
	}
	if (!cs->focus) {
		if (ch == '\r' || ch == '\n' || ch == KEY_ENTER || ch == 'i' || ch == ':') {
			cs->focus = 1;
			return 1;
		}
		return 0;
	}
	switch (ch) {
	case KEY_RESIZE: case '\t': case KEY_BTAB:
		return 0;
	case 27:
		cs->focus = 0;
		tui_status(t, 0, "left the prompt: q quits, 1-7 switch screens, Enter returns to the prompt");
		return 1;
	case '\r': case '\n': case KEY_ENTER:
		if (s->running)
			return 1;
		if (cs->line[0]) {
			tui_session_eval(s, cs->line);
			if (tui_session_log_role(s, 0) == TUI_LOG_ERROR)
				tui_status(t, 1, "%s", tui_session_log_line(s, 0));
		}
		cs->line[0] = '\0';
		cs->pos = 0;
		cs->browsing = -1;
		cs->scroll = 0;
		return 1;
	case KEY_UP:
		browse(cs, s, 1);
		return 1;
	case KEY_DOWN:
		browse(cs, s, -1);
		return 1;
	}
	if ((ch >= KEY_F(1) && ch <= KEY_F(12)) || (ch == '?' && cs->line[0] == '\0'))
		return 0;                       /* the framework's screen and help keys (Lua has no '?') */
	if (ch >= 0x20 && ch <= 0xff && ch != 0x7f && strlen(cs->line) + 1 >= sizeof cs->line) {
		/* said, not dropped: a line cut short would be run as something else */
		tui_status(t, 1, "the console line is full (%zu bytes at most): shorten it, or put the code in the "
		           "script and load it again (l)", sizeof cs->line - 1);
		return 1;
	}
	tui_line_key(cs->line, sizeof cs->line, &cs->pos, ch);
	return 1;                               /* every other key belongs to the prompt */
}

/* the prompt has the keys, on a new line (not a history entry) */
static void init(tui *t)
{
	tui_console_screen *cs = &t->screens.console;
	cs->focus = 1;
	cs->browsing = -1;
}

const tui_screen tui_screen_console = {
	"Console", '5',
	"Enter      evaluate the line (an expression's values are printed)\n"
	"Up/Down    walk the history; Left/Right/Home/End/Backspace/Delete edit\n"
	"PgUp/PgDn  scroll the log\n"
	"Esc        leave the prompt (then q quits, 1-7 switch screens; Enter returns)\n"
	"           in scope: the script's actuators by name, act = the selected one\n",
	draw, on_key, NULL, init, NULL
};
