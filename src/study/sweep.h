/*
** sweep.h -- a parameter sweep without Lua: its design (the points to
** evaluate), the PRNG of the Latin hypercube, the sweep's id, the table of
** its runs, and that table's JSON and CSV forms, shards and their merge.
** l_sweep.c evaluates the runs (in worker processes); `ehalab merge` joins
** the shards' JSON files with the same writers, so that a merged sweep is
** byte for byte the sweep computed in one piece.
**
** Designs, for parameters p = 1..P (index i = 1..n of a run):
**   grid  the full factorial of the parameters' values, the first parameter
**         slowest (the last one changes at every run).  A parameter gives
**         values = {...}, or range = { lo, hi } with `samples` equidistant
**         points lo + (hi - lo) k/(samples - 1), k = 0..samples-1 (both
**         ends exact).  n = the product of the counts.
**   list  run i takes the i-th value of every parameter; every parameter
**         gives values, all of one length n.
**   lhs   a Latin hypercube of n = samples points in the ranges: for each
**         parameter, [lo, hi] is cut into n strata of equal width, a random
**         permutation pi_p of 0..n-1 gives run i its stratum pi_p(i-1), and
**         a position inside it is drawn uniformly:
**            x_p(i) = lo + (hi - lo) ((pi_p(i-1) + u) / n),  u in [0, 1).
**         Every stratum of every parameter holds exactly one point.
**
** The PRNG is xoshiro256** (Blackman and Vigna, 2018) seeded with four
** outputs of splitmix64 (Steele, Lea and Flood, 2014) started at `seed`:
** integer arithmetic only, so the same seed gives the same points on every
** machine.  Draws, in this order, for each parameter p = 1..P:
**   the permutation (Fisher-Yates, from the end): pi = 0..n-1, then for
**     k = n-1 down to 1: swap pi[k] and pi[below(k+1)];
**   then u for the runs i = 1..n: u = (next >> 11) * 2^-53.
** below(m) is unbiased: draw x = next until x < 2^64 - (2^64 mod m), then
** x mod m.
**
** The id is a 64-bit FNV-1a hash (16 hex digits) of the design's name,
** samples, seed and every parameter's name, values and range (exact, as
** C99 hexadecimal floats): it identifies the sweep, not the shard, not the
** outputs (the evaluate function cannot be hashed).
*/
#ifndef EHA_SWEEP_H
#define EHA_SWEEP_H

#include <stddef.h>
#include <stdint.h>

#include <jansson.h>

#include "core/err.h"

#define EHA_SWEEP_MAX_RUNS 10000000L   /* 10^7: beyond that a design is a mistake */
#define EHA_SWEEP_FORMAT "ehalab sweep 1"
#define EHA_SWEEP_MAX_MSG 4000          /* bytes of a run's error message kept */

typedef enum eha_sweep_design { EHA_SWEEP_GRID, EHA_SWEEP_LIST, EHA_SWEEP_LHS } eha_sweep_design;

/* the designs' names, by eha_sweep_design; NULL-terminated */
extern const char *const eha_sweep_design_names[];

/* ------------------------------------------------------------ the PRNG */

typedef struct eha_rng {
	uint64_t s[4];
} eha_rng;

/* splitmix64: advance *state and return the next output */
uint64_t eha_splitmix64(uint64_t *state);
/* xoshiro256** seeded with four splitmix64 outputs from seed */
void eha_rng_seed(eha_rng *r, uint64_t seed);
uint64_t eha_rng_next(eha_rng *r);
/* uniform in [0, 1): the top 53 bits */
double eha_rng_uniform(eha_rng *r);
/* uniform in 0..m-1 (m >= 1), unbiased (rejection) */
uint64_t eha_rng_below(eha_rng *r, uint64_t m);

/* ------------------------------------------------------------ the spec */

typedef struct eha_sweep_param {
	char *name;          /* free text, UTF-8, unique in the sweep */
	int nvalues;         /* values given; 0: none */
	double *values;      /* SI */
	int has_range;
	double lo, hi;       /* SI, lo < hi */
} eha_sweep_param;

typedef struct eha_sweep_out {
	char *name;
	double value;        /* finite */
	int oid;             /* its place in eha_sweep.outputs (eha_sweep_finish) */
} eha_sweep_out;

typedef struct eha_sweep_run {
	long index;          /* 1..n */
	int nout, cap;
	eha_sweep_out *out;  /* sorted by name (byte order) by eha_sweep_finish */
	char *error;         /* the message of a failed run, or NULL */
} eha_sweep_run;

typedef struct eha_sweep {
	/* the spec: filled by the caller (strings and arrays malloc'd, owned) */
	eha_sweep_design design;
	int np;
	eha_sweep_param *p;
	long samples;        /* 0: not given */
	uint64_t seed;
	/* bytes the design may take (x, the runs, the permutations); 0: no
	   bound.  The binding passes what --memory-limit leaves: the design
	   is C memory the Lua allocator does not see (issue 12) */
	size_t max_bytes;
	/* eha_sweep_init */
	long n;              /* runs of the design */
	double *x;           /* n * np: x[(i-1) np + p], SI */
	char id[17];
	/* the runs held (all, or one shard's), by eha_sweep_add_run */
	int shard_k, shard_n;  /* 0, 0: the whole sweep */
	long nruns, cap;
	eha_sweep_run *runs;
	/* eha_sweep_finish: the outputs of all runs, in first-seen order */
	int nout;
	char **outputs;
	long failed;
} eha_sweep;

/*
** Check the spec and make the design: s->n, s->x, s->id.  Messages start
** with "sweep: " and name the parameter, the value and what is accepted:
** an empty parameter list, a parameter twice, lo >= hi, a value outside a
** given range, a range without samples >= 2 (grid), values of different
** lengths (list), values where a range is needed (lhs), samples where no
** range uses them, more than EHA_SWEEP_MAX_RUNS runs.  0 or -1.
*/
int eha_sweep_init(eha_sweep *s, eha_err *err);
/* free everything s holds (also a half-made s) and zero it */
void eha_sweep_free(eha_sweep *s);

/* run index i (1-based) belongs to shard ((i-1) mod n) + 1 */
int eha_sweep_in_shard(long index, int k, int n);
/* "K/N" with 1 <= K <= N <= 1e6 into *k, *n; 0, or -1 with a message naming spec */
int eha_sweep_parse_shard(const char *spec, int *k, int *n, eha_err *err);

/* a new run (outputs none, no error) appended; NULL when out of memory */
eha_sweep_run *eha_sweep_add_run(eha_sweep *s, long index);
/* add an output (name copied); 0, or -1 (out of memory, a name given twice) */
int eha_sweep_run_output(eha_sweep_run *r, const char *name, double v, eha_err *err);
/* the run failed: the len bytes of msg (copied; bytes that are not UTF-8,
   and NUL, become '?'; cut at EHA_SWEEP_MAX_MSG bytes); 0, or -1 out of memory */
int eha_sweep_run_fail(eha_sweep_run *r, const char *msg, size_t len);
/* a name an output or a parameter may have: non-empty UTF-8 without NUL */
int eha_sweep_name_ok(const char *s, size_t len);
/*
** After the runs are in (in any order): sort them by index, sort each run's
** outputs by name, unite the output names in first-seen order and count the
** failures.  -1 when an index is outside 1..n or given twice.
*/
int eha_sweep_finish(eha_sweep *s, eha_err *err);
/* the output number of name, or -1 */
int eha_sweep_output_index(const eha_sweep *s, const char *name);

/* ------------------------------------------------------- JSON and CSV */

/* one run as its JSON object { error, index, outputs, values }; NULL: out of memory */
json_t *eha_sweep_run_json(const eha_sweep *s, const eha_sweep_run *r);
/* read a run object (as eha_sweep_run_json writes) into a new run of s; what names the source */
int eha_sweep_run_from_json(eha_sweep *s, const json_t *j, const char *what, eha_err *err);
/* the whole table as JSON (format, id, design, seed, samples, parameters,
   n, outputs, failed, runs; shard when s is one); NULL: out of memory */
json_t *eha_sweep_json(const eha_sweep *s);
/* read a file eha_sweep_json wrote into an empty s (spec checked again,
   the runs' values checked against the design) */
int eha_sweep_from_json(eha_sweep *s, const json_t *j, const char *what, eha_err *err);
/* the JSON text to path (atomic, plot/json.h) */
int eha_sweep_write_json(const eha_sweep *s, const char *path, eha_err *err);
/*
** The CSV to path (atomic): the header index, the parameters, the outputs,
** error; then one row per run held, in index order.  Numbers are written
** as in the JSON (the shortest text that reads back as the same double,
** integers without a point); a missing output and the error of a run that
** did not fail are empty; text is quoted per RFC 4180 when it holds a
** comma, a quote or a line break.
*/
int eha_sweep_write_csv(const eha_sweep *s, const char *path, eha_err *err);

/*
** Join the shards parts[0..nparts-1] (each read by eha_sweep_from_json;
** names[i] its file, for messages) into the empty out: they must be of one
** sweep (same id, design and parameters), of one N, each K once and all K
** present.  The runs are moved out of the parts.  0, or -1 with a message
** that names the file and how it differs.
*/
int eha_sweep_merge(eha_sweep *out, eha_sweep *parts, int nparts, const char *const *names, eha_err *err);

#endif
