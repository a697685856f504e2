/*
** csv.h -- time series to CSV, and the one JSON helper the report writers
** share.  Files are written atomically (plot/outfile.h).
*/
#ifndef EHA_CSV_H
#define EHA_CSV_H

#include <stdio.h>

#include "core/err.h"

/*
** One header line of column names (e.g. "t [s]"), quoted per RFC 4180 when
** they hold a comma, quote or line break; then nrows lines of %.17g numbers
** ("nan" for NaN, "inf"/"-inf").  Lines end in "\n".  data is row-major:
** data[row * ncols + col].
*/
int eha_csv_write(const char *path, int ncols, const char *const *names,
	const double *data, int nrows, eha_err *err);
/* the same with one array per column: cols[col][row] */
int eha_csv_write_cols(const char *path, int ncols, const char *const *names,
	const double *const *cols, int nrows, eha_err *err);

/* s as a JSON string literal: quoted, \" \\ escaped, bytes < 0x20 as \u00XX;
** other bytes (UTF-8) pass through.  NULL is written as null.  Write errors
** stay in f's error flag (eha_outfile_commit reports them). */
void eha_json_string(FILE *f, const char *s);

#endif
