/* printfext — glibc's printf extensions, refused for this program.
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
 */
#include <errno.h>
#include <printf.h>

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
