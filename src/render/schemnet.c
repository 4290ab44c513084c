/* schemnet — the schematic's network of masses and links; see schemnet.h. */
#include "schemnet.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "model.h"

/* Each link's units, from the kinds of its ends (a grounded end takes the
 * other's). */
static void link_units(const struct vr_results *r, struct vr_net *nt)
{
	for (size_t i = 0; i < nt->nlinks; i++) {
		struct vr_link *l = &nt->links[i];
		enum vr_kind ka = vr_case_kind(r->c, l->a != VR_GROUND ? l->a : l->b),
			     kb = vr_case_kind(r->c, l->b != VR_GROUND ? l->b : l->a);
		l->kd = vr_units_matrix_dim(VR_DIM_STIFFNESS, ka, kb);
		l->cd = vr_units_matrix_dim(VR_DIM_DAMPING, ka, kb);
		l->shown = r->c->shown;
	}
}

bool vr_schemnet_build(const struct vr_results *r, struct vr_net *nt)
{
	const struct vr_case *c = r->c;
	const struct vr_model *m = r->model;
	size_t n = c->n, cap = c->form == VR_FORM_TOPOLOGY ? c->nsprings : n * (n + 1) / 2;
	nt->n = n;
	nt->nlinks = 0;
	nt->links = calloc(cap ? cap : 1, sizeof *nt->links);
	nt->level = calloc(n, sizeof *nt->level);
	nt->x = calloc(n, sizeof *nt->x);
	nt->bw = calloc(n, sizeof *nt->bw);
	nt->role = calloc(n, sizeof *nt->role);
	nt->reach = calloc(n, sizeof *nt->reach);
	if (!nt->role || !nt->reach)
		return false;
	for (size_t i = 0; i < c->nbodies; i++) {
		nt->role[c->bodies[i].dof] = VR_ROLE_BAR;
		nt->role[c->bodies[i].dof + 1] = VR_ROLE_HIDDEN;
	}
	for (size_t i = 0; i < c->nforces; i++) /* a force off a body's centre acts along its bar */
		if (c->forces[i].rot != VR_GROUND)
			nt->reach[c->forces[i].dof] = fmax(nt->reach[c->forces[i].dof], fabs(c->forces[i].arm));
	if (!nt->links || !nt->level || !nt->x || !nt->bw)
		return false;
	if (c->form == VR_FORM_TOPOLOGY) {
		for (size_t i = 0; i < c->nsprings; i++) {
			struct vr_link *l = &nt->links[nt->nlinks++];
			l->a = c->springs[i].a;
			l->b = c->springs[i].b;
			l->k = c->springs[i].stiffness;
			l->c = c->springs[i].damping;
			snprintf(l->name, sizeof l->name, "%s", c->springs[i].name ? c->springs[i].name : "");
			l->moves = c->springs[i].support != SIZE_MAX && c->supports[c->springs[i].support].moved;
			l->arm_a = c->springs[i].arm_a;
			l->arm_b = c->springs[i].arm_b;
			if (l->a != VR_GROUND)
				nt->reach[l->a] = fmax(nt->reach[l->a], fabs(l->arm_a));
			if (l->b != VR_GROUND)
				nt->reach[l->b] = fmax(nt->reach[l->b], fabs(l->arm_b));
		}
		link_units(r, nt);
		return true;
	}
#define CIJ(i, j) (m->C ? m->C[(i)*n + (j)] : 0)
	for (size_t i = 0; i < n; i++) {
		double ks = 0, cs = 0;
		for (size_t j = 0; j < n; j++) {
			ks += m->K[i * n + j];
			cs += CIJ(i, j);
		}
		for (size_t j = i + 1; j < n; j++)
			if (m->K[i * n + j] != 0 || CIJ(i, j) != 0) {
				struct vr_link *l = &nt->links[nt->nlinks++];
				l->a = i;
				l->b = j;
				l->k = -m->K[i * n + j];
				l->c = -CIJ(i, j);
				l->coupling = l->k < 0 || l->c < 0;
			}
		double kscale = fabs(m->K[i * n + i]) + 1e-300, cscale = fabs(CIJ(i, i)) + 1e-300;
		if (fabs(ks) > 1e-12 * kscale || fabs(cs) > 1e-12 * cscale) {
			struct vr_link *l = &nt->links[nt->nlinks++];
			l->a = i;
			l->b = VR_GROUND;
			l->k = fabs(ks) > 1e-12 * kscale ? ks : 0;
			l->c = fabs(cs) > 1e-12 * cscale ? cs : 0;
			l->coupling = l->k < 0 || l->c < 0;
			l->moves = m->gk_re &&
				   (m->gk_re[i] != 0 || m->gk_im[i] != 0 || m->gc_re[i] != 0 || m->gc_im[i] != 0);
		}
	}
#undef CIJ
	link_units(r, nt);
	return true;
}

void vr_schemnet_free(struct vr_net *nt)
{
	free(nt->role);
	free(nt->reach);
	free(nt->links);
	free(nt->level);
	free(nt->x);
	free(nt->bw);
}

/* Levels by breadth-first search from the ground (level 0). */
void vr_schemnet_levels(struct vr_net *nt)
{
	size_t n = nt->n;
	for (size_t i = 0; i < n; i++)
		nt->level[i] = 0;
	int lv = 0;
	for (bool changed = true; changed;) {
		changed = false;
		for (size_t e = 0; e < nt->nlinks; e++) {
			struct vr_link *l = &nt->links[e];
			for (int s = 0; s < 2; s++) {
				size_t u = s ? l->b : l->a, v = s ? l->a : l->b;
				if (u == VR_GROUND || nt->level[u] || nt->role[u] == VR_ROLE_HIDDEN ||
				    (v != VR_GROUND && nt->role[v] == VR_ROLE_HIDDEN))
					continue;
				int base = v == VR_GROUND ? 0 : nt->level[v];
				if (v == VR_GROUND || base) {
					nt->level[u] = base + 1;
					changed = true;
				}
			}
		}
		if (!changed) /* a floating part: start it on level 1 */
			for (size_t i = 0; i < n; i++)
				if (!nt->level[i] && nt->role[i] != VR_ROLE_HIDDEN) {
					nt->level[i] = 1;
					changed = true;
					break;
				}
	}
	/* Two connected masses on one level read badly (the printed lathe K ties
	 * the bed to the floor, putting it beside its legs): lift the one with
	 * more neighbours, then keep everything that was above it above it. */
	int *d = malloc(n * sizeof *d);
	size_t *deg = calloc(n, sizeof *deg);
	if (d && deg) {
		memcpy(d, nt->level, n * sizeof *d);
		for (size_t e = 0; e < nt->nlinks; e++)
			if (nt->links[e].a != VR_GROUND && nt->links[e].b != VR_GROUND) {
				deg[nt->links[e].a]++;
				deg[nt->links[e].b]++;
			}
		for (size_t iter = 0; iter <= n; iter++) {
			bool changed = false;
			for (size_t e = 0; e < nt->nlinks; e++) {
				size_t u = nt->links[e].a, v = nt->links[e].b;
				if (u == VR_GROUND || v == VR_GROUND || !nt->level[u] || !nt->level[v])
					continue;
				if (nt->level[u] == nt->level[v] && deg[u] != deg[v]) {
					nt->level[deg[u] > deg[v] ? u : v]++;
					changed = true;
				}
				if (d[u] > d[v] && nt->level[u] <= nt->level[v]) {
					nt->level[u] = nt->level[v] + 1;
					changed = true;
				} else if (d[v] > d[u] && nt->level[v] <= nt->level[u]) {
					nt->level[v] = nt->level[u] + 1;
					changed = true;
				}
			}
			if (!changed)
				break;
		}
	}
	free(d);
	free(deg);
	for (size_t i = 0; i < n; i++)
		if (nt->level[i] > lv)
			lv = nt->level[i];
	nt->levels = lv;
}
