/*
** screen_power.c -- the Power screen (placeholder until it is written).
*/
#include "tui/tui.h"

static void draw(tui *t, int rows, int cols)
{
	(void)rows;
	(void)cols;
	tui_text(t, 0, 0, 0, "Power");
}

const tui_screen tui_screen_power = { "Power", '2', NULL, draw, NULL, NULL };
