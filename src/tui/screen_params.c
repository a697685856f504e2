/*
** screen_params.c -- the Parameters screen (placeholder until it is written).
*/
#include "tui/tui.h"

static void draw(tui *t, int rows, int cols)
{
	(void)rows;
	(void)cols;
	tui_text(t, 0, 0, 0, "Parameters");
}

const tui_screen tui_screen_params = { "Parameters", '4', NULL, draw, NULL, NULL };
