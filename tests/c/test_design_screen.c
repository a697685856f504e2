/*
** test_design_screen.c -- what the Design screen shows and does, without a
** terminal: the verdict of a margin, the motor's torque limit it draws and
** compares against, and the session's design functions (session.h) on
** Frischemeier's requirement sized as an EHA-SM by eha.design -- the sheet
** with its requirement rows, the margins against hand-computed values, the
** re-sizing from an edited requirement (p_max, OP1 stated as a power, OP2's
** speed) and the refusals that leave the design and the actuator as they
** were; the script's rules for where a design is given.
**
** The repository is found as in test_session.c: EHALAB_TOP, else the
** current folder (make check runs from the top), else this file's path.
*/
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lua/sandbox.h"
#include "tui/session.h"
#include "tap.h"

#define PI 3.14159265358979323846

static char top[PATH_MAX], tmp[PATH_MAX];

static void find_top(void)
{
	const char *env = getenv("EHALAB_TOP");
	if (env && *env) {
		snprintf(top, sizeof top, "%s", env);
		return;
	}
	if (access("examples/frischemeier_eha_sm.lua", R_OK) == 0) {
		if (getcwd(top, sizeof top) == NULL)
			snprintf(top, sizeof top, ".");
		return;
	}
	snprintf(top, sizeof top, "%s", __FILE__);
	char *p = strstr(top, "/tests/c/test_design_screen.c");
	if (p)
		*p = '\0';
	else
		snprintf(top, sizeof top, ".");
}

static void write_file(const char *name, const char *text, char *path, size_t n)
{
	snprintf(path, n, "%s/%s", tmp, name);
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

/* a Lua expression in the session's state, A the selected actuator: its number (NAN on error) */
static double lua_number(tui_session *s, const char *expr)
{
	char code[512], msg[1024];
	snprintf(code, sizeof code, "return %s", expr);
	lua_State *L = s->L;
	tui_session_push_actuator(s);
	lua_setglobal(L, "A");
	if (luaL_loadstring(L, code) != LUA_OK) {
		lua_pop(L, 1);
		return NAN;
	}
	if (eha_lua_pcall(L, 0, 1, msg, sizeof msg) != LUA_OK) {
		printf("# %s: %s\n", expr, msg);
		return NAN;
	}
	double v = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
	lua_pop(L, 1);
	return v;
}

static const tui_design_row *find_row(const tui_design *d, const char *quantity)
{
	for (int i = 0; i < d->nrows; i++)
		if (strncmp(d->rows[i].quantity, quantity, strlen(quantity)) == 0)
			return &d->rows[i];
	return NULL;
}

static const tui_design_margin *find_margin(const tui_design *d, const char *what)
{
	for (int i = 0; i < d->nmargin; i++)
		if (strcmp(d->margin[i].what, what) == 0)
			return &d->margin[i];
	return NULL;
}

static double row_value(const tui_design *d, const char *quantity)
{
	const tui_design_row *r = find_row(d, quantity);
	return r ? r->value : NAN;
}

/* the requirement and parts of examples/frischemeier_sizing.lua's EHA-SM; RETURN is the script's value */
#define SM_SCRIPT(RETURN)                                                                                      \
	"local eha = require 'ehalab'\n"                                                                           \
	"local d = eha.design { architecture = 'fpvs',\n"                                                          \
	"  requirements = { stall = '102 kN', op1 = { power = '3.9 kW', velocity = '80 mm/s' }, p_max = '20.7 MPa',\n" \
	"                   stroke = '0.1 m' },\n"                                                                 \
	"  pump = { leak_speed = 0.02, leak_pressure_share = 0.05, eta_hm = 1 },\n"                                \
	"  motor = { speed_max = '10000 rpm', op1_speed = 0.9, bus_voltage = '270 V', emf_share = 0.85 } }\n"       \
	"local act = d:actuator { fluid = eha.fluid { bulk_modulus = '1.2e9 Pa' },\n"                             \
	"  cylinder = { dead_volume = '2e-5 m3', line_volume = '5e-5 m3' }, load = { mass = '1000 kg' },\n"       \
	"  motor = { resistance = '0.08 Ohm', inductance = '0.4 mH', inertia = '3e-4 kg*m^2', t_pwm = '0.1 ms', i_max = '60 A' },\n"  \
	"  pump = { inertia = '5e-5 kg*m^2' }, reservoir = eha.reservoir { pressure = '5 bar' },\n"               \
	"  control = function(dd) return eha.control.p { kp = 1, speed_gain = 15 * dd.area / dd.displacement } end }\n" \
	RETURN "\n"

int main(void)
{
	find_top();
	snprintf(tmp, sizeof tmp, "%s/ehalab-design.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
	if (mkdtemp(tmp) == NULL) {
		printf("Bail out! no temporary folder\n");
		return 1;
	}

	/* ---- the verdict: limit / need - 1 */
	tap_ok(tui_design_verdict(0.5) == TUI_VERDICT_OK, "a margin of 50 %% is ok");
	tap_ok(tui_design_verdict(0.10) == TUI_VERDICT_OK, "10 %% is ok (tight is below 10 %%)");
	tap_ok(tui_design_verdict(0.0999) == TUI_VERDICT_TIGHT, "9.99 %% is tight");
	tap_ok(tui_design_verdict(0.0) == TUI_VERDICT_TIGHT, "0 %% (rated exactly at the point) is tight");
	tap_ok(tui_design_verdict(-1e-12) == TUI_VERDICT_TIGHT, "a rounding error below 0 is still tight");
	tap_ok(tui_design_verdict(-0.001) == TUI_VERDICT_FAILS, "-0.1 %% fails");
	tap_ok(tui_design_verdict(NAN) == TUI_VERDICT_FAILS, "an unknown margin fails");
	tap_ok(strcmp(tui_design_verdict_text(TUI_VERDICT_OK), "ok") == 0 &&
	       strcmp(tui_design_verdict_text(TUI_VERDICT_TIGHT), "tight") == 0 &&
	       strcmp(tui_design_verdict_text(TUI_VERDICT_FAILS), "FAILS") == 0, "the marks: ok, tight, FAILS");

	/* ---- the motor's torque limit */
	tui_design *d = calloc(1, sizeof *d);
	snprintf(d->architecture, sizeof d->architecture, "vpfs");
	d->n_syn = 2 * PI * 200.0;      /* 400 Hz, 2 pole pairs */
	d->s_k = 0.25;
	d->M_k = 5.0;
	tap_near(tui_design_torque(d, 0, d->n_syn), 0.0, 1e-12, "Kloss: no torque at synchronous speed");
	tap_near(tui_design_torque(d, 0, 0.75 * d->n_syn), 5.0, 1e-12, "Kloss: M_k at the break-down slip s_k");
	/* s = 0.5: 2 0.5 0.25 / (0.25 + 0.0625) = 0.8 */
	tap_near(tui_design_torque(d, 0, 0.5 * d->n_syn), 4.0, 1e-12, "Kloss at s = 0.5: 0.8 M_k");
	memset(d, 0, sizeof *d);
	snprintf(d->architecture, sizeof d->architecture, "fpvs");
	d->n_max = 1000.0;
	d->M_cont = 4.0;
	d->M_peak = 9.0;
	tap_near(tui_design_torque(d, 0, 700.0), 4.0, 0, "fpvs without a curve: M_cont at every speed");
	tap_near(tui_design_torque(d, 1, 0.0), 9.0, 0, "... and M_peak");
	d->ncont = 2;
	d->cont_x[0] = 0.0, d->cont_y[0] = 1.0;
	d->cont_x[1] = 1.0, d->cont_y[1] = 0.5;
	tap_near(tui_design_torque(d, 0, 500.0), 3.0, 1e-12, "the continuous curve at n_max / 2: 4 x 0.75");
	tap_near(tui_design_torque(d, 0, 2000.0), 2.0, 1e-12, "... clamped past n_max");

	/* ---- a session on the designed actuator */
	char lib[PATH_MAX + 16], path[PATH_MAX + 64];
	snprintf(lib, sizeof lib, "%s/lua", top);
	eha_lua_opts opts = { 0 };
	opts.lib_dir = lib;
	opts.out_dir = tmp;
	opts.time_limit = 10.0;
	opts.memory_limit = (size_t)512 << 20;
	tui_session *s = malloc(sizeof *s);
	eha_err err;
	tap_ok(tui_session_init(s, &opts, &err) == 0, "session initialised");
	write_file("designed.lua", SM_SCRIPT("return { actuator = act, design = d }"), path, sizeof path);
	if (!tap_ok(tui_session_load(s, path, &err) == 0, "the designed script loads"))
		printf("# %s\n", err.msg);
	tap_ok(s->nact == 1 && s->act[0].design_ref != LUA_NOREF, "its actuator carries the design");
	int has = tui_session_design(s, d, &err);
	if (!tap_ok(has == 1, "the design is read"))
		printf("# %s\n", err.msg);
	tap_ok(strcmp(d->architecture, "fpvs") == 0, "architecture fpvs");
	tap_ok(d->nrows >= 25, "the sheet's rows (%d)", d->nrows);
	const double F0 = 102e3, p_max = 20.7e6, F1 = 3.9e3 / 0.08;
	tap_rel(row_value(d, "piston area A"), F0 / p_max * 1e4, 1e-12, "piston area A = F0 / p_max, in cm^2");
	tap_rel(d->area, F0 / p_max, 1e-12, "d.area in m^2");
	tap_rel(row_value(d, "OP1 load F1"), F1 * 1e-3, 1e-12, "OP1's load P1 / v1 in kN");
	static const char *const reqs[][2] = { { "stall load F0", "stall" }, { "OP1 load F1", "op1.force" },
		{ "OP1 speed v1", "op1.velocity" }, { "OP2 load F2", "op2.force" }, { "OP2 speed v2", "op2.velocity" },
		{ "largest pressure p_max", "p_max" } };
	int nreq = 0, bad = 0;
	for (size_t i = 0; i < sizeof reqs / sizeof reqs[0]; i++) {
		const tui_design_row *r = find_row(d, reqs[i][0]);
		bad += r == NULL || strcmp(r->req, reqs[i][1]) != 0;
	}
	for (int i = 0; i < d->nrows; i++)
		nreq += d->rows[i].req[0] != '\0';
	tap_ok(bad == 0 && nreq == 6, "the six requirement rows map to their requirements (%d, %d wrong)", nreq, bad);
	tap_ok(find_row(d, "piston area A")->req[0] == '\0', "a sized row states no requirement");
	tap_ok(d->op2_is_op1 && d->op2_is_op1_motor, "no op2 stated: OP2 is OP1");
	/* the margins: S_DC = 1 rates the motor at the points exactly */
	const tui_design_margin *m = find_margin(d, "OP1,2 torque / continuous");
	tap_ok(m && m->verdict == TUI_VERDICT_TIGHT && fabs(m->margin) < 1e-9, "OP1's torque on the continuous rating: 0, tight");
	m = find_margin(d, "OP0 torque / peak");
	tap_ok(m && m->verdict == TUI_VERDICT_TIGHT && fabs(m->margin) < 1e-9, "OP0's torque on the peak rating: 0, tight");
	/* K_M = 0.85 U_bus / n_max; the current holding F0 is M0 / K_M against the script's 60 A */
	const double K_M = 0.85 * 270.0 / (10000.0 * 2 * PI / 60.0);
	tap_rel(d->k_m, K_M, 1e-12, "the actuator's k_m is the design's K_M");
	tap_near(d->i_max, 60.0, 0, "the drive's i_max from the script");
	m = find_margin(d, "OP0 current / i_max");
	tap_ok(m != NULL, "a current margin");
	if (m) {
		tap_rel(m->need, d->op[0].torque / K_M, 1e-12, "OP0's current M0 / K_M");
		tap_near(m->need, 41.28, 0.01, "... 41.28 A, the EHA-SM example's 41 A");
		tap_rel(m->margin, 60.0 / m->need - 1.0, 1e-12, "its margin 60 A / I0 - 1");
		tap_ok(m->verdict == TUI_VERDICT_OK, "... ok");
	}
	/* p_L1 = F1 / A = F1 p_max / F0: p_max / p_L1 - 1 = F0 / F1 - 1 */
	m = find_margin(d, "OP1,2 pressure / p_max");
	tap_ok(m && fabs(m->margin - (F0 / F1 - 1.0)) < 1e-12, "OP1's pressure margin F0 / F1 - 1 = %.6f", F0 / F1 - 1.0);

	/* ---- re-sizing: p_max */
	int ref0 = s->act[0].ref, edits0 = s->edits;
	const tui_design_row *pr = find_row(d, "largest pressure p_max");
	tui_design_row row = *pr;
	if (!tap_ok(tui_session_design_edit(s, &row, "25 MPa", &err) == 0, "p_max = 25 MPa re-sizes"))
		printf("# %s\n", err.msg);
	tap_ok(s->act[0].ref != ref0 && s->edits == edits0 + 1, "the actuator is replaced, an edit counted");
	tap_ok(tui_session_design(s, d, &err) == 1, "the new design is read");
	tap_rel(d->area, F0 / 25e6, 1e-12, "A = F0 / 25 MPa");
	tap_rel(row_value(d, "piston area A"), 40.8, 1e-12, "... 40.8 cm^2 on the sheet");
	tap_rel(lua_number(s, "A:spec().cylinder.area"), F0 / 25e6, 1e-12, "the rebuilt actuator's cylinder has it");
	tap_near(lua_number(s, "A:spec().motor.i_max"), 60.0, 0, "... built from the first actuator's parts (i_max 60 A)");
	tap_contains(tui_session_log_line(s, 0), "design: largest pressure p_max = 25 MPa", "the log says what was re-sized");
	/* a bare number is in the row's unit */
	row = *find_row(d, "largest pressure p_max");
	tap_ok(tui_session_design_edit(s, &row, "22", &err) == 0, "p_max = 22 (the row's MPa)");
	tui_session_design(s, d, &err);
	tap_rel(d->p_max, 22e6, 1e-12, "... is 22 MPa");

	/* ---- OP1 stated as a power stays a power */
	row = *find_row(d, "OP1 load F1");
	tap_ok(tui_session_design_edit(s, &row, "40 kN", &err) == 0, "OP1's load = 40 kN (the script gives OP1's power)");
	tui_session_design(s, d, &err);
	tap_rel(row_value(d, "OP1 load F1"), 40.0, 1e-12, "OP1's load on the sheet: 40 kN");
	row = *find_row(d, "OP1 speed v1");
	tap_ok(tui_session_design_edit(s, &row, "70 mm/s", &err) == 0, "OP1's speed = 70 mm/s");
	tui_session_design(s, d, &err);
	tap_rel(row_value(d, "OP1 speed v1"), 70.0, 1e-12, "OP1's speed: 70 mm/s");
	tap_rel(row_value(d, "OP1 load F1"), 40.0, 1e-12, "... its load kept at 40 kN");
	/* OP2's speed alone would make OP2 unloaded: its load is kept */
	row = *find_row(d, "OP2 speed v2");
	tap_ok(tui_session_design_edit(s, &row, "90 mm/s", &err) == 0, "OP2's speed = 90 mm/s");
	tui_session_design(s, d, &err);
	tap_rel(row_value(d, "OP2 speed v2"), 90.0, 1e-12, "OP2's speed: 90 mm/s");
	tap_rel(row_value(d, "OP2 load F2"), 40.0, 1e-12, "... its load kept (OP1's, 40 kN)");
	tap_ok(!d->op2_is_op1 && find_margin(d, "OP2 torque / continuous") != NULL, "OP2 has its own margins now");

	/* ---- refusals change nothing */
	double area = d->area;
	int ref = s->act[0].ref, dref = s->act[0].design_ref;
	row = *find_row(d, "OP1 load F1");
	tap_ok(tui_session_design_edit(s, &row, "150 kN", &err) == -1, "OP1's load 150 kN above the stall load is refused");
	tap_contains(err.msg, "OP1's load 150 kN", "... with the design's reason");
	printf("#   %s\n", err.msg);
	tap_ok(strncmp(err.msg, "design: ", 8) != 0, "... without the design's own prefix");
	row = *find_row(d, "largest pressure p_max");
	tap_ok(tui_session_design_edit(s, &row, "25 m", &err) == -1, "a length for p_max is refused");
	tap_contains(err.msg, "pressure", "... naming the dimension wanted");
	printf("#   %s\n", err.msg);
	tap_ok(tui_session_design_edit(s, &row, "  ", &err) == -1, "no value is refused");
	row = *find_row(d, "piston area A");
	tap_ok(tui_session_design_edit(s, &row, "40 cm^2", &err) == -1, "a sized value is not edited");
	tap_contains(err.msg, "edit a requirement row", "... saying what to edit");
	printf("#   %s\n", err.msg);
	tap_ok(s->act[0].ref == ref && s->act[0].design_ref == dref, "the actuator and the design are as they were");
	tui_session_design(s, d, &err);
	tap_rel(d->area, area, 0, "... and so is the area");

	/* ---- where a design is given */
	write_file("nested.lua", SM_SCRIPT("return { sm = { actuator = act, design = d }, plain = act }"), path, sizeof path);
	tap_ok(tui_session_load(s, path, &err) == 0, "a design in a table of actuators loads");
	int sm = -1, plain = -1;
	for (int i = 0; i < s->nact; i++) {
		if (strcmp(s->act[i].name, "sm.actuator") == 0)
			sm = i;
		if (strcmp(s->act[i].name, "plain") == 0)
			plain = i;
	}
	tap_ok(sm >= 0 && plain >= 0 && s->act[sm].design_ref != LUA_NOREF && s->act[plain].design_ref == LUA_NOREF,
	       "it belongs to that table's actuator, not to the others");
	tui_session_select(s, plain);
	tap_ok(tui_session_design(s, d, &err) == 0, "the actuator without a design has none");
	write_file("only.lua", SM_SCRIPT("return { main = act, design = d }"), path, sizeof path);
	tap_ok(tui_session_load(s, path, &err) == 0 && s->act[0].design_ref != LUA_NOREF,
	       "a table with one actuator: the design is its");
	write_file("two.lua", SM_SCRIPT("return { a = act, b = act, design = d }"), path, sizeof path);
	tap_ok(tui_session_load(s, path, &err) == -1, "two actuators and no field 'actuator': refused");
	tap_contains(err.msg, "the script's design has no actuator to belong to", "... saying the design has no actuator");
	printf("#   %s\n", err.msg);
	write_file("bad.lua", SM_SCRIPT("return { actuator = act, design = 42 }"), path, sizeof path);
	tap_ok(tui_session_load(s, path, &err) == -1, "a design that is not one: refused");
	tap_contains(err.msg, "the script's design is a number, not an eha.design result", "... naming what it is");
	printf("#   %s\n", err.msg);

	tui_session_free(s);
	free(s);
	free(d);
	char cmd[PATH_MAX + 16];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", tmp);
	return tap_done();
}
