/*
** screen_oppoints.c -- the Operating points screen (placeholder until it is written).
*/
#include "tui/tui.h"

static void draw(tui *t, int rows, int cols)
{
	(void)rows;
	(void)cols;
	tui_text(t, 0, 0, 0, "Operating points");
}

const tui_screen tui_screen_oppoints = { "Operating points", '3', NULL, draw, NULL, NULL };
