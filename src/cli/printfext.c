/* printfext — what this program changes in glibc's printf for its libraries.
 *
 * libquadmath (loaded with libgfortran under Debian's LAPACK) registers a
 * 'Q' modifier and handlers for %f, %e, %g and %a from its constructor, so
 * that printf can print __float128.  Once anything is registered, glibc
 * sends every printf of the process down its slow positional path and
 * through those handlers: Cairo prints each coordinate of a PDF or SVG with
 * snprintf("%f"), and the slow path alone was 6 % of the paper case's
 * instructions (callgrind, 1.317 G -> 1.237 G).  Nothing here prints a
 * __float128, and quadmath_snprintf, which libgfortran uses, needs no
 * registration.
 *
 * These definitions, in the executable, come first in the dynamic linker's
 * search order, so libquadmath's calls land here; register_printf_type
 * failing makes it stop before it registers anything else.  Only main.c's
 * executable links this file: the libraries and their tests see glibc's.
 * tests/run-world.sh checks the binding.
 *
 * The same precedence gives Cairo a faster "%f".  Cairo writes every PDF
 * and SVG coordinate and glyph outline point with snprintf "%f", "%.18f"
 * or "%.*f" (_cairo_dtostr), about 2300 instructions each through glibc's
 * multi-precision printf: over half of the SVG figures' instructions and a
 * seventh of a -f pdf run's.  __snprintf_chk, what a fortified library
 * calls, takes those formats of a double below 2^53 in the C locale's
 * decimal point to vr_format_fixed, which writes the same bytes
 * (tests/test-export.c compares them on a million doubles), and everything
 * else to glibc.  tests/run-world.sh checks Cairo's binding.
 */
#include <errno.h>
#include <locale.h>
#include <printf.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "format.h"

int __snprintf_chk(char *s, size_t maxlen, int flag, size_t slen, const char *fmt, ...);
int __vsnprintf_chk(char *s, size_t maxlen, int flag, size_t slen, const char *fmt, va_list ap);

/* The precision of "%f", "%.*f" (-2: from the arguments) or "%.NNf", or -1. */
static int fixed_format(const char *fmt)
{
	if (fmt[0] != '%')
		return -1;
	if (!strcmp(fmt + 1, "f"))
		return 6;
	if (fmt[1] != '.')
		return -1;
	if (!strcmp(fmt + 2, "*f"))
		return -2;
	int p = 0, i = 2;
	for (; fmt[i] >= '0' && fmt[i] <= '9' && i < 4; i++)
		p = p * 10 + (fmt[i] - '0');
	return i > 2 && !strcmp(fmt + i, "f") ? p : -1;
}

int __snprintf_chk(char *s, size_t maxlen, int flag, size_t slen, const char *fmt, ...)
{
	va_list ap, again;
	va_start(ap, fmt);
	va_copy(again, ap);
	int prec = slen >= maxlen && maxlen >= 48 ? fixed_format(fmt) : -1, n = -1;
	if (prec != -1) {
		if (prec == -2)
			prec = va_arg(ap, int);
		double d = va_arg(ap, double);
		const char *point = localeconv()->decimal_point; /* glibc's follows LC_NUMERIC */
		size_t len = point[0] == '.' && !point[1] ? vr_format_fixed(s, d, prec) : 0;
		n = len ? (int)len : -1;
	}
	if (n < 0)
		n = __vsnprintf_chk(s, maxlen, flag, slen, fmt, again);
	va_end(again);
	va_end(ap);
	return n;
}

int register_printf_type(printf_va_arg_function *fct)
{
	(void)fct;
	errno = ENOSYS;
	return -1;
}

int register_printf_modifier(const wchar_t *str)
{
	(void)str;
	errno = ENOSYS;
	return -1;
}

int register_printf_specifier(int spec, printf_function converter, printf_arginfo_size_function arginfo)
{
	(void)spec;
	(void)converter;
	(void)arginfo;
	errno = ENOSYS;
	return -1;
}

int register_printf_function(int spec, printf_function converter, printf_arginfo_function arginfo)
{
	(void)spec;
	(void)converter;
	(void)arginfo;
	errno = ENOSYS;
	return -1;
}
