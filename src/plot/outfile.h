/*
** outfile.h -- atomic output files.  Every report, CSV and plot ehalab
** writes goes first to "<path>.tmp.<pid>.<n>" in the same directory and is
** renamed over <path> only once it is complete, so an interrupted run never
** leaves a truncated file behind: the old file stays, or the new one is whole.
*/
#ifndef EHA_OUTFILE_H
#define EHA_OUTFILE_H

#include <stdio.h>

#include "core/err.h"

typedef struct eha_outfile {
	FILE *fp;		/* open on tmp between open and commit/abort */
	char path[4096];	/* final name */
	char tmp[4200];		/* temporary name; "" when there is none */
} eha_outfile;

/* Create the temporary file (exclusively) and open it for writing. */
int eha_outfile_open(eha_outfile *o, const char *path, eha_err *err);
/* Check every write, close, rename tmp over path.  On error tmp is removed. */
int eha_outfile_commit(eha_outfile *o, eha_err *err);
/* Close and remove the temporary file; safe twice, after commit, or on a
** zeroed struct. */
void eha_outfile_abort(eha_outfile *o);
/* mkdir -p: create dir and its missing parents (mode 0777 & ~umask). */
int eha_mkdir_p(const char *dir, eha_err *err);

#endif
