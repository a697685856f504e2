/*
** outfile.h -- atomic output files.  Every report, CSV, JSON, JUnit file and
** plot ehalab writes goes first to "<name>.tmp.<pid>.<n>" in the same
** directory and is renamed over <name> only once it is complete and checked,
** so an interrupted or failed write never leaves a truncated file behind:
** the old file stays, or the new one is whole.
**
** Confinement: after eha_outfile_confine(DIR), every file whose path starts
** with "DIR/" is created by walking the rest of the path from DIR's
** descriptor (opened once, O_DIRECTORY), one component at a time with
** O_NOFOLLOW (missing folders made with mkdirat), and renamed with renameat
** in the folder reached.  No path is ever resolved again by name, so a
** symbolic link -- made beforehand or swapped in while the file is being
** written -- cannot redirect it: the walk refuses a link in any folder
** component, and the final rename replaces a link of the file's own name
** instead of following it.  This is why a realpath check was not chosen: it
** leaves a window between the check and the open.
*/
#ifndef EHA_OUTFILE_H
#define EHA_OUTFILE_H

#include <stdio.h>

#include "core/err.h"

typedef struct eha_outfile {
	FILE *fp;		/* open on tmp between open and commit/abort */
	int dirfd;		/* the folder of the file (valid when own_dir) */
	int own_dir;		/* dirfd is ours to close; 0 in a zeroed struct */
	char path[4096];	/* final name, as messages show it */
	char name[256];		/* its last component, relative to dirfd */
	char tmp[300];		/* temporary name relative to dirfd; "" when there is none */
} eha_outfile;

/*
** Confine outputs below dir (see above); dir itself is opened following
** links (the user named it).  Calling it again with the same dir does
** nothing; another dir replaces the first.  NULL lifts the confinement
** (--trust).  0, or -1 with a message.
*/
int eha_outfile_confine(const char *dir, eha_err *err);
/* the confinement folder, or NULL */
const char *eha_outfile_root(void);
/* a name for messages: the text of s with control characters as \n, \x01;
   NUL-terminated in out[n] (cut with "...") */
void eha_outfile_show(const char *s, size_t len, char *out, size_t n);
/*
** Create the temporary file (exclusively, never through a link) and open it
** for writing.  A path with a control character (newline, tab, ESC...) is
** refused, as is a folder component that is a link (when confined).
*/
int eha_outfile_open(eha_outfile *o, const char *path, eha_err *err);
/* Check every write, fsync, close, rename tmp over path.  On error tmp is removed. */
int eha_outfile_commit(eha_outfile *o, eha_err *err);
/* Close and remove the temporary file; safe twice, after commit, or on a
** zeroed struct. */
void eha_outfile_abort(eha_outfile *o);
/* mkdir -p: create dir and its missing parents (mode 0777 & ~umask). */
int eha_mkdir_p(const char *dir, eha_err *err);

#endif
