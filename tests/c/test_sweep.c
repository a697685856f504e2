/*
** test_sweep.c -- the sweep's design, PRNG, id, run table, files and merge
** (study/sweep.h), without Lua:
**   PRNG      splitmix64 from 0 gives 0xe220a8397b1dcdaf first (the value
**             published with the reference implementation); xoshiro256**
**             seeded with 1 and 42 against an independent Python
**             implementation of both generators (tests/c comment below);
**             uniform in [0, 1), below(m) in 0..m-1 hitting every value;
**   grid      n = product, the first parameter slowest, range points with
**             both ends exact, values in SI as given;
**   list      the i-th values together;
**   lhs       every stratum of every parameter holds exactly one point
**             (n = 50, 3 parameters), the points against the Python
**             reference (n = 4, seed 1, 1e-15), same seed -> same points,
**             another seed -> other points;
**   id        the same spec -> the same id; seed, samples, a value, a name
**             change it; the shard does not;
**   errors    every bad spec with the name, value and accepted range;
**   shards    K/N parsing and the rule (i-1) mod N + 1 = K;
**   table     outputs united in first-seen order by run index; JSON read
**             back gives the same text; three shards merged give the text
**             of the whole (JSON and CSV); the merge's refusals;
**   messages  bytes that are not UTF-8 become '?', the cut is idempotent.
**
** The Python reference (python3, integers masked to 64 bits) is the
** published algorithms transcribed: splitmix64 (state += 0x9e3779b97f4a7c15,
** two xor-shift-multiply rounds) and xoshiro256** (rotl(s1 * 5, 7) * 9),
** with the draws in the order sweep.h states.
*/
#include "tap.h"

#include <stdlib.h>
#include <unistd.h>

#include "plot/json.h"
#include "study/sweep.h"

static eha_sweep_param par_values(const char *name, int n, const double *v)
{
	eha_sweep_param p = { 0 };
	p.name = strdup(name);
	p.nvalues = n;
	p.values = malloc(sizeof *v * (size_t)n);
	memcpy(p.values, v, sizeof *v * (size_t)n);
	return p;
}

static eha_sweep_param par_range(const char *name, double lo, double hi)
{
	eha_sweep_param p = { 0 };
	p.name = strdup(name);
	p.has_range = 1;
	p.lo = lo;
	p.hi = hi;
	return p;
}

/* a sweep of np parameters (copied) */
static void make(eha_sweep *s, eha_sweep_design d, long samples, uint64_t seed, int np, const eha_sweep_param *p)
{
	memset(s, 0, sizeof *s);
	s->design = d;
	s->samples = samples;
	s->seed = seed;
	s->np = np;
	s->p = calloc((size_t)np, sizeof *s->p);
	for (int j = 0; j < np; j++) {
		s->p[j] = p[j];
		s->p[j].name = strdup(p[j].name);
		if (p[j].nvalues) {
			s->p[j].values = malloc(sizeof(double) * (size_t)p[j].nvalues);
			memcpy(s->p[j].values, p[j].values, sizeof(double) * (size_t)p[j].nvalues);
		}
	}
}

static void free_params(int np, eha_sweep_param *p)
{
	for (int j = 0; j < np; j++) {
		free(p[j].name);
		free(p[j].values);
	}
}

/* the message of a spec that must be refused */
static const char *refused(eha_sweep_design d, long samples, int np, const eha_sweep_param *p)
{
	static eha_err err;
	eha_sweep s;
	make(&s, d, samples, 1, np, p);
	int rc = eha_sweep_init(&s, &err);
	eha_sweep_free(&s);
	return rc < 0 ? err.msg : "(accepted)";
}

static void test_prng(void)
{
	uint64_t st = 0;
	tap_ok(eha_splitmix64(&st) == UINT64_C(0xe220a8397b1dcdaf), "splitmix64 from 0: first output 0xe220a8397b1dcdaf");
	tap_ok(eha_splitmix64(&st) == UINT64_C(0x6e789e6aa1b965f4), "splitmix64 from 0: second output 0x6e789e6aa1b965f4");
	static const uint64_t want1[4] = { UINT64_C(0xb3f2af6d0fc710c5), UINT64_C(0x853b559647364cea),
		                               UINT64_C(0x92f89756082a4514), UINT64_C(0x642e1c7bc266a3a7) };
	static const uint64_t want42[4] = { UINT64_C(0x15780b2e0c2ec716), UINT64_C(0x6104d9866d113a7e),
		                                UINT64_C(0xae17533239e499a1), UINT64_C(0xecb8ad4703b360a1) };
	eha_rng r;
	int same = 1;
	eha_rng_seed(&r, 1);
	for (int k = 0; k < 4; k++)
		same &= eha_rng_next(&r) == want1[k];
	tap_ok(same, "xoshiro256** seeded with 1: the first 4 outputs of the Python reference");
	same = 1;
	eha_rng_seed(&r, 42);
	for (int k = 0; k < 4; k++)
		same &= eha_rng_next(&r) == want42[k];
	tap_ok(same, "xoshiro256** seeded with 42: the first 4 outputs of the Python reference");
	double lo = 1, hi = 0, sum = 0;
	for (int k = 0; k < 100000; k++) {
		double u = eha_rng_uniform(&r);
		lo = u < lo ? u : lo;
		hi = u > hi ? u : hi;
		sum += u;
	}
	tap_ok(lo >= 0 && hi < 1, "uniform: 1e5 draws in [0, 1) (min %.3g, max %.17g)", lo, hi);
	/* the mean of 1e5 uniform draws: sd 1/sqrt(12e5) = 2.9e-4; 6 sd */
	tap_near(sum / 100000, 0.5, 0.0018, "uniform: mean of 1e5 draws, 0.5 within 6 standard deviations");
	int count[7] = { 0 }, inrange = 1;
	for (int k = 0; k < 70000; k++) {
		uint64_t v = eha_rng_below(&r, 7);
		if (v < 7)
			count[v]++;
		else
			inrange = 0;
	}
	int all = inrange;
	for (int k = 0; k < 7; k++)   /* 10000 expected each, sd 93: 6 sd */
		all &= count[k] > 10000 - 560 && count[k] < 10000 + 560;
	tap_ok(all, "below(7): 7e4 draws in 0..6, each value 10000 +- 560 times (%d %d %d %d %d %d %d)", count[0],
	       count[1], count[2], count[3], count[4], count[5], count[6]);
	tap_ok(eha_rng_below(&r, 1) == 0, "below(1) is 0");
}

static void test_grid(void)
{
	double av[3] = { 1, 2, 3 };
	eha_sweep_param p[2] = { par_values("a", 3, av), par_range("b", 0.1, 0.3) };
	eha_sweep s;
	eha_err err;
	make(&s, EHA_SWEEP_GRID, 5, 1, 2, p);
	tap_ok(eha_sweep_init(&s, &err) == 0, "grid: 3 values x a range of 5 samples accepted");
	tap_ok(s.n == 15, "grid: n = 3 x 5 = 15 (%ld)", s.n);
	tap_ok(s.x[0] == 1 && s.x[1] == 0.1 && s.x[2 * 4] == 1 && s.x[2 * 4 + 1] == 0.3 && s.x[2 * 5] == 2 &&
	       s.x[2 * 5 + 1] == 0.1 && s.x[2 * 14] == 3 && s.x[2 * 14 + 1] == 0.3,
	       "grid: the first parameter slowest, both ends of the range exact");
	tap_near(s.x[2 * 2 + 1], 0.2, 1e-16, "grid: the middle of the range, 0.1 + 0.2 * 2/4");
	char id1[17];
	memcpy(id1, s.id, sizeof id1);
	tap_ok(strlen(s.id) == 16 && strspn(s.id, "0123456789abcdef") == 16, "id: 16 hex digits (%s)", s.id);
	eha_sweep_free(&s);
	make(&s, EHA_SWEEP_GRID, 5, 1, 2, p);
	s.shard_k = 2;
	s.shard_n = 3;
	eha_sweep_init(&s, &err);
	tap_ok(strcmp(s.id, id1) == 0, "id: the same spec (and another shard) gives the same id");
	eha_sweep_free(&s);
	make(&s, EHA_SWEEP_GRID, 6, 1, 2, p);
	eha_sweep_init(&s, &err);
	tap_ok(strcmp(s.id, id1) != 0, "id: other samples, another id");
	eha_sweep_free(&s);
	make(&s, EHA_SWEEP_GRID, 5, 2, 2, p);
	eha_sweep_init(&s, &err);
	tap_ok(strcmp(s.id, id1) != 0, "id: another seed, another id");
	eha_sweep_free(&s);
	p[0].values[2] = 3.0000000000000004;
	make(&s, EHA_SWEEP_GRID, 5, 1, 2, p);
	eha_sweep_init(&s, &err);
	tap_ok(strcmp(s.id, id1) != 0, "id: a value one ulp away, another id");
	eha_sweep_free(&s);
	free_params(2, p);
}

static void test_list(void)
{
	double av[3] = { 1, 2, 3 }, bv[3] = { 10, 20, 30 };
	eha_sweep_param p[2] = { par_values("a", 3, av), par_values("b", 3, bv) };
	eha_sweep s;
	eha_err err;
	make(&s, EHA_SWEEP_LIST, 0, 1, 2, p);
	tap_ok(eha_sweep_init(&s, &err) == 0 && s.n == 3 && s.x[2] == 2 && s.x[3] == 20 && s.x[5] == 30,
	       "list: n = 3, run i takes the i-th value of each");
	eha_sweep_free(&s);
	free_params(2, p);
}

/* stratum of x on [lo, hi] cut into n */
static long stratum(double x, double lo, double hi, long n)
{
	return (long)floor((x - lo) / (hi - lo) * (double)n);
}

static void test_lhs(void)
{
	eha_sweep_param p[3] = { par_range("a", 0, 1), par_range("b", -5, 5), par_range("c", 1e-7, 3e-7) };
	eha_sweep s, t;
	eha_err err;
	long n = 50;
	make(&s, EHA_SWEEP_LHS, n, 7, 3, p);
	tap_ok(eha_sweep_init(&s, &err) == 0 && s.n == n, "lhs: 50 samples of 3 parameters");
	int ok = 1;
	for (int j = 0; j < 3; j++) {
		int hits[50] = { 0 };
		for (long i = 0; i < n; i++) {
			double x = s.x[i * 3 + j];
			long k = stratum(x, p[j].lo, p[j].hi, n);
			ok &= x >= p[j].lo && x <= p[j].hi && k >= 0 && k < n;
			if (k >= 0 && k < n)
				hits[k]++;
		}
		for (long k = 0; k < n; k++)
			ok &= hits[k] == 1;
	}
	tap_ok(ok, "lhs: each of the 50 strata of each parameter holds exactly one point");
	make(&t, EHA_SWEEP_LHS, n, 7, 3, p);
	eha_sweep_init(&t, &err);
	tap_ok(memcmp(s.x, t.x, sizeof(double) * (size_t)n * 3) == 0 && strcmp(s.id, t.id) == 0,
	       "lhs: the same seed gives the same points and id");
	eha_sweep_free(&t);
	make(&t, EHA_SWEEP_LHS, n, 8, 3, p);
	eha_sweep_init(&t, &err);
	int differ = 0;
	for (long i = 0; i < n * 3; i++)
		differ += s.x[i] != t.x[i];
	tap_ok(differ == n * 3, "lhs: another seed moves every point (%d of %ld differ)", differ, n * 3);
	eha_sweep_free(&t);
	eha_sweep_free(&s);
	/* the Python reference: seed 1, n = 4, a on [0, 1], b on [10, 20] */
	static const double want[4][2] = { { 0.5978321505104761, 17.33143110517732 },
		                               { 0.17429460413999037, 12.393045417211042 },
		                               { 0.785893009186109, 19.831931752783554 },
		                               { 0.2677613040173031, 14.172741955673644 } };
	eha_sweep_param q[2] = { par_range("a", 0, 1), par_range("b", 10, 20) };
	make(&s, EHA_SWEEP_LHS, 4, 1, 2, q);
	eha_sweep_init(&s, &err);
	double worst = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 2; j++)
			worst = fmax(worst, fabs(s.x[i * 2 + j] - want[i][j]));
	tap_near(worst, 0, 1e-14, "lhs: seed 1, n = 4: the points of the Python reference (largest difference)");
	eha_sweep_free(&s);
	free_params(3, p);
	free_params(2, q);
}

static void test_errors(void)
{
	double av[3] = { 1, 2, 3 }, bv[2] = { 1, 2 }, big[2] = { 0.5, 7 };
	eha_sweep_param a = par_values("a", 3, av), b = par_values("b", 2, bv), r = par_range("r", 0, 1);
	eha_sweep_param bad = par_range("bad", 2, 2), out = par_values("out", 2, big);
	out.has_range = 1;
	out.lo = 0;
	out.hi = 4;
	tap_contains(refused(EHA_SWEEP_GRID, 0, 0, NULL), "sweep: 'parameters' is empty", "empty parameter list");
	eha_sweep_param gr[1] = { r };
	tap_contains(refused(EHA_SWEEP_GRID, 1, 1, gr), "parameter 'r' has a range: design 'grid' needs samples >= 2 points "
	             "per range, got samples = 1", "grid range with samples = 1");
	tap_contains(refused(EHA_SWEEP_GRID, 0, 1, gr), "needs samples >= 2 points per range (samples is not given)",
	             "grid range without samples");
	eha_sweep_param ls[2] = { a, b };
	tap_contains(refused(EHA_SWEEP_LIST, 0, 2, ls), "design 'list': parameter 'b' has 2 values, parameter 'a' has 3",
	             "list of different lengths");
	eha_sweep_param lr[2] = { a, r };
	tap_contains(refused(EHA_SWEEP_LIST, 0, 2, lr), "parameter 'r' has no values: design 'list'", "list with a range");
	eha_sweep_param lv[1] = { a };
	tap_contains(refused(EHA_SWEEP_LHS, 5, 1, lv), "parameter 'a' has values: design 'lhs' draws from range",
	             "lhs with values");
	tap_contains(refused(EHA_SWEEP_LHS, 0, 1, gr), "design 'lhs' needs samples", "lhs without samples");
	eha_sweep_param o1[1] = { out };
	tap_contains(refused(EHA_SWEEP_GRID, 0, 1, o1), "parameter 'out': value 2 of 2 = 7 (SI) is outside its range [0, 4]",
	             "a value outside its range");
	eha_sweep_param b1[1] = { bad };
	tap_contains(refused(EHA_SWEEP_LHS, 4, 1, b1), "parameter 'bad': range lo = 2 must be < hi = 2", "lo >= hi");
	eha_sweep_param dup[2] = { a, a };
	tap_contains(refused(EHA_SWEEP_GRID, 0, 2, dup), "parameter 'a' is given twice (parameters 1 and 2)", "a name twice");
	tap_contains(refused(EHA_SWEEP_GRID, 4, 1, lv), "samples = 4 is not used", "samples that no range uses");
	tap_contains(refused(EHA_SWEEP_LIST, 4, 1, lv), "samples = 4 is not used: design 'list'", "samples with a list");
	/* 3 x 4000^2 = 4.8e7 > 1e7 */
	eha_sweep_param g3[3] = { a, par_range("x", 0, 1), par_range("y", 0, 1) };
	tap_contains(refused(EHA_SWEEP_GRID, 4000, 3, g3), "the grid of 3 x 4000 x 4000 = 4.8e+07 runs is more than the "
	             "10000000 a sweep may have", "more than 1e7 runs");
	tap_contains(refused(EHA_SWEEP_LHS, EHA_SWEEP_MAX_RUNS + 1, 1, gr), "samples = 10000001 must be from 1 to 10000000",
	             "lhs samples beyond 1e7");
	free(g3[1].name);
	free(g3[2].name);
	eha_sweep_param *all[] = { &a, &b, &r, &bad, &out };
	for (int k = 0; k < 5; k++)
		free_params(1, all[k]);
}

static void test_shards(void)
{
	int k = 0, n = 0;
	eha_err err;
	tap_ok(eha_sweep_parse_shard("2/3", &k, &n, &err) == 0 && k == 2 && n == 3, "--shard 2/3 read");
	tap_contains(eha_sweep_parse_shard("3/2", &k, &n, &err) < 0 ? err.msg : "", "--shard 3/2: K = 3 must be from 1 to N = 2",
	             "--shard 3/2 refused");
	tap_contains(eha_sweep_parse_shard("0/4", &k, &n, &err) < 0 ? err.msg : "", "--shard 0/4: K = 0 must be from 1 to N = 4",
	             "--shard 0/4 refused");
	tap_contains(eha_sweep_parse_shard("1/0", &k, &n, &err) < 0 ? err.msg : "", "--shard 1/0: N = 0 must be from 1 to 1000000",
	             "--shard 1/0 refused");
	tap_contains(eha_sweep_parse_shard("a/b", &k, &n, &err) < 0 ? err.msg : "", "--shard needs K/N, two whole numbers with "
	             "1 <= K <= N (e.g. 2/8), got 'a/b'", "--shard a/b refused");
	tap_contains(eha_sweep_parse_shard("1/3x", &k, &n, &err) < 0 ? err.msg : "", "got '1/3x'", "--shard 1/3x refused");
	tap_ok(eha_sweep_in_shard(1, 1, 3) && eha_sweep_in_shard(4, 1, 3) && eha_sweep_in_shard(3, 3, 3) &&
	       !eha_sweep_in_shard(2, 1, 3) && eha_sweep_in_shard(7, 0, 0), "run i is in shard ((i-1) mod N) + 1");
}

/* the runs of the 6-run grid below: y = 10 a + b, and run 4 fails; run 1 has no z, the others have z */
static void add_runs(eha_sweep *s)
{
	for (long i = 1; i <= s->n; i++) {
		if (!eha_sweep_in_shard(i, s->shard_k, s->shard_n))
			continue;
		eha_sweep_run *r = eha_sweep_add_run(s, i);
		const double *x = &s->x[(i - 1) * s->np];
		if (i == 4) {
			eha_sweep_run_fail(r, "x.lua:3: boom, \"quoted\"", strlen("x.lua:3: boom, \"quoted\""));
			continue;
		}
		if (i > 1)
			eha_sweep_run_output(r, "z", 0.1 * (double)i, NULL);
		eha_sweep_run_output(r, "y", 10 * x[0] + x[1], NULL);
	}
}

static void spec6(eha_sweep *s, int k, int n)
{
	double av[2] = { 1, 2.5 };
	eha_sweep_param p[2] = { par_values("a", 2, av), par_range("b,c", 0, 1) };
	make(s, EHA_SWEEP_GRID, 3, 1, 2, p);
	s->shard_k = k;
	s->shard_n = n;
	eha_sweep_init(s, NULL);
	free_params(2, p);
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (f == NULL)
		return strdup("(none)");
	char *b = calloc(1, 1 << 16);
	size_t n = fread(b, 1, (1 << 16) - 1, f);
	b[n] = '\0';
	fclose(f);
	return b;
}

static void test_table(void)
{
	eha_sweep whole;
	eha_err err;
	spec6(&whole, 0, 0);
	add_runs(&whole);
	tap_ok(eha_sweep_finish(&whole, &err) == 0, "table: 6 runs finished");
	tap_ok(whole.nout == 2 && strcmp(whole.outputs[0], "y") == 0 && strcmp(whole.outputs[1], "z") == 0 && whole.failed == 1,
	       "table: outputs in first-seen order (run 1: y; run 2 adds z), 1 failed");
	char dir[] = "/tmp/ehalab-sweep-XXXXXX";
	if (mkdtemp(dir) == NULL)
		return;
	char pj[128], pc[128], mj[128], mc[128];
	snprintf(pj, sizeof pj, "%s/whole.json", dir);
	snprintf(pc, sizeof pc, "%s/whole.csv", dir);
	snprintf(mj, sizeof mj, "%s/merged.json", dir);
	snprintf(mc, sizeof mc, "%s/merged.csv", dir);
	eha_sweep_write_json(&whole, pj, &err);
	eha_sweep_write_csv(&whole, pc, &err);
	char *csv = slurp(pc);
	tap_ok(strcmp(csv, "index,a,\"b,c\",y,z,error\n"
	                   "1,1,0,10,,\n"
	                   "2,1,0.5,10.5,0.2,\n"
	                   "3,1,1,11,0.30000000000000004,\n"
	                   "4,2.5,0,,,\"x.lua:3: boom, \"\"quoted\"\"\"\n"
	                   "5,2.5,0.5,25.5,0.5,\n"
	                   "6,2.5,1,26,0.6000000000000001,\n") == 0,
	       "CSV: header, shortest numbers, empty cells, RFC 4180 quoting");
	if (strncmp(csv, "index", 5) == 0 && strstr(csv, "0.6000000000000001") == NULL)
		printf("# %s", csv);
	free(csv);
	/* read the JSON back: the same text */
	json_error_t jerr;
	json_t *j = json_load_file(pj, 0, &jerr);
	eha_sweep back;
	int rc = eha_sweep_from_json(&back, j, "whole.json", &err);
	json_decref(j);
	tap_ok(rc == 0, "JSON read back (%s)", rc ? err.msg : "ok");
	json_t *j1 = eha_sweep_json(&whole), *j2 = rc == 0 ? eha_sweep_json(&back) : NULL;
	char *t1 = eha_json_dumps(j1, NULL), *t2 = j2 ? eha_json_dumps(j2, NULL) : NULL;
	tap_ok(t1 && t2 && strcmp(t1, t2) == 0, "JSON read back gives the same text");
	json_decref(j1);
	json_decref(j2);
	free(t2);
	eha_sweep_free(&back);
	/* three shards, through their files, merged */
	eha_sweep parts[3];
	const char *names[3] = { "p1.json", "p2.json", "p3.json" };
	for (int k = 0; k < 3; k++) {
		eha_sweep sh;
		char pp[128];
		spec6(&sh, k + 1, 3);
		add_runs(&sh);
		eha_sweep_finish(&sh, &err);
		snprintf(pp, sizeof pp, "%s/p%d.json", dir, k + 1);
		eha_sweep_write_json(&sh, pp, &err);
		eha_sweep_free(&sh);
		j = json_load_file(pp, 0, &jerr);
		eha_sweep_from_json(&parts[2 - k], j, names[k], &err);   /* in reverse: the order must not matter */
		json_decref(j);
	}
	const char *rnames[3] = { "p3.json", "p2.json", "p1.json" };
	eha_sweep merged;
	rc = eha_sweep_merge(&merged, parts, 3, rnames, &err);
	tap_ok(rc == 0, "merge of shards 3, 2, 1 (%s)", rc ? err.msg : "ok");
	eha_sweep_write_json(&merged, mj, &err);
	eha_sweep_write_csv(&merged, mc, &err);
	char *a = slurp(pj), *b = slurp(mj), *c = slurp(pc), *d = slurp(mc);
	tap_ok(strcmp(a, b) == 0, "merged JSON byte for byte the whole sweep's");
	tap_ok(strcmp(c, d) == 0, "merged CSV byte for byte the whole sweep's");
	free(a);
	free(b);
	free(c);
	free(d);
	for (int k = 0; k < 3; k++)
		eha_sweep_free(&parts[k]);
	eha_sweep_free(&merged);
	free(t1);

	/* refusals: another seed, a missing shard, a shard twice, not a shard */
	eha_sweep q[3];
	for (int k = 0; k < 3; k++) {
		spec6(&q[k], k + 1, 3);
		add_runs(&q[k]);
		eha_sweep_finish(&q[k], &err);
	}
	q[1].seed = 2;
	eha_sweep_init(&q[1], NULL);
	tap_contains(eha_sweep_merge(&merged, q, 3, names, &err) < 0 ? err.msg : "",
	             "merge: p2.json is a part of another sweep than p1.json: its seed is 2, not 1", "merge: another seed");
	tap_contains(eha_sweep_merge(&merged, (eha_sweep[]){ q[0], q[2] }, 2, (const char *[]){ "p1.json", "p3.json" }, &err) < 0
	             ? err.msg : "", "merge: shard 2/3 is missing", "merge: a missing shard");
	tap_contains(eha_sweep_merge(&merged, (eha_sweep[]){ q[0], q[0], q[2] }, 3,
	                             (const char *[]){ "p1.json", "again.json", "p3.json" }, &err) < 0 ? err.msg : "",
	             "merge: shard 1/3 is given twice: p1.json and again.json", "merge: a shard twice");
	q[2].shard_n = 0;
	tap_contains(eha_sweep_merge(&merged, (eha_sweep[]){ q[2] }, 1, (const char *[]){ "whole.json" }, &err) < 0
	             ? err.msg : "", "merge: whole.json is not a shard", "merge: a file without a shard");
	for (int k = 0; k < 3; k++)
		eha_sweep_free(&q[k]);
	eha_sweep_free(&whole);
	char cmd[160];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
}

static void test_messages(void)
{
	eha_sweep_run r = { 0 };
	eha_sweep_run_fail(&r, "a\xff" "b\xc3\xa9" "c\0d", 8);
	tap_ok(strcmp(r.error, "a?b\xc3\xa9" "c?d") == 0, "message: a byte that is not UTF-8 and a NUL become '?', UTF-8 kept");
	char big[5000];
	memset(big, 'x', sizeof big);
	eha_sweep_run_fail(&r, big, sizeof big);
	size_t n1 = strlen(r.error);
	char *once = strdup(r.error);
	eha_sweep_run_fail(&r, once, n1);
	tap_ok(n1 <= EHA_SWEEP_MAX_MSG + 3 && strcmp(r.error, once) == 0 && strcmp(once + n1 - 3, "...") == 0,
	       "message: cut at %d bytes with '...', and cutting again changes nothing", EHA_SWEEP_MAX_MSG);
	free(once);
	free(r.error);
}

int main(void)
{
	test_prng();
	test_grid();
	test_list();
	test_lhs();
	test_errors();
	test_shards();
	test_table();
	test_messages();
	return tap_done();
}
