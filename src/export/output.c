/* output — temporary files, renamed together at the end. */
#define _GNU_SOURCE /* sync_file_range */
#include "output.h"
#include "threads.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <signal.h>
#include <stdatomic.h>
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

struct vr_out {
	char *dir;
	struct vr_file *files;
	size_t nfiles, cap;
	/* the folders this output created, in order: an output that is never
	 * committed removes them again (when empty), so a run that fails after
	 * opening its output leaves no trace, not even an empty folder */
	char **made;
	size_t nmade, capmade;
	bool committed;
	int lock; /* the folder, open and flock'ed while this run writes it (-1: none) */
	/* open, close and discard come from two threads while the data exports
	 * run beside the report's figures: they guard files and made */
	pthread_mutex_t mu;
	/* arrays files and made outgrew: a signal handler may be reading one
	 * (vr_out_on_signal takes no lock), so they are freed with o */
	void *retired[64];
	size_t nretired;
};

/* A larger copy of the n elements of size at *array, published only once
 * whole, the old one kept for vr_out_free: whatever a signal handler reads
 * is whole memory.  false without memory. */
static bool grow(struct vr_out *o, void **array, size_t n, size_t size, size_t cap)
{
	if (o->nretired == sizeof o->retired / sizeof o->retired[0])
		return false;
	void *a = malloc(cap * size);
	if (!a)
		return false;
	if (n)
		memcpy(a, *array, n * size);
	atomic_thread_fence(memory_order_release); /* the copy before the pointer */
	void *old = *array;
	*array = a;
	if (old)
		o->retired[o->nretired++] = old;
	return true;
}

const char *vr_out_dir(const struct vr_out *o)
{
	return o->dir;
}

/* The outputs open in this process, for vr_out_on_signal: a signal
 * handler has nothing else to find them by.  The only process-wide state
 * here, and it exists for the handler alone. */
#define VR_LIVE 8
static struct vr_out *volatile live[VR_LIVE];

static void live_add(struct vr_out *o)
{
	for (int i = 0; i < VR_LIVE; i++)
		if (!live[i]) {
			live[i] = o;
			return;
		}
}

static void live_remove(struct vr_out *o)
{
	for (int i = 0; i < VR_LIVE; i++)
		if (live[i] == o)
			live[i] = NULL;
}

void vr_out_on_signal(void)
{
	for (int k = 0; k < VR_LIVE; k++) { /* unlink and rmdir only: async-signal-safe */
		struct vr_out *o = live[k];
		if (!o || o->committed)
			continue;
		for (size_t i = 0; i < o->nfiles; i++)
			if (!o->files[i].done && o->files[i].tmp)
				unlink(o->files[i].tmp);
		for (size_t i = o->nmade; i-- > 0;)
			if (o->made[i])
				rmdir(o->made[i]);
	}
}

/* Temporaries a killed run left behind (".NAME.tmp-PID-XXXXXX" of a PID
 * that no longer runs) in dir: removed, as the run would have. */
static void remove_stale(const char *dir)
{
	DIR *dp = opendir(dir);
	if (!dp)
		return;
	for (struct dirent *de; (de = readdir(dp));) {
		const char *t = de->d_name[0] == '.' ? strstr(de->d_name, ".tmp-") : NULL;
		char *end;
		long pid = t ? strtol(t + 5, &end, 10) : 0;
		if (pid <= 0 || *end != '-' || pid == (long)getpid() || kill((pid_t)pid, 0) == 0 || errno != ESRCH)
			continue;
		char path[4096];
		if (snprintf(path, sizeof path, "%s/%s", dir, de->d_name) < (int)sizeof path)
			unlink(path);
	}
	closedir(dp);
}

/* One folder, noted in o when this call created it. */
static bool make_one(const char *dir, struct vr_out *o)
{
	if (mkdir(dir, 0777))
		return errno == EEXIST;
	if (o->nmade == o->capmade) { /* every one is noted, however deep the path: each is removed on failure */
		size_t cap = o->capmade ? 2 * o->capmade : 8;
		if (!grow(o, (void **)&o->made, o->nmade, sizeof *o->made, cap)) {
			rmdir(dir);
			return false;
		}
		o->capmade = cap;
	}
	if (!(o->made[o->nmade] = strdup(dir))) {
		rmdir(dir);
		return false;
	}
	o->nmade++;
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
	o->lock = -1;
	pthread_mutex_init(&o->mu, NULL);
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
	/* one run per folder: a second one waits for nothing and says so */
	if ((o->lock = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC)) >= 0 && flock(o->lock, LOCK_EX | LOCK_NB)) {
		int err = errno;
		vr_out_free(o);
		return vr_fail(d, VR_E_CANTCREAT, dir, 0, 0,
			       err == EWOULDBLOCK ? "another vibreport is writing this folder (expected one run per "
						    "output folder at a time)"
						  : "cannot lock the output folder: %s",
			       strerror(err));
	}
	char figs[4096];
	remove_stale(dir);
	if (snprintf(figs, sizeof figs, "%s/figures", dir) < (int)sizeof figs)
		remove_stale(figs);
	live_add(o);
	*out = o;
	return VR_OK;
}

static enum vr_status open_locked(struct vr_out *o, const char *relpath, FILE **f, struct vr_diag *d)
{
	*f = NULL;
	if (o->nfiles == o->cap) {
		size_t cap = o->cap ? 2 * o->cap : 16;
		if (!grow(o, (void **)&o->files, o->nfiles, sizeof *o->files, cap))
			return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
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
		struct stat st; /* a link planted for a subfolder would take our files elsewhere */
		if (!lstat(e->tmp, &st) && !S_ISDIR(st.st_mode)) {
			enum vr_status s = vr_fail(d, VR_E_CANTCREAT, e->tmp, 0, 0,
						   "is a symbolic link or not a folder (expected a folder: "
						   "vibreport never writes through links in its output)");
			free(e->final);
			free(e->tmp);
			return s;
		}
		snprintf(e->tmp, len, "%s/%.*s/.%s.tmp-%ld-XXXXXX", o->dir, (int)(slash - relpath), relpath, slash + 1,
			 (long)getpid());
	} else {
		snprintf(e->tmp, len, "%s/.%s.tmp-%ld-XXXXXX", o->dir, relpath, (long)getpid());
	}
	o->nfiles++;
	/* a new file of a name no one could guess: O_CREAT|O_EXCL, so a planted
	 * link is never followed */
	int fd = mkstemp(e->tmp);
	if (fd < 0 || fchmod(fd, 0644) || !(e->f = fdopen(fd, "wb"))) {
		int err = errno;
		if (fd >= 0)
			close(fd);
		if (fd < 0)
			e->done = true; /* nothing was created */
		return vr_fail(d, VR_E_CANTCREAT, e->tmp, 0, 0, "cannot create: %s (expected a writable folder)",
			       strerror(err));
	}
	*f = e->f;
	return VR_OK;
}

enum vr_status vr_out_open(struct vr_out *o, const char *relpath, FILE **f, struct vr_diag *d)
{
	pthread_mutex_lock(&o->mu);
	enum vr_status s = open_locked(o, relpath, f, d);
	pthread_mutex_unlock(&o->mu);
	return s;
}

static enum vr_status close_locked(struct vr_out *o, FILE *f, struct vr_diag *d)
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

void vr_out_flush(FILE *f)
{
	int err = errno;
	if (!ferror(f) && !fflush(f))
		sync_file_range(fileno(f), 0, 0, SYNC_FILE_RANGE_WRITE);
	errno = err; /* a failed flush is ferror's, for vr_out_close to tell */
}

enum vr_status vr_out_close(struct vr_out *o, FILE *f, struct vr_diag *d)
{
	vr_out_flush(f); /* outside the lock: the other thread may open or close meanwhile */
	pthread_mutex_lock(&o->mu);
	enum vr_status s = close_locked(o, f, d);
	pthread_mutex_unlock(&o->mu);
	return s;
}

void vr_out_discard(struct vr_out *o, FILE *f)
{
	pthread_mutex_lock(&o->mu);
	for (size_t i = 0; i < o->nfiles; i++) {
		struct vr_file *e = &o->files[i];
		if (e->f != f || !f)
			continue;
		fclose(f);
		e->f = NULL;
		unlink(e->tmp);
		e->done = true; /* nothing left to rename */
	}
	pthread_mutex_unlock(&o->mu);
}

/* Is name (in sub, "" or "figures") one of the files a run writes: a
 * result or CSV, or a figure of the registry as SVG or PNG? */
static bool run_file(const char *sub, const char *name, const char *const *figures, size_t nfigures)
{
	static const char *const top[] = {
		"report.pdf",	   "results.json",  "time-response.csv", "frequency-response.csv",
		"speed-sweep.csv", "transient.csv", "study.csv",	 "transfer-functions.csv"};
	size_t len = strlen(name);
	if (*sub) {
		bool ext = len > 4 && (!strcmp(name + len - 4, ".svg") || !strcmp(name + len - 4, ".png"));
		for (size_t i = 0; ext && i < nfigures; i++)
			if (strlen(figures[i]) == len - 4 && !strncmp(name, figures[i], len - 4))
				return true;
		return false;
	}
	for (size_t i = 0; i < sizeof top / sizeof top[0]; i++)
		if (!strcmp(name, top[i]))
			return true;
	return false;
}

/* After a commit, what an earlier run (of another case, or with more
 * formats) left in the folder under a run's names goes: the folder then
 * holds this run's results only.  Anything else is the user's and stays. */
static void remove_not_ours(const struct vr_out *o, const char *sub, const char *const *figures, size_t nfigures)
{
	char path[4096];
	if (snprintf(path, sizeof path, "%s%s%s", o->dir, *sub ? "/" : "", sub) >= (int)sizeof path)
		return;
	DIR *dp = opendir(path);
	if (!dp)
		return;
	for (struct dirent *de; (de = readdir(dp));) {
		if (!run_file(sub, de->d_name, figures, nfigures))
			continue;
		char full[4096 + 256];
		bool ours = false;
		if (snprintf(full, sizeof full, "%s/%s", path, de->d_name) >= (int)sizeof full)
			continue; /* no file of ours has so long a name */
		for (size_t i = 0; i < o->nfiles && !ours; i++)
			ours = !strcmp(o->files[i].final, full);
		struct stat st;
		if (!ours && !lstat(full, &st) && S_ISREG(st.st_mode))
			unlink(full);
	}
	closedir(dp);
}

enum vr_status vr_out_commit(struct vr_out *o, const char *const *figures, size_t nfigures, struct vr_diag *d)
{
	for (size_t i = 0; i < o->nfiles; i++)
		if (o->files[i].f)
			return vr_fail(d, VR_E_INTERNAL, o->files[i].final, 0, 0, "file still open at commit");
	for (size_t i = 0; i < o->nfiles; i++) { /* every final name first: a rename that would fail fails here */
		struct stat st;
		if (!o->files[i].done && !lstat(o->files[i].final, &st) && S_ISDIR(st.st_mode))
			return vr_fail(d, VR_E_CANTCREAT, o->files[i].final, 0, 0,
				       "is a folder (expected a file or nothing there; nothing was replaced)");
	}
	/* the renames run whole: a signal between two would leave one file of
	 * this run among the last run's; it is delivered once all are in place */
	sigset_t old;
	vr_threads_hold(&old);
	for (size_t i = 0; i < o->nfiles; i++) {
		struct vr_file *e = &o->files[i];
		if (e->done)
			continue;
		if (rename(e->tmp, e->final)) {
			vr_threads_release(&old);
			return vr_fail(d, VR_E_IO, e->final, 0, 0, "cannot rename into place: %s", strerror(errno));
		}
		e->done = true;
	}
	o->committed = true;
	vr_threads_release(&old);
	remove_not_ours(o, "", figures, nfigures);
	remove_not_ours(o, "figures", figures, nfigures);
	return VR_OK;
}

void vr_out_free(struct vr_out *o)
{
	if (!o)
		return;
	live_remove(o);
	if (o->lock >= 0)
		close(o->lock); /* and with it the lock */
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
	free(o->made);
	free(o->files);
	for (size_t i = 0; i < o->nretired; i++)
		free(o->retired[i]);
	free(o->dir);
	pthread_mutex_destroy(&o->mu);
	free(o);
}
