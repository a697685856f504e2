/*
** main.c -- ehalab's subcommands and options.  Everything real happens in the
** layers; this file parses the command line, finds the Lua library, runs the
** scripts and turns their outcome into an exit status:
**   0  everything ran and every check held
**   1  a check failed, or a simulation could not be finished
**   2  a usage error or a script error (syntax, runtime, limits)
**   130 interrupted (Ctrl-C)
*/
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "lua/sandbox.h"
#include "plot/outfile.h"
#include "plot/gnuplot.h"
#include "plot/tmpreg.h"
#include "study/sweep.h"
#include "tui/tui.h"

static volatile sig_atomic_t g_abort;
static lua_State *volatile g_L;

static const char usage_text[] =
	"usage: ehalab [OPTIONS] [tui [FILE.lua]]\n"
	"       ehalab [OPTIONS] run FILE.lua [ARGS...]\n"
	"       ehalab [OPTIONS] test FILE.lua... [--junit FILE]\n"
	"       ehalab merge -o OUT.json PART.json...\n"
	"       ehalab --help | --version\n"
	"\n"
	"ehalab, a terminal workbench for electro-hydrostatic actuators: actuators and\n"
	"test procedures are Lua scripts; models are integrated by SUNDIALS CVODE.\n"
	"\n"
	"commands:\n"
	"  tui [FILE]          the interactive workbench on the actuators FILE defines\n"
	"                      (default: the example eha_study_20kN.lua); also what\n"
	"                      ehalab does without a command on a terminal\n"
	"  run FILE [ARGS]     run a script; ARGS become the script's arg table and ...;\n"
	"                      procedures it registers run at its end (PASS/FAIL lines);\n"
	"                      ehalab's options may follow FILE (all after -- are ARGS)\n"
	"  test FILE...        run the test procedures of each file; TAP on stdout\n"
	"  merge -o OUT PART...  join the JSON files of a sweep's shards (--shard) into\n"
	"                      OUT and its CSV (ehalab merge --help)\n"
	"\n"
	"options:\n"
	"  --out DIR           folder for the files scripts write (default: .)\n"
	"  --junit FILE        test: also write a JUnit XML report to FILE\n"
	"  --trust             lift the sandbox: full Lua standard library, any output path\n"
	"  --time-limit SEC    stop a script after SEC seconds of wall time (default 600, 0: none)\n"
	"  --memory-limit MB   stop a script that allocates more than MB MiB (default 2048, 0: none)\n"
	"  --plot-dump         write gnuplot command streams to stdout instead of running gnuplot\n"
	"  --shard K/N         run and test: every eha.sweep evaluates only the runs i with\n"
	"                      (i-1) mod N = K-1 (ehalab merge joins the parts)\n"
	"  -h, --help          this text\n"
	"  -V, --version       the version\n"
	"\n"
	"exit status: 0 all good, 1 a check failed or a simulation did not finish,\n"
	"2 usage or script error, 130 interrupted.  See ehalab(1) and ehalab-lua(7).\n";

static const char merge_usage[] =
	"usage: ehalab merge -o OUT.json PART.json...\n"
	"\n"
	"Join the parts of one sweep, each written by sweep:write_json under\n"
	"ehalab --shard K/N (K = 1..N, every K once), into OUT.json and the CSV\n"
	"beside it (OUT.csv: .json replaced, or .csv appended): byte for byte the\n"
	"files the sweep writes when it runs in one piece.  The parts must have\n"
	"the same id (design, parameters, samples, seed) and the same N.\n"
	"Nothing is written unless every check holds.\n"
	"\n"
	"  -o, --output FILE   the merged JSON (required)\n"
	"  -h, --help          this text\n"
	"\n"
	"exit status: 0 merged, 2 a usage error or parts that do not make one sweep.\n";

/*
** The first Ctrl-C asks the script to stop (the hook raises at its next
** instruction; the watchdog ends the process if it is stuck in C code).
** The second ends the process at once: the temporaries of outputs being
** written are removed, and only async-signal-safe calls are made
** (clock_gettime is one).  "Second" means a later press: one within
** SIGINT_SAME s of the first is the same one delivered twice -- timeout(1)
** sends a signal it gets to its child and to the child's process group.
*/
#define SIGINT_SAME 0.25
static void on_sigint(int sig)
{
	static double first;
	struct timespec ts;
	(void)sig;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	double now = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
	if (g_abort && now - first < SIGINT_SAME)
		return;
	if (g_abort) {
		static const char msg[] = "ehalab: interrupted again: stopped at once\n";
		eha_plot_kill_running();
		eha_tmpreg_unlink_all();
		if (write(STDERR_FILENO, msg, sizeof msg - 1) < 0)
			_exit(130);
		_exit(130);
	}
	first = now;
	g_abort = 1;
	if (g_L != NULL)
		eha_lua_interrupt(g_L);
}

/*
** SIGTERM and SIGHUP (a batch system's stop, a closed terminal) end the
** process as they would, but without the temporaries of outputs being
** written (plot/tmpreg.h): nothing half-written stays in --out.
*/
static void on_sigterm(int sig)
{
	eha_plot_kill_running();            /* a gnuplot in its own process group would stay */
	eha_tmpreg_unlink_all();
	signal(sig, SIG_DFL);
	raise(sig);
}

/*
** SIGTERM, SIGHUP: the process ends by the signal as before (status 143,
** 129), but without leaving the temporary of an output being written.
*/
static void on_term(int sig)
{
	eha_tmpreg_unlink_all();
	signal(sig, SIG_DFL);
	raise(sig);
}

/*
** A folder of ehalab's data next to the binary (build tree: ../lua,
** ../examples; installed prefix: ../share/ehalab/lua, .../examples), found
** by a file it must hold; else the compiled-in path.
*/
static void find_data_dir(char *out, size_t n, const char *name, const char *probe_file, const char *fallback)
{
	char exe[PATH_MAX];
	ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (len > 0) {
		exe[len] = '\0';
		char *slash = strrchr(exe, '/');
		if (slash) {
			*slash = '\0';
			static const char *const rel[] = { "..", "../share/ehalab" };
			for (int i = 0; i < 2; i++) {
				char probe[PATH_MAX + 128];
				snprintf(probe, sizeof probe, "%s/%s/%s/%s", exe, rel[i], name, probe_file);
				if (access(probe, R_OK) == 0) {
					snprintf(probe, sizeof probe, "%s/%s/%s", exe, rel[i], name);
					char full[PATH_MAX];
					const char *best = realpath(probe, full) ? full : probe;
					size_t len2 = strlen(best);
					if (len2 < n) {
						memcpy(out, best, len2 + 1);
						return;
					}
				}
			}
		}
	}
	snprintf(out, n, "%s", fallback);
}

static void find_lib_dir(char *out, size_t n)
{
	find_data_dir(out, n, "lua", "ehalab/init.lua", EHALAB_LUADIR);
}


static int usage_error(const char *fmt, const char *arg)
{
	fprintf(stderr, "ehalab: ");
	fprintf(stderr, fmt, arg);
	fprintf(stderr, "\n(ehalab --help lists the commands and options)\n");
	return 2;
}

/*
** A limit: 0 (none), or a number in [lo, hi] of `unit`.  A positive value
** below lo is refused, not rounded: --memory-limit 1e-9 became 0 bytes,
** which means no limit at all.
*/
static int parse_limit(const char *opt, const char *val, double lo, double hi, const char *unit, double *out)
{
	char *end;
	errno = 0;
	double v = val ? strtod(val, &end) : 0;
	if (val == NULL || !val[0] || end == val || *end || errno || !(v == 0.0 || (v >= lo && v <= hi))) {
		fprintf(stderr, "ehalab: %s needs 0 (no limit) or a number of %s between %.10g and %.10g, got '%s'\n", opt,
		        unit, lo, hi, val ? val : "(nothing)");
		return -1;
	}
	*out = v;
	return 0;
}

typedef struct cli {
	eha_lua_opts lua;
	const char *junit;
	char lib_dir[PATH_MAX];
} cli;

/* one option at argv[*i]; returns 1 if consumed, 0 if not an option, -1 on
   error; an unknown "-x" is an error when strict, a plain argument if not */
static int parse_option_as(cli *c, int argc, char **argv, int *i, int strict)
{
	const char *a = argv[*i], *val = *i + 1 < argc ? argv[*i + 1] : NULL;
	double v;
	if (strcmp(a, "--trust") == 0)
		c->lua.trust = 1;
	else if (strcmp(a, "--plot-dump") == 0)
		c->lua.plot_dump = 1;
	else if (strcmp(a, "--out") == 0) {
		if (!val || !val[0])
			return usage_error("%s needs a folder name (got nothing)", a), -1;
		c->lua.out_dir = val;
		(*i)++;
	} else if (strcmp(a, "--junit") == 0) {
		if (!val || !val[0])
			return usage_error("%s needs a file name (got nothing)", a), -1;
		c->junit = val;
		(*i)++;
	} else if (strcmp(a, "--time-limit") == 0) {
		if (parse_limit(a, val, 0.001, 1e7, "seconds", &v) < 0)
			return -1;
		c->lua.time_limit = v;
		(*i)++;
	} else if (strcmp(a, "--shard") == 0) {
		eha_err err;
		if (eha_sweep_parse_shard(val, &c->lua.shard_k, &c->lua.shard_n, &err) < 0) {
			fprintf(stderr, "ehalab: %s\n", err.msg);
			return -1;
		}
		(*i)++;
	} else if (strcmp(a, "--memory-limit") == 0) {
		/* below 1 MiB a state cannot even open its libraries */
		if (parse_limit(a, val, 1, 1 << 20, "MiB", &v) < 0)
			return -1;
		c->lua.memory_limit = (size_t)(v * 1048576.0);
		(*i)++;
	} else if (strict && a[0] == '-' && a[1] != '\0')
		return usage_error("unknown option '%s'", a), -1;
	else
		return 0;
	return 1;
}

static int parse_option(cli *c, int argc, char **argv, int *i)
{
	return parse_option_as(c, argc, argv, i, 1);
}

/* the folder of a script, for require */
static void script_dir(const char *path, char *out, size_t n)
{
	char full[PATH_MAX];
	if (realpath(path, full) == NULL)
		snprintf(full, sizeof full, "%s", path);
	char *slash = strrchr(full, '/');
	if (slash == full)
		snprintf(out, n, "/");
	else if (slash) {
		*slash = '\0';
		snprintf(out, n, "%s", full);
	} else
		snprintf(out, n, ".");
}

static void report_error(const char *msg)
{
	fprintf(stderr, "ehalab: %s\n", msg);
}

/*
** A script that failed outside any check: on stderr, or under `ehalab test`
** as a "not ok" line and a JUnit error, so that TAP and XML readers see the
** failure too (not only the exit status).
*/
static void file_failed(cli *c, const char *path, char *err)
{
	if (c->lua.tap == NULL) {
		report_error(err);
		return;
	}
	lx_tap_file_failed(c->lua.tap, path, err);   /* escaped: a file name cannot forge a TAP line */
}

static cli *volatile g_cli;              /* for the watchdog's stop (cli_hard_stop) */
static const char *volatile g_file;     /* the script being run */

/*
** The watchdog found the script stuck past a limit in C code or a finalizer
** (sandbox.c) and removed the temporaries: what is printed so far goes
** out, under `ehalab test` with a "not ok" line and the plan so that a TAP
** reader sees the failure, then the message, and the process ends.  This
** runs on the watchdog's thread: stdout only if the stuck thread does not
** hold it (ftrylockfile), stderr by write(2).
*/
static void cli_hard_stop(const char *msg, int status)
{
	cli *c = g_cli;
	if (ftrylockfile(stdout) == 0) {
		if (c != NULL && c->lua.tap != NULL) {
			char name[256];
			const char *f = g_file ? g_file : "?";
			size_t k = 0;
			for (; f[k] && k + 1 < sizeof name; k++)      /* a name cannot start a TAP line */
				name[k] = (unsigned char)f[k] < 0x20 || f[k] == 0x7f ? '?' : f[k];
			name[k] = '\0';
			int n = c->lua.tap->count + 1;
			printf("not ok %d - %s: the script failed\n#   %s\n1..%d\n", n, name, msg, n);
		}
		fflush(stdout);
		funlockfile(stdout);
	}
	char line[800];
	int n = snprintf(line, sizeof line, "ehalab: %s\n", msg);
	if (n > 0 && write(STDERR_FILENO, line, (size_t)n < sizeof line ? (size_t)n : sizeof line - 1) < 0)
		status = 2;
	_exit(status);
}

/* run one script file in a fresh state; returns the exit status it implies */
static int run_file(cli *c, const char *path, int argc, char **argv, int *checks, int *failed)
{
	char dir[PATH_MAX], err[8192];
	script_dir(path, dir, sizeof dir);
	c->lua.script_dir = dir;
	int sim_failures = 0;
	c->lua.sim_failures = &sim_failures;
	lua_State *L = eha_lua_new(&c->lua, &g_abort, err, sizeof err);
	if (L == NULL) {
		report_error(err);
		return 2;
	}
	g_L = L;
	g_file = path;
	int status = 0;
	if (eha_lua_dofile(L, path, argc, argv, err, sizeof err) != LUA_OK) {
		file_failed(c, path, err);
		status = g_abort ? 130 : 2;
	} else {
		/* the procedures the script registered; a limit that stops one of
		   them also stops this call */
		lua_getglobal(L, "require");
		lua_pushliteral(L, "ehalab.test");
		if (eha_lua_pcall(L, 1, 1, err, sizeof err) != LUA_OK) {
			file_failed(c, path, err);
			status = g_abort ? 130 : 2;
		} else {
			lua_getfield(L, -1, "_run_registered");
			if (eha_lua_pcall(L, 0, 3, err, sizeof err) != LUA_OK) {
				file_failed(c, path, err);
				status = g_abort ? 130 : 2;
			} else {
				*checks += (int)lua_tointeger(L, -3);
				*failed += (int)lua_tointeger(L, -2);
				if (lua_tointeger(L, -1) > 0)
					status = 2;
				else if (lua_tointeger(L, -2) > 0)
					status = 1;
			}
		}
	}
	g_L = NULL;
	/* an error in a __gc finalizer (also one run by lua_close) fails the
	   file: Lua swallows it, so it is reported here (sandbox.c warned) */
	char gcmsg[600];
	if (eha_lua_close_status(L, gcmsg, sizeof gcmsg) > 0 && status != 2 && status != 130) {
		if (c->lua.tap) {
			snprintf(err, sizeof err, "%s", gcmsg);
			file_failed(c, path, err);
		}
		status = 2;
	}
	if (sim_failures > 0) {
		fprintf(stderr, "ehalab: %s: %d simulation%s could not be finished (see the messages above)\n",
		        path, sim_failures, sim_failures > 1 ? "s" : "");
		if (status == 0)
			status = 1;
	}
	return status;
}

static int write_junit(const char *path, eha_tap *tap)
{
	eha_err err;
	if (lx_junit_write(path, tap, &err) < 0) {   /* l_test.c: valid UTF-8 XML, time attributes */
		report_error(err.msg);
		return -1;
	}
	return 0;
}

static int cmd_test(cli *c, int nfiles, char **files)
{
	eha_tap tap = { 0 };
	int worst = 0, checks = 0, failed = 0;
	/* a report over one of the test files would replace the source with XML */
	struct stat js;
	if (c->junit && stat(c->junit, &js) == 0)
		for (int i = 0; i < nfiles; i++) {
			struct stat fs;
			if (stat(files[i], &fs) == 0 && fs.st_dev == js.st_dev && fs.st_ino == js.st_ino) {
				fprintf(stderr, "ehalab: --junit %s is the test file %s itself: the report would replace it "
				        "(name another file)\n", c->junit, files[i]);
				return 2;
			}
		}
	if (c->junit) {
		tap.junit = tmpfile();
		if (tap.junit == NULL) {
			fprintf(stderr, "ehalab: cannot create a temporary file for the JUnit report: %s\n", strerror(errno));
			return 2;
		}
	}
	c->lua.tap = &tap;
	for (int i = 0; i < nfiles && !g_abort; i++) {
		lx_tap_file(&tap, files[i]);                /* "# FILE", escaped */
		int st = run_file(c, files[i], 0, NULL, &checks, &failed);
		if (st == 130 || (st == 2 && worst != 130) || (st == 1 && worst == 0))
			worst = st;
	}
	worst = lx_tap_finish(&tap, worst);           /* the plan; no check at all is a failure */
	if (c->junit && write_junit(c->junit, &tap) < 0 && worst != 130)
		worst = 2;                                  /* the JUnit verdicts are lost */
	if (tap.junit)
		fclose(tap.junit);
	return worst;
}

/*
** `ehalab tui [FILE]`, and `ehalab` alone on a terminal: the workbench.
** The default script is the example actuator, found like the library.
*/
static int cmd_tui(cli *c, const char *script)
{
	char dir[PATH_MAX], def[PATH_MAX + 32];
	if (script == NULL) {
		find_data_dir(dir, sizeof dir, "examples", "eha_study_20kN.lua", EHALAB_LUADIR "/../examples");
		snprintf(def, sizeof def, "%s/eha_study_20kN.lua", dir);
		script = def;
	}
	char sdir[PATH_MAX];
	script_dir(script, sdir, sizeof sdir);
	c->lua.script_dir = sdir;
	eha_err err;
	if (eha_mkdir_p(c->lua.out_dir, &err) < 0)
		return report_error(err.msg), 2;
	tui_opts o = { .script = script, .lua = c->lua };
	return tui_main(&o);
}

/* OUT.json -> OUT.csv; another name gets ".csv" appended */
static void csv_beside(const char *json, char *out, size_t n)
{
	size_t len = strlen(json);
	if (len > 5 && strcmp(json + len - 5, ".json") == 0)
		snprintf(out, n, "%.*s.csv", (int)(len - 5), json);
	else
		snprintf(out, n, "%s.csv", json);
}

/*
** `ehalab merge -o OUT.json PART.json...`: the shards of one sweep into the
** files the unsharded sweep writes (study/sweep.c checks and joins them).
** Writes only OUT and the CSV beside it, and only when every part fits.
*/
static int cmd_merge(int argc, char **argv)
{
	const char *out = NULL;
	char **files = calloc((size_t)argc + 1, sizeof *files);
	int nfiles = 0, status = 2;
	if (files == NULL)
		return report_error("out of memory"), 2;
	for (int i = 0; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			fputs(merge_usage, stdout);
			free(files);
			return 0;
		}
		if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
			if (i + 1 >= argc) {
				free(files);
				return usage_error("merge: %s needs the name of the merged JSON file", a);
			}
			out = argv[++i];
		} else if (a[0] == '-' && a[1] != '\0') {
			free(files);
			return usage_error("merge: unknown option '%s' (ehalab merge --help)", a);
		} else
			files[nfiles++] = argv[i];
	}
	if (out == NULL || nfiles == 0) {
		free(files);
		return usage_error("%s", "merge needs -o OUT.json and at least one part: ehalab merge -o OUT.json PART.json...");
	}
	eha_sweep *parts = calloc((size_t)nfiles, sizeof *parts), merged = { 0 };
	eha_err err;
	char csv[PATH_MAX + 8];
	if (parts == NULL) {
		free(files);
		return report_error("out of memory"), 2;
	}
	int i;
	for (i = 0; i < nfiles; i++) {
		json_error_t jerr;
		json_t *j = json_load_file(files[i], 0, &jerr);
		if (j == NULL) {
			fprintf(stderr, "ehalab: merge: cannot read %s: %s (line %d)\n", files[i], jerr.text, jerr.line);
			goto done;
		}
		int rc = eha_sweep_from_json(&parts[i], j, files[i], &err);
		json_decref(j);
		if (rc < 0) {
			fprintf(stderr, "ehalab: merge: %s\n", err.msg);
			goto done;
		}
	}
	if (eha_sweep_merge(&merged, parts, nfiles, (const char *const *)files, &err) < 0) {
		report_error(err.msg);
		goto done;
	}
	csv_beside(out, csv, sizeof csv);
	/* the folder of -o, as --out DIR is made: only now that every part fits */
	char dir[PATH_MAX];
	snprintf(dir, sizeof dir, "%s", out);
	char *slash = strrchr(dir, '/');
	if (slash != NULL && slash != dir) {
		*slash = '\0';
		if (eha_mkdir_p(dir, &err) < 0) {
			fprintf(stderr, "ehalab: merge: %s\n", err.msg);
			goto done;
		}
	}
	if (eha_sweep_write_json(&merged, out, &err) < 0 || eha_sweep_write_csv(&merged, csv, &err) < 0) {
		fprintf(stderr, "ehalab: merge: %s\n", err.msg);
		goto done;
	}
	printf("merged %d parts of sweep %s: %ld runs, %ld failed -> %s, %s\n", nfiles, merged.id, merged.n,
	       merged.failed, out, csv);
	status = 0;
done:
	for (int k = 0; k < nfiles; k++)
		eha_sweep_free(&parts[k]);
	eha_sweep_free(&merged);
	free(parts);
	free(files);
	return status;
}

int main(int argc, char **argv)
{
	cli c = { 0 };
	lx_stdio_guard();   /* a closed stdout must not become the first file we open */
	c.lua.time_limit = 600.0;
	c.lua.memory_limit = (size_t)2048 << 20;
	c.lua.out_dir = ".";
	find_lib_dir(c.lib_dir, sizeof c.lib_dir);
	c.lua.lib_dir = c.lib_dir;

	int i = 1;
	for (; i < argc; i++) {
		if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
			fputs(usage_text, stdout);
			return lx_stdout_finish(0);
		}
		if (strcmp(argv[i], "-V") == 0 || strcmp(argv[i], "--version") == 0) {
			printf("ehalab %s (Lua %s.%s, SUNDIALS CVODE 6)\n", EHALAB_VERSION, LUA_VERSION_MAJOR, LUA_VERSION_MINOR);
			return lx_stdout_finish(0);
		}
		int r = parse_option(&c, argc, argv, &i);
		if (r < 0)
			return 2;
		if (r == 0)
			break;
	}
	if (i >= argc) {
		/* no command: the workbench on a terminal, the usage elsewhere */
		if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO))
			return cmd_tui(&c, NULL);
		fputs(usage_text, stderr);
		return 2;
	}
	const char *cmd = argv[i++];
	if (strcmp(cmd, "tui") == 0) {
		const char *script = NULL;
		for (; i < argc; i++) {
			int r = parse_option(&c, argc, argv, &i);
			if (r < 0)
				return 2;
			if (r == 0) {
				if (script)
					return usage_error("tui takes one script, got a second one: '%s'", argv[i]);
				script = argv[i];
			}
		}
		if (script && access(script, R_OK) != 0)
			return usage_error("tui: cannot read the script '%s'", script);
		if (c.lua.shard_n > 0)
			return usage_error("%s", "--shard applies to run and test, not to the workbench");
		return cmd_tui(&c, script);
	}

	if (strcmp(cmd, "merge") == 0)
		return lx_stdout_finish(cmd_merge(argc - i, argv + i));

	g_cli = &c;
	eha_lua_on_hard_stop(cli_hard_stop);
	struct sigaction sa = { 0 };
	sa.sa_handler = on_sigint;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sa.sa_handler = on_term;
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	sa.sa_handler = on_sigterm;
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);

	eha_err err;
	if (strcmp(cmd, "run") == 0) {
		if (i >= argc)
			return usage_error("%s needs a script: ehalab run FILE.lua [ARGS...]", cmd);
		/* ehalab's own options may follow the script too (ehalab run s.lua
		   --out DIR); the others, and all after "--", are the script's */
		char *args[argc];
		int nargs = 0;
		for (int k = i + 1; k < argc; k++) {
			if (strcmp(argv[k], "--") == 0) {
				while (++k < argc)
					args[nargs++] = argv[k];
				break;
			}
			int r = parse_option_as(&c, argc, argv, &k, 0);
			if (r < 0)
				return 2;
			if (r == 0)
				args[nargs++] = argv[k];
		}
		if (eha_mkdir_p(c.lua.out_dir, &err) < 0)
			return report_error(err.msg), 2;
		int checks = 0, failed = 0;
		int st = run_file(&c, argv[i], nargs, args, &checks, &failed);
		if (checks > 0)
			printf("%d of %d checks passed\n", checks - failed, checks);
		return lx_stdout_finish(g_abort ? 130 : st);   /* lost output is exit 2 */
	}
	if (strcmp(cmd, "test") == 0) {
		char *files[argc];
		int nfiles = 0;
		for (; i < argc; i++) {
			int r = parse_option(&c, argc, argv, &i);
			if (r < 0)
				return 2;
			if (r == 0)
				files[nfiles++] = argv[i];
		}
		if (nfiles == 0)
			return usage_error("%s needs at least one file: ehalab test FILE.lua...", cmd);
		if (eha_mkdir_p(c.lua.out_dir, &err) < 0)
			return report_error(err.msg), 2;
		if (!c.lua.trust && eha_outfile_confine(c.lua.out_dir, &err) < 0)
			return report_error(err.msg), 2;   /* a JUnit file under --out goes through it too */
		int st = cmd_test(&c, nfiles, files);
		return lx_stdout_finish(g_abort ? 130 : st);   /* lost verdicts are exit 2 */
	}
	return usage_error("unknown command '%s' (commands: tui, run, test, merge)", cmd);
}
