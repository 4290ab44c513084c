/* mtx — Matrix Market files: the text of one file into a dense matrix.
 * See mtx.h.  The caller opens and reads the file (its errors belong to the
 * case file's key); errors in the text point at the .mtx itself. */
#include "mtx.h"
#include "schema.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"

/* Reads the next line of a Matrix Market text (without the newline); false at the end. */
static bool next_line(const char *buf, size_t len, size_t *pos, const char **line, size_t *llen)
{
	if (*pos >= len)
		return false;
	const char *p = buf + *pos, *e = memchr(p, '\n', len - *pos);
	*llen = e ? (size_t)(e - p) : len - *pos;
	*line = p;
	*pos += *llen + (e ? 1 : 0);
	if (*llen && p[*llen - 1] == '\r')
		--*llen;
	return true;
}

enum vr_status vr_mtx_parse(const char *path, const char *buf, size_t len, const char *what, double scale, size_t *np,
			    double **out, struct vr_diag *d)
{
	size_t pos = 0, lineno = 0, llen;
	enum vr_status s;
	const char *line;
	char fmt[16] = "", field[16] = "", sym[24] = "";
	bool coordinate = false, symmetric = false;
	size_t rows = 0, cols = 0, nnz = 0, got = 0;
	double *A = NULL;
#define MTX_FAIL(col, ...)                                                                                             \
	do {                                                                                                           \
		s = vr_fail(d, VR_E_DATA, path, lineno, (col), __VA_ARGS__);                                           \
		goto done;                                                                                             \
	} while (0)
	if (!next_line(buf, len, &pos, &line, &llen) ||
	    (++lineno, sscanf(line, "%%%%MatrixMarket matrix %15s %15s %23s", fmt, field, sym) != 3))
		MTX_FAIL(1, "not a Matrix Market header (expected %%%%MatrixMarket matrix coordinate|array real "
			    "general|symmetric)");
	coordinate = !strcmp(fmt, "coordinate");
	if (!coordinate && strcmp(fmt, "array"))
		MTX_FAIL(23, "format '%s' (expected coordinate or array)", fmt);
	if (strcmp(field, "real") && strcmp(field, "integer") && strcmp(field, "double"))
		MTX_FAIL(1, "field '%s' (expected real or integer: complex and pattern matrices have no meaning here)",
			 field);
	symmetric = !strcmp(sym, "symmetric");
	if (!symmetric && strcmp(sym, "general"))
		MTX_FAIL(1, "symmetry '%s' (expected general or symmetric)", sym);
	/* the size line after the comments */
	line = NULL;
	while (next_line(buf, len, &pos, &line, &llen)) {
		lineno++;
		if (llen && line[0] != '%')
			break;
		line = NULL;
	}
	if (!line)
		MTX_FAIL(1, "no size line (expected rows, columns%s)", coordinate ? " and entries" : "");
	char tmp[128];
	snprintf(tmp, sizeof tmp, "%.*s", (int)(llen < 127 ? llen : 127), line);
	int k = coordinate ? sscanf(tmp, "%zu %zu %zu", &rows, &cols, &nnz) : sscanf(tmp, "%zu %zu", &rows, &cols);
	if (k != (coordinate ? 3 : 2) || rows == 0 || rows != cols)
		MTX_FAIL(1, "size line '%s' (expected a square matrix: n n%s)", tmp, coordinate ? " entries" : "");
	if (rows > VR_MAX_DOF)
		MTX_FAIL(1, "%zu rows, above the limit of %d degrees of freedom (expected a smaller model)", rows,
			 VR_MAX_DOF);
	if (*np == 0)
		*np = rows;
	if (rows != *np)
		MTX_FAIL(1, "%s is %zu x %zu (expected %zu x %zu, the size of stiffness)", what, rows, rows, *np, *np);
	if (coordinate && nnz > rows * rows)
		MTX_FAIL(1, "%zu entries in a %zu x %zu matrix (expected at most %zu)", nnz, rows, rows, rows * rows);
	size_t n = rows, want = coordinate ? nnz : (symmetric ? n * (n + 1) / 2 : n * n);
	if (!(A = calloc(n * n, sizeof *A)))
		MTX_FAIL(1, "out of memory for a %zu x %zu matrix", n, n);
	size_t ai = 0, aj = 0; /* array format: column-major, lower triangle when symmetric */
	while (got < want && next_line(buf, len, &pos, &line, &llen)) {
		lineno++;
		if (!llen || line[0] == '%')
			continue;
		snprintf(tmp, sizeof tmp, "%.*s", (int)(llen < 127 ? llen : 127), line);
		char *p = tmp, *e;
		size_t i = ai, j = aj;
		if (coordinate) {
			unsigned long long ii = strtoull(p, &e, 10), jj = e > p ? strtoull(e, &p, 10) : 0;
			if (e == tmp || ii < 1 || ii > n || jj < 1 || jj > n)
				MTX_FAIL(1, "entry '%s' (expected row and column from 1 to %zu, then a value)", tmp, n);
			i = (size_t)ii - 1;
			j = (size_t)jj - 1;
			if (symmetric && j > i)
				MTX_FAIL(1,
					 "entry (%zu,%zu) above the diagonal of a symmetric file (expected the lower "
					 "triangle)",
					 i + 1, j + 1);
		}
		while (*p == ' ' || *p == '\t')
			p++;
		char *endv = p + strcspn(p, " \t");
		char save = *endv;
		*endv = 0;
		double val;
		const char *why;
		if (!vr_schema_parse_number(p, &val, &why))
			MTX_FAIL((size_t)(p - tmp) + 1, "value '%s': %s (expected a finite decimal number)", p, why);
		*endv = save;
		A[i * n + j] = val * scale;
		if (symmetric)
			A[j * n + i] = val * scale;
		if (!isfinite(A[i * n + j]))
			MTX_FAIL(1, "value overflows after scaling (expected a finite product)");
		got++;
		if (!coordinate) { /* next position, column by column */
			if (++ai == n) {
				aj++;
				ai = symmetric ? aj : 0;
			}
		}
	}
	if (got < want)
		MTX_FAIL(1, "%zu of %zu entries (expected the file to hold them all)", got, want);
	*out = A;
	A = NULL;
	s = VR_OK;
done:
#undef MTX_FAIL
	free(A);
	return s;
}
