/*
** l_result.c -- the result of a run: series, metrics, power ledger, solver
** statistics, CSV and plots.
**
** Methods and computed fields share __index: a method name gives the method,
** a field name (ok, error, metrics, energy, ledger, balance, stats, channels,
** n) gives a fresh table.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/metrics.h"
#include "lua/l_result.h"
#include "lua/lx.h"
#include "plot/csv.h"
#include "plot/gnuplot.h"

lx_result *lx_new_result(lua_State *L, const eha_system_class *cls, const eha_run_opts *o)
{
	int nch = eha_result_channels(cls), cap = eha_run_samples(o);
	size_t cells = (size_t)nch * (size_t)cap;
	if (cells > ((size_t)1 << 40) / sizeof(double))
		lx_error(L, "run: %d samples of %d channels do not fit in memory", cap, nch);
	lx_result *res = lua_newuserdatauv(L, sizeof(lx_result) + cells * sizeof(double), 0);
	memset(res, 0, sizeof *res);
	res->cls = *cls;
	memcpy(res->outputs, cls->outputs, sizeof(eha_channel) * (size_t)cls->noutputs);
	memcpy(res->power, cls->power, sizeof(eha_power_term) * (size_t)cls->npower);
	res->cls.outputs = res->outputs;
	res->cls.power = res->power;
	res->r.cls = &res->cls;
	res->r.nch = nch;
	res->r.cap = cap;
	res->r.data = res->data;
	luaL_setmetatable(L, LX_RESULT);
	return res;
}

void lx_result_own_class(lx_result *res)
{
	res->r.cls = &res->cls;
}

lx_result *lx_check_lresult(lua_State *L, int idx)
{
	return luaL_checkudata(L, idx, LX_RESULT);
}

struct eha_result *lx_check_result(lua_State *L, int idx)
{
	return &lx_check_lresult(L, idx)->r;
}

/* the channel index for the name at idx; raises with a suggestion */
static int channel_arg(lua_State *L, const eha_result *r, int idx)
{
	if (lua_type(L, idx) != LUA_TSTRING)
		lx_error(L, "result: a channel is named by a string (\"x\", \"p_A\"), got a %s", luaL_typename(L, idx));
	const char *name = lx_checkcstring(L, idx, "result: channel name", NULL);
	int c = eha_result_find(r->cls, name);
	if (c >= 0)
		return c;
	char buf[64];
	eha_suggest sg;
	eha_suggest_init(&sg, name);
	for (int i = 0; i < r->nch; i++)
		eha_suggest_add(&sg, eha_result_channel(r->cls, i, buf, sizeof buf, NULL));
	const char *best = eha_suggest_best(&sg);
	if (best)
		return lx_error(L, "result: no channel '%s' (did you mean '%s'? r.channels lists them)", name, best);
	return lx_error(L, "result: no channel '%s' (r.channels lists them)", name);
}

/* sample range [k0, k1] for the optional time window at idx, idx+1 */
static void window(lua_State *L, const eha_result *r, int idx, int *k0, int *k1)
{
	const double *t = eha_result_series(r, 0);
	double t0 = luaL_optnumber(L, idx, -INFINITY), t1 = luaL_optnumber(L, idx + 1, INFINITY);
	/* a NaN bound compares false both ways: the window would silently be everything */
	if (isnan(t0) || isnan(t1))
		lx_error(L, "result: the time window [%g, %g] s has a NaN bound (mean, max, ... take t0 <= t1 in s)", t0, t1);
	*k0 = 0;
	*k1 = r->n - 1;
	while (*k0 < r->n - 1 && t[*k0] < t0)
		(*k0)++;
	while (*k1 > 0 && t[*k1] > t1)
		(*k1)--;
	if (r->n == 0 || *k1 < *k0)
		lx_error(L, "result: no samples in the time window [%g, %g] s", t0, t1);
}

static int r_series(lua_State *L)
{
	eha_result *r = lx_check_result(L, 1);
	const double *y = eha_result_series(r, channel_arg(L, r, 2));
	lua_createtable(L, r->n, 0);
	for (int k = 0; k < r->n; k++) {
		lua_pushnumber(L, y[k]);
		lua_rawseti(L, -2, k + 1);
	}
	return 1;
}

static int r_value(lua_State *L)
{
	eha_result *r = lx_check_result(L, 1);
	const double *y = eha_result_series(r, channel_arg(L, r, 2)), *t = eha_result_series(r, 0);
	double tq = luaL_checknumber(L, 3);
	if (r->n == 0 || tq < t[0] || tq > t[r->n - 1])
		return lx_error(L, "result: t = %g s is outside the run [0, %g] s", tq, r->n ? t[r->n - 1] : 0.0);
	int k = 0;
	while (k < r->n - 2 && t[k + 1] < tq)
		k++;
	double f = r->n > 1 ? (tq - t[k]) / (t[k + 1] - t[k]) : 0.0;
	lua_pushnumber(L, r->n > 1 ? y[k] + f * (y[k + 1] - y[k]) : y[0]);
	return 1;
}

/* v of channel c, its unit noted for the checks' dimension test (l_test.c) */
static void push_channel_value(lua_State *L, const eha_result *r, int c, double v, const char *how)
{
	char nm[64], src[96];
	const char *unit = NULL;
	eha_result_channel(r->cls, c, nm, sizeof nm, &unit);
	snprintf(src, sizeof src, "r:%s(\"%s\")", how, nm);
	lx_note_unit(L, v, unit, src);
	lua_pushnumber(L, v);
}

static int r_final(lua_State *L)
{
	eha_result *r = lx_check_result(L, 1);
	int c = channel_arg(L, r, 2);
	const double *y = eha_result_series(r, c);
	if (r->n == 0)
		return lx_error(L, "result: the run has no samples");
	push_channel_value(L, r, c, y[r->n - 1], "final");
	return 1;
}

static int extremum(lua_State *L, int sign)
{
	eha_result *r = lx_check_result(L, 1);
	int c = channel_arg(L, r, 2);
	const double *y = eha_result_series(r, c), *t = eha_result_series(r, 0);
	int k0, k1, best;
	window(L, r, 3, &k0, &k1);
	best = k0;
	for (int k = k0; k <= k1; k++)
		if (sign * y[k] > sign * y[best])
			best = k;
	push_channel_value(L, r, c, y[best], sign > 0 ? "max" : "min");
	lx_note_unit(L, t[best], "s", "the time of an extremum");
	lua_pushnumber(L, t[best]);
	return 2;
}

static int r_max(lua_State *L) { return extremum(L, 1); }
static int r_min(lua_State *L) { return extremum(L, -1); }

static int r_integral_mean(lua_State *L, int mean)
{
	eha_result *r = lx_check_result(L, 1);
	const double *y = eha_result_series(r, channel_arg(L, r, 2)), *t = eha_result_series(r, 0);
	int k0, k1;
	window(L, r, 3, &k0, &k1);
	int n = k1 - k0 + 1;
	if (mean && n < 2)
		return lx_error(L, "result: a mean needs at least 2 samples in the window");
	lua_pushnumber(L, mean ? eha_mean(t + k0, y + k0, n) : eha_trapz(t + k0, y + k0, n));
	return 1;
}

/*
** r:harmonic(channel, frequency [, t_from]) -> amplitude, phase (rad): the
** fundamental of a channel at frequency (Hz, or a string with units) by a
** single-bin DFT over the whole periods from t_from (default: the start) to
** the end, y ~ amplitude sin(2 pi f t + phase) in absolute time.
*/
static int r_harmonic(lua_State *L)
{
	eha_result *r = lx_check_result(L, 1);
	const double *y = eha_result_series(r, channel_arg(L, r, 2)), *t = eha_result_series(r, 0);
	double f, t_from = luaL_optnumber(L, 4, -INFINITY), amp, phase;
	eha_err err;
	if (lx_quantity(L, 3, &EHA_DIM_FREQ, 0, "result: harmonic: frequency", &f, &err) < 0)
		return lx_raise(L, &err);
	if (!(f > 0.0) || !isfinite(f))
		return lx_error(L, "result: harmonic: frequency %g Hz must be > 0 and finite", f);
	if (eha_dft_bin(t, y, r->n, f, t_from, &amp, &phase) < 0)
		return lx_error(L, "result: harmonic: no whole period of %g Hz fits in the window from %g s", f,
		                isfinite(t_from) ? t_from : t[0]);
	lua_pushnumber(L, amp);
	lua_pushnumber(L, phase);
	return 2;
}

static int r_integral(lua_State *L) { return r_integral_mean(L, 0); }
static int r_mean(lua_State *L) { return r_integral_mean(L, 1); }

/* r:write_csv(path [, {channels}]) -> path, or nil, message */
static int r_write_csv(lua_State *L)
{
	eha_result *r = lx_check_result(L, 1);
	char path[4096], names[EHA_MAX_OUTPUTS + 2 * EHA_MAX_POWER + 1][72];
	const char *namep[EHA_MAX_OUTPUTS + 2 * EHA_MAX_POWER + 1];
	const double *cols[EHA_MAX_OUTPUTS + 2 * EHA_MAX_POWER + 1];
	int ncols = 0;
	size_t plen;
	const char *p = luaL_checklstring(L, 2, &plen);
	if (lua_istable(L, 3)) {
		int n = (int)luaL_len(L, 3);
		if (n < 1 || n > r->nch)
			return lx_error(L, "write_csv: give between 1 and %d channel names", r->nch);
		/* time first, always */
		cols[ncols] = eha_result_series(r, 0);
		snprintf(names[ncols], sizeof names[0], "t [s]");
		namep[ncols] = names[ncols];
		ncols++;
		for (int i = 1; i <= n && ncols < r->nch; i++) {
			lua_rawgeti(L, 3, i);
			int c = channel_arg(L, r, -1);
			lua_pop(L, 1);
			if (c == 0)
				continue;
			const char *unit;
			char nm[64];
			eha_result_channel(r->cls, c, nm, sizeof nm, &unit);
			snprintf(names[ncols], sizeof names[0], "%s [%s]", nm, unit);
			namep[ncols] = names[ncols];
			cols[ncols++] = eha_result_series(r, c);
		}
	} else {
		for (int c = 0; c < r->nch; c++) {
			const char *unit;
			char nm[64];
			eha_result_channel(r->cls, c, nm, sizeof nm, &unit);
			snprintf(names[c], sizeof names[0], "%s [%s]", nm, unit);
			namep[c] = names[c];
			cols[c] = eha_result_series(r, c);
		}
		ncols = r->nch;
	}
	lx_output_path(L, p, plen, path, sizeof path);
	eha_err err;
	if (eha_csv_write_cols(path, ncols, namep, cols, r->n, &err) < 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	lua_pushstring(L, path);
	return 1;
}

#define MAX_PANELS 6
#define MAX_SERIES 10

/* read one panel: a list of channel names, ylabel, scale */
static int read_panel(lua_State *L, int t, const eha_result *r, int *chan, double *scale, const char **ylabel)
{
	int n = (int)luaL_len(L, t);
	if (n < 1 || n > MAX_SERIES)
		return lx_error(L, "plot: a panel lists 1 to %d channel names, got %d", MAX_SERIES, n);
	for (int i = 1; i <= n; i++) {
		lua_rawgeti(L, t, i);
		chan[i - 1] = channel_arg(L, r, -1);
		lua_pop(L, 1);
	}
	lua_getfield(L, t, "scale");
	*scale = lx_optnum(L, -1, 1.0, "plot: 'scale' (the factor the channels are multiplied by, e.g. 1000 for mm)");
	lua_pop(L, 1);
	if (*scale == 0.0)
		return lx_error(L, "plot: 'scale' = 0 must be a finite non-zero number");
	lua_getfield(L, t, "ylabel");
	*ylabel = lx_optcstring(L, -1, NULL, "plot: 'ylabel'");    /* kept alive by the spec table */
	lua_pop(L, 1);
	return n;
}

/*
** r:plot{ "x_ref", "x", title = ..., ylabel = ..., scale = 1000, output = "step.png" }
** r:plot{ panels = { { "x_ref", "x", ylabel = ..., scale = ... }, { "P_shaft", ... } }, title = ..., output = ... }
** -> the output path (or true for a window), or nil, message (gnuplot missing, no display...)
*/
static int r_plot(lua_State *L)
{
	lx_result *res = lx_check_lresult(L, 1);
	eha_result *r = &res->r;
	eha_lua_ctx *c = lx_ctx(L);
	luaL_checktype(L, 2, LUA_TTABLE);
	static const char *const known[] = { "panels", "title", "xlabel", "ylabel", "scale", "output", "width", "height", NULL };
	lua_pushnil(L);
	while (lua_next(L, 2)) {
		if (lua_type(L, -2) == LUA_TSTRING) {
			const char *key = lua_tostring(L, -2);
			int ok = 0;
			for (const char *const *k = known; *k; k++)
				ok |= strcmp(*k, key) == 0;
			if (!ok)
				lx_error(L, "plot: unknown option '%s' (known: panels, title, xlabel, ylabel, scale, output, width, height)", key);
		}
		lua_pop(L, 1);
	}
	int chan[MAX_PANELS][MAX_SERIES], nser[MAX_PANELS], npanels = 0;
	double scale[MAX_PANELS];
	const char *ylabel[MAX_PANELS];
	lua_getfield(L, 2, "panels");
	if (lua_istable(L, -1)) {
		npanels = (int)luaL_len(L, -1);
		if (npanels < 1 || npanels > MAX_PANELS)
			return lx_error(L, "plot: 'panels' lists 1 to %d panels", MAX_PANELS);
		for (int p = 0; p < npanels; p++) {
			lua_rawgeti(L, -1, p + 1);
			if (!lua_istable(L, -1))
				return lx_error(L, "plot: panel %d must be a list of channel names", p + 1);
			nser[p] = read_panel(L, lua_gettop(L), r, chan[p], &scale[p], &ylabel[p]);
			lua_pop(L, 1);
		}
	} else {
		npanels = 1;
		nser[0] = read_panel(L, 2, r, chan[0], &scale[0], &ylabel[0]);
	}
	lua_pop(L, 1);
	lua_getfield(L, 2, "title");
	const char *title = lx_optcstring(L, -1, NULL, "plot: 'title'");   /* a NUL would cut it */
	lua_getfield(L, 2, "xlabel");
	const char *xlabel = lx_optcstring(L, -1, "time [s]", "plot: 'xlabel'");
	lua_getfield(L, 2, "output");
	size_t olen = 0;
	const char *output = lua_tolstring(L, -1, &olen);
	/* checked whole numbers: (int) of 2^32 + 640 was 640 */
	lua_getfield(L, 2, "width");
	int width = (int)lx_optint(L, -1, 0, 0, 10000, "plot: 'width' (pixels)");
	lua_getfield(L, 2, "height");
	int height = (int)lx_optint(L, -1, 0, 0, 10000, "plot: 'height' (pixels)");
	lua_pop(L, 2);      /* title, xlabel, output stay referenced by the option table */
	if (width < 0 || width > 10000 || height < 0 || height > 10000)
		return lx_error(L, "plot: width and height must be 0 .. 10000 pixels");
	char path[4096];
	if (output)
		output = lx_output_path(L, output, olen, path, sizeof path);
	if (r->n < 1)
		return lx_error(L, "plot: the result has no samples");

	/* scaled copies live in a userdata: collected even if gnuplot fails */
	int total = 0;
	for (int p = 0; p < npanels; p++)
		total += nser[p];
	double *scaled = lua_newuserdatauv(L, sizeof(double) * (size_t)total * (size_t)r->n, 0);
	eha_plot_series series[MAX_PANELS][MAX_SERIES];
	eha_plot_panel panels[MAX_PANELS];
	char labels[MAX_PANELS][MAX_SERIES][80];
	int used = 0;
	for (int p = 0; p < npanels; p++) {
		for (int s = 0; s < nser[p]; s++) {
			const char *unit;
			char nm[64];
			eha_result_channel(r->cls, chan[p][s], nm, sizeof nm, &unit);
			snprintf(labels[p][s], sizeof labels[p][s], "%s", nm);
			const double *y = eha_result_series(r, chan[p][s]);
			double *ys = scaled + (size_t)used++ * (size_t)r->n;
			for (int k = 0; k < r->n; k++)
				ys[k] = y[k] * scale[p];
			series[p][s] = (eha_plot_series){ labels[p][s], eha_result_series(r, 0), ys, r->n, EHA_PLOT_LINES };
		}
		panels[p] = (eha_plot_panel){ .ylabel = ylabel[p], .nseries = nser[p], .series = series[p] };
	}
	eha_plot plot = { title, xlabel, npanels, panels, output, width, height, 0 };
	eha_err err;
	/* gnuplot is killed at the script's own deadline (or interrupt) too */
	eha_plot_limits lim = { 0.0, lx_should_stop, c };
	if (eha_plot_run_limited(&plot, c->opts.plot_dump ? stdout : NULL, &lim, &err) < 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	if (output)
		lua_pushstring(L, output);
	else
		lua_pushboolean(L, 1);
	return 1;
}

/* ---------------------------------------------------------------- fields */

static void push_stepinfo(lua_State *L, const eha_stepinfo *s)
{
	/* the times and shares are noted: a check against a limit in another dimension is refused */
	lx_note_unit(L, s->rise_time, "s", "metrics.rise_time");
	lx_note_unit(L, s->settling_time, "s", "metrics.settling_time");
	lx_note_unit(L, s->peak_time, "s", "metrics.peak_time");
	lx_note_unit(L, s->overshoot, "%", "metrics.overshoot");
	lx_set_number(L, "rise_time", s->rise_time);
	lx_set_number(L, "settling_time", s->settling_time);
	lx_set_number(L, "settling_min", s->settling_min);
	lx_set_number(L, "settling_max", s->settling_max);
	lx_set_number(L, "overshoot", s->overshoot);
	lx_set_number(L, "undershoot", s->undershoot);
	lx_set_number(L, "peak", s->peak);
	lx_set_number(L, "peak_time", s->peak_time);
	lx_set_number(L, "initial_value", s->initial_value);
	lx_set_number(L, "final_value", s->final_value);
	lx_set_number(L, "steady_state_error", s->steady_state_error);
}

static void push_metrics(lua_State *L, const lx_result *res)
{
	const eha_stepinfo *s = &res->step;
	lua_createtable(L, 0, 20);
	/* MATLAB stepinfo relative to the last sample */
	lua_createtable(L, 0, 12);
	push_stepinfo(L, &res->stepinfo);
	lua_setfield(L, -2, "stepinfo");
	push_stepinfo(L, s);
	lua_pushboolean(L, s->rose);
	lua_setfield(L, -2, "rose");
	lua_pushboolean(L, s->settled);
	lua_setfield(L, -2, "settled");
	lx_set_number(L, "step_from", res->step_from);
	lx_set_number(L, "step_to", res->step_to);
	lx_set_number(L, "step_at", res->step_at);
	lx_set_number(L, "settling_band", res->step_opts.settle_frac);
	lua_pushstring(L, res->step_opts.rule == EHA_SETTLE_PEAK_ERROR ? "peak_error" : "step");
	lua_setfield(L, -2, "settle_rule");
}

static void push_stats(lua_State *L, const eha_result *r)
{
	const eha_ode_stats *s = &r->stats;
	lua_createtable(L, 0, 14);
	lx_set_number(L, "steps", (double)s->steps);
	lx_set_number(L, "rhs_calls", (double)(s->rhs_calls + s->lin_rhs_calls));
	lx_set_number(L, "jac_evals", (double)s->jac_evals);
	lx_set_number(L, "err_test_fails", (double)s->err_test_fails);
	lx_set_number(L, "nonlin_iters", (double)s->nonlin_iters);
	lx_set_number(L, "nonlin_conv_fails", (double)s->nonlin_conv_fails);
	lx_set_number(L, "root_evals", (double)s->root_evals);
	lx_set_number(L, "events", (double)s->events);
	lx_set_number(L, "restarts", (double)s->restarts);
	lx_set_number(L, "last_step", s->last_step);
	lx_set_number(L, "wall_time", r->wall_time);
	lx_set_number(L, "samples", r->n);
	lx_set_number(L, "t_reached", r->t_reached);
}

static int r_index(lua_State *L)
{
	lx_result *res = lx_check_lresult(L, 1);
	const eha_result *r = &res->r;
	const char *key = luaL_checkstring(L, 2);
	lua_getmetatable(L, 1);
	lua_getfield(L, -1, "methods");
	if (lua_getfield(L, -1, key) != LUA_TNIL)
		return 1;
	lua_settop(L, 2);
	const eha_system_class *cls = r->cls;
	if (strcmp(key, "ok") == 0)
		lua_pushboolean(L, r->status == EHA_ODE_OK);
	else if (strcmp(key, "error") == 0) {
		if (r->status == EHA_ODE_OK)
			lua_pushnil(L);
		else
			lua_pushstring(L, r->message);
	} else if (strcmp(key, "architecture") == 0)
		lua_pushstring(L, cls->architecture);
	else if (strcmp(key, "n") == 0)
		lua_pushinteger(L, r->n);
	else if (strcmp(key, "metrics") == 0) {
		if (res->has_step)
			push_metrics(L, res);
		else
			lua_pushnil(L);
	} else if (strcmp(key, "metrics_error") == 0)
		lua_pushstring(L, res->step_error);
	else if (strcmp(key, "stats") == 0)
		push_stats(L, r);
	else if (strcmp(key, "balance") == 0) {
		lua_createtable(L, 0, 6);
		lx_set_number(L, "input", r->balance.input);
		lx_set_number(L, "output", r->balance.output);
		lx_set_number(L, "loss", r->balance.loss);
		lx_set_number(L, "stored", r->balance.stored);
		lx_set_number(L, "residual", r->balance.residual);
		lx_set_number(L, "relative", r->balance.relative);
	} else if (strcmp(key, "energy") == 0) {
		lua_createtable(L, 0, cls->npower);
		for (int i = 0; i < cls->npower; i++)
			lx_set_number(L, cls->power[i].name, cls->power[i].kind == EHA_PW_STORED ? r->stored_delta[i] : r->energy[i]);
	} else if (strcmp(key, "ledger") == 0) {
		lua_createtable(L, cls->npower, 0);
		for (int i = 0; i < cls->npower; i++) {
			lua_createtable(L, 0, 5);
			lua_pushstring(L, cls->power[i].name);
			lua_setfield(L, -2, "name");
			lua_pushstring(L, eha_pw_kind_name(cls->power[i].kind));
			lua_setfield(L, -2, "kind");
			lua_pushstring(L, eha_pw_stage_name(cls->power[i].stage));
			lua_setfield(L, -2, "stage");
			lx_set_number(L, "energy", cls->power[i].kind == EHA_PW_STORED ? r->stored_delta[i] : r->energy[i]);
			lua_pushstring(L, cls->power[i].doc);
			lua_setfield(L, -2, "doc");
			lua_rawseti(L, -2, i + 1);
		}
	} else if (strcmp(key, "cavitation") == 0) {
		eha_cavitation cv[8];
		int n = eha_result_cavitation(r, cv, 8);
		lua_createtable(L, n, 0);
		for (int i = 0; i < n; i++) {
			lua_createtable(L, 0, 5);
			lua_pushstring(L, cv[i].node);
			lua_setfield(L, -2, "node");
			lx_set_number(L, "t_first", cv[i].t_first);
			lx_set_number(L, "t_last", cv[i].t_last);
			lx_set_number(L, "gas_max", cv[i].gas_max);
			lx_set_number(L, "p_min", cv[i].p_min);
			lua_rawseti(L, -2, i + 1);
		}
	} else if (strcmp(key, "channels") == 0) {
		lua_createtable(L, r->nch, 0);
		for (int ch = 0; ch < r->nch; ch++) {
			char nm[64];
			const char *unit;
			eha_result_channel(cls, ch, nm, sizeof nm, &unit);
			lua_createtable(L, 0, 3);
			lua_pushstring(L, nm);
			lua_setfield(L, -2, "name");
			lua_pushstring(L, unit);
			lua_setfield(L, -2, "unit");
			if (ch >= 1 && ch <= cls->noutputs) {
				lua_pushstring(L, cls->outputs[ch - 1].doc);
				lua_setfield(L, -2, "doc");
			}
			lua_rawseti(L, -2, ch + 1);
		}
	} else
		lua_pushnil(L);
	return 1;
}

static int r_tostring(lua_State *L)
{
	eha_result *r = lx_check_result(L, 1);
	lua_pushfstring(L, "ehalab.Result(%s, %d samples%s)", r->cls->architecture, r->n,
	                r->status == EHA_ODE_OK ? "" : ", incomplete");
	return 1;
}

void lx_open_result(lua_State *L)
{
	static const luaL_Reg methods[] = {
		{ "series", r_series }, { "value", r_value }, { "final", r_final }, { "max", r_max }, { "min", r_min },
		{ "integral", r_integral }, { "mean", r_mean }, { "harmonic", r_harmonic }, { "write_csv", r_write_csv }, { "plot", r_plot },
		{ NULL, NULL }
	};
	luaL_newmetatable(L, LX_RESULT);
	lua_pushcfunction(L, r_index);
	lua_setfield(L, -2, "__index");
	lua_pushcfunction(L, r_tostring);
	lua_setfield(L, -2, "__tostring");
	lua_newtable(L);
	luaL_setfuncs(L, methods, 0);
	lua_setfield(L, -2, "methods");
	lua_pop(L, 1);
}
