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

static void refresh_rows(tui_params_screen *ps, tui_session *s)
{
	int ref = s->nact > 0 ? s->act[s->cur].ref : -1;
	if (s->running || (ps->key.L == s->L && ps->key.loads == s->loads && ps->key.cur == s->cur && ps->key.ref == ref))
		return;
	if (ps->key.L != s->L || ps->key.loads != s->loads)
		ps->nedited = 0;
	ps->n = tui_session_params(s, ps->rows, TUI_PARAM_ROWS);
	ps->key.L = s->L;
	ps->key.loads = s->loads;
	ps->key.cur = s->cur;
	ps->key.ref = ref;
	if (ps->sel >= ps->n)
		ps->sel = ps->n > 0 ? ps->n - 1 : 0;
	/* land on an editable row */
	if (ps->n > 0 && !ps->rows[ps->sel].editable)
		for (int i = ps->sel; i < ps->n; i++)
			if (ps->rows[i].editable) {
				ps->sel = i;
				break;
			}
}

static int was_edited(const tui_params_screen *ps, const tui_param *p)
{
	char key[80];
	snprintf(key, sizeof key, "%s.%s", p->slot, p->name);
	for (int i = 0; i < ps->nedited; i++)
		if (strcmp(ps->edited[i], key) == 0)
			return 1;
	return 0;
}

static void note_edited(tui_params_screen *ps, const tui_param *p)
{
	if (was_edited(ps, p) || ps->nedited == TUI_PARAM_EDITED)
		return;
	/* through a copy: p points into ps->rows, and the compiler cannot tell
	   that the row and ps->edited do not overlap (-Wrestrict) */
	char key[sizeof ps->edited[0]];
	snprintf(key, sizeof key, "%s.%s", p->slot, p->name);
	memcpy(ps->edited[ps->nedited++], key, sizeof key);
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
static void draw_input(tui *t, const tui_params_screen *ps, int y, const char *label)
{
	char buf[TUI_LOG_WIDTH + 96];
	int x = 0;
	/* the label is "slot.name": short, but cut rather than overflow */
	snprintf(buf, sizeof buf, "%.*s = ", (int)(sizeof buf - 4), label);
	tui_text(t, y, 0, TUI_ROLE_KEY, buf);
	x = (int)strlen(buf);
	const char *e = ps->edit;
	int pos = ps->edit_pos;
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
	tui_params_screen *ps = &t->screens.params;
	char buf[512], val[64];
	refresh_rows(ps, s);
	if (s->nact == 0) {
		tui_text(t, 0, 0, TUI_ROLE_TITLE, "Parameters");
		tui_text(t, 2, 2, TUI_ROLE_DIM, "No actuator is loaded: the script did not load (see the Console, key 5).");
		return;
	}
	snprintf(buf, sizeof buf, "Parameters of %s  (%d of %d actuators; a: next)", s->act[s->cur].name, s->cur + 1, s->nact);
	tui_text(t, 0, 0, TUI_ROLE_TITLE, buf);
	int wslot = 0, wname = 0;
	for (int i = 0; i < ps->n; i++) {
		int a = (int)strlen(ps->rows[i].slot), b = (int)strlen(ps->rows[i].name);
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
	if (ps->sel < ps->top)
		ps->top = ps->sel;
	if (ps->sel >= ps->top + n)
		ps->top = ps->sel - n + 1;
	if (ps->top > ps->n - n)
		ps->top = ps->n - n > 0 ? ps->n - n : 0;
	for (int r = 0; r < n && ps->top + r < ps->n; r++) {
		int i = ps->top + r;
		const tui_param *p = &ps->rows[i];
		int y = 2 + r, sel = i == ps->sel;
		if (sel) {
			snprintf(buf, sizeof buf, "%*s", cols, "");
			tui_text(t, y, 0, TUI_ROLE_SELECT, buf);
		}
		/* the component once per group; then its parameters */
		if (i == 0 || strcmp(ps->rows[i - 1].slot, p->slot) != 0 || r == 0) {
			snprintf(buf, sizeof buf, "%.*s", xname - 1, p->slot);
			tui_text(t, y, 0, sel ? TUI_ROLE_SELECT : TUI_ROLE_TITLE, buf);
		}
		snprintf(buf, sizeof buf, "%.*s", xval - xname - 1, p->name);
		tui_text(t, y, xname, sel ? TUI_ROLE_SELECT : TUI_ROLE_NONE, buf);
		value_text(p, val, sizeof val);
		snprintf(buf, sizeof buf, "%s%s", val, was_edited(ps, p) ? "  *" : "");
		int role = sel ? TUI_ROLE_SELECT : !p->editable || isnan(p->value) ? TUI_ROLE_DIM : TUI_ROLE_NONE;
		tui_text(t, y, xval, role, buf);
	}
	if (ps->n > n) {
		snprintf(buf, sizeof buf, "[%d-%d of %d]", ps->top + 1,
		         ps->top + n < ps->n ? ps->top + n : ps->n, ps->n);
		tui_text(t, 1, cols - (int)strlen(buf) - 1, TUI_ROLE_DIM, buf);
	}
	/* the selected row: kind, range, doc; or the input line */
	int y = rows - 3;
	if (ps->n == 0)
		return;
	const tui_param *p = &ps->rows[ps->sel];
	if (ps->editing) {
		snprintf(buf, sizeof buf, "%s.%s", p->slot, p->name);
		draw_input(t, ps, y, buf);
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

static void apply(tui *t, tui_params_screen *ps)
{
	tui_session *s = t->s;
	const tui_param *p = &ps->rows[ps->sel];
	eha_err err = { "" };
	char slot[sizeof p->slot], name[sizeof p->name], val[64];
	memcpy(slot, p->slot, sizeof slot);
	memcpy(name, p->name, sizeof name);
	int rc = tui_session_edit(s, slot, name, ps->edit, &err);
	if (rc < 0) {
		/* nothing changed; the line stays for a fix */
		tui_status(t, 1, "refused: %s", err.msg);
		return;
	}
	note_edited(ps, p);
	ps->editing = 0;
	refresh_rows(ps, s);
	/* the row of the edited parameter, wherever the list put it */
	for (int i = 0; i < ps->n; i++)
		if (strcmp(ps->rows[i].slot, slot) == 0 && strcmp(ps->rows[i].name, name) == 0) {
			ps->sel = i;
			value_text(&ps->rows[i], val, sizeof val);
			if (rc > 0)      /* applied, but most likely a wrong unit or a typo: said where the eye is */
				tui_status(t, 1, "%s.%s = %s, warning: %s", slot, name, val, err.msg);
			else
				tui_status(t, 0, "%s.%s = %s; r re-runs (the Step screen overlays the previous run)", slot, name, val);
			break;
		}
}

static int move_sel(tui_params_screen *ps, int by)
{
	int i = ps->sel + by;
	if (i < 0)
		i = 0;
	if (i >= ps->n)
		i = ps->n - 1;
	ps->sel = i < 0 ? 0 : i;
	return 1;
}

static int on_key(tui *t, int ch)
{
	tui_params_screen *ps = &t->screens.params;
	refresh_rows(ps, t->s);
	if (ps->editing) {
		if (ch == KEY_RESIZE)
			return 0;
		if (ch == 27) {
			ps->editing = 0;
			tui_status(t, 0, "edit cancelled");
			return 1;
		}
		if (ch == '\r' || ch == '\n' || ch == KEY_ENTER) {
			apply(t, ps);
			return 1;
		}
		if (ch == KEY_UP && ps->n > 0) {
			/* the current value, to change rather than retype */
			const tui_param *p = &ps->rows[ps->sel];
			if (!isnan(p->value))
				tui_session_format(p->value, p->unit, ps->edit, sizeof ps->edit);
			ps->edit_pos = (int)strlen(ps->edit);
			return 1;
		}
		tui_line_key(ps->edit, sizeof ps->edit, &ps->edit_pos, ch);
		return 1;                         /* every key belongs to the line */
	}
	int page = list_rows(t->rows - 2);
	switch (ch) {
	case KEY_UP: case 'k':
		return move_sel(ps, -1);
	case KEY_DOWN: case 'j':
		return move_sel(ps, 1);
	case KEY_PPAGE:
		return move_sel(ps, -page);
	case KEY_NPAGE: case ' ':
		return move_sel(ps, page);
	case KEY_HOME:
		return move_sel(ps, -TUI_PARAM_ROWS);
	case KEY_END:
		return move_sel(ps, TUI_PARAM_ROWS);
	case '\r': case '\n': case KEY_ENTER: case 'e':
		if (ps->n == 0)
			return 1;
		if (!ps->rows[ps->sel].editable) {
			tui_status(t, 1, "%s.%s is shown only: change it in the script (l loads it again)",
			           ps->rows[ps->sel].slot, ps->rows[ps->sel].name);
			return 1;
		}
		if (t->s->running)
			return 1;
		ps->editing = 1;
		ps->edit[0] = '\0';
		ps->edit_pos = 0;
		return 1;
	}
	return 0;
}

/* no rows read yet: the first frame reads them */
static void init(tui *t)
{
	tui_params_screen *ps = &t->screens.params;
	ps->key.L = NULL;
	ps->key.loads = ps->key.cur = ps->key.ref = -1;
}

const tui_screen tui_screen_params = {
	"Parameters", '4',
	"Up/Down    select a parameter (PgUp/PgDn, Home/End)\n"
	"Enter      edit its value: units accepted (\"45 cm2\", \"25 MPa\"), a bare number is SI\n"
	"           in the input line: Enter applies, Esc cancels, Up fills in the value\n"
	"r          re-run: the Step screen overlays the new and the previous response\n",
	draw, on_key, NULL, init, NULL
};
