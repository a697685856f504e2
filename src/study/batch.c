/*
** batch.c -- independent runs on POSIX threads (batch.h).
*/
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "study/batch.h"

int eha_batch_workers(const eha_batch_opts *o, int n)
{
	if (o->copy == NULL || n <= 1)
		return 1;
	int w = o->workers;
	if (w <= 0) {
		long cores = sysconf(_SC_NPROCESSORS_ONLN);
		w = cores > 0 ? (int)cores : 1;
	}
	if (w > EHA_BATCH_MAX_WORKERS)
		w = EHA_BATCH_MAX_WORKERS;
	return w < n ? w : n;
}

typedef struct batch {
	eha_system *proto;
	eha_batch_job *jobs;
	int n, next, stop;
	const eha_batch_opts *o;
	void *const *storage;
	pthread_mutex_t lock;
} batch;

/* job i on worker w; 1 when the batch must stop (interrupted, time limit) */
static int run_job(batch *b, int w, int i)
{
	const eha_batch_opts *o = b->o;
	eha_batch_job *j = &b->jobs[i];
	eha_system *s = o->copy ? o->copy(o->copy_user, b->proto, b->storage[w], &j->err) : b->proto;
	j->ran = 1;
	if (s == NULL) {
		j->rc = -1;
		return 0;
	}
	const eha_system saved = *s;
	s->command = j->command;
	s->command_fn = NULL;
	s->load = j->load;
	s->load_fn = NULL;
	s->has_load = 1;
	s->open_loop = j->open_loop;
	eha_run_opts ro = j->run;
	ro.abort_flag = o->abort_flag;
	ro.should_stop = o->should_stop;
	ro.stop_user = o->stop_user;
	ro.progress = NULL;
	j->rc = eha_run(s, &ro, j->result, &j->err);
	if (!o->copy) {                /* the prototype as it was */
		s->command = saved.command;
		s->command_fn = saved.command_fn;
		s->load = saved.load;
		s->load_fn = saved.load_fn;
		s->has_load = saved.has_load;
		s->open_loop = saved.open_loop;
	}
	return j->rc < 0 && (j->result->status == EHA_ODE_INTERRUPTED || (o->abort_flag && *o->abort_flag));
}

static void *worker(void *arg)
{
	batch *b = ((void **)arg)[0];
	int w = (int)(intptr_t)((void **)arg)[1];
	for (;;) {
		pthread_mutex_lock(&b->lock);
		int i = b->stop || b->next >= b->n ? -1 : b->next++;
		pthread_mutex_unlock(&b->lock);
		if (i < 0)
			break;
		if (run_job(b, w, i)) {
			pthread_mutex_lock(&b->lock);
			b->stop = 1;
			pthread_mutex_unlock(&b->lock);
		}
	}
	return NULL;
}

int eha_batch_run(eha_system *proto, eha_batch_job *jobs, int n, const eha_batch_opts *o, void *const *storage,
                  eha_err *err)
{
	if (proto == NULL || n < 0 || (n > 0 && jobs == NULL))
		return eha_err_set(err, "batch: no actuator or no runs");
	int nw = eha_batch_workers(o, n);
	for (int i = 0; i < n; i++) {
		jobs[i].ran = 0;
		jobs[i].rc = -1;
		snprintf(jobs[i].err.msg, sizeof jobs[i].err.msg, "not run (the study was stopped first)");
		if (jobs[i].result == NULL || jobs[i].result->data == NULL)
			return eha_err_set(err, "batch: run %d has no sample buffer", i + 1);
	}
	for (int w = 0; o->copy && w < nw; w++)
		if (storage == NULL || storage[w] == NULL)
			return eha_err_set(err, "batch: worker %d has no storage for its copy", w);
	batch b = { .proto = proto, .jobs = jobs, .n = n, .o = o, .storage = storage };
	pthread_mutex_init(&b.lock, NULL);
	pthread_t tid[EHA_BATCH_MAX_WORKERS];
	void *args[EHA_BATCH_MAX_WORKERS][2];
	int started = 0;
	for (int w = 1; w < nw; w++) {
		args[w][0] = &b;
		args[w][1] = (void *)(intptr_t)w;
		if (pthread_create(&tid[w], NULL, worker, args[w]) != 0)
			break;                 /* fewer threads: the others take their share */
		started = w;
	}
	args[0][0] = &b;
	args[0][1] = (void *)(intptr_t)0;
	worker(args[0]);
	for (int w = 1; w <= started; w++)
		pthread_join(tid[w], NULL);
	pthread_mutex_destroy(&b.lock);
	if (b.stop)
		return eha_err_set(err, "the study was stopped (interrupted, or the time limit)");
	return 0;
}
