/* Test helper: one case file through the library's pipeline (vr_analyse),
 * as main.c runs it, without output and without the template's analyses. */
#ifndef VR_TEST_PIPELINE_H
#define VR_TEST_PIPELINE_H

#include <string.h>

#include "analyse.h"
#include "check.h"

struct pipeline {
	struct vr_run *run;
	struct vr_case *c;
	struct vr_model *model;
	struct vr_modal *modes;
	struct vr_harmonic *h;
	struct vr_results r;
	struct vr_diag d; /* the run's warnings */
};

/* plan: the VR_NEED_* analyses to run besides the case's own. */
static inline enum vr_status pipeline_plan(const char *path, unsigned plan, struct pipeline *p, struct vr_diag *d)
{
	*p = (struct pipeline){0};
	struct vr_analyse_opts o = {.plan = plan};
	enum vr_status s = vr_analyse(path, NULL, 0, &o, &p->run, d);
	if (s)
		return s;
	p->c = p->run->c;
	p->model = p->run->model;
	p->modes = p->run->modes;
	p->h = p->run->h;
	p->r = p->run->r;
	return VR_OK;
}

static inline enum vr_status pipeline_run(const char *path, struct pipeline *p, struct vr_diag *d)
{
	return pipeline_plan(path, 0, p, d);
}

static inline void pipeline_free(struct pipeline *p)
{
	vr_run_free(p->run);
}

/* A case given as text (name for its diagnostics), analysed as a run
 * would; plan: the VR_NEED_* analyses a template would add.  A failure is
 * a failed check, and NULL. */
static inline struct vr_run *pipeline_text(const char *name, const char *y, unsigned plan)
{
	struct vr_analyse_opts o = {.plan = plan};
	struct vr_run *run = NULL;
	struct vr_diag d = {0};
	CHECK(vr_analyse(name, (const unsigned char *)y, strlen(y), &o, &run, &d) == VR_OK, "%s: %s", name, d.msg);
	vr_diag_free(&d);
	return run;
}

#endif
