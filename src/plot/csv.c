/*
** csv.c -- CSV writer.  %.17g round-trips every double, so a CSV read back
** by Octave or SciPy reproduces the run bit for bit.
*/
#include "plot/csv.h"

#include <locale.h>
#include <math.h>
#include <string.h>

#include "plot/outfile.h"

static void csv_field(FILE *f, const char *s)
{
	if (strpbrk(s, ",\"\r\n") == NULL) {
		fputs(s, f);
		return;
	}
	putc('"', f);
	for (; *s; s++) {
		if (*s == '"')
			putc('"', f);
		putc(*s, f);
	}
	putc('"', f);
}

static void csv_number(FILE *f, double v)
{
	if (isnan(v))
		fputs("nan", f);	/* not "-nan": one spelling for readers */
	else
		fprintf(f, "%.17g", v);
}

/*
** Shared by both layouts: exactly one of data (row-major) and cols is set.
** Arguments are checked before the temporary file exists, so a bad call
** leaves nothing on disk.  Numbers are printed in the C locale: after the
** front end's setlocale(LC_ALL, "") a German LC_NUMERIC would write "0,5".
*/
static int csv_write(const char *path, int ncols, const char *const *names,
	const double *data, const double *const *cols, int nrows, eha_err *err)
{
	eha_outfile o;
	locale_t cloc, old;
	int r, c;

	if (ncols < 1 || nrows < 0)
		return eha_err_set(err, "CSV '%s': %d columns x %d rows (need >= 1 column, >= 0 rows)",
			path ? path : "", ncols, nrows);
	if (names == NULL || (nrows > 0 && data == NULL && cols == NULL))
		return eha_err_set(err, "CSV '%s': no column names or no data", path ? path : "");
	for (c = 0; c < ncols; c++)
		if (names[c] == NULL || (nrows > 0 && cols != NULL && cols[c] == NULL))
			return eha_err_set(err, "CSV '%s': column %d has no name or no data",
				path ? path : "", c + 1);
	cloc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
	if (cloc == (locale_t)0)
		return eha_err_set(err, "CSV '%s': cannot select the C locale", path ? path : "");
	if (eha_outfile_open(&o, path, err) != 0) {
		freelocale(cloc);
		return -1;
	}
	old = uselocale(cloc);
	for (c = 0; c < ncols; c++) {
		if (c > 0)
			putc(',', o.fp);
		csv_field(o.fp, names[c]);
	}
	putc('\n', o.fp);
	for (r = 0; r < nrows; r++) {
		for (c = 0; c < ncols; c++) {
			if (c > 0)
				putc(',', o.fp);
			csv_number(o.fp, cols ? cols[c][r] : data[(size_t)r * ncols + c]);
		}
		putc('\n', o.fp);
	}
	uselocale(old);
	freelocale(cloc);
	return eha_outfile_commit(&o, err);
}

int eha_csv_write(const char *path, int ncols, const char *const *names,
	const double *data, int nrows, eha_err *err)
{
	return csv_write(path, ncols, names, data, NULL, nrows, err);
}

int eha_csv_write_cols(const char *path, int ncols, const char *const *names,
	const double *const *cols, int nrows, eha_err *err)
{
	return csv_write(path, ncols, names, NULL, cols, nrows, err);
}

void eha_json_string(FILE *f, const char *s)
{
	if (s == NULL) {
		fputs("null", f);
		return;
	}
	putc('"', f);
	for (; *s; s++) {
		unsigned char ch = (unsigned char)*s;
		if (ch == '"' || ch == '\\')
			fprintf(f, "\\%c", ch);
		else if (ch < 0x20)
			fprintf(f, "\\u%04x", ch);
		else
			putc(ch, f);
	}
	putc('"', f);
}
