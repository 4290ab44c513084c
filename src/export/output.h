/* output — an output folder written all-or-nothing.
 *
 * Every file is first written under a temporary name in its final folder
 * (".NAME.tmp-PID"), so a rename is atomic on the same file system.  Only
 * vr_out_commit renames them, after everything succeeded; vr_out_abort (or
 * vr_out_free without a commit) removes every temporary, leaving the
 * previous report untouched.  Stages that write files (report, export) take
 * a struct vr_out and never call fopen themselves.  vr_out_open, vr_out_close
 * and vr_out_discard may be called from two threads at once (the data
 * exports run beside the report's figures); the rest from one.
 */
#ifndef VR_OUTPUT_H
#define VR_OUTPUT_H

#include <stdbool.h>
#include <stdio.h>

#include "diag.h"

struct vr_out;

/* Prepare dir (created with its parents if missing).  VR_E_CANTCREAT with
 * the path when it cannot be created or is not a writable folder. */
enum vr_status vr_out_new(const char *dir, struct vr_out **out, struct vr_diag *d);

/* Open a temporary for relpath (e.g. "figures/modes.svg"; subfolders are
 * created).  The FILE belongs to the vr_out: finish it with vr_out_close. */
enum vr_status vr_out_open(struct vr_out *o, const char *relpath, FILE **f, struct vr_diag *d);

/* Flush and close f; VR_E_IO (with the path) if any write failed, e.g. on a
 * full disk.  It starts the file's writeback, as vr_out_flush. */
enum vr_status vr_out_close(struct vr_out *o, FILE *f, struct vr_diag *d);

/* Write f's buffer and start the writeback of what it holds, without
 * waiting for it: on ext4 a rename over an existing file first allocates
 * and submits the new file's unwritten data, which at the commit would be
 * paid on the one thread at the end of a run.
 * The thread that finishes a file does it instead.  Errors stay in f, for
 * vr_out_close. */
void vr_out_flush(FILE *f);

/* Close f and remove its temporary: the file will not be part of the output
 * (an analysis that was left out after it had started writing). */
void vr_out_discard(struct vr_out *o, FILE *f);

/* Rename every temporary to its final name, then remove what an earlier
 * run left under a name a run writes and this one did not: the results
 * and CSVs, and figures/NAME.svg or .png for the nfigures names of the
 * figure registry.  Every other file in the folder is the user's and
 * stays. */
enum vr_status vr_out_commit(struct vr_out *o, const char *const *figures, size_t nfigures, struct vr_diag *d);

/* Remove every temporary not yet committed and free o.  NULL is a no-op. */
void vr_out_free(struct vr_out *o);

/* For a signal handler: remove the temporaries and created folders of
 * every output of this process not yet committed (unlink and rmdir only,
 * async-signal-safe).  The handler then re-raises the signal. */
void vr_out_on_signal(void);

/* The folder given to vr_out_new. */
const char *vr_out_dir(const struct vr_out *o);

#endif
