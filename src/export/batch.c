/* batch — many cases on a pool of worker processes (see batch.h). */
#include "batch.h"

#include <errno.h>
#include <poll.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

struct worker {
	pid_t pid;   /* 0: none (not started, retired or dead) */
	int fd;	     /* the parent's end of its socket */
	size_t held; /* the case it runs, when busy */
	bool busy;
};

struct result {
	size_t i;
	int code;
};

/* All n bytes, or false (the other end has gone). */
static bool io_full(int fd, void *buf, size_t n, bool out)
{
	char *p = buf;
	while (n) {
		ssize_t k = out ? send(fd, p, n, MSG_NOSIGNAL) : recv(fd, p, n, 0);
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0)
			return false;
		p += k;
		n -= (size_t)k;
	}
	return true;
}

/* A worker's life: a case index in, its exit code out, until the parent
 * closes its end. */
static void serve(const struct vr_batch *b, int fd)
{
	size_t i;
	while (io_full(fd, &i, sizeof i, false)) {
		struct result r = {i, b->run(b->ctx, i)};
		fflush(stdout); /* its lines, before the parent hears it is done */
		fflush(stderr);
		if (!io_full(fd, &r, sizeof r, true))
			break;
	}
}

static void pid_slot(const struct vr_batch *b, pid_t old, pid_t pid)
{
	for (size_t k = 0; k < b->npids; k++)
		if (b->pids[k] == old) {
			b->pids[k] = pid;
			return;
		}
}

/* Start worker w; false when no process or socket can be had. */
static bool spawn(const struct vr_batch *b, struct worker *ws, size_t nw, size_t w)
{
	int sv[2];
	if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv))
		return false;
	fflush(stdout); /* or the child would write the parent's buffer again */
	fflush(stderr);
	pid_t pid = fork();
	if (pid < 0) {
		close(sv[0]);
		close(sv[1]);
		return false;
	}
	if (pid == 0) {
		close(sv[0]);
		for (size_t k = 0; k < nw; k++) /* the siblings' sockets: their end must close with the parent's */
			if (ws[k].pid)
				close(ws[k].fd);
		for (size_t k = 0; k < b->npids; k++)
			b->pids[k] = 0; /* the siblings are not this worker's to signal */
		serve(b, sv[1]);
		fflush(stdout);
		fflush(stderr);
		_exit(0);
	}
	close(sv[1]);
	ws[w] = (struct worker){.pid = pid, .fd = sv[0]};
	pid_slot(b, 0, pid);
	return true;
}

/* Hand case i to worker w (a failed send shows as its death). */
static void give(struct worker *w, size_t i)
{
	w->held = i;
	w->busy = true;
	io_full(w->fd, &i, sizeof i, true);
}

/* No more work for w: closing its socket ends its loop. */
static void retire(const struct vr_batch *b, struct worker *w)
{
	close(w->fd);
	waitpid(w->pid, NULL, 0);
	pid_slot(b, w->pid, 0);
	w->pid = 0;
	w->busy = false;
}

/* Worker w answered or died: report its case, then give it (or a new
 * worker in its place) the next one. */
static void collect(const struct vr_batch *b, struct worker *ws, size_t nw, size_t w, size_t *next)
{
	struct worker *k = &ws[w];
	struct result r;
	if (io_full(k->fd, &r, sizeof r, false)) {
		k->busy = false;
		b->done(b->ctx, r.i, W_EXITCODE(r.code & 255, 0));
	} else {
		int st = 0;
		close(k->fd);
		waitpid(k->pid, &st, 0);
		pid_slot(b, k->pid, 0);
		k->pid = 0;
		k->busy = false;
		/* an exit with no answer is a lost result, not a success */
		b->done(b->ctx, k->held, WIFEXITED(st) && WEXITSTATUS(st) == 0 ? W_EXITCODE(70, 0) : st);
		if (*next >= b->ncases || !spawn(b, ws, nw, w))
			return;
	}
	if (*next < b->ncases)
		give(k, (*next)++);
	else
		retire(b, k);
}

void vr_batch_run(const struct vr_batch *b)
{
	size_t n = b->ncases, next = 0, nw = b->workers > 1 && n > 1 ? (size_t)b->workers : 0, live = 0;
	nw = nw < n ? nw : n;
	struct worker *ws = nw ? calloc(nw, sizeof *ws) : NULL;
	struct pollfd *pf = nw ? calloc(nw, sizeof *pf) : NULL;
	size_t *who = nw ? calloc(nw, sizeof *who) : NULL;
	for (size_t w = 0; ws && pf && who && w < nw; w++)
		live += spawn(b, ws, nw, w);
	for (size_t w = 0; w < nw && live; w++)
		if (ws[w].pid)
			give(&ws[w], next++);
	for (;;) {
		size_t np = 0;
		for (size_t w = 0; w < nw; w++)
			if (ws[w].busy) {
				pf[np] = (struct pollfd){.fd = ws[w].fd, .events = POLLIN};
				who[np++] = w;
			}
		if (!np)
			break;
		if (poll(pf, np, -1) < 0)
			continue; /* EINTR: a signal's handler has run */
		for (size_t q = 0; q < np; q++)
			if (pf[q].revents)
				collect(b, ws, nw, who[q], &next);
	}
	/* no worker to be had, or every one gone: the rest here */
	for (; next < n; next++)
		b->done(b->ctx, next, W_EXITCODE(b->run(b->ctx, next) & 255, 0));
	free(ws);
	free(pf);
	free(who);
}
