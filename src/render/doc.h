/* doc — the document model of a report: blocks of text, figures and
 * tables, measured before anything is drawn, and the bump allocator their
 * strings and tables live in.
 *
 * The report's sections (text.c, tables.c) add blocks; pages (report.c)
 * measures, paginates and draws them.  A block knows its height for the
 * page width; a table its column widths, which both its height and its
 * drawing read.  Everything here is freed with the arena at once.
 */
#ifndef VR_DOC_H
#define VR_DOC_H

#include <cairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "figkit.h"
#include "plot.h"

/* A bump allocator: the report's strings and tables live and die together.
 * A failed allocation sets failed (reported as VR_E_NOMEM at the end) and
 * returns NULL, or "" from vr_doc_str. */
struct vr_arena {
	struct vr_chunk *head;
	bool failed; /* an allocation failed: report VR_E_NOMEM at the end */
};
struct vr_chunk {
	struct vr_chunk *next;
	size_t used, size;
	max_align_t data[];
};

void *vr_doc_alloc(struct vr_arena *a, size_t size);
char *vr_doc_str(struct vr_arena *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void vr_doc_arena_free(struct vr_arena *a);
/* A display number (vr_format_num with sig), escaped text: in the arena. */
char *vr_doc_num(struct vr_arena *a, double v, int sig);
char *vr_doc_esc(struct vr_arena *a, const char *s);

struct vr_table {
	size_t rows, cols;    /* rows includes the header row */
	char **cell;	      /* rows*cols markup strings */
	enum vr_align *align; /* cols */
	double *w;	      /* cols, measured */
	double rowh;
	double width;
	double pad;   /* space around each cell's text, split half on each side */
	double scale; /* < 1 when even tight padding leaves it wider than the page */
	char *title;  /* "Table k. ..." */
	char *note;   /* optional small print below */
};

#define CELL(t, i, j) ((t)->cell[(i) * (t)->cols + (j)])

enum vr_block_kind { B_TEXT, B_FIGURE, B_TABLE, B_BREAK };

struct vr_block {
	enum vr_block_kind kind;
	char *markup; /* B_TEXT */
	double size;  /* B_TEXT font size */
	bool bold;
	double indent;
	const struct vr_figure *fig; /* B_FIGURE */
	char *caption;		     /* B_FIGURE: below; B_TABLE: title above */
	struct vr_table *tab;	     /* B_TABLE */
	double h;		     /* measured height (figure: with caption) */
	double fig_h;		     /* figure drawing height */
	double before;		     /* space above */
	char *outline;		     /* bookmark text, NULL = none */
	bool keep_next;		     /* do not end a page after this block */
};

struct vr_placed {
	size_t block;
	size_t page;
	double y;
	size_t row0, row1; /* table rows [row0, row1) placed here (header repeated) */
};

struct vr_doc {
	struct vr_arena a;
	struct vr_block *b;
	size_t nb, capb;
	struct vr_placed *p;
	size_t np, capp;
	size_t pages;
	int nfig, ntab, nsec; /* figures, tables and sections numbered so far */
	char sha[65];
};

/* A new empty block at the end (NULL when out of memory). */
struct vr_block *vr_doc_add(struct vr_doc *d);
/* A paragraph of markup at size (pt), space `before` above it. */
void vr_doc_text(struct vr_doc *d, const char *markup, double size, bool bold, double before);
/* A section heading, numbered as the sections appear (a number the
 * template typed in front is dropped, so a section left out leaves no
 * gap); kept with what follows, and bookmarked. */
void vr_doc_heading(struct vr_doc *d, const char *markup, double size);

/* Column widths of t for the small font, tightened or scaled to maxw. */
void vr_doc_measure_table(cairo_t *cr, const struct vr_fonts *f, struct vr_table *t, double maxw);
/* Heights of rows rows, of the title line, of the note below. */
double vr_doc_rows_h(const struct vr_table *t, size_t rows);
double vr_doc_title_h(cairo_t *cr, const struct vr_fonts *f);
double vr_doc_note_h(cairo_t *cr, const struct vr_fonts *f, const struct vr_table *t);
/* Rows [row0, row1) of t under its title (header row repeated), at x0, y0. */
void vr_doc_draw_table(cairo_t *cr, const struct vr_fonts *f, const struct vr_table *t, double x0, double y0,
		       size_t row0, size_t row1, const char *title, bool continued);

/* An empty rows x cols table (cells ""), every column but the first
 * right-aligned; NULL when out of memory. */
struct vr_table *vr_doc_table_new(struct vr_arena *a, size_t rows, size_t cols);
/* The header row from a list of column titles, one per column. */
void vr_doc_table_header(struct vr_table *t, const char *const *titles);

#endif
