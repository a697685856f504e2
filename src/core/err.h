/*
** err.h -- the error record every ehalab layer fills instead of printing
** or exiting.  A function that can fail takes an `eha_err *` (may be NULL),
** writes one human-readable message into it and returns a non-zero status.
** The message names what was wrong: the component, the parameter, the value
** and the accepted range, so that the Lua layer can pass it on unchanged.
*/
#ifndef EHA_ERR_H
#define EHA_ERR_H

#include <stdarg.h>

#define EHA_ERR_MSG 512

typedef struct eha_err {
	char msg[EHA_ERR_MSG];
} eha_err;

/* printf-style; a NULL err is allowed (the message is dropped). Returns -1. */
int eha_err_set(eha_err *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
int eha_err_vset(eha_err *err, const char *fmt, va_list ap);

#endif
