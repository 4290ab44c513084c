/* prescan — the quick, bounded look at a case file's bytes before libyaml
 * builds a tree; see prescan.h. */
#include "prescan.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "case.h"

const char *vr_prescan_hint(const yaml_parser_t *p)
{
	if (p->error == YAML_READER_ERROR)
		return "expected UTF-8 text";
	return "expected well-formed YAML";
}

void vr_prescan_line_col(const unsigned char *b, size_t len, size_t off, size_t *line, size_t *col)
{
	*line = 1;
	*col = 1;
	for (size_t i = 0; i < off && i < len; i++) {
		if (b[i] == '\n') {
			++*line;
			*col = 1;
		} else if ((b[i] & 0xC0) != 0x80) {
			++*col; /* count characters, not UTF-8 continuation bytes */
		}
	}
}

/* A frame of the pre-scan: one open list or mapping. */
struct scan_frame {
	bool mapping;	 /* else a sequence */
	bool expect_key; /* mapping: the next node is a key */
	bool masses;	 /* the root's masses: list */
	size_t items;	 /* entries so far */
	size_t start;	 /* node count when it opened */
	char *anchor;	 /* its anchor, to size aliases to it */
};

struct scan_anchor {
	char *name;
	size_t size; /* nodes under it */
};

/* The pre-scan's state: the open frames, the node count so far and the
 * anchors seen with their sizes (owned here, freed by scan_free). */
struct scan {
	const char *path;
	struct scan_frame st[VR_MAX_DEPTH + 1];
	size_t depth, nodes;
	struct scan_anchor *anchors;
	size_t nanchors, cap;
	bool masses_next; /* the root's last key was "masses" */
};

static void scan_free(struct scan *sc)
{
	while (sc->depth)
		free(sc->st[--sc->depth].anchor);
	for (size_t i = 0; i < sc->nanchors; i++)
		free(sc->anchors[i].name);
	free(sc->anchors);
}

/* Remember an anchor of `size` nodes; takes name (NULL: strdup failed, the
 * alias then counts as one node, which only makes the limit looser). */
static enum vr_status add_anchor(struct scan *sc, char *name, size_t size, struct vr_diag *d)
{
	if (!name)
		return VR_OK;
	if (sc->nanchors == sc->cap) {
		size_t nc = sc->cap ? 2 * sc->cap : 16;
		struct scan_anchor *na = realloc(sc->anchors, nc * sizeof *na);
		if (!na) {
			free(name);
			return vr_fail(d, VR_E_NOMEM, sc->path, 0, 0, "out of memory");
		}
		sc->anchors = na;
		sc->cap = nc;
	}
	sc->anchors[sc->nanchors++] = (struct scan_anchor){name, size};
	return VR_OK;
}

static size_t alias_size(const struct scan *sc, const char *name)
{
	size_t weight = 1;
	for (size_t i = 0; i < sc->nanchors; i++)
		if (!strcmp(sc->anchors[i].name, name))
			weight = sc->anchors[i].size; /* the latest definition wins, as in YAML */
	return weight;
}

static enum vr_status close_frame(struct scan *sc, struct vr_diag *d)
{
	if (!sc->depth)
		return VR_OK;
	struct scan_frame *f = &sc->st[--sc->depth];
	enum vr_status s = f->anchor ? add_anchor(sc, f->anchor, sc->nodes - f->start + 1, d) : VR_OK;
	if (sc->depth && sc->st[sc->depth - 1].mapping)
		sc->st[sc->depth - 1].expect_key = !sc->st[sc->depth - 1].expect_key;
	return s;
}

/* Count a node event of `weight` nodes against the limits, then open its
 * frame (opens) or note its scalar anchor. */
static enum vr_status count(struct scan *sc, const yaml_event_t *ev, size_t weight, const yaml_char_t *anchor,
			    bool opens, bool is_key, struct vr_diag *d)
{
	size_t line = ev->start_mark.line + 1, col = ev->start_mark.column + 1;
	struct scan_frame *top = sc->depth ? &sc->st[sc->depth - 1] : NULL;
	sc->nodes += weight;
	if (sc->nodes > VR_MAX_NODES)
		return vr_fail(d, VR_E_DATA, sc->path, line, col,
			       "more than %d YAML nodes%s (expected a smaller case file)", VR_MAX_NODES,
			       ev->type == YAML_ALIAS_EVENT ? " once aliases are expanded" : "");
	if (top && !top->mapping && ++top->items > VR_MAX_DOF && top->masses)
		return vr_fail(
			d, VR_E_DATA, sc->path, line, col,
			"more than %d masses (expected at most %d degrees of freedom: the dense solve is O(n^3))",
			VR_MAX_DOF, VR_MAX_DOF);
	if (top && top->mapping && !opens && !is_key)
		top->expect_key = true;
	else if (top && top->mapping && is_key)
		top->expect_key = false;
	if (anchor && !opens)
		return add_anchor(sc, strdup((const char *)anchor), 1, d);
	if (!opens)
		return VR_OK;
	bool masses = sc->depth == 1 && sc->masses_next && ev->type == YAML_SEQUENCE_START_EVENT;
	if (sc->depth == 1)
		sc->masses_next = false;
	sc->st[sc->depth++] = (struct scan_frame){
		.mapping = ev->type == YAML_MAPPING_START_EVENT,
		.expect_key = true,
		.masses = masses,
		.start = sc->nodes,
		.anchor = anchor ? strdup((const char *)anchor) : NULL,
	};
	return VR_OK;
}

/* One event: its weight in nodes, its anchor, whether it opens a frame. */
static enum vr_status event(struct scan *sc, const yaml_event_t *ev, struct vr_diag *d)
{
	size_t line = ev->start_mark.line + 1, col = ev->start_mark.column + 1;
	struct scan_frame *top = sc->depth ? &sc->st[sc->depth - 1] : NULL;
	bool is_key = false, opens = false;
	const yaml_char_t *anchor = NULL;
	switch (ev->type) {
	case YAML_SCALAR_EVENT:
		if (ev->data.scalar.length > VR_MAX_SCALAR)
			return vr_fail(d, VR_E_DATA, sc->path, line, col,
				       "a scalar of %zu bytes (expected at most %d bytes)", ev->data.scalar.length,
				       VR_MAX_SCALAR);
		is_key = top && top->mapping && top->expect_key;
		if (is_key && sc->depth == 1)
			sc->masses_next = !strcmp((const char *)ev->data.scalar.value, "masses");
		return count(sc, ev, 1, ev->data.scalar.anchor, false, is_key, d);
	case YAML_ALIAS_EVENT:
		return count(sc, ev, alias_size(sc, (const char *)ev->data.alias.anchor), NULL, false, false, d);
	case YAML_SEQUENCE_START_EVENT:
	case YAML_MAPPING_START_EVENT:
		opens = true;
		anchor = ev->type == YAML_SEQUENCE_START_EVENT ? ev->data.sequence_start.anchor
							       : ev->data.mapping_start.anchor;
		if (sc->depth == VR_MAX_DEPTH)
			return vr_fail(d, VR_E_DATA, sc->path, line, col,
				       "nesting deeper than %d levels (expected a case file's few levels)",
				       VR_MAX_DEPTH);
		return count(sc, ev, 1, anchor, opens, false, d);
	case YAML_SEQUENCE_END_EVENT:
	case YAML_MAPPING_END_EVENT:
		return close_frame(sc, d);
	default:
		return VR_OK;
	}
}

/* Limits first, on the event stream: nesting, node count with alias
 * expansion, scalar size, and the number of masses, so hostile files are
 * refused before libyaml builds a tree for them.  Syntax errors are left to
 * the loader, which reports them the same way. */
enum vr_status vr_prescan(const char *path, const unsigned char *bytes, size_t len, struct vr_diag *d)
{
	yaml_parser_t p;
	yaml_event_t ev;
	struct scan sc = {.path = path};
	enum vr_status s = VR_OK;
	if (!yaml_parser_initialize(&p))
		return vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
	yaml_parser_set_input_string(&p, bytes, len);
	for (bool done = false; !done && !s;) {
		if (!yaml_parser_parse(&p, &ev))
			break; /* the loader reports it */
		done = ev.type == YAML_STREAM_END_EVENT;
		s = event(&sc, &ev, d);
		yaml_event_delete(&ev);
	}
	scan_free(&sc);
	yaml_parser_delete(&p);
	return s;
}

enum vr_status vr_prescan_read_file(const char *path, size_t max, const char *what, char **buf, size_t *len,
				    struct vr_diag *d)
{
	*buf = NULL;
	*len = 0;
	/* O_NONBLOCK: opening a FIFO for reading would wait for a writer forever */
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	if (fd < 0)
		return vr_fail(d, VR_E_NOINPUT, path, 0, 0, "cannot open %s: %s (expected a readable file)", what,
			       strerror(errno));
	struct stat st;
	if (fstat(fd, &st) || !S_ISREG(st.st_mode)) {
		close(fd);
		return vr_fail(d, VR_E_NOINPUT, path, 0, 0,
			       "%s is not a regular file (expected a file: a pipe, device or folder is not read)",
			       what);
	}
	if ((unsigned long long)st.st_size > max) {
		close(fd);
		return vr_fail(d, VR_E_DATA, path, 0, 0, "%s is %lld bytes, larger than %zu (expected a smaller file)",
			       what, (long long)st.st_size, max);
	}
	size_t n = (size_t)st.st_size, got = 0;
	char *b = malloc(n + 1);
	if (!b) {
		close(fd);
		return vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory for a %s of %zu bytes", what, n);
	}
	fcntl(fd, F_SETFL, 0); /* a regular file: plain blocking reads */
	while (got < n) {
		ssize_t r = read(fd, b + got, n - got);
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0)
			break;
		got += (size_t)r;
	}
	close(fd);
	if (got != n) {
		free(b);
		return vr_fail(d, VR_E_IO, path, 0, 0, "read failed: the %s changed or could not be read", what);
	}
	b[n] = 0;
	*buf = b;
	*len = n;
	return VR_OK;
}
