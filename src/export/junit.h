/* junit — a case's reference values and numerical checks as one JUnit XML
 * <testsuite>, the shape GitLab, GitHub and Jenkins read (testsuites /
 * testsuite / testcase with failure, skipped or error).
 *
 * Each reference row is a test case (classname "reference"): a mismatch
 * fails with the comparison's note, a value that cannot be compared is
 * skipped, so failures and skipped equal reference_summary's mismatch and
 * not_comparable.  Each numerical check (classname "checks") fails above
 * round-off, as the report's checks table reads it.  A case that did not
 * run is one test case in error with its diagnostic.  main.c gathers the
 * suites of a batch into <testsuites>. */
#ifndef VR_JUNIT_H
#define VR_JUNIT_H

#include <stdio.h>

#include "diag.h"
#include "results.h"

/* The suite of a case that ran: r its results, seconds its wall time. */
void vr_junit_suite(FILE *f, const struct vr_results *r, double seconds);
/* The suite of a case that did not run: path as given, d its error. */
void vr_junit_error(FILE *f, const char *path, const struct vr_diag *d);
/* Text as an XML attribute value, quotes included: & < > " escaped,
 * controls and bytes that are not UTF-8 as U+FFFD. */
void vr_junit_attr(FILE *f, const char *s);

#endif
