/* prescan — the quick, bounded look at a case file's bytes before libyaml
 * builds a tree; see prescan.h. */
#include "prescan.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "case.h"

const char *vr_prescan_hint(const yaml_parser_t *p)
{
	if (p->error == YAML_READER_ERROR)
		return "expected UTF-8 text";
	return "expected well-formed YAML";
}

void vr_prescan_line_col(const unsigned char *b, size_t len, size_t off, size_t *line,
			       size_t *col)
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
	bool mapping;        /* else a sequence */
	bool expect_key;     /* mapping: the next node is a key */
	bool masses;         /* the root's masses: list */
	size_t items;        /* entries so far */
	size_t start;        /* node count when it opened */
	char *anchor;        /* its anchor, to size aliases to it */
};

struct scan_anchor {
	char *name;
	size_t size; /* nodes under it */
};

/* Limits first, on the event stream: nesting, node count with alias
 * expansion, scalar size, and the number of masses, so hostile files are
 * refused before libyaml builds a tree for them.  Syntax errors are left to
 * the loader, which reports them the same way. */
enum vr_status vr_prescan(const char *path, const unsigned char *bytes, size_t len,
			      struct vr_diag *d)
{
	yaml_parser_t p;
	yaml_event_t ev;
	struct scan_frame st[VR_MAX_DEPTH + 1];
	struct scan_anchor *anchors = NULL;
	size_t depth = 0, nodes = 0, nanchors = 0, cap = 0;
	bool masses_next = false;
	enum vr_status s = VR_OK;
	if (!yaml_parser_initialize(&p))
		return vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
	yaml_parser_set_input_string(&p, bytes, len);
	for (bool done = false; !done && !s;) {
		if (!yaml_parser_parse(&p, &ev))
			break; /* the loader reports it */
		size_t line = ev.start_mark.line + 1, col = ev.start_mark.column + 1;
		size_t weight = 0;          /* nodes this event stands for */
		const yaml_char_t *anchor = NULL;
		bool opens = false, is_key = false;
		struct scan_frame *top = depth ? &st[depth - 1] : NULL;
		switch (ev.type) {
		case YAML_STREAM_END_EVENT:
			done = true;
			break;
		case YAML_SCALAR_EVENT:
			weight = 1;
			anchor = ev.data.scalar.anchor;
			if (ev.data.scalar.length > VR_MAX_SCALAR)
				s = vr_fail(d, VR_E_DATA, path, line, col,
					    "a scalar of %zu bytes (expected at most %d bytes)", ev.data.scalar.length,
					    VR_MAX_SCALAR);
			is_key = top && top->mapping && top->expect_key;
			if (is_key && depth == 1)
				masses_next = !strcmp((const char *)ev.data.scalar.value, "masses");
			break;
		case YAML_ALIAS_EVENT:
			weight = 1;
			for (size_t i = 0; i < nanchors; i++)
				if (!strcmp(anchors[i].name, (const char *)ev.data.alias.anchor))
					weight = anchors[i].size; /* the latest definition wins, as in YAML */
			break;
		case YAML_SEQUENCE_START_EVENT:
		case YAML_MAPPING_START_EVENT:
			weight = 1;
			opens = true;
			anchor = ev.type == YAML_SEQUENCE_START_EVENT ? ev.data.sequence_start.anchor
								      : ev.data.mapping_start.anchor;
			if (depth == VR_MAX_DEPTH)
				s = vr_fail(d, VR_E_DATA, path, line, col,
					    "nesting deeper than %d levels (expected a case file's few levels)",
					    VR_MAX_DEPTH);
			break;
		case YAML_SEQUENCE_END_EVENT:
		case YAML_MAPPING_END_EVENT:
			if (depth) {
				struct scan_frame *f = &st[--depth];
				if (f->anchor) {
					if (nanchors == cap) {
						size_t nc = cap ? 2 * cap : 16;
						struct scan_anchor *na = realloc(anchors, nc * sizeof *na);
						if (!na) {
							free(f->anchor);
							s = vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
							break;
						}
						anchors = na;
						cap = nc;
					}
					anchors[nanchors++] = (struct scan_anchor){f->anchor, nodes - f->start + 1};
				}
				if (depth && st[depth - 1].mapping)
					st[depth - 1].expect_key = !st[depth - 1].expect_key;
			}
			break;
		default:
			break;
		}
		if (!s && weight) {
			nodes += weight;
			if (nodes > VR_MAX_NODES)
				s = vr_fail(d, VR_E_DATA, path, line, col,
					    "more than %d YAML nodes%s (expected a smaller case file)", VR_MAX_NODES,
					    ev.type == YAML_ALIAS_EVENT ? " once aliases are expanded" : "");
			if (top && !top->mapping && ++top->items > VR_MAX_DOF && top->masses)
				s = vr_fail(d, VR_E_DATA, path, line, col,
					    "more than %d masses (expected at most %d degrees of freedom: the dense "
					    "solve is O(n^3))",
					    VR_MAX_DOF, VR_MAX_DOF);
			if (top && top->mapping && !opens && !is_key)
				top->expect_key = true;
			else if (top && top->mapping && is_key)
				top->expect_key = false;
			if (anchor && !opens) {
				/* a scalar anchor: size 1 */
				if (nanchors == cap) {
					size_t nc = cap ? 2 * cap : 16;
					struct scan_anchor *na = realloc(anchors, nc * sizeof *na);
					if (!na) {
						s = vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
						yaml_event_delete(&ev);
						break;
					}
					anchors = na;
					cap = nc;
				}
				anchors[nanchors].name = strdup((const char *)anchor);
				anchors[nanchors].size = 1;
				if (anchors[nanchors].name)
					nanchors++;
			}
			if (opens && !s) {
				bool masses = depth == 1 && masses_next && ev.type == YAML_SEQUENCE_START_EVENT;
				if (depth == 1)
					masses_next = false;
				st[depth++] = (struct scan_frame){
					.mapping = ev.type == YAML_MAPPING_START_EVENT,
					.expect_key = true,
					.masses = masses,
					.start = nodes,
					.anchor = anchor ? strdup((const char *)anchor) : NULL,
				};
			}
		}
		yaml_event_delete(&ev);
	}
	while (depth)
		free(st[--depth].anchor);
	for (size_t i = 0; i < nanchors; i++)
		free(anchors[i].name);
	free(anchors);
	yaml_parser_delete(&p);
	return s;
}

