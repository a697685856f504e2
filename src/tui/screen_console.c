/*
** screen_console.c -- the Console screen (placeholder until it is written).
*/
#include "tui/tui.h"

static void draw(tui *t, int rows, int cols)
{
	(void)rows;
	(void)cols;
	tui_text(t, 0, 0, 0, "Console");
}

const tui_screen tui_screen_console = { "Console", '5', NULL, draw, NULL, NULL };
