/*
** screen_step.c -- the Step screen (placeholder until it is written).
*/
#include "tui/tui.h"

static void draw(tui *t, int rows, int cols)
{
	(void)rows;
	(void)cols;
	tui_text(t, 0, 0, 0, "Step");
}

const tui_screen tui_screen_step = { "Step", '1', NULL, draw, NULL, NULL };
