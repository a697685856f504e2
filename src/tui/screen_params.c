/*
** screen_params.c -- the Parameters screen: every component and parameter
** of the selected actuator with its value and unit, the range and the doc of
** the selected row, and an input line to edit a value with units.
**
**   Up/Down, PgUp/PgDn, Home/End   move            Enter  edit the value
**   in the input line: Enter applies (tui_session_edit), Esc cancels,
**   Left/Right/Home/End/Backspace/Delete edit, Up fills in the current value
**   r (the framework's key) re-runs: the Step screen overlays new on previous
**
** The rows come from tui_session_params and are cached: the list is walked
** in Lua, which is not free, and not possible while a run is in progress;
** the cache is refreshed when the actuator changes (a load, an edit, a
** selection).  A refused edit leaves the actuator as it was and the reason in
** the status line; the input line stays open with the text for a fix.
*/
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui/tui.h"

#define MAX_ROWS 512
#define MAX_EDITED 64

static tui_param g_rows[MAX_ROWS];
static int g_n;
static struct {
	const lua_State *L;
	int loads, cur, ref;
} g_key = { NULL, -1, -1, -1 };
/* parameters edited since the script was loaded, "slot.name", marked '*' */
static char g_edited[MAX_EDITED][80];
static int g_nedited;

static void refresh_rows(tui *t)
{
	tui_session *s = t->s;
	int ref = s->nact > 0 ? s->act[s->cur].ref : -1;
	if (s->running || (g_key.L == s->L && g_key.loads == s->loads && g_key.cur == s->cur && g_key.ref == ref))
		return;
	if (g_key.L != s->L || g_key.loads != s->loads)
		g_nedited = 0;
	g_n = tui_session_params(s, g_rows, MAX_ROWS);
	g_key.L = s->L;
	g_key.loads = s->loads;
	g_key.cur = s->cur;
	g_key.ref = ref;
	if (t->param_sel >= g_n)
		t->param_sel = g_n > 0 ? g_n - 1 : 0;
	/* land on an editable row */
	if (g_n > 0 && !g_rows[t->param_sel].editable)
		for (int i = t->param_sel; i < g_n; i++)
			if (g_rows[i].editable) {
				t->param_sel = i;
				break;
			}
}

static int was_edited(const tui_param *p)
{
	char key[80];
	snprintf(key, sizeof key, "%s.%s", p->slot, p->name);
	for (int i = 0; i < g_nedited; i++)
		if (strcmp(g_edited[i], key) == 0)
			return 1;
	return 0;
}

static void note_edited(const tui_param *p)
{
	if (was_edited(p) || g_nedited == MAX_EDITED)
		return;
	snprintf(g_edited[g_nedited++], sizeof g_edited[0], "%s.%s", p->slot, p->name);
}

static void value_text(const tui_param *p, char *buf, size_t n)
{
	if (!p->editable)
		snprintf(buf, n, "%s", p->text);
	else
		tui_session_format(p->value, p->unit, buf, n);
}

/* rows of the list: the area minus the title, the header and the 3 detail rows */
static int list_rows(int rows)
{
	int n = rows - 5;
	return n < 1 ? 1 : n;
}

/* the input line at y: "slot.name = text" with a reverse-video cursor */
static void draw_input(tui *t, int y, const char *label)
{
	char buf[TUI_LOG_WIDTH + 96];
	int x = 0;
	/* the label is "slot.name": short, but cut rather than overflow */
	snprintf(buf, sizeof buf, "%.*s = ", (int)(sizeof buf - 4), label);
	tui_text(t, y, 0, TUI_ROLE_KEY, buf);
	x = (int)strlen(buf);
	const char *e = t->edit;
	int pos = t->edit_pos;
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
	/* cells, not bytes: count the UTF-8 lead bytes before the cursor */
	int cells = 0;
	for (int i = first; i < pos; i++)
		cells += ((unsigned char)e[i] & 0xC0) != 0x80;
	tui_text(t, y, x + cells, TUI_ROLE_SELECT, cur);
}

static void draw(tui *t, int rows, int cols)
{
	tui_session *s = t->s;
	char buf[512], val[64];
	refresh_rows(t);
	if (s->nact == 0) {
		tui_text(t, 0, 0, TUI_ROLE_TITLE, "Parameters");
		tui_text(t, 2, 2, TUI_ROLE_DIM, "No actuator is loaded: the script did not load (see the Console, key 5).");
		return;
	}
	snprintf(buf, sizeof buf, "Parameters of %s  (%d of %d actuators; a: next)", s->act[s->cur].name, s->cur + 1, s->nact);
	tui_text(t, 0, 0, TUI_ROLE_TITLE, buf);
	int wslot = 0, wname = 0;
	for (int i = 0; i < g_n; i++) {
		int a = (int)strlen(g_rows[i].slot), b = (int)strlen(g_rows[i].name);
		wslot = a > wslot ? a : wslot;
		wname = b > wname ? b : wname;
	}
	/* the columns share what there is; the value gets at least 24 */
	if (wslot > 28)
		wslot = 28;
	if (wname > 20)
		wname = 20;
	int xname = wslot + 2, xval = xname + wname + 2;
	if (xval + 24 > cols) {
		xval = cols - 24 > 12 ? cols - 24 : 12;
		xname = xval / 2;
	}
	tui_text(t, 1, 0, TUI_ROLE_DIM, "component");
	tui_text(t, 1, xname, TUI_ROLE_DIM, "parameter");
	tui_text(t, 1, xval, TUI_ROLE_DIM, "value");
	int n = list_rows(rows);
	if (t->param_sel < t->param_top)
		t->param_top = t->param_sel;
	if (t->param_sel >= t->param_top + n)
		t->param_top = t->param_sel - n + 1;
	if (t->param_top > g_n - n)
		t->param_top = g_n - n > 0 ? g_n - n : 0;
	for (int r = 0; r < n && t->param_top + r < g_n; r++) {
		int i = t->param_top + r;
		const tui_param *p = &g_rows[i];
		int y = 2 + r, sel = i == t->param_sel;
		if (sel) {
			snprintf(buf, sizeof buf, "%*s", cols, "");
			tui_text(t, y, 0, TUI_ROLE_SELECT, buf);
		}
		/* the component once per group; then its parameters */
		if (i == 0 || strcmp(g_rows[i - 1].slot, p->slot) != 0 || r == 0) {
			snprintf(buf, sizeof buf, "%.*s", xname - 1, p->slot);
			tui_text(t, y, 0, sel ? TUI_ROLE_SELECT : TUI_ROLE_TITLE, buf);
		}
		snprintf(buf, sizeof buf, "%.*s", xval - xname - 1, p->name);
		tui_text(t, y, xname, sel ? TUI_ROLE_SELECT : TUI_ROLE_NONE, buf);
		value_text(p, val, sizeof val);
		snprintf(buf, sizeof buf, "%s%s", val, was_edited(p) ? "  *" : "");
		int role = sel ? TUI_ROLE_SELECT : !p->editable || isnan(p->value) ? TUI_ROLE_DIM : TUI_ROLE_NONE;
		tui_text(t, y, xval, role, buf);
	}
	if (g_n > n) {
		snprintf(buf, sizeof buf, "[%d-%d of %d]", t->param_top + 1,
		         t->param_top + n < g_n ? t->param_top + n : g_n, g_n);
		tui_text(t, 1, cols - (int)strlen(buf) - 1, TUI_ROLE_DIM, buf);
	}
	/* the selected row: kind, range, doc; or the input line */
	int y = rows - 3;
	if (g_n == 0)
		return;
	const tui_param *p = &g_rows[t->param_sel];
	if (t->editing) {
		snprintf(buf, sizeof buf, "%s.%s", p->slot, p->name);
		draw_input(t, y, buf);
		value_text(p, val, sizeof val);
		snprintf(buf, sizeof buf, "now %s; range %s (%s).  Enter applies, Esc cancels, Up: the current value",
		         val, p->range[0] ? p->range : "any", p->unit[0] ? p->unit : "no unit");
		tui_text(t, y + 1, 0, TUI_ROLE_DIM, buf);
	} else {
		value_text(p, val, sizeof val);
		if (p->editable)
			snprintf(buf, sizeof buf, "%s.%s (%s) = %s   range %s   SI unit %s", p->slot, p->name, p->kind, val,
			         p->range[0] ? p->range : "any", p->unit[0] ? p->unit : "none");
		else
			snprintf(buf, sizeof buf, "%s.%s (%s) = %s", p->slot, p->name, p->kind, val);
		tui_text(t, y, 0, TUI_ROLE_NONE, buf);
		tui_text(t, y + 1, 0, TUI_ROLE_DIM, p->doc);
		tui_text(t, y + 2, 0, TUI_ROLE_DIM,
		         p->editable ? "Enter: edit (units accepted, e.g. \"25 MPa\")   r: re-run, the Step screen overlays the previous run"
		                     : "shown only: change it in the script and load it again (l)");
	}
}

/* ---- the input line ---- */

static int utf8_back(const char *e, int pos)
{
	if (pos <= 0)
		return 0;
	pos--;
	while (pos > 0 && ((unsigned char)e[pos] & 0xC0) == 0x80)
		pos--;
	return pos;
}

static int utf8_fwd(const char *e, int pos)
{
	if (!e[pos])
		return pos;
	pos++;
	while (e[pos] && ((unsigned char)e[pos] & 0xC0) == 0x80)
		pos++;
	return pos;
}

/*
** A key for a line being edited, shared with the Console (tui.h): 1 when it
** was a line-editing key.  Bytes >= 0x20 are inserted (UTF-8 arrives a byte
** at a time through getch).
*/
int tui_line_key(char *e, size_t cap, int *pos, int ch)
{
	int len = (int)strlen(e);
	switch (ch) {
	case KEY_LEFT:
		*pos = utf8_back(e, *pos);
		return 1;
	case KEY_RIGHT:
		*pos = utf8_fwd(e, *pos);
		return 1;
	case KEY_HOME: case 1:          /* Ctrl-A */
		*pos = 0;
		return 1;
	case KEY_END: case 5:           /* Ctrl-E */
		*pos = len;
		return 1;
	case KEY_BACKSPACE: case 127: case 8: {
		int from = utf8_back(e, *pos);
		memmove(e + from, e + *pos, (size_t)(len - *pos + 1));
		*pos = from;
		return 1;
	}
	case KEY_DC: case 4: {          /* Delete, Ctrl-D */
		int to = utf8_fwd(e, *pos);
		memmove(e + *pos, e + to, (size_t)(len - to + 1));
		return 1;
	}
	case 21:                        /* Ctrl-U: the whole line */
		e[0] = '\0';
		*pos = 0;
		return 1;
	case 11:                        /* Ctrl-K: to the end */
		e[*pos] = '\0';
		return 1;
	default:
		if (ch >= 0x20 && ch <= 0xff && ch != 0x7f && (size_t)len + 1 < cap) {
			memmove(e + *pos + 1, e + *pos, (size_t)(len - *pos + 1));
			e[*pos] = (char)ch;
			(*pos)++;
			return 1;
		}
		return 0;
	}
}

static void apply(tui *t)
{
	tui_session *s = t->s;
	const tui_param *p = &g_rows[t->param_sel];
	eha_err err = { "" };
	char slot[sizeof p->slot], name[sizeof p->name], val[64];
	memcpy(slot, p->slot, sizeof slot);
	memcpy(name, p->name, sizeof name);
	if (tui_session_edit(s, slot, name, t->edit, &err) < 0) {
		/* nothing changed; the line stays for a fix */
		tui_status(t, 1, "refused: %s", err.msg);
		return;
	}
	note_edited(p);
	t->editing = 0;
	refresh_rows(t);
	/* the row of the edited parameter, wherever the list put it */
	for (int i = 0; i < g_n; i++)
		if (strcmp(g_rows[i].slot, slot) == 0 && strcmp(g_rows[i].name, name) == 0) {
			t->param_sel = i;
			value_text(&g_rows[i], val, sizeof val);
			tui_status(t, 0, "%s.%s = %s; r re-runs (the Step screen overlays the previous run)", slot, name, val);
			break;
		}
}

static int move_sel(tui *t, int by)
{
	int i = t->param_sel + by;
	if (i < 0)
		i = 0;
	if (i >= g_n)
		i = g_n - 1;
	t->param_sel = i < 0 ? 0 : i;
	return 1;
}

static int on_key(tui *t, int ch)
{
	refresh_rows(t);
	if (t->editing) {
		if (ch == KEY_RESIZE)
			return 0;
		if (ch == 27) {
			t->editing = 0;
			tui_status(t, 0, "edit cancelled");
			return 1;
		}
		if (ch == '\r' || ch == '\n' || ch == KEY_ENTER) {
			apply(t);
			return 1;
		}
		if (ch == KEY_UP && g_n > 0) {
			/* the current value, to change rather than retype */
			const tui_param *p = &g_rows[t->param_sel];
			if (!isnan(p->value))
				tui_session_format(p->value, p->unit, t->edit, sizeof t->edit);
			t->edit_pos = (int)strlen(t->edit);
			return 1;
		}
		tui_line_key(t->edit, sizeof t->edit, &t->edit_pos, ch);
		return 1;                         /* every key belongs to the line */
	}
	int page = list_rows(t->rows - 2);
	switch (ch) {
	case KEY_UP: case 'k':
		return move_sel(t, -1);
	case KEY_DOWN: case 'j':
		return move_sel(t, 1);
	case KEY_PPAGE:
		return move_sel(t, -page);
	case KEY_NPAGE: case ' ':
		return move_sel(t, page);
	case KEY_HOME:
		return move_sel(t, -MAX_ROWS);
	case KEY_END:
		return move_sel(t, MAX_ROWS);
	case '\r': case '\n': case KEY_ENTER: case 'e':
		if (g_n == 0)
			return 1;
		if (!g_rows[t->param_sel].editable) {
			tui_status(t, 1, "%s.%s is shown only: change it in the script (l loads it again)",
			           g_rows[t->param_sel].slot, g_rows[t->param_sel].name);
			return 1;
		}
		if (t->s->running)
			return 1;
		t->editing = 1;
		t->edit[0] = '\0';
		t->edit_pos = 0;
		return 1;
	}
	return 0;
}

const tui_screen tui_screen_params = {
	"Parameters", '4',
	"Up/Down    select a parameter (PgUp/PgDn, Home/End)\n"
	"Enter      edit its value: units accepted (\"45 cm2\", \"25 MPa\"), a bare number is SI\n"
	"           in the input line: Enter applies, Esc cancels, Up fills in the value\n"
	"r          re-run: the Step screen overlays the new and the previous response\n",
	draw, on_key, NULL
};
