/* output — temporary files, renamed together at the end. */
#include "output.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

struct vr_file {
	char *tmp;   /* temporary path */
	char *final; /* final path */
	FILE *f;     /* open stream, NULL once closed */
	bool done;   /* renamed */
};

#define VR_OUT_MADE 32 /* folders one output may create */

struct vr_out {
	char *dir;
	struct vr_file *files;
	size_t nfiles, cap;
	/* the folders this output created, in order: an output that is never
	 * committed removes them again (when empty), so a run that fails after
	 * opening its output leaves no trace, not even an empty folder */
	char *made[VR_OUT_MADE];
	size_t nmade;
	bool committed;
};

const char *vr_out_dir(const struct vr_out *o)
{
	return o->dir;
}

/* One folder, noted in o when this call created it. */
static bool make_one(const char *dir, struct vr_out *o)
{
	if (mkdir(dir, 0777))
		return errno == EEXIST;
	if (o->nmade < VR_OUT_MADE)
		o->made[o->nmade++] = strdup(dir);
	return true;
}

/* mkdir -p; the folders it creates are noted in o */
static bool make_dirs(const char *path, struct vr_out *o)
{
	char buf[4096];
	if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
		return false;
	for (char *p = buf + 1; *p; p++) {
		if (*p != '/')
			continue;
		*p = 0;
		if (!make_one(buf, o))
			return false;
		*p = '/';
	}
	if (!make_one(buf, o))
		return false;
	struct stat st;
	return !stat(buf, &st) && S_ISDIR(st.st_mode);
}

enum vr_status vr_out_new(const char *dir, struct vr_out **out, struct vr_diag *d)
{
	*out = NULL;
	struct vr_out *o = calloc(1, sizeof *o);
	if (!o || !(o->dir = strdup(dir))) {
		free(o);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	if (!make_dirs(dir, o)) {
		int err = errno ? errno : ENOTDIR;
		vr_out_free(o);
		return vr_fail(d, VR_E_CANTCREAT, dir, 0, 0,
			       "cannot create the output folder: %s (expected a writable path)", strerror(err));
	}
	if (access(dir, W_OK | X_OK)) {
		int err = errno;
		vr_out_free(o);
		return vr_fail(d, VR_E_CANTCREAT, dir, 0, 0,
			       "output folder is not writable: %s (expected a writable folder)", strerror(err));
	}
	*out = o;
	return VR_OK;
}

enum vr_status vr_out_open(struct vr_out *o, const char *relpath, FILE **f, struct vr_diag *d)
{
	*f = NULL;
	if (o->nfiles == o->cap) {
		size_t cap = o->cap ? 2 * o->cap : 16;
		struct vr_file *nf = realloc(o->files, cap * sizeof *nf);
		if (!nf)
			return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		o->files = nf;
		o->cap = cap;
	}
	size_t len = strlen(o->dir) + strlen(relpath) + 64;
	struct vr_file *e = &o->files[o->nfiles];
	memset(e, 0, sizeof *e);
	if (!(e->final = malloc(len)) || !(e->tmp = malloc(len))) {
		free(e->final);
		free(e->tmp);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	snprintf(e->final, len, "%s/%s", o->dir, relpath);
	const char *slash = strrchr(relpath, '/');
	if (slash) {
		snprintf(e->tmp, len, "%s/%.*s", o->dir, (int)(slash - relpath), relpath);
		if (!make_dirs(e->tmp, o)) {
			enum vr_status s =
				vr_fail(d, VR_E_CANTCREAT, e->tmp, 0, 0,
					"cannot create folder: %s (expected a writable path)", strerror(errno));
			free(e->final);
			free(e->tmp);
			return s;
		}
		snprintf(e->tmp, len, "%s/%.*s/.%s.tmp-%ld", o->dir, (int)(slash - relpath), relpath, slash + 1,
			 (long)getpid());
	} else {
		snprintf(e->tmp, len, "%s/.%s.tmp-%ld", o->dir, relpath, (long)getpid());
	}
	o->nfiles++;
	if (!(e->f = fopen(e->tmp, "wb")))
		return vr_fail(d, VR_E_CANTCREAT, e->tmp, 0, 0, "cannot create: %s (expected a writable folder)",
			       strerror(errno));
	*f = e->f;
	return VR_OK;
}

enum vr_status vr_out_close(struct vr_out *o, FILE *f, struct vr_diag *d)
{
	for (size_t i = 0; i < o->nfiles; i++) {
		struct vr_file *e = &o->files[i];
		if (e->f != f)
			continue;
		bool bad = ferror(f) != 0;
		int err = errno;
		if (fflush(f)) {
			bad = true;
			err = errno;
		}
		if (fclose(f)) {
			bad = true;
			err = errno;
		}
		e->f = NULL;
		if (bad)
			return vr_fail(d, VR_E_IO, e->final, 0, 0, "write failed: %s (expected room on the disk)",
				       strerror(err));
		return VR_OK;
	}
	return vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "closing a stream this output did not open");
}

void vr_out_discard(struct vr_out *o, FILE *f)
{
	for (size_t i = 0; i < o->nfiles; i++) {
		struct vr_file *e = &o->files[i];
		if (e->f != f || !f)
			continue;
		fclose(f);
		e->f = NULL;
		unlink(e->tmp);
		e->done = true; /* nothing left to rename */
	}
}

enum vr_status vr_out_commit(struct vr_out *o, struct vr_diag *d)
{
	for (size_t i = 0; i < o->nfiles; i++)
		if (o->files[i].f)
			return vr_fail(d, VR_E_INTERNAL, o->files[i].final, 0, 0, "file still open at commit");
	for (size_t i = 0; i < o->nfiles; i++) {
		struct vr_file *e = &o->files[i];
		if (e->done)
			continue;
		if (rename(e->tmp, e->final))
			return vr_fail(d, VR_E_IO, e->final, 0, 0, "cannot rename into place: %s", strerror(errno));
		e->done = true;
	}
	o->committed = true;
	return VR_OK;
}

void vr_out_free(struct vr_out *o)
{
	if (!o)
		return;
	for (size_t i = 0; i < o->nfiles; i++) {
		struct vr_file *e = &o->files[i];
		if (e->f)
			fclose(e->f);
		if (!e->done)
			unlink(e->tmp);
		free(e->tmp);
		free(e->final);
	}
	for (size_t i = o->nmade; i-- > 0;) {
		if (!o->committed && o->made[i])
			rmdir(o->made[i]); /* only when empty: never anything of the user's */
		free(o->made[i]);
	}
	free(o->files);
	free(o->dir);
	free(o);
}
