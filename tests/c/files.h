/*
** files.h -- file helpers the C tests share (header only, like tap.h).
*/
#ifndef EHA_TEST_FILES_H
#define EHA_TEST_FILES_H

#include <dirent.h>
#include <stdio.h>
#include <string.h>

/* the number of temporary files (".tmp." in the name) left in folder d, -1 if unreadable */
static inline int count_tmp(const char *d)
{
	DIR *dp = opendir(d);
	struct dirent *de;
	int n = 0;
	if (dp == NULL)
		return -1;
	while ((de = readdir(dp)) != NULL)
		n += strstr(de->d_name, ".tmp.") != NULL;
	closedir(dp);
	return n;
}

/* whole file into a static buffer ("" if unreadable); *len (may be NULL) its size */
static inline const char *slurp(const char *path, size_t *len)
{
	static char buf[1 << 20];
	size_t n = 0;
	FILE *f = fopen(path, "rb");
	if (f != NULL) {
		n = fread(buf, 1, sizeof buf - 1, f);
		fclose(f);
	}
	buf[n] = '\0';
	if (len)
		*len = n;
	return buf;
}

#endif
