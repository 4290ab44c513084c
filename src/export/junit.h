/* junit — a case's reference values and numerical checks as one JUnit XML
 * <testsuite>, the shape GitLab, GitHub and Jenkins read (testsuites /
 * testsuite / testcase with failure, skipped or error).
 *
 * Each reference row is a test case (classname "reference"): a mismatch
 * fails with the comparison's note, a value that cannot be compared is
 * skipped, so failures and skipped equal reference_summary's mismatch and
 * not_comparable.  Each numerical check (classname "checks") fails above
 * round-off, as the report's checks table reads it.  A case that did not
 * run is one test case in error with its diagnostic.  A batch's suites
 * are written one file a case into a private folder made beside the JUnit
 * file (mkdtemp: no name another process can plant), then gathered in
 * case order under <testsuites> into a temporary there and renamed over
 * the file: all or nothing, and never over one of the case files. */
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

struct vr_junit_batch {
	const char *file; /* the JUnit file asked for */
	char dir[4200];	  /* FILE.XXXXXX/: the private folder of the parts */
	size_t ncases;	  /* the parts it may hold, 0..ncases-1 */
	char tmp[4300];	  /* the JUnit file being put together in it, "" before */
};

/* Before the cases run: refuse a JUnit file that is one of the cases
 * (VR_E_USAGE), make the private folder (VR_E_CANTCREAT). */
enum vr_status vr_junit_begin(const char *file, char *const *cases, size_t ncases, struct vr_junit_batch *b,
			      struct vr_diag *d);
/* From a signal handler: the private folder and what is in it removed,
 * with async-signal-safe calls only. */
void vr_junit_on_signal(const struct vr_junit_batch *b);

/* Where case index's suite goes (a worker opens it with "wx"). */
void vr_junit_part(const struct vr_junit_batch *b, size_t index, char *buf, size_t size);
/* After them: the suites in case order (a case that left none is a suite
 * in error) into the JUnit file, the folder removed either way.
 * VR_E_CANTCREAT or VR_E_IO when the file cannot be written. */
enum vr_status vr_junit_end(struct vr_junit_batch *b, char *const *cases, size_t ncases, struct vr_diag *d);

#endif
