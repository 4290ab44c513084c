/* cplx — C11 complex arithmetic as the solver writes it: <complex.h> and
 * CMPLX, which glibc hides from clang (a header only: nothing to link).
 */
#ifndef VR_CPLX_H
#define VR_CPLX_H

#include <complex.h>

#ifndef CMPLX
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#endif

#endif
