/* A minimal table-driven test harness: CHECK counts, the summary line is the
 * plain "N passed, N failed" that CI reads. */
#ifndef VR_TEST_CHECK_H
#define VR_TEST_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_passed, check_failed;

#define CHECK(cond, ...)                                                                                               \
	do {                                                                                                           \
		if (cond) {                                                                                            \
			check_passed++;                                                                                \
		} else {                                                                                               \
			check_failed++;                                                                                \
			fprintf(stderr, "%s:%d: FAIL: ", __FILE__, __LINE__);                                          \
			fprintf(stderr, __VA_ARGS__);                                                                  \
			fputc('\n', stderr);                                                                           \
		}                                                                                                      \
	} while (0)

/* |a - b| <= rel * max(|a|, |b|) + abs_tol */
#define CHECK_CLOSE(a, b, rel, abs_tol, what)                                                                          \
	do {                                                                                                           \
		double a_ = (a), b_ = (b);                                                                             \
		CHECK(fabs(a_ - b_) <= (rel)*fmax(fabs(a_), fabs(b_)) + (abs_tol), "%s: %.17g vs %.17g (rel %.3g)",    \
		      what, a_, b_, fabs(a_ - b_) / fmax(fmax(fabs(a_), fabs(b_)), 1e-300));                           \
	} while (0)

static int check_summary(const char *suite)
{
	printf("%s: %d passed, %d failed\n", suite, check_passed, check_failed);
	return check_failed ? 1 : 0;
}

#endif
