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

/* A coordinate entry's row and column, 0-based into *i, *j; false with
 * the error in d (and *s) otherwise. */
static bool entry_position(const char *text, size_t n, bool symmetric, size_t *i, size_t *j, enum vr_status *s,
			   const char *path, size_t lineno, struct vr_diag *d)
{
	char *e, *p;
	unsigned long long ii = strtoull(text, &e, 10), jj = e > text ? strtoull(e, &p, 10) : 0;
	if (e == text || ii < 1 || ii > n || jj < 1 || jj > n) {
		*s = vr_fail(d, VR_E_DATA, path, lineno, 1,
			     "entry '%.60s' (expected row and column from 1 to %zu, then a value)", text, n);
		return false;
	}
	*i = (size_t)ii - 1;
	*j = (size_t)jj - 1;
	if (symmetric && *j > *i) {
		*s = vr_fail(d, VR_E_DATA, path, lineno, 1,
			     "entry (%zu,%zu) above the diagonal of a symmetric file (expected the lower triangle)",
			     *i + 1, *j + 1);
		return false;
	}
	return true;
}

/* The value of an entry line (after its row and column in a coordinate
 * file): one number and nothing after it; a whole number in an integer
 * file.  *at is its column. */
static bool entry_value(char *text, bool coordinate, bool integer, double *val, size_t *at, enum vr_status *s,
			const char *path, size_t lineno, struct vr_diag *d)
{
	char *p = text;
	for (int skip = coordinate ? 2 : 0; skip > 0; skip--) { /* past the row and the column */
		p += strspn(p, " \t");
		p += strcspn(p, " \t");
	}
	p += strspn(p, " \t");
	char *endv = p + strcspn(p, " \t"), *rest = endv + strspn(endv, " \t");
	*at = (size_t)(p - text) + 1;
	const char *why = NULL;
	if (*rest) {
		*s = vr_fail(d, VR_E_DATA, path, lineno, (size_t)(rest - text) + 1,
			     "'%.40s' after the value (expected one value per entry line)", rest);
		return false;
	}
	*endv = 0;
	if (!vr_schema_parse_number(p, val, &why)) {
		*s = vr_fail(d, VR_E_DATA, path, lineno, *at, "value '%.60s': %s (expected a finite decimal number)", p,
			     why);
		return false;
	}
	if (integer && (strspn(p + (*p == '-' || *p == '+'), "0123456789") != strlen(p + (*p == '-' || *p == '+')))) {
		*s = vr_fail(d, VR_E_DATA, path, lineno, *at,
			     "value '%.60s' in an integer file (expected a whole number, or a real file)", p);
		return false;
	}
	return true;
}

/* A Matrix Market file's header and size line. */
struct mtx_head {
	bool coordinate, symmetric, integer;
	size_t rows, nnz;
};

/* The banner and the size line after the comments into *h, *pos and
 * *lineno past them; a located error otherwise. */
static enum vr_status parse_head(const char *path, const char *buf, size_t len, size_t *pos, size_t *lineno,
				 struct mtx_head *h, struct vr_diag *d)
{
	const char *line;
	size_t llen, rows = 0, cols = 0, nnz = 0;
	char fmt[16] = "", field[16] = "", sym[24] = "";
#define HEAD_FAIL(col, ...) return vr_fail(d, VR_E_DATA, path, *lineno, (col), __VA_ARGS__)
	if (!next_line(buf, len, pos, &line, &llen) ||
	    (++*lineno, sscanf(line, "%%%%MatrixMarket matrix %15s %15s %23s", fmt, field, sym) != 3))
		HEAD_FAIL(1, "not a Matrix Market header (expected %%%%MatrixMarket matrix coordinate|array real "
			     "general|symmetric)");
	bool coordinate = !strcmp(fmt, "coordinate");
	if (!coordinate && strcmp(fmt, "array"))
		HEAD_FAIL(23, "format '%s' (expected coordinate or array)", fmt);
	if (strcmp(field, "real") && strcmp(field, "integer") && strcmp(field, "double"))
		HEAD_FAIL(1, "field '%s' (expected real or integer: complex and pattern matrices have no meaning here)",
			  field);
	bool symmetric = !strcmp(sym, "symmetric");
	if (!symmetric && strcmp(sym, "general"))
		HEAD_FAIL(1, "symmetry '%s' (expected general or symmetric)", sym);
	/* the size line after the comments */
	line = NULL;
	while (next_line(buf, len, pos, &line, &llen)) {
		(*lineno)++;
		if (llen && line[0] != '%')
			break;
		line = NULL;
	}
	if (!line)
		HEAD_FAIL(1, "no size line (expected rows, columns%s)", coordinate ? " and entries" : "");
	char tmp[128];
	snprintf(tmp, sizeof tmp, "%.*s", (int)(llen < 127 ? llen : 127), line);
	int k = coordinate ? sscanf(tmp, "%zu %zu %zu", &rows, &cols, &nnz) : sscanf(tmp, "%zu %zu", &rows, &cols);
	if (k != (coordinate ? 3 : 2) || rows == 0 || rows != cols)
		HEAD_FAIL(1, "size line '%s' (expected a square matrix: n n%s)", tmp, coordinate ? " entries" : "");
	if (rows > VR_MAX_DOF)
		HEAD_FAIL(1, "%zu rows, above the limit of %d degrees of freedom (expected a smaller model)", rows,
			  VR_MAX_DOF);
	*h = (struct mtx_head){.coordinate = coordinate,
			       .symmetric = symmetric,
			       .integer = !strcmp(field, "integer"),
			       .rows = rows,
			       .nnz = nnz};
	return VR_OK;
#undef HEAD_FAIL
}

/* An entry's scaled value v, summed into a (duplicates add up): finite
 * and physical, or a located error. */
static enum vr_status check_value(double a, double v, const char *path, size_t lineno, size_t at, struct vr_diag *d)
{
	if (!isfinite(a))
		return vr_fail(d, VR_E_DATA, path, lineno, at,
			       "value overflows after scaling (expected a finite product)");
	if (v != 0 && (fabs(v) < VR_PHYSICAL_MIN || fabs(v) > VR_PHYSICAL_MAX))
		return vr_fail(d, VR_E_DATA, path, lineno, at,
			       "value %.3g in SI after scaling, outside 1e-30 to 1e30 (expected a physical value)", v);
	return VR_OK;
}

static void warn_duplicates(const char *path, size_t dup, size_t dup_line, struct vr_diag *d)
{
	if (dup)
		vr_warn(d, path, dup_line, 1,
			"%zu duplicate entr%s summed, the first repeat here (as the Matrix Market readers of SciPy and "
			"MATLAB do)",
			dup, dup == 1 ? "y" : "ies");
}

enum vr_status vr_mtx_parse(const char *path, const char *buf, size_t len, const char *what, double scale, size_t *np,
			    double **out, struct vr_diag *d)
{
	size_t pos = 0, lineno = 0, llen;
	enum vr_status s;
	const char *line;
	size_t got = 0;
	double *A = NULL;
	unsigned char *seen = NULL; /* coordinate: entries given, for duplicates */
	char *text = NULL;	    /* the current line, whole */
#define MTX_FAIL(col, ...)                                                                                             \
	do {                                                                                                           \
		s = vr_fail(d, VR_E_DATA, path, lineno, (col), __VA_ARGS__);                                           \
		goto done;                                                                                             \
	} while (0)
	struct mtx_head h = {0};
	if ((s = parse_head(path, buf, len, &pos, &lineno, &h, d)))
		goto done;
	bool coordinate = h.coordinate, symmetric = h.symmetric;
	size_t rows = h.rows, nnz = h.nnz;
	if (*np == 0)
		*np = rows;
	if (rows != *np)
		MTX_FAIL(1, "%s is %zu x %zu (expected %zu x %zu, the size of stiffness)", what, rows, rows, *np, *np);
	if (coordinate && nnz > rows * rows)
		MTX_FAIL(1, "%zu entries in a %zu x %zu matrix (expected at most %zu)", nnz, rows, rows, rows * rows);
	size_t n = rows, want = coordinate ? nnz : (symmetric ? n * (n + 1) / 2 : n * n);
	if (!(A = calloc(n * n, sizeof *A)))
		MTX_FAIL(1, "out of memory for a %zu x %zu matrix", n, n);
	size_t ai = 0, aj = 0, dup = 0, dup_line = 0; /* array format: column-major, lower triangle when symmetric */
	bool integer = h.integer;
	if (coordinate && !(seen = calloc(n * n, 1)))
		MTX_FAIL(1, "out of memory for a %zu x %zu matrix", n, n);
	while (next_line(buf, len, &pos, &line, &llen)) {
		lineno++;
		if (!llen || line[0] == '%')
			continue;
		if (got == want) /* the size line's count is the file's: more is an error, not ignored */
			MTX_FAIL(1, "more entries than the %zu the size line gives (expected exactly %zu)", want, want);
		free(text);
		if (!(text = malloc(llen + 1)))
			MTX_FAIL(1, "out of memory for a line of %zu bytes", llen);
		memcpy(text, line, llen); /* the whole line: a long value is read whole */
		text[llen] = 0;
		size_t i = ai, j = aj;
		if (coordinate && !entry_position(text, n, symmetric, &i, &j, &s, path, lineno, d))
			goto done;
		double val;
		size_t at;
		if (!entry_value(text, coordinate, integer, &val, &at, &s, path, lineno, d))
			goto done;
		if (coordinate && seen[i * n + j]) { /* COO exports repeat entries to be summed, as readers do */
			dup++;
			dup_line = dup_line ? dup_line : lineno;
		}
		if (coordinate)
			seen[i * n + j] = 1;
		A[i * n + j] += val * scale;
		if (symmetric && i != j)
			A[j * n + i] += val * scale;
		if ((s = check_value(A[i * n + j], val * scale, path, lineno, at, d)))
			goto done;
		got++;
		if (!coordinate && ++ai == n) { /* next position, column by column */
			aj++;
			ai = symmetric ? aj : 0;
		}
	}
	if (got < want)
		MTX_FAIL(1, "%zu of %zu entries (expected the file to hold them all)", got, want);
	warn_duplicates(path, dup, dup_line, d);
	*out = A;
	A = NULL;
	s = VR_OK;
done:
#undef MTX_FAIL
	free(A);
	free(seen);
	free(text);
	return s;
}
