/*
** sweep.c -- a parameter sweep's design, PRNG and id, and the table of its
** runs with its JSON and CSV forms and the merge of shards (see sweep.h for
** the definitions).  The JSON text comes from plot/json.c (jansson, keys
** sorted, shortest reals), and the CSV writes every number with that same
** routine, so that both files are functions of the runs alone: the same
** runs give the same bytes whether they were computed in one process, in
** workers or in shards merged afterwards.
*/
#include "study/sweep.h"

#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/json.h"
#include "plot/outfile.h"
#include "study/sensitivity.h"

const char *const eha_sweep_design_names[] = { "grid", "list", "lhs", NULL };

/* ------------------------------------------------------------ the PRNG */

uint64_t eha_splitmix64(uint64_t *state)
{
	uint64_t z = (*state += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

void eha_rng_seed(eha_rng *r, uint64_t seed)
{
	/* splitmix64 never gives four zeros in a row: xoshiro's only bad state */
	for (int k = 0; k < 4; k++)
		r->s[k] = eha_splitmix64(&seed);
}

static uint64_t rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

uint64_t eha_rng_next(eha_rng *r)
{
	uint64_t *s = r->s;
	uint64_t result = rotl(s[1] * 5, 7) * 9;
	uint64_t t = s[1] << 17;
	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return result;
}

double eha_rng_uniform(eha_rng *r)
{
	return (double)(eha_rng_next(r) >> 11) * 0x1.0p-53;
}

uint64_t eha_rng_below(eha_rng *r, uint64_t m)
{
	/* 2^64 mod m, computed in 64 bits: (2^64 - m) mod m */
	uint64_t rest = (0 - m) % m, x;
	do
		x = eha_rng_next(r);
	while (x > UINT64_MAX - rest);   /* x >= 2^64 - rest: the incomplete last block */
	return x % m;
}

/* ------------------------------------------------------------ the spec */

int eha_sweep_name_ok(const char *s, size_t len)
{
	return len > 0 && memchr(s, '\0', len) == NULL && eha_json_utf8_ok(s, len);
}

static const char *design_name(eha_sweep_design d)
{
	return (unsigned)d <= EHA_SWEEP_LHS ? eha_sweep_design_names[d] : "?";
}

/* the number of points parameter p gives on a grid (0 when it gives none) */
static long grid_count(const eha_sweep *s, const eha_sweep_param *p)
{
	return p->nvalues > 0 ? p->nvalues : p->has_range ? s->samples : 0;
}

static int check_param(const eha_sweep *s, int j, eha_err *err)
{
	const eha_sweep_param *p = &s->p[j];
	if (p->name == NULL || !eha_sweep_name_ok(p->name, strlen(p->name)))
		return eha_err_set(err, "sweep: parameter %d has no name (a non-empty UTF-8 string such as "
		                   "\"pump.displacement\")", j + 1);
	for (int q = 0; q < j; q++)
		if (strcmp(s->p[q].name, p->name) == 0)
			return eha_err_set(err, "sweep: parameter '%s' is given twice (parameters %d and %d)", p->name, q + 1, j + 1);
	if (p->nvalues == 0 && !p->has_range)
		return eha_err_set(err, "sweep: parameter '%s' has neither values = {...} nor range = { lo, hi }", p->name);
	if (p->nvalues < 0 || (p->nvalues > 0 && p->values == NULL))
		return eha_err_set(err, "sweep: parameter '%s': no values", p->name);
	if (p->has_range) {
		if (!isfinite(p->lo) || !isfinite(p->hi))
			return eha_err_set(err, "sweep: parameter '%s': range { %g, %g } is not finite", p->name, p->lo, p->hi);
		if (!(p->lo < p->hi))
			return eha_err_set(err, "sweep: parameter '%s': range lo = %g must be < hi = %g (SI)", p->name, p->lo, p->hi);
	}
	for (int k = 0; k < p->nvalues; k++) {
		double v = p->values[k];
		if (!isfinite(v))
			return eha_err_set(err, "sweep: parameter '%s': value %d = %g is not a finite number", p->name, k + 1, v);
		if (p->has_range && (v < p->lo || v > p->hi))
			return eha_err_set(err, "sweep: parameter '%s': value %d of %d = %.17g (SI) is outside its range "
			                   "[%.17g, %.17g]", p->name, k + 1, p->nvalues, v, p->lo, p->hi);
	}
	switch (s->design) {
	case EHA_SWEEP_GRID:
		if (p->nvalues == 0 && s->samples < 2)
			return s->samples == 0
			       ? eha_err_set(err, "sweep: parameter '%s' has a range: design 'grid' needs samples >= 2 points "
			                     "per range (samples is not given)", p->name)
			       : eha_err_set(err, "sweep: parameter '%s' has a range: design 'grid' needs samples >= 2 points "
			                     "per range, got samples = %ld", p->name, s->samples);
		break;
	case EHA_SWEEP_LIST:
		if (p->nvalues == 0)
			return eha_err_set(err, "sweep: parameter '%s' has no values: design 'list' takes the i-th of every "
			                   "parameter's values = {...}", p->name);
		if (p->nvalues != s->p[0].nvalues)
			return eha_err_set(err, "sweep: design 'list': parameter '%s' has %d values, parameter '%s' has %d "
			                   "(run i takes the i-th value of each: all lists must have the same length)",
			                   p->name, p->nvalues, s->p[0].name, s->p[0].nvalues);
		break;
	case EHA_SWEEP_LHS:
		if (p->nvalues > 0)
			return eha_err_set(err, "sweep: parameter '%s' has values: design 'lhs' draws from range = { lo, hi } "
			                   "(give a range, or use design 'grid' or 'list')", p->name);
		break;
	}
	return 0;
}

/*
** The hash of the id: 64-bit FNV-1a over a canonical text of the spec.
** Strings go with their length and numbers as "%a" (exact), so that two
** different specs cannot give the same text.
*/
typedef struct fnv {
	uint64_t h;
} fnv;

static void fnv_bytes(fnv *f, const void *p, size_t n)
{
	const unsigned char *b = p;
	for (size_t k = 0; k < n; k++) {
		f->h ^= b[k];
		f->h *= UINT64_C(0x100000001b3);
	}
}

static void fnv_text(fnv *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void fnv_text(fnv *f, const char *fmt, ...)
{
	char buf[128];
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	fnv_bytes(f, buf, n < (int)sizeof buf ? (size_t)n : sizeof buf - 1);
}

static void make_id(eha_sweep *s)
{
	fnv f = { UINT64_C(0xcbf29ce484222325) };
	fnv_text(&f, "%s;design=%s;samples=%ld;seed=%" PRIu64 ";np=%d;", EHA_SWEEP_FORMAT, design_name(s->design),
	         s->samples, s->seed, s->np);
	for (int j = 0; j < s->np; j++) {
		const eha_sweep_param *p = &s->p[j];
		fnv_text(&f, "name=%zu:", strlen(p->name));
		fnv_bytes(&f, p->name, strlen(p->name));
		fnv_text(&f, ";values=%d:", p->nvalues);
		for (int k = 0; k < p->nvalues; k++)
			fnv_text(&f, "%a,", p->values[k]);
		if (p->has_range)
			fnv_text(&f, ";range=%a,%a", p->lo, p->hi);
		fnv_text(&f, ";");
	}
	snprintf(s->id, sizeof s->id, "%016" PRIx64, f.h);
}

/* the Latin hypercube (sweep.h gives the order of the draws) */
static int make_lhs(eha_sweep *s, eha_err *err)
{
	long n = s->n;
	long *perm = malloc(sizeof *perm * (size_t)n);
	if (perm == NULL)
		return eha_err_set(err, "sweep: out of memory for %ld points", n);
	eha_rng r;
	eha_rng_seed(&r, s->seed);
	for (int j = 0; j < s->np; j++) {
		const eha_sweep_param *p = &s->p[j];
		for (long k = 0; k < n; k++)
			perm[k] = k;
		for (long k = n - 1; k > 0; k--) {
			long q = (long)eha_rng_below(&r, (uint64_t)k + 1);
			long t = perm[k];
			perm[k] = perm[q];
			perm[q] = t;
		}
		for (long i = 0; i < n; i++) {
			/* separate steps, no fused multiply-add (-std=c11: no contraction) */
			double frac = ((double)perm[i] + eha_rng_uniform(&r)) / (double)n;
			s->x[i * s->np + j] = p->lo + (p->hi - p->lo) * frac;
		}
	}
	free(perm);
	return 0;
}

int eha_sweep_init(eha_sweep *s, eha_err *err)
{
	if ((unsigned)s->design > EHA_SWEEP_LHS)
		return eha_err_set(err, "sweep: design %d is not a design: grid, list or lhs", (int)s->design);
	if (s->np <= 0 || s->p == NULL)
		return eha_err_set(err, "sweep: 'parameters' is empty: give at least one { name = ..., values = {...} } "
		                   "or { name = ..., range = { lo, hi } }");
	if (s->samples < 0 || s->samples > EHA_SWEEP_MAX_RUNS)
		return eha_err_set(err, "sweep: samples = %ld must be from %d to %ld", s->samples,
		                   s->design == EHA_SWEEP_LHS ? 1 : 2, EHA_SWEEP_MAX_RUNS);
	for (int j = 0; j < s->np; j++)
		if (check_param(s, j, err) < 0)
			return -1;
	long n = 1;
	int uses_samples = 0;
	switch (s->design) {
	case EHA_SWEEP_GRID: {
		double total = 1;
		for (int j = 0; j < s->np; j++) {
			total *= (double)grid_count(s, &s->p[j]);
			uses_samples |= s->p[j].nvalues == 0;
		}
		if (total > (double)EHA_SWEEP_MAX_RUNS) {
			char dims[160];
			size_t len = 0;
			for (int j = 0; j < s->np && len + 24 < sizeof dims; j++)
				len += (size_t)snprintf(dims + len, sizeof dims - len, "%s%ld", j ? " x " : "", grid_count(s, &s->p[j]));
			return eha_err_set(err, "sweep: the grid of %s = %.4g runs is more than the %ld a sweep may have",
			                   dims, total, EHA_SWEEP_MAX_RUNS);
		}
		n = (long)total;
		break;
	}
	case EHA_SWEEP_LIST:
		n = s->p[0].nvalues;
		if (n > EHA_SWEEP_MAX_RUNS)
			return eha_err_set(err, "sweep: the lists of %ld values are more runs than the %ld a sweep may have",
			                   n, EHA_SWEEP_MAX_RUNS);
		break;
	case EHA_SWEEP_LHS:
		uses_samples = 1;
		if (s->samples < 1)
			return eha_err_set(err, "sweep: design 'lhs' needs samples, the number of points: a whole number from "
			                   "1 to %ld (samples is not given)", EHA_SWEEP_MAX_RUNS);
		n = s->samples;
		break;
	}
	if (s->samples != 0 && !uses_samples)
		return eha_err_set(err, "sweep: samples = %ld is not used: %s", s->samples,
		                   s->design == EHA_SWEEP_LIST ? "design 'list' runs the values given (n is their length)"
		                   : "no parameter of design 'grid' has a range without values");
	/* n <= EHA_SWEEP_MAX_RUNS, but times the parameters and the runs'
	   records it is gigabytes, checked before any of it is allocated */
	double need = (double)n * ((double)s->np * sizeof(double) + sizeof(eha_sweep_run) + sizeof(long));
	if (s->max_bytes > 0 && need > (double)s->max_bytes)
		return eha_err_set(err, "sweep: %ld runs of %d parameters need %.0f MiB, more than the %.0f MiB "
		                   "--memory-limit leaves (fewer samples or parameters, or a larger --memory-limit)",
		                   n, s->np, need / 1048576.0, (double)s->max_bytes / 1048576.0);
	free(s->x);
	s->n = n;
	s->x = malloc(sizeof *s->x * (size_t)n * (size_t)s->np);
	if (s->x == NULL)
		return eha_err_set(err, "sweep: out of memory for %ld runs of %d parameters", n, s->np);
	if (s->design == EHA_SWEEP_LHS) {
		if (make_lhs(s, err) < 0)
			return -1;
	} else {
		for (long i = 0; i < n; i++) {
			long rem = i;
			/* grid: mixed radix, the last parameter fastest; list: the i-th of each */
			for (int j = s->np - 1; j >= 0; j--) {
				const eha_sweep_param *p = &s->p[j];
				long k = i;
				if (s->design == EHA_SWEEP_GRID) {
					long c = grid_count(s, p);
					k = rem % c;
					rem /= c;
				}
				s->x[i * s->np + j] = p->nvalues > 0 ? p->values[k] : eha_sens_value(p->lo, p->hi, (int)k, (int)s->samples);
			}
		}
	}
	make_id(s);
	return 0;
}

static void run_clear(eha_sweep_run *r)
{
	for (int k = 0; k < r->nout; k++)
		free(r->out[k].name);
	free(r->out);
	free(r->error);
	memset(r, 0, sizeof *r);
}

void eha_sweep_free(eha_sweep *s)
{
	for (int j = 0; j < s->np && s->p; j++) {
		free(s->p[j].name);
		free(s->p[j].values);
	}
	free(s->p);
	free(s->x);
	for (long i = 0; i < s->nruns; i++)
		run_clear(&s->runs[i]);
	free(s->runs);
	for (int k = 0; k < s->nout; k++)
		free(s->outputs[k]);
	free(s->outputs);
	memset(s, 0, sizeof *s);
}

int eha_sweep_in_shard(long index, int k, int n)
{
	return n <= 1 || (index - 1) % n + 1 == k;
}

int eha_sweep_parse_shard(const char *spec, int *k, int *n, eha_err *err)
{
	char *end;
	const char *slash = spec ? strchr(spec, '/') : NULL;
	if (spec == NULL || slash == NULL || slash == spec || !(spec[0] >= '0' && spec[0] <= '9') ||
	    !(slash[1] >= '0' && slash[1] <= '9'))
		return eha_err_set(err, "--shard needs K/N, two whole numbers with 1 <= K <= N (e.g. 2/8), got '%s'",
		                   spec ? spec : "");
	long kk = strtol(spec, &end, 10);
	if (end != slash)
		return eha_err_set(err, "--shard needs K/N, two whole numbers with 1 <= K <= N (e.g. 2/8), got '%s'", spec);
	long nn = strtol(slash + 1, &end, 10);
	if (*end != '\0')
		return eha_err_set(err, "--shard needs K/N, two whole numbers with 1 <= K <= N (e.g. 2/8), got '%s'", spec);
	if (nn < 1 || nn > 1000000)
		return eha_err_set(err, "--shard %s: N = %ld must be from 1 to 1000000", spec, nn);
	if (kk < 1 || kk > nn)
		return eha_err_set(err, "--shard %s: K = %ld must be from 1 to N = %ld", spec, kk, nn);
	*k = (int)kk;
	*n = (int)nn;
	return 0;
}

/* ------------------------------------------------------------ the runs */

eha_sweep_run *eha_sweep_add_run(eha_sweep *s, long index)
{
	if (s->nruns == s->cap) {
		long cap = s->cap ? 2 * s->cap : 64;
		eha_sweep_run *r = realloc(s->runs, sizeof *r * (size_t)cap);
		if (r == NULL)
			return NULL;
		s->runs = r;
		s->cap = cap;
	}
	eha_sweep_run *r = &s->runs[s->nruns++];
	memset(r, 0, sizeof *r);
	r->index = index;
	return r;
}

int eha_sweep_run_output(eha_sweep_run *r, const char *name, double v, eha_err *err)
{
	for (int k = 0; k < r->nout; k++)
		if (strcmp(r->out[k].name, name) == 0)
			return eha_err_set(err, "output '%s' is given twice", name);
	if (r->nout == r->cap) {
		int cap = r->cap ? 2 * r->cap : 8;
		eha_sweep_out *o = realloc(r->out, sizeof *o * (size_t)cap);
		if (o == NULL)
			return eha_err_set(err, "out of memory");
		r->out = o;
		r->cap = cap;
	}
	char *copy = strdup(name);
	if (copy == NULL)
		return eha_err_set(err, "out of memory");
	r->out[r->nout++] = (eha_sweep_out){ copy, v, -1 };
	return 0;
}

int eha_sweep_run_fail(eha_sweep_run *r, const char *msg, size_t len)
{
	size_t cut = len > EHA_SWEEP_MAX_MSG ? EHA_SWEEP_MAX_MSG : len;
	char *m = malloc(cut + 4);
	if (m == NULL)
		return -1;
	size_t w = 0;
	for (size_t k = 0; k < cut;) {
		unsigned char c = (unsigned char)msg[k];
		size_t seq = c < 0x80 ? 1 : c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
		if (c == 0 || seq == 0 || k + seq > cut || !eha_json_utf8_ok(msg + k, seq)) {
			m[w++] = '?';          /* JSON holds UTF-8 only; say where a byte was */
			k++;
		} else {
			memcpy(m + w, msg + k, seq);
			w += seq;
			k += seq;
		}
	}
	if (cut < len) {
		memcpy(m + w, "...", 3);
		w += 3;
	}
	m[w] = '\0';
	free(r->error);
	r->error = m;
	/* a failed run has no outputs: what it returned is not trusted */
	for (int k = 0; k < r->nout; k++)
		free(r->out[k].name);
	r->nout = 0;
	return 0;
}

static int cmp_run(const void *a, const void *b)
{
	long x = ((const eha_sweep_run *)a)->index, y = ((const eha_sweep_run *)b)->index;
	return (x > y) - (x < y);
}

static int cmp_out(const void *a, const void *b)
{
	return strcmp(((const eha_sweep_out *)a)->name, ((const eha_sweep_out *)b)->name);
}

int eha_sweep_output_index(const eha_sweep *s, const char *name)
{
	for (int k = 0; k < s->nout; k++)
		if (strcmp(s->outputs[k], name) == 0)
			return k;
	return -1;
}

int eha_sweep_finish(eha_sweep *s, eha_err *err)
{
	if (s->nruns > 1)            /* qsort may not get NULL, even for 0 elements */
		qsort(s->runs, (size_t)s->nruns, sizeof *s->runs, cmp_run);
	for (int k = 0; k < s->nout; k++)
		free(s->outputs[k]);
	free(s->outputs);
	s->outputs = NULL;
	s->nout = 0;
	s->failed = 0;
	int cap = 0;
	for (long i = 0; i < s->nruns; i++) {
		eha_sweep_run *r = &s->runs[i];
		if (r->index < 1 || r->index > s->n)
			return eha_err_set(err, "sweep: run %ld is not a run of the design (1..%ld)", r->index, s->n);
		if (i > 0 && r->index == s->runs[i - 1].index)
			return eha_err_set(err, "sweep: run %ld is given twice", r->index);
		if (r->error)
			s->failed++;
		if (r->nout > 1)
			qsort(r->out, (size_t)r->nout, sizeof *r->out, cmp_out);
		/* most runs have the outputs of the previous one: try the next place first */
		int guess = 0;
		for (int k = 0; k < r->nout; k++) {
			int o = guess < s->nout && strcmp(s->outputs[guess], r->out[k].name) == 0
			        ? guess : eha_sweep_output_index(s, r->out[k].name);
			if (o < 0) {
				if (s->nout == cap) {
					cap = cap ? 2 * cap : 8;
					char **names = realloc(s->outputs, sizeof *names * (size_t)cap);
					if (names == NULL)
						return eha_err_set(err, "sweep: out of memory");
					s->outputs = names;
				}
				if ((s->outputs[s->nout] = strdup(r->out[k].name)) == NULL)
					return eha_err_set(err, "sweep: out of memory");
				o = s->nout++;
			}
			r->out[k].oid = o;
			guess = o + 1;
		}
	}
	return 0;
}

/* ------------------------------------------------------------------ JSON */

/* a new reference to a number; json_null only when out of memory -- callers check the tree as a whole */
static json_t *num(double v)
{
	return eha_json_number(v);
}

json_t *eha_sweep_run_json(const eha_sweep *s, const eha_sweep_run *r)
{
	json_t *o = json_object(), *values = json_object(), *outs = json_object();
	int bad = o == NULL || values == NULL || outs == NULL;
	if (!bad) {
		bad |= json_object_set_new(o, "index", json_integer(r->index)) < 0;
		bad |= json_object_set_new(o, "error", r->error ? json_string(r->error) : json_null()) < 0;
		for (int j = 0; j < s->np; j++)
			bad |= json_object_set_new(values, s->p[j].name, num(s->x[(r->index - 1) * s->np + j])) < 0;
		for (int k = 0; k < r->nout; k++)
			bad |= json_object_set_new(outs, r->out[k].name, num(r->out[k].value)) < 0;
	}
	if (!bad) {
		bad |= json_object_set_new(o, "values", values) < 0;
		values = NULL;
		bad |= json_object_set_new(o, "outputs", outs) < 0;
		outs = NULL;
	}
	json_decref(values);
	json_decref(outs);
	if (bad) {
		json_decref(o);
		return NULL;
	}
	return o;
}

json_t *eha_sweep_json(const eha_sweep *s)
{
	json_t *o = json_object(), *pars = json_array(), *outs = json_array(), *runs = json_array();
	int bad = o == NULL || pars == NULL || outs == NULL || runs == NULL;
	for (int j = 0; !bad && j < s->np; j++) {
		const eha_sweep_param *p = &s->p[j];
		json_t *po = json_object();
		bad |= po == NULL || json_array_append_new(pars, po) < 0;
		if (bad)
			break;
		bad |= json_object_set_new(po, "name", json_string(p->name)) < 0;
		if (p->nvalues > 0) {
			json_t *v = json_array();
			bad |= json_object_set_new(po, "values", v) < 0;
			for (int k = 0; !bad && k < p->nvalues; k++)
				bad |= json_array_append_new(v, num(p->values[k])) < 0;
		}
		if (p->has_range) {
			json_t *v = json_array();
			bad |= json_object_set_new(po, "range", v) < 0;
			bad |= bad || json_array_append_new(v, num(p->lo)) < 0 || json_array_append_new(v, num(p->hi)) < 0;
		}
	}
	for (int k = 0; !bad && k < s->nout; k++)
		bad |= json_array_append_new(outs, json_string(s->outputs[k])) < 0;
	for (long i = 0; !bad && i < s->nruns; i++) {
		json_t *r = eha_sweep_run_json(s, &s->runs[i]);
		bad |= r == NULL || json_array_append_new(runs, r) < 0;
	}
	if (!bad) {
		bad |= json_object_set_new(o, "format", json_string(EHA_SWEEP_FORMAT)) < 0;
		bad |= json_object_set_new(o, "id", json_string(s->id)) < 0;
		bad |= json_object_set_new(o, "design", json_string(design_name(s->design))) < 0;
		bad |= json_object_set_new(o, "seed", json_integer((json_int_t)s->seed)) < 0;
		bad |= json_object_set_new(o, "samples", s->samples ? json_integer(s->samples) : json_null()) < 0;
		bad |= json_object_set_new(o, "n", json_integer(s->n)) < 0;
		bad |= json_object_set_new(o, "failed", json_integer(s->failed)) < 0;
		if (s->shard_n > 0)
			bad |= json_object_set_new(o, "shard", json_pack("[ii]", s->shard_k, s->shard_n)) < 0;
		bad |= json_object_set_new(o, "parameters", pars) < 0;
		pars = NULL;
		bad |= json_object_set_new(o, "outputs", outs) < 0;
		outs = NULL;
		bad |= json_object_set_new(o, "runs", runs) < 0;
		runs = NULL;
	}
	json_decref(pars);
	json_decref(outs);
	json_decref(runs);
	if (bad) {
		json_decref(o);
		return NULL;
	}
	return o;
}

int eha_sweep_write_json(const eha_sweep *s, const char *path, eha_err *err)
{
	json_t *j = eha_sweep_json(s);
	if (j == NULL)
		return eha_err_set(err, "sweep: out of memory for the JSON of '%s'", path);
	int rc = eha_json_write(path, j, err);
	json_decref(j);
	return rc;
}

/* a number field of object o: 0 and *v, or -1 with a message */
static int get_number(const json_t *o, const char *key, double *v, const char *what, eha_err *err)
{
	const json_t *j = json_object_get(o, key);
	if (!json_is_number(j))
		return eha_err_set(err, "%s: '%s' must be a number", what, key);
	*v = json_number_value(j);
	return 0;
}

static int get_integer(const json_t *o, const char *key, long lo, long hi, long *v, const char *what, eha_err *err)
{
	const json_t *j = json_object_get(o, key);
	if (!json_is_integer(j) || json_integer_value(j) < lo || json_integer_value(j) > hi)
		return eha_err_set(err, "%s: '%s' must be a whole number from %ld to %ld", what, key, lo, hi);
	*v = (long)json_integer_value(j);
	return 0;
}

static char *dup_string(const json_t *j)
{
	const char *t = json_string_value(j);
	size_t n = json_string_length(j);
	char *c = malloc(n + 1);
	if (c != NULL) {
		memcpy(c, t, n);
		c[n] = '\0';
	}
	return c;
}

int eha_sweep_run_from_json(eha_sweep *s, const json_t *j, const char *what, eha_err *err)
{
	long index;
	char where[400];
	if (!json_is_object(j))
		return eha_err_set(err, "%s: a run must be an object { index, values, outputs, error }", what);
	if (get_integer(j, "index", 1, s->n, &index, what, err) < 0)
		return -1;
	snprintf(where, sizeof where, "%s: run %ld", what, index);
	const json_t *values = json_object_get(j, "values"), *outs = json_object_get(j, "outputs");
	const json_t *e = json_object_get(j, "error");
	if (!json_is_object(values) || !json_is_object(outs) || !(json_is_null(e) || json_is_string(e)))
		return eha_err_set(err, "%s: needs 'values' and 'outputs' objects and 'error' (a string or null)", where);
	if (json_object_size(values) != (size_t)s->np)
		return eha_err_set(err, "%s: 'values' has %zu parameters, the sweep has %d", where, json_object_size(values), s->np);
	for (int p = 0; p < s->np; p++) {
		double v = 0, want = s->x[(index - 1) * s->np + p];
		if (get_number(values, s->p[p].name, &v, where, err) < 0)
			return -1;
		if (v != want)
			return eha_err_set(err, "%s: '%s' = %.17g, but the design gives %.17g", where, s->p[p].name, v, want);
	}
	eha_sweep_run *r = eha_sweep_add_run(s, index);
	if (r == NULL)
		return eha_err_set(err, "%s: out of memory", where);
	const char *key;
	const json_t *val;
	json_object_foreach((json_t *)outs, key, val) {
		if (!json_is_number(val))
			return eha_err_set(err, "%s: output '%s' is not a number", where, key);
		if (eha_sweep_run_output(r, key, json_number_value(val), err) < 0)
			return -1;
	}
	if (json_is_string(e) && eha_sweep_run_fail(r, json_string_value(e), json_string_length(e)) < 0)
		return eha_err_set(err, "%s: out of memory", where);
	return 0;
}

/* the numbers of a JSON array into a new C array */
static int read_numbers(const json_t *a, double **out, int *n, const char *what, const char *name, eha_err *err)
{
	size_t len = json_array_size(a);
	*out = malloc(sizeof **out * (len ? len : 1));
	if (*out == NULL)
		return eha_err_set(err, "%s: out of memory", what);
	for (size_t k = 0; k < len; k++) {
		const json_t *v = json_array_get(a, k);
		if (!json_is_number(v))
			return eha_err_set(err, "%s: parameter '%s': entry %zu is not a number", what, name, k + 1);
		(*out)[k] = json_number_value(v);
	}
	*n = (int)len;
	return 0;
}

int eha_sweep_from_json(eha_sweep *s, const json_t *j, const char *what, eha_err *err)
{
	memset(s, 0, sizeof *s);
	if (!json_is_object(j))
		return eha_err_set(err, "%s: not a sweep (the JSON is not an object)", what);
	const json_t *fmt = json_object_get(j, "format");
	if (!json_is_string(fmt) || strcmp(json_string_value(fmt), EHA_SWEEP_FORMAT) != 0)
		return eha_err_set(err, "%s: not a sweep file of this ehalab ('format' must be \"%s\", as "
		                   "sweep:write_json writes)", what, EHA_SWEEP_FORMAT);
	const json_t *d = json_object_get(j, "design");
	int di = -1;
	for (int k = 0; json_is_string(d) && eha_sweep_design_names[k]; k++)
		if (strcmp(json_string_value(d), eha_sweep_design_names[k]) == 0)
			di = k;
	if (di < 0)
		return eha_err_set(err, "%s: 'design' must be \"grid\", \"list\" or \"lhs\"", what);
	s->design = (eha_sweep_design)di;
	long seed, n, failed;
	if (get_integer(j, "seed", 0, (long)EHA_JSON_INT_LIMIT, &seed, what, err) < 0 ||
	    get_integer(j, "n", 1, EHA_SWEEP_MAX_RUNS, &n, what, err) < 0 ||
	    get_integer(j, "failed", 0, EHA_SWEEP_MAX_RUNS, &failed, what, err) < 0)
		return -1;
	s->seed = (uint64_t)seed;
	if (!json_is_null(json_object_get(j, "samples")) &&
	    get_integer(j, "samples", 1, EHA_SWEEP_MAX_RUNS, &s->samples, what, err) < 0)
		return -1;
	const json_t *pars = json_object_get(j, "parameters");
	if (!json_is_array(pars) || json_array_size(pars) == 0 || json_array_size(pars) > 100000)
		return eha_err_set(err, "%s: 'parameters' must be a list of { name, values, range }", what);
	s->p = calloc(json_array_size(pars), sizeof *s->p);
	if (s->p == NULL)
		return eha_err_set(err, "%s: out of memory", what);
	for (size_t k = 0; k < json_array_size(pars); k++) {
		const json_t *po = json_array_get(pars, k), *name = json_object_get(po, "name");
		eha_sweep_param *p = &s->p[s->np++];
		if (!json_is_string(name))
			return eha_err_set(err, "%s: parameter %zu has no 'name'", what, k + 1);
		if ((p->name = dup_string(name)) == NULL)
			return eha_err_set(err, "%s: out of memory", what);
		const json_t *v = json_object_get(po, "values"), *r = json_object_get(po, "range");
		if (v != NULL) {
			if (!json_is_array(v) || json_array_size(v) == 0)
				return eha_err_set(err, "%s: parameter '%s': 'values' must be a list of numbers", what, p->name);
			if (read_numbers(v, &p->values, &p->nvalues, what, p->name, err) < 0)
				return -1;
		}
		if (r != NULL) {
			double *lh = NULL;
			int two = 0;
			if (!json_is_array(r) || json_array_size(r) != 2 || read_numbers(r, &lh, &two, what, p->name, err) < 0) {
				free(lh);
				return eha_err_set(err, "%s: parameter '%s': 'range' must be [lo, hi]", what, p->name);
			}
			p->has_range = 1;
			p->lo = lh[0];
			p->hi = lh[1];
			free(lh);
		}
	}
	char msg[EHA_ERR_MSG];
	if (eha_sweep_init(s, err) < 0) {
		snprintf(msg, sizeof msg, "%s", err->msg);
		return eha_err_set(err, "%s: %s", what, msg);
	}
	const json_t *id = json_object_get(j, "id");
	if (!json_is_string(id) || strcmp(json_string_value(id), s->id) != 0)
		return eha_err_set(err, "%s: its id %s is not the id of its design and parameters (%s): the file was "
		                   "edited, or written by another version", what, json_is_string(id) ? json_string_value(id) : "(none)",
		                   s->id);
	if (n != s->n)
		return eha_err_set(err, "%s: 'n' = %ld, but the design has %ld runs", what, n, s->n);
	const json_t *shard = json_object_get(j, "shard");
	if (shard != NULL) {
		if (!json_is_array(shard) || json_array_size(shard) != 2 || !json_is_integer(json_array_get(shard, 0)) ||
		    !json_is_integer(json_array_get(shard, 1)))
			return eha_err_set(err, "%s: 'shard' must be [K, N]", what);
		json_int_t k = json_integer_value(json_array_get(shard, 0)), nn = json_integer_value(json_array_get(shard, 1));
		if (nn < 1 || nn > 1000000 || k < 1 || k > nn)
			return eha_err_set(err, "%s: 'shard' = [%lld, %lld] is not a shard K/N with 1 <= K <= N <= 1000000", what,
			                   (long long)k, (long long)nn);
		s->shard_k = (int)k;
		s->shard_n = (int)nn;
	}
	const json_t *runs = json_object_get(j, "runs");
	if (!json_is_array(runs))
		return eha_err_set(err, "%s: 'runs' must be a list", what);
	for (size_t k = 0; k < json_array_size(runs); k++) {
		if (eha_sweep_run_from_json(s, json_array_get(runs, k), what, err) < 0)
			return -1;
		long index = s->runs[s->nruns - 1].index;
		if (!eha_sweep_in_shard(index, s->shard_k, s->shard_n))
			return eha_err_set(err, "%s: run %ld is not in shard %d/%d (run i is in shard ((i-1) mod N) + 1)", what, index,
			                   s->shard_k, s->shard_n);
	}
	if (eha_sweep_finish(s, err) < 0) {
		snprintf(msg, sizeof msg, "%s", err->msg);
		return eha_err_set(err, "%s: %s", what, msg);
	}
	if (failed != s->failed)
		return eha_err_set(err, "%s: 'failed' = %ld, but %ld runs have an error", what, failed, s->failed);
	return 0;
}

/* ------------------------------------------------------------------- CSV */

static void csv_text(FILE *f, const char *t)
{
	if (strpbrk(t, ",\"\r\n") == NULL) {
		fputs(t, f);
		return;
	}
	putc('"', f);
	for (; *t; t++) {
		if (*t == '"')
			putc('"', f);
		putc(*t, f);
	}
	putc('"', f);
}

/* a number as the JSON writes it (plot/json.c: the shortest text that reads back) */
static int csv_number(FILE *f, double v)
{
	eha_err err;
	json_t *j = eha_json_number(v);
	char *t = j ? eha_json_dumps(j, &err) : NULL;
	json_decref(j);
	if (t == NULL)
		return -1;
	fputs(t, f);
	free(t);
	return 0;
}

int eha_sweep_write_csv(const eha_sweep *s, const char *path, eha_err *err)
{
	eha_outfile o;
	double *row = malloc(sizeof *row * (size_t)(s->nout ? s->nout : 1));
	if (row == NULL)
		return eha_err_set(err, "sweep: out of memory for the CSV of '%s'", path);
	if (eha_outfile_open(&o, path, err) < 0) {
		free(row);
		return -1;
	}
	int bad = 0;
	fputs("index", o.fp);
	for (int j = 0; j < s->np; j++) {
		putc(',', o.fp);
		csv_text(o.fp, s->p[j].name);
	}
	for (int k = 0; k < s->nout; k++) {
		putc(',', o.fp);
		csv_text(o.fp, s->outputs[k]);
	}
	fputs(",error\n", o.fp);
	for (long i = 0; i < s->nruns && !bad; i++) {
		const eha_sweep_run *r = &s->runs[i];
		fprintf(o.fp, "%ld", r->index);
		for (int j = 0; j < s->np; j++) {
			putc(',', o.fp);
			bad |= csv_number(o.fp, s->x[(r->index - 1) * s->np + j]) < 0;
		}
		for (int k = 0; k < s->nout; k++)
			row[k] = NAN;
		for (int k = 0; k < r->nout; k++)
			row[r->out[k].oid] = r->out[k].value;
		for (int k = 0; k < s->nout; k++) {
			putc(',', o.fp);
			if (!isnan(row[k]))          /* outputs are finite: NaN marks a missing one */
				bad |= csv_number(o.fp, row[k]) < 0;
		}
		putc(',', o.fp);
		if (r->error)
			csv_text(o.fp, r->error);
		putc('\n', o.fp);
	}
	free(row);
	if (bad) {
		eha_outfile_abort(&o);
		return eha_err_set(err, "sweep: out of memory writing '%s'", path);
	}
	if (eha_outfile_commit(&o, err) < 0) {
		eha_outfile_abort(&o);
		return -1;
	}
	return 0;
}

/* ----------------------------------------------------------------- merge */

/* how part b's spec differs from a's, into msg (empty when it does not) */
static void spec_diff(const eha_sweep *a, const eha_sweep *b, char *msg, size_t n)
{
	msg[0] = '\0';
	if (a->design != b->design)
		snprintf(msg, n, "its design is '%s', not '%s'", design_name(b->design), design_name(a->design));
	else if (a->seed != b->seed)
		snprintf(msg, n, "its seed is %" PRIu64 ", not %" PRIu64, b->seed, a->seed);
	else if (a->samples != b->samples)
		snprintf(msg, n, "its samples is %ld, not %ld", b->samples, a->samples);
	else if (a->np != b->np)
		snprintf(msg, n, "it has %d parameters, not %d", b->np, a->np);
	else {
		for (int j = 0; j < a->np && !msg[0]; j++) {
			const eha_sweep_param *p = &a->p[j], *q = &b->p[j];
			if (strcmp(p->name, q->name) != 0)
				snprintf(msg, n, "its parameter %d is '%s', not '%s'", j + 1, q->name, p->name);
			else if (p->nvalues != q->nvalues)
				snprintf(msg, n, "its parameter '%s' has %d values, not %d", q->name, q->nvalues, p->nvalues);
			else if (p->has_range != q->has_range || (p->has_range && (p->lo != q->lo || p->hi != q->hi)))
				snprintf(msg, n, "its parameter '%s' has another range", q->name);
			else
				for (int k = 0; k < p->nvalues && !msg[0]; k++)
					if (p->values[k] != q->values[k])
						snprintf(msg, n, "value %d of its parameter '%s' is %.17g, not %.17g", k + 1, q->name,
						         q->values[k], p->values[k]);
		}
	}
	if (!msg[0] && strcmp(a->id, b->id) != 0)
		snprintf(msg, n, "its id differs");
}

int eha_sweep_merge(eha_sweep *out, eha_sweep *parts, int nparts, const char *const *names, eha_err *err)
{
	char how[300];
	memset(out, 0, sizeof *out);
	if (nparts < 1)
		return eha_err_set(err, "merge: no parts given");
	for (int i = 0; i < nparts; i++) {
		if (parts[i].shard_n == 0)
			return eha_err_set(err, "merge: %s is not a shard: it has no 'shard' (it was written without --shard K/N)",
			                   names[i]);
		if (i == 0)
			continue;
		spec_diff(&parts[0], &parts[i], how, sizeof how);
		if (how[0])
			return eha_err_set(err, "merge: %s is a part of another sweep than %s: %s (id %s, not %s)", names[i],
			                   names[0], how, parts[i].id, parts[0].id);
		if (parts[i].shard_n != parts[0].shard_n)
			return eha_err_set(err, "merge: %s is shard %d of %d, but %s is shard %d of %d: all parts must be of one N",
			                   names[i], parts[i].shard_k, parts[i].shard_n, names[0], parts[0].shard_k, parts[0].shard_n);
		for (int q = 0; q < i; q++)
			if (parts[q].shard_k == parts[i].shard_k)
				return eha_err_set(err, "merge: shard %d/%d is given twice: %s and %s", parts[i].shard_k,
				                   parts[i].shard_n, names[q], names[i]);
	}
	int nsh = parts[0].shard_n;
	for (int k = 1; k <= nsh; k++) {
		int found = 0;
		for (int i = 0; i < nparts && !found; i++)
			found = parts[i].shard_k == k;
		if (!found)
			return eha_err_set(err, "merge: shard %d/%d is missing: give all %d parts (%d given)", k, nsh, nsh, nparts);
	}
	/* the first part's spec and design become the merged sweep's */
	*out = parts[0];
	memset(&parts[0], 0, sizeof parts[0]);
	out->shard_k = out->shard_n = 0;
	for (int i = 1; i < nparts; i++) {
		for (long r = 0; r < parts[i].nruns; r++) {
			eha_sweep_run *dst = eha_sweep_add_run(out, parts[i].runs[r].index);
			if (dst == NULL)
				return eha_err_set(err, "merge: out of memory");
			*dst = parts[i].runs[r];
		}
		free(parts[i].runs);
		parts[i].runs = NULL;
		parts[i].nruns = parts[i].cap = 0;
	}
	if (eha_sweep_finish(out, err) < 0)
		return -1;
	if (out->nruns != out->n) {
		long missing = 1;
		for (long r = 0; r < out->nruns && out->runs[r].index == missing; r++)
			missing++;
		return eha_err_set(err, "merge: the parts hold %ld of the sweep's %ld runs: run %ld is missing", out->nruns,
		                   out->n, missing);
	}
	return 0;
}
