/*
** tmpreg.c -- the temporary files an abrupt stop removes (see tmpreg.h).
**
** A slot is claimed by a compare-and-swap of its state from FREE to
** FILLING, filled, then published as USED (release); unlink_all reads the
** state with acquire, so it sees the whole name or skips the slot.  A slot
** being filled or emptied at the moment of the stop is skipped: its file
** is at most a few instructions old, or already renamed.
*/
#include "plot/tmpreg.h"

#include <fcntl.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

enum { FREE, FILLING, USED };

static struct {
	atomic_int state;
	const void *key;
	int dirfd;
	pid_t pid;              /* the process that made it: a forked worker leaves the parent's alone */
	char name[EHA_TMPREG_NAME];
} slots[EHA_TMPREG_SLOTS];

int eha_tmpreg_add(const void *key, int dirfd, const char *name)
{
	size_t len = strlen(name);
	if (len >= EHA_TMPREG_NAME)
		return -1;
	for (int i = 0; i < EHA_TMPREG_SLOTS; i++) {
		int expect = FREE;
		if (!atomic_compare_exchange_strong(&slots[i].state, &expect, FILLING))
			continue;
		slots[i].key = key;
		slots[i].dirfd = dirfd;
		slots[i].pid = getpid();
		memcpy(slots[i].name, name, len + 1);
		atomic_store_explicit(&slots[i].state, USED, memory_order_release);
		return 0;
	}
	return -1;
}

void eha_tmpreg_remove(const void *key)
{
	for (int i = 0; i < EHA_TMPREG_SLOTS; i++) {
		int expect = USED;
		if (slots[i].key != key)
			continue;
		if (atomic_compare_exchange_strong(&slots[i].state, &expect, FILLING)) {
			slots[i].key = NULL;
			atomic_store_explicit(&slots[i].state, FREE, memory_order_release);
		}
	}
}

void eha_tmpreg_unlink_all(void)
{
	pid_t self = getpid();
	for (int i = 0; i < EHA_TMPREG_SLOTS; i++) {
		int expect = USED;
		if (slots[i].pid != self)
			continue;
		/* claimed, so that a handler and a thread do not both unlink it */
		if (atomic_compare_exchange_strong(&slots[i].state, &expect, FILLING)) {
			unlinkat(slots[i].dirfd, slots[i].name, 0);
			slots[i].key = NULL;
			atomic_store_explicit(&slots[i].state, FREE, memory_order_release);
		}
	}
}

int eha_tmpreg_count(void)
{
	int n = 0;
	for (int i = 0; i < EHA_TMPREG_SLOTS; i++)
		n += atomic_load_explicit(&slots[i].state, memory_order_acquire) == USED;
	return n;
}
