/*
** tmpreg.h -- the temporary files of outputs being written, for an abrupt
** stop.  A limit that cannot stop the script in an orderly way (C code or a
** __gc finalizer that does not return: sandbox.c's watchdog) and a second
** Ctrl-C end the process with _exit, past every eha_outfile_abort; before
** that, eha_tmpreg_unlink_all removes every temporary still registered, so
** that nothing half-written stays in --out.
**
** The writer registers a temporary as soon as it exists (eha_outfile_open)
** and unregisters it when it is renamed or removed (commit, abort).  The
** table is a fixed array of slots with atomic flags: eha_tmpreg_unlink_all
** takes no lock and calls only unlinkat, so a signal handler or another
** thread may run it at any moment.
*/
#ifndef EHA_TMPREG_H
#define EHA_TMPREG_H

/* slots: files open at the same time; one more is not tracked (add returns -1) */
#define EHA_TMPREG_SLOTS 64
#define EHA_TMPREG_NAME 512

/* the temporary `name` (relative to dirfd, or AT_FDCWD) owned by key (the
   writer's struct); 0, or -1 when the table is full or the name too long */
int eha_tmpreg_add(const void *key, int dirfd, const char *name);
/* forget key's temporary (renamed or removed by its writer); no-op if unknown */
void eha_tmpreg_remove(const void *key);
/* remove every registered temporary; async-signal-safe, for the way out */
void eha_tmpreg_unlink_all(void);
/* how many are registered (tests) */
int eha_tmpreg_count(void);

#endif
