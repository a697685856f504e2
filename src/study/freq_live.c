/*
** freq_live.c -- a sine-dwell sweep in the background, point by point (see freq_live.h).
*/
#include "study/freq_live.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define LIVE_MAX_WORKERS 256

typedef struct live_arg {
	struct eha_freq_live *lv;
	int w;                       /* the worker's buffer and copy */
} live_arg;

struct eha_freq_live {
	eha_system *proto;
	eha_freq_opts o;             /* the caller's, freq pointing at our copy */
	double *freq;
	int n, nw, started;
	double **buffers;            /* nw sample buffers */
	void **storage;              /* nw copies of the actuator */
	eha_freq_point *pt;          /* the points done (under lock) */
	unsigned char *state;        /* EHA_LIVE_* (under lock) */
	int *order;                  /* the longest run first */
	int next;                    /* the next entry of order (under lock) */
	int active;                  /* workers still running (under lock) */
	atomic_int stop;
	double t0, wall;             /* monotonic s at the start; s of the whole sweep once quiet */
	pthread_mutex_t lock;
	pthread_t tid[LIVE_MAX_WORKERS];
	live_arg arg[LIVE_MAX_WORKERS];
};

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* the runs' stop test: ours, then the caller's (which stops them all) */
static int live_should_stop(void *user)
{
	eha_freq_live *lv = user;
	if (atomic_load(&lv->stop))
		return 1;
	if (lv->o.should_stop && lv->o.should_stop(lv->o.stop_user)) {
		atomic_store(&lv->stop, 1);
		return 1;
	}
	return 0;
}

/* one worker: the next frequency, as a sweep of that one, until none is left or it is told to stop */
static void *worker(void *arg)
{
	eha_freq_live *lv = ((live_arg *)arg)->lv;
	int w = ((live_arg *)arg)->w;
	for (;;) {
		pthread_mutex_lock(&lv->lock);
		int i = atomic_load(&lv->stop) || lv->next >= lv->n ? -1 : lv->order[lv->next++];
		if (i >= 0)
			lv->state[i] = EHA_LIVE_RUNNING;
		pthread_mutex_unlock(&lv->lock);
		if (i < 0)
			break;
		eha_freq_opts o1 = lv->o;
		o1.n = 1;
		o1.freq = &lv->freq[i];
		o1.workers = 1;
		o1.should_stop = live_should_stop;
		o1.stop_user = lv;
		eha_freq_point p;
		eha_freq_result r = { .pt = &p };
		double *buf[1] = { lv->buffers[w] };
		void *st[1] = { lv->storage[w] };
		eha_err err = { "" };
		memset(&p, 0, sizeof p);
		int rc = eha_freq_response(lv->proto, &o1, buf, st, &r, &err);
		int stopped = rc < 0 && atomic_load(&lv->stop) &&
		              (p.status == EHA_ODE_INTERRUPTED || p.status == EHA_ODE_STOPPED);
		if (rc < 0 && !stopped && !p.failed) {
			eha_freq_point_empty(&p, lv->freq[i], err.msg);   /* bad options: the point says why */
			p.status = EHA_ODE_BADINPUT;
		}
		pthread_mutex_lock(&lv->lock);
		if (stopped) {
			lv->state[i] = EHA_LIVE_PENDING;          /* interrupted: not run */
		} else {
			lv->pt[i] = p;
			lv->state[i] = EHA_LIVE_DONE;
		}
		pthread_mutex_unlock(&lv->lock);
	}
	pthread_mutex_lock(&lv->lock);
	if (--lv->active == 0)
		lv->wall = now() - lv->t0;
	pthread_mutex_unlock(&lv->lock);
	return NULL;
}

typedef struct job { double duration; int index; } job;

static int by_duration(const void *a, const void *b)
{
	const job *x = a, *y = b;
	if (x->duration != y->duration)
		return x->duration > y->duration ? -1 : 1;
	return (x->index > y->index) - (x->index < y->index);
}

static void live_release(eha_freq_live *lv)
{
	for (int w = 0; w < lv->nw; w++) {
		if (lv->buffers)
			free(lv->buffers[w]);
		if (lv->storage)
			free(lv->storage[w]);
	}
	free(lv->buffers);
	free(lv->storage);
	free(lv->freq);
	free(lv->pt);
	free(lv->state);
	free(lv->order);
	free(lv);
}

eha_freq_live *eha_freq_live_start(eha_system *proto, const eha_freq_opts *o, eha_err *err)
{
	if (eha_freq_check(o, err) < 0)
		return NULL;
	if (o->copy == NULL) {
		eha_err_set(err, "bode: a sweep in the background needs a copy of the actuator for each thread");
		return NULL;
	}
	if (proto == NULL || proto->cls == NULL || proto->cls->out_position < 0) {
		eha_err_set(err, "bode: the actuator has no position output");
		return NULL;
	}
	eha_freq_live *lv = calloc(1, sizeof *lv);
	if (lv == NULL) {
		eha_err_set(err, "bode: out of memory");
		return NULL;
	}
	lv->proto = proto;
	lv->o = *o;
	lv->n = o->n;
	lv->nw = eha_freq_workers(o);
	if (lv->nw > LIVE_MAX_WORKERS)
		lv->nw = LIVE_MAX_WORKERS;
	size_t len = eha_freq_buffer_len(proto->cls, o);
	lv->freq = malloc(sizeof(double) * (size_t)lv->n);
	lv->pt = calloc((size_t)lv->n, sizeof *lv->pt);
	lv->state = calloc((size_t)lv->n, 1);
	lv->order = malloc(sizeof(int) * (size_t)lv->n);
	lv->buffers = calloc((size_t)lv->nw, sizeof *lv->buffers);
	lv->storage = calloc((size_t)lv->nw, sizeof *lv->storage);
	job *jobs = malloc(sizeof(job) * (size_t)lv->n);
	int ok = lv->freq && lv->pt && lv->state && lv->order && lv->buffers && lv->storage && jobs;
	for (int w = 0; ok && w < lv->nw; w++) {
		lv->buffers[w] = malloc(sizeof(double) * (len > 0 ? len : 1));
		lv->storage[w] = malloc(o->copy_size);
		ok = lv->buffers[w] && lv->storage[w];
	}
	if (!ok) {
		free(jobs);
		live_release(lv);
		eha_err_set(err, "bode: out of memory for the sweep's buffers");
		return NULL;
	}
	memcpy(lv->freq, o->freq, sizeof(double) * (size_t)lv->n);
	lv->o.freq = lv->freq;
	for (int i = 0; i < lv->n; i++) {
		double ts, dt;
		int np, ns;
		eha_freq_plan(o, lv->freq[i], &ts, &np, &dt, &ns);
		jobs[i] = (job){ ts + np / lv->freq[i], i };
	}
	qsort(jobs, (size_t)lv->n, sizeof(job), by_duration);
	for (int i = 0; i < lv->n; i++)
		lv->order[i] = jobs[i].index;
	free(jobs);
	atomic_init(&lv->stop, 0);
	pthread_mutex_init(&lv->lock, NULL);
	lv->t0 = now();
	/* fewer threads than asked for (one failed to start): the others take its share */
	for (int w = 0; w < lv->nw; w++) {
		lv->arg[w].lv = lv;
		lv->arg[w].w = w;
		pthread_mutex_lock(&lv->lock);
		lv->active++;
		pthread_mutex_unlock(&lv->lock);
		if (pthread_create(&lv->tid[w], NULL, worker, &lv->arg[w]) != 0) {
			pthread_mutex_lock(&lv->lock);
			lv->active--;
			pthread_mutex_unlock(&lv->lock);
			break;
		}
		lv->started = w + 1;
	}
	if (lv->started == 0) {
		pthread_mutex_destroy(&lv->lock);
		live_release(lv);
		eha_err_set(err, "bode: no thread could be started for the sweep");
		return NULL;
	}
	return lv;
}

int eha_freq_live_read(eha_freq_live *lv, eha_freq_result *r, unsigned char *state)
{
	int done = 0, failed = 0;
	pthread_mutex_lock(&lv->lock);
	for (int i = 0; i < lv->n; i++) {
		if (lv->state[i] == EHA_LIVE_DONE) {
			r->pt[i] = lv->pt[i];
			done++;
			failed += lv->pt[i].failed;
		} else
			eha_freq_point_empty(&r->pt[i], lv->freq[i], "not run yet");
		if (state)
			state[i] = lv->state[i];
	}
	double wall = lv->active > 0 ? now() - lv->t0 : lv->wall;
	pthread_mutex_unlock(&lv->lock);
	r->kind = lv->o.kind;
	r->amplitude = lv->o.amplitude;
	r->around = lv->o.around;
	r->load = lv->o.load;
	r->n = lv->n;
	r->workers = lv->started;
	r->nfailed = failed;          /* of the points done: the ones not run yet are not failures */
	r->wall_time = wall;
	eha_freq_derive(r);
	return done;
}

int eha_freq_live_busy(eha_freq_live *lv)
{
	pthread_mutex_lock(&lv->lock);
	int busy = lv->active > 0;
	pthread_mutex_unlock(&lv->lock);
	return busy;
}

int eha_freq_live_workers(const eha_freq_live *lv)
{
	return lv->started;
}

void eha_freq_live_stop(eha_freq_live *lv)
{
	if (lv)
		atomic_store(&lv->stop, 1);
}

void eha_freq_live_free(eha_freq_live *lv)
{
	if (lv == NULL)
		return;
	atomic_store(&lv->stop, 1);
	for (int w = 0; w < lv->started; w++)
		pthread_join(lv->tid[w], NULL);
	pthread_mutex_destroy(&lv->lock);
	live_release(lv);
}
