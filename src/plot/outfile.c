/*
** outfile.c -- write-to-temporary-then-rename.  rename(2) within one
** directory is atomic on POSIX file systems, which is why the temporary
** lives next to the final name and not in /tmp.
*/
#include "plot/outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/*
** The temporary is created with O_EXCL: a name left by a crashed run or made
** by someone else is never opened, let alone truncated.  pid + counter keep
** concurrent writers (processes, or several files in one run) apart; a few
** retries cover a stale leftover with our own pid.
*/
int eha_outfile_open(eha_outfile *o, const char *path, eha_err *err)
{
	static unsigned long counter;
	int fd = -1, tries;

	o->fp = NULL;
	o->path[0] = o->tmp[0] = '\0';
	if (path == NULL || path[0] == '\0')
		return eha_err_set(err, "output file: empty path");
	if (strlen(path) >= sizeof o->path)
		return eha_err_set(err, "output file '%.200s...': path too long", path);
	strcpy(o->path, path);
	for (tries = 0; tries < 100 && fd < 0; tries++) {
		snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld.%lu", path, (long)getpid(), counter++);
		fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
		if (fd < 0 && errno != EEXIST)
			break;
	}
	if (fd < 0) {
		int e = errno;
		o->tmp[0] = '\0';
		return eha_err_set(err, "cannot write '%s': %s", path, strerror(e));
	}
	o->fp = fdopen(fd, "w");
	if (o->fp == NULL) {
		int e = errno;
		close(fd);
		eha_outfile_abort(o);
		return eha_err_set(err, "cannot write '%s': %s", path, strerror(e));
	}
	return 0;
}

/*
** A full disk shows up at fflush or fclose, not at fprintf, so both are
** checked; fsync makes the data durable before the name points at it.
*/
int eha_outfile_commit(eha_outfile *o, eha_err *err)
{
	const char *what = NULL;
	int e = 0;

	if (o->fp == NULL)
		return eha_err_set(err, "output file '%s': not open", o->path);
	if (fflush(o->fp) != 0 || ferror(o->fp)) {
		what = "write";
		e = errno;
	} else if (fsync(fileno(o->fp)) != 0 && errno != EINVAL) {
		what = "fsync";
		e = errno;
	}
	if (fclose(o->fp) != 0 && what == NULL) {
		what = "close";
		e = errno;
	}
	o->fp = NULL;
	if (what == NULL && rename(o->tmp, o->path) != 0) {
		what = "rename";
		e = errno;
	}
	if (what != NULL) {
		eha_outfile_abort(o);
		return eha_err_set(err, "cannot write '%s' (%s): %s", o->path, what,
			e ? strerror(e) : "I/O error");
	}
	o->tmp[0] = '\0';
	return 0;
}

void eha_outfile_abort(eha_outfile *o)
{
	if (o->fp != NULL)
		fclose(o->fp);
	o->fp = NULL;
	if (o->tmp[0] != '\0')
		unlink(o->tmp);
	o->tmp[0] = '\0';
}

/*
** Walk the path one component at a time; a component that already exists
** is fine only if it is a directory, so "out/report.csv/x" fails clearly.
*/
int eha_mkdir_p(const char *dir, eha_err *err)
{
	char buf[4096];
	size_t len, i;
	struct stat st;

	if (dir == NULL || dir[0] == '\0')
		return eha_err_set(err, "mkdir: empty path");
	len = strlen(dir);
	if (len >= sizeof buf)
		return eha_err_set(err, "mkdir '%.200s...': path too long", dir);
	memcpy(buf, dir, len + 1);
	for (i = 1; i <= len; i++) {
		if (buf[i] != '/' && buf[i] != '\0')
			continue;
		if (buf[i - 1] == '/')
			continue;	/* "a//b" */
		buf[i] = '\0';
		if (mkdir(buf, 0777) != 0) {
			int e = errno;	/* EEXIST, or EROFS/EACCES on an existing one */
			if (stat(buf, &st) != 0)
				return eha_err_set(err, "cannot create folder '%s': %s", buf, strerror(e));
			if (!S_ISDIR(st.st_mode))
				return eha_err_set(err, "cannot create folder '%s': '%s' is not a folder",
					dir, buf);
		}
		buf[i] = dir[i];
	}
	return 0;
}
