/*
** err.c -- filling an eha_err.  Always NUL-terminated, silently truncated:
** an error message must never itself become an error.
*/
#include "core/err.h"

#include <stdio.h>

int eha_err_vset(eha_err *err, const char *fmt, va_list ap)
{
	if (err != NULL)
		vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	return -1;
}

int eha_err_set(eha_err *err, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	eha_err_vset(err, fmt, ap);
	va_end(ap);
	return -1;
}
