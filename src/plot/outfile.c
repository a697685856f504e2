/*
** outfile.c -- write-to-temporary-then-rename.  rename(2) within one
** directory is atomic on POSIX file systems, which is why the temporary
** lives next to the final name and not in /tmp; both are named relative to
** one open folder descriptor (renameat), so the two names cannot end up in
** different places.
*/
#include "plot/outfile.h"
#include "plot/tmpreg.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* the confinement folder: its descriptor and the text it was named by */
static int root_fd = -1;
static char root_path[4096];

void eha_outfile_show(const char *s, size_t len, char *out, size_t n)
{
	size_t i, j = 0;

	if (n == 0)
		return;
	for (i = 0; i < len && j + 8 < n; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c == '\n')
			j += (size_t)snprintf(out + j, n - j, "\\n");
		else if (c < 0x20 || c == 0x7f)
			j += (size_t)snprintf(out + j, n - j, "\\x%02x", c);
		else
			out[j++] = (char)c;
	}
	if (i < len && j + 4 <= n)
		memcpy(out + j, "...", 4);
	else
		out[j] = '\0';		/* j < n - 4: the loop keeps 8 bytes free */
}

/* the text without trailing slashes ("out/" and "out" are one folder) */
static size_t trimmed_len(const char *s)
{
	size_t n = strlen(s);
	while (n > 1 && s[n - 1] == '/')
		n--;
	return n;
}

int eha_outfile_confine(const char *dir, eha_err *err)
{
	size_t n;
	int fd;

	if (dir == NULL) {
		if (root_fd >= 0)
			close(root_fd);
		root_fd = -1;
		root_path[0] = '\0';
		return 0;
	}
	if (dir[0] == '\0')
		dir = ".";
	n = trimmed_len(dir);
	if (n >= sizeof root_path)
		return eha_err_set(err, "output folder '%.200s...': path too long", dir);
	if (root_fd >= 0 && strlen(root_path) == n && memcmp(root_path, dir, n) == 0)
		return 0;
	memcpy(root_path, dir, n);
	root_path[n] = '\0';
	fd = open(root_path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (fd < 0) {
		int e = errno;
		root_path[0] = '\0';
		return eha_err_set(err, "cannot open the output folder '%s': %s", dir, strerror(e));
	}
	if (root_fd >= 0)
		close(root_fd);
	root_fd = fd;
	return 0;
}

const char *eha_outfile_root(void)
{
	return root_fd >= 0 ? root_path : NULL;
}

/* the part of path below the confinement folder, or NULL when it is not below it */
static const char *below_root(const char *path)
{
	size_t n;

	if (root_fd < 0)
		return NULL;
	n = strlen(root_path);
	if (strncmp(path, root_path, n) != 0)
		return NULL;
	if (n == 1 && root_path[0] == '/')
		return path + 1;
	return path[n] == '/' ? path + n + 1 : NULL;
}

/*
** The folder of the file, walked from the confinement folder: each
** component opened with O_NOFOLLOW | O_DIRECTORY, created when missing.  On
** success *dirfd is a new descriptor and *last points at the file's own
** name inside rel.  A refused component is named in the message.
*/
static int walk_below(const char *path, const char *rel, int *dirfd, const char **last, eha_err *err)
{
	int cur = dup(root_fd);
	const char *s = rel;

	if (cur < 0)
		return eha_err_set(err, "cannot write '%s': %s", path, strerror(errno));
	for (;;) {
		const char *e = strchr(s, '/');
		char comp[256];
		size_t n;
		int next;

		if (e == NULL)
			break;			/* s is the file's own name */
		n = (size_t)(e - s);
		if (n == 0 || (n == 1 && s[0] == '.')) {
			s = e + 1;		/* "a//b", "a/./b" */
			continue;
		}
		if (n >= sizeof comp) {
			close(cur);
			return eha_err_set(err, "cannot write '%s': a folder name is longer than %zu bytes",
				path, sizeof comp - 1);
		}
		memcpy(comp, s, n);
		comp[n] = '\0';
		if (strcmp(comp, "..") == 0) {
			close(cur);
			return eha_err_set(err, "cannot write '%s': '..' would leave the output folder '%s'",
				path, root_path);
		}
		next = openat(cur, comp, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
		if (next < 0 && errno == ENOENT) {
			if (mkdirat(cur, comp, 0777) != 0 && errno != EEXIST) {
				int ee = errno;
				close(cur);
				return eha_err_set(err, "cannot create folder '%.*s' for '%s': %s",
					(int)(e - path), path, path, strerror(ee));
			}
			next = openat(cur, comp, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
		}
		if (next < 0) {
			int ee = errno;
			struct stat st;
			int isl = fstatat(cur, comp, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
			int notdir = !isl && fstatat(cur, comp, &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISDIR(st.st_mode);
			close(cur);
			if (isl)
				return eha_err_set(err, "cannot write '%s': '%s' is a symbolic link; files under "
					"the output folder are written only through real folders, so that a link "
					"cannot send them elsewhere (use a folder, or run with --trust)", path, comp);
			if (notdir)
				return eha_err_set(err, "cannot write '%s': '%s' is not a folder", path, comp);
			return eha_err_set(err, "cannot write '%s': folder '%s': %s", path, comp, strerror(ee));
		}
		close(cur);
		cur = next;
		s = e + 1;
	}
	*dirfd = cur;
	*last = s;
	return 0;
}

/* the folder of a path that is not confined: opened by name, links followed */
static int open_parent(const char *path, int *dirfd, const char **last, eha_err *err)
{
	const char *slash = strrchr(path, '/');
	char dir[4096];
	int fd;

	if (slash == NULL) {
		*last = path;
		fd = open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	} else {
		size_t n = slash == path ? 1 : (size_t)(slash - path);
		memcpy(dir, path, n);
		dir[n] = '\0';
		*last = slash + 1;
		fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	}
	if (fd < 0)
		return eha_err_set(err, "cannot write '%s': %s", path, strerror(errno));
	*dirfd = fd;
	return 0;
}

/*
** The temporary is created with O_EXCL | O_NOFOLLOW: a name left by a
** crashed run or made by someone else is never opened, let alone truncated,
** and a link of that name is not followed.  pid + counter keep concurrent
** writers (processes, or several files in one run) apart; a few retries
** cover a stale leftover with our own pid.
*/
int eha_outfile_open(eha_outfile *o, const char *path, eha_err *err)
{
	static unsigned long counter;
	const char *rel, *last = NULL;
	char shown[300];
	size_t i, len;
	int fd = -1, tries;

	memset(o, 0, sizeof *o);
	o->dirfd = -1;
	if (path == NULL || path[0] == '\0')
		return eha_err_set(err, "output file: empty path");
	len = strlen(path);
	for (i = 0; i < len; i++)
		if ((unsigned char)path[i] < 0x20 || path[i] == 0x7f) {
			eha_outfile_show(path, len, shown, sizeof shown);
			return eha_err_set(err, "output file '%s': the name contains a control character "
				"(0x%02x at byte %zu); newlines, tabs and other control characters are not "
				"allowed in file names", shown, (unsigned char)path[i], i + 1);
		}
	if (len >= sizeof o->path)
		return eha_err_set(err, "output file '%.200s...': path too long", path);
	memcpy(o->path, path, len + 1);
	rel = below_root(path);
	if ((rel != NULL ? walk_below(path, rel, &o->dirfd, &last, err)
	                 : open_parent(path, &o->dirfd, &last, err)) != 0) {
		o->dirfd = -1;
		return -1;
	}
	o->own_dir = 1;
	if (last[0] == '\0' || strcmp(last, ".") == 0 || strcmp(last, "..") == 0) {
		eha_outfile_abort(o);
		return eha_err_set(err, "output file '%s': the path names a folder, not a file", path);
	}
	if (strlen(last) >= sizeof o->name) {
		eha_outfile_abort(o);
		return eha_err_set(err, "output file '%.200s...': the file name is longer than %zu bytes",
			path, sizeof o->name - 1);
	}
	strcpy(o->name, last);
	for (tries = 0; tries < 100 && fd < 0; tries++) {
		/* the name cut so that the temporary stays within NAME_MAX */
		snprintf(o->tmp, sizeof o->tmp, "%.200s.tmp.%ld.%lu", o->name, (long)getpid(), counter++);
		fd = openat(o->dirfd, o->tmp, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);	/* RDWR: a plot is read back (gp_verify) */
		if (fd < 0 && errno != EEXIST)
			break;
	}
	if (fd < 0) {
		int e = errno;
		o->tmp[0] = '\0';
		eha_outfile_abort(o);
		return eha_err_set(err, "cannot write '%s': %s", path, strerror(e));
	}
	/* an abrupt stop (a second Ctrl-C, the watchdog) removes it too */
	eha_tmpreg_add(o, o->dirfd, o->tmp);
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
	if (what == NULL && renameat(o->dirfd, o->tmp, o->dirfd, o->name) != 0) {
		what = "rename";
		e = errno;
	}
	if (what != NULL) {
		eha_outfile_abort(o);
		return eha_err_set(err, "cannot write '%s' (%s): %s", o->path, what,
			e ? strerror(e) : "I/O error");
	}
	eha_tmpreg_remove(o);		/* renamed: nothing to remove any more */
	o->tmp[0] = '\0';
	eha_outfile_abort(o);		/* closes the folder */
	return 0;
}

void eha_outfile_abort(eha_outfile *o)
{
	if (o->fp != NULL)
		fclose(o->fp);
	o->fp = NULL;
	if (o->tmp[0] != '\0' && o->own_dir) {
		eha_tmpreg_remove(o);
		unlinkat(o->dirfd, o->tmp, 0);
	}
	o->tmp[0] = '\0';
	if (o->own_dir)
		close(o->dirfd);
	o->own_dir = 0;
	o->dirfd = -1;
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
