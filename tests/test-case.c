/* The case parser, the assembly, and results.json read back with libyaml. */
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <yaml.h>

#include "analyse.h"
#include "case.h"
#include "caseload.h"
#include "caseset.h"
#include "caseschema.h"
#include "cost.h"
#include "schema.h"
#include "check.h"
#include "pipeline.h"
#include "csv.h"
#include "export.h"
#include "modal.h"
#include "mtx.h"
#include "model.h"
#include "output.h"
#include "results.h"

static void test_numbers(void)
{
	static const struct {
		const char *s; /* input */
		int ok;	       /* accepted */
		double v;      /* value when accepted */
	} t[] = {
		{"0", 1, 0},	   {"50", 1, 50},    {"-2", 1, -2},	{"+3.5", 1, 3.5},
		{"2.0e5", 1, 2e5}, {".5", 1, 0.5},   {"1E-3", 1, 1e-3}, {"4.9e-324", 1, 4.9e-324},
		{"", 0, 0},	   {"abc", 0, 0},    {"0x10", 0, 0},	{"nan", 0, 0},
		{".nan", 0, 0},	   {"inf", 0, 0},    {"-.inf", 0, 0},	{"1e999", 0, 0},
		{"-1e999", 0, 0},  {"1e-999", 0, 0}, {"5kg", 0, 0},	{"1,5", 0, 0},
		{" 5", 0, 0},	   {"5 ", 0, 0},     {"1_000", 0, 0},	{"--1", 0, 0},
		{".", 0, 0},	   {"e5", 0, 0},     {"0x1p3", 0, 0},
	};
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
		double v = -12345;
		const char *why = NULL;
		bool ok = vr_schema_parse_number(t[i].s, &v, &why);
		CHECK(ok == (bool)t[i].ok, "parse_number(\"%s\") %s", t[i].s, ok ? "accepted" : why);
		if (ok && t[i].ok)
			CHECK(v == t[i].v, "parse_number(\"%s\") = %g", t[i].s, v);
		if (!ok)
			CHECK(why && *why, "a reason for \"%s\"", t[i].s);
	}
}

static struct vr_case *load(const char *root, const char *name)
{
	char path[1024];
	snprintf(path, sizeof path, "%s/cases/%s", root, name);
	struct vr_diag d = {0};
	struct vr_case *c = NULL;
	CHECK(vr_caseload_file(path, &c, &d) == VR_OK, "%s: %s", name, d.msg);
	return c;
}

static void test_assembly(const char *root)
{
	struct vr_case *paper = load(root, "lathe-paper.yaml"), *lathe = load(root, "lathe.yaml");
	if (!paper || !lathe)
		return;
	struct vr_diag d = {0};
	struct vr_model *mp, *ml;
	CHECK(vr_model_assemble(paper, &mp, &d) == VR_OK, "%s", d.msg);
	CHECK(vr_model_assemble(lathe, &ml, &d) == VR_OK, "%s", d.msg);
	size_t n = 6;
	CHECK(paper->n == 6 && lathe->n == 6, "six DOF");
	CHECK(mp->K[3 * n + 3] == 20e5, "printed K44 = 20e5");
	CHECK(ml->K[3 * n + 3] == 14e5, "assembled K44 = k1+..+k5 = 14e5");
	int differ = 0;
	for (size_t i = 0; i < n * n; i++) {
		differ += mp->K[i] != ml->K[i];
		CHECK(mp->M[i] == ml->M[i], "same mass matrix");
	}
	CHECK(differ == 1, "the printed K differs from the springs in one entry only (%d)", differ);
	CHECK(paper->omega == 2 * M_PI * 1750 / 60, "1750 rpm = 183.26 rad/s");
	CHECK(fabs(paper->omega - 183.26) < 5e-3, "omega as printed");
	CHECK(paper->force_amp[0] == 50 && paper->force_amp[4] == 20 && paper->force_amp[5] == 20 &&
		      paper->force_amp[1] == 0,
	      "forces 50/0/0/0/20/20");
	CHECK(vr_case_find_dof(lathe, "Bed") == 3 && vr_case_find_dof(lathe, "bed") == 3, "DOF found by name or label");
	vr_model_free(mp);
	vr_model_free(ml);
	vr_case_free(paper);
	vr_case_free(lathe);
}

/* Find a mapping value by key in a libyaml document. */
static yaml_node_t *get(yaml_document_t *doc, yaml_node_t *map, const char *key)
{
	if (!map || map->type != YAML_MAPPING_NODE)
		return NULL;
	for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
		yaml_node_t *k = yaml_document_get_node(doc, p->key);
		if (k->type == YAML_SCALAR_NODE && !strcmp((char *)k->data.scalar.value, key))
			return yaml_document_get_node(doc, p->value);
	}
	return NULL;
}

static double item(yaml_document_t *doc, yaml_node_t *seq, size_t i)
{
	if (!seq || seq->type != YAML_SEQUENCE_NODE ||
	    (size_t)(seq->data.sequence.items.top - seq->data.sequence.items.start) <= i)
		return (double)NAN;
	yaml_node_t *v = yaml_document_get_node(doc, seq->data.sequence.items.start[i]);
	return v->type == YAML_SCALAR_NODE ? strtod((char *)v->data.scalar.value, NULL) : (double)NAN;
}

static void test_results_json(const char *root)
{
	struct vr_case *c = load(root, "lathe-paper.yaml");
	if (!c)
		return;
	struct vr_diag d = {0};
	struct vr_model *model = NULL;
	struct vr_modal *m = NULL;
	struct vr_harmonic *h = NULL;
	struct vr_out *o = NULL;
	char dir[] = "/tmp/vr-test-XXXXXX";
	CHECK(mkdtemp(dir) != NULL, "mkdtemp");
	CHECK(vr_model_assemble(c, &model, &d) == VR_OK && vr_modal_solve(6, model->M, model->K, &m, &d) == VR_OK &&
		      vr_response_harmonic(6, model->M, model->K, NULL, m, c->zeta, c->force_re, c->force_im, c->omega,
					   &h, &d) == VR_OK,
	      "pipeline: %s", d.msg);
	struct vr_results r = {.c = c, .model = model, .modes = m, .h = h};
	CHECK(vr_out_new(dir, &o, &d) == VR_OK, "%s", d.msg);
	CHECK(vr_export_json(o, &r, &d) == VR_OK && vr_csv_write(o, &r, &d) == VR_OK, "%s", d.msg);
	char path[1400];
	snprintf(path, sizeof path, "%s/results.json", dir);
	CHECK(access(path, F_OK) != 0, "nothing under the final name before commit");
	CHECK(vr_out_commit(o, NULL, 0, &d) == VR_OK, "%s", d.msg);
	vr_out_free(o);

	FILE *f = fopen(path, "rb");
	CHECK(f != NULL, "results.json exists after commit");
	yaml_parser_t p;
	yaml_document_t doc;
	yaml_parser_initialize(&p);
	yaml_parser_set_input_file(&p, f);
	CHECK(yaml_parser_load(&p, &doc), "results.json parses");
	yaml_node_t *rootn = yaml_document_get_root_node(&doc);
	yaml_node_t *fmt = get(&doc, rootn, "format"), *dof = get(&doc, rootn, "dof");
	CHECK(fmt && !strcmp((char *)fmt->data.scalar.value, "vibreport-results"), "format");
	CHECK(dof && !strcmp((char *)dof->data.scalar.value, "6"), "dof");
	yaml_node_t *w = get(&doc, get(&doc, rootn, "natural_frequencies"), "rad_s");
	for (size_t k = 0; k < 6; k++)
		CHECK(item(&doc, w, k) == m->omega[k], "omega %zu round-trips exactly", k + 1);
	yaml_node_t *amp = get(&doc, get(&doc, rootn, "response"), "amplitude");
	for (size_t k = 0; k < 6; k++)
		CHECK(item(&doc, amp, k) == h->amp[k], "amplitude %zu round-trips exactly", k + 1);
	yaml_node_t *g = get(&doc, rootn, "degenerate_groups");
	CHECK(g && g->type == YAML_SEQUENCE_NODE && g->data.sequence.items.top - g->data.sequence.items.start == 1,
	      "one degenerate group");
	if (g && g->type == YAML_SEQUENCE_NODE && g->data.sequence.items.top > g->data.sequence.items.start) {
		yaml_node_t *g0 = yaml_document_get_node(&doc, g->data.sequence.items.start[0]);
		CHECK(item(&doc, g0, 0) == 2 && item(&doc, g0, 3) == 5, "group is modes 2..5");
	}
	yaml_node_t *largest = get(&doc, get(&doc, rootn, "response"), "largest");
	CHECK(largest && !strcmp((char *)largest->data.scalar.value, "headstock"), "largest");
	yaml_document_delete(&doc);
	yaml_parser_delete(&p);
	fclose(f);

	/* an output abandoned before commit leaves nothing behind */
	char dir2[1200];
	snprintf(dir2, sizeof dir2, "%s/abandoned", dir);
	CHECK(vr_out_new(dir2, &o, &d) == VR_OK, "%s", d.msg);
	FILE *t;
	CHECK(vr_out_open(o, "figures/x.svg", &t, &d) == VR_OK, "%s", d.msg);
	fputs("partial", t);
	vr_out_free(o);
	snprintf(path, sizeof path, "%s/figures", dir2);
	DIR *dd = opendir(path);
	int files = 0;
	for (struct dirent *e; dd && (e = readdir(dd));)
		files += e->d_name[0] != '.' || strlen(e->d_name) > 2;
	if (dd)
		closedir(dd);
	CHECK(files == 0, "abandoned output left %d files", files);

	char cmd[1500];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	CHECK(system(cmd) == 0, "cleanup");
	vr_harmonic_free(h);
	vr_modal_free(m);
	vr_model_free(model);
	vr_case_free(c);
}

/* The floor load is one function of the model: every sweep point and every
 * what-if of lathe-floor (the floor moving under k6, k7) equals lathe's
 * (forces k6 y, k7 y on the legs), but for those that change k6 or k7: a
 * stiffer grounded spring takes more of a moving floor, where the lathe's
 * leg forces stay as they are.  Before the floor load was one function, the
 * small what-ifs took it from the row sums of the variant's total damping,
 * modal part included, and the tuned absorber left the tool post at
 * 0.942 um against 0.333 um.  Both run undamped: modal damping acts on the
 * motion relative to the floor, so on a moving floor it pushes too (C_m
 * x_s, response.h), which the lathe's fixed leg forces do not. */
static void test_floor_what_ifs(const char *root)
{
	char pa[1024], pb[1024];
	snprintf(pa, sizeof pa, "%s/cases/lathe.yaml", root);
	snprintf(pb, sizeof pb, "%s/cases/lathe-floor.yaml", root);
	static const char *const undamped[] = {"damping.ratio=0"};
	struct vr_analyse_opts o = {.plan = VR_NEED_ALL, .sets = undamped, .nsets = 1};
	struct vr_run *a = NULL, *b = NULL;
	struct vr_diag d = {0};
	CHECK(vr_analyse(pa, NULL, 0, &o, &a, &d) == VR_OK && vr_analyse(pb, NULL, 0, &o, &b, &d) == VR_OK, "%s",
	      d.msg);
	vr_diag_free(&d);
	if (!a || !b || !a->measures || !b->measures || !a->speed || !b->speed || !a->frf || !b->frf) {
		CHECK(false, "both lathes have their measures and sweeps");
		goto done;
	}
	double worst = 0;
	const struct vr_measures *ma = a->measures, *mb = b->measures;
	size_t same = 0;
	CHECK(ma->nmeas == mb->nmeas, "as many what-ifs (%zu, %zu)", ma->nmeas, mb->nmeas);
	for (size_t i = 0; i < ma->nmeas; i++) {
		const struct vr_measure *x = &ma->meas[i], *y = NULL;
		for (size_t k = 0; k < mb->nmeas; k++)
			y = !strcmp(mb->meas[k].what, x->what) ? &mb->meas[k] : y;
		CHECK(y != NULL, "lathe-floor has the what-if '%s'", x->what);
		if (!y || strstr(x->what, "ground)"))
			continue;
		same++;
		for (size_t j = 0; j < ma->n + (x->absorber_amp > 0); j++)
			worst = fmax(worst, fabs(y->amp[j] / x->amp[j] - 1));
	}
	CHECK(same >= 16 && worst < 1e-9, "%zu what-ifs of lathe-floor equal lathe's (%.1e)", same, worst);
	const struct vr_sweep *sa[2] = {a->speed, a->frf}, *sb[2] = {b->speed, b->frf};
	worst = 0;
	for (int s = 0; s < 2; s++)
		for (size_t p = 0; p < sa[s]->npts * sa[s]->nkeep && sa[s]->npts == sb[s]->npts; p++)
			worst = fmax(worst, fabs(sb[s]->amp[p] / sa[s]->amp[p] - 1));
	CHECK(worst < 1e-9, "the run-up and frequency response of lathe-floor equal lathe's (%.1e)", worst);
done:
	vr_run_free(a);
	vr_run_free(b);
}

/* Floor motion y under k6, k7 is the same as forces k6 y, k7 y on the legs:
 * cases/lathe-floor.yaml must reproduce cases/lathe.yaml exactly. */
static void test_base_excitation(const char *root)
{
	struct vr_case *a = load(root, "lathe.yaml"), *b = load(root, "lathe-floor.yaml");
	struct vr_diag d = {0};
	struct vr_model *ma = NULL, *mb = NULL;
	if (!a || !b)
		goto done;
	CHECK(b->base_given && vr_case_base_peak(b) > 0 && b->nsupports == 1, "base motion parsed");
	CHECK(vr_model_assemble(a, &ma, &d) == VR_OK && vr_model_assemble(b, &mb, &d) == VR_OK, "%s", d.msg);
	for (size_t j = 0; ma && mb && j < 6; j++) {
		CHECK_CLOSE(mb->f_re[j], ma->f_re[j], 1e-12, 1e-12, "equivalent force of the floor motion");
		CHECK(fabs(mb->f_im[j]) < 1e-12, "in phase");
	}
	CHECK(mb && mb->k_ground[4] == 3e5 && mb->k_ground[3] == 0, "ground stiffness per DOF");
done:
	vr_model_free(ma);
	vr_model_free(mb);
	vr_case_free(a);
	vr_case_free(b);
}

/* Matrix-form DOFs may be {name, label}: the name for references, the
 * label for the report; and the report: front matter is kept as written. */
static void test_matrix_labels(void)
{
	static const char y[] = "title: two storeys\n"
				"report: {project: P-1, date: 2026-02-28}\n"
				"matrices:\n"
				"  labels: [{name: s1, label: First floor}, s2]\n"
				"  mass: [1000, 800]\n"
				"  stiffness: [[2.0e6, -1.0e6], [-1.0e6, 1.0e6]]\n"
				"excitation: {frequency_hz: 2, forces: [{at: s2, amplitude: 100}]}\n";
	struct vr_case *c = NULL;
	struct vr_diag d = {0};
	CHECK(vr_caseload_bytes("labels.yaml", (const unsigned char *)y, sizeof y - 1, &c, &d) == VR_OK, "%s", d.msg);
	if (c) {
		CHECK(!strcmp(c->names[0], "s1") && !strcmp(c->labels[0], "First floor"), "s1 labelled '%s'",
		      c->labels[0]);
		CHECK(!strcmp(c->names[1], "s2") && !strcmp(c->labels[1], "s2"), "s2 is its own label");
		CHECK(c->front.project && !strcmp(c->front.project, "P-1") && !strcmp(c->front.date, "2026-02-28"),
		      "front matter kept");
	}
	vr_case_free(c);
	vr_diag_free(&d);
}

/* Matrix Market as SciPy's and MATLAB's readers take it: repeated
 * coordinate entries are summed (with a warning that says so), a value is
 * read whole however long its line. */
static void test_mtx_reading(void)
{
	char long_value[200];
	snprintf(long_value, sizeof long_value, "4.%0130de2", 0); /* 4.000...0e2 = 400, 134 characters */
	char text[600];
	snprintf(text, sizeof text,
		 "%%%%MatrixMarket matrix coordinate real symmetric\n%% a comment\n3 3 5\n1 1 200\n1 1 100\n2 1 "
		 "-100\n2 2 %s\n3 3 50\n",
		 long_value);
	struct vr_diag d = {0};
	size_t n = 0;
	double *A = NULL;
	CHECK(vr_mtx_parse("K.mtx", text, strlen(text), "stiffness", 1, &n, &A, &d) == VR_OK && n == 3, "%s", d.msg);
	if (A) {
		CHECK(A[0] == 300, "(1,1) = 200 + 100 summed (%g)", A[0]);
		CHECK(A[4] == 400, "(2,2) read whole from a %zu-character value (%g)", strlen(long_value), A[4]);
		CHECK(A[1] == -100 && A[3] == -100 && A[8] == 50, "the rest as written, mirrored");
	}
	CHECK(d.nwarn == 1 && strstr(d.warn[0].msg, "1 duplicate entry summed"), "the sum is said (%s)",
	      d.nwarn ? d.warn[0].msg : "no warning");
	free(A);
	vr_diag_free(&d);
}

/* The generator refuses a table with an undescribed key (so no key of the
 * parser can go missing from the schema or the manual), names its path,
 * and writes the described ones' types as JSON Schema words. */
static void test_schema_generator(void)
{
	static const struct vr_type t_count = VR_T_COUNT(2, 9);
	static const struct vr_field inner[] = {{"ok", true, &t_count, NULL, "A count."},
						{"untyped", false, NULL, NULL, NULL}};
	static const struct vr_type t_inner = VR_T_MAP(inner);
	static const struct vr_field outer[] = {{"block", false, &t_inner, NULL, "A block."}};
	static const struct vr_type root = VR_T_MAP(outer);
	char *buf = NULL;
	size_t len = 0;
	struct vr_diag d = {0};
	FILE *m = open_memstream(&buf, &len);
	CHECK(vr_caseschema_json(m, &root, "t", &d) == VR_E_INTERNAL, "an untyped key refused");
	CHECK(!strcmp(d.msg, "key 'block.untyped' has no type in the parser's table (expected every key described)"),
	      "message: %s", d.msg);
	vr_diag_free(&d);
	fclose(m);
	free(buf);
	m = open_memstream(&buf, &len);
	CHECK(vr_caseschema_roff(m, &root, &d) == VR_E_INTERNAL, "the manual refuses it too");
	vr_diag_free(&d);
	fclose(m);
	free(buf);
	d = (struct vr_diag){0}; /* a diagnostic keeps its first error */
	static const char *const wrong[] = {"ok", "okay"};
	static const struct vr_keyset sets[] = {VR_KEYSET(VR_AT_MOST_ONE, wrong)};
	static const struct vr_type t_set = VR_T_MAP_SETS(inner, sets);
	m = open_memstream(&buf, &len);
	CHECK(vr_caseschema_json(m, &t_set, "t", &d) == VR_E_INTERNAL &&
		      !strcmp(d.msg, "a rule at 'the top' names 'okay', which is not one of its keys (expected keys of "
				     "its table)"),
	      "a rule naming no key refused: %s", d.msg);
	vr_diag_free(&d);
	fclose(m);
	free(buf);
	static const struct vr_field typed[] = {{"ok", true, &t_count, "3", "A count."}};
	static const struct vr_type t_typed = VR_T_MAP(typed);
	m = open_memstream(&buf, &len);
	CHECK(vr_caseschema_json(m, &t_typed, "t", &d) == VR_OK, "%s", d.msg);
	fclose(m);
	CHECK(strstr(buf, "\"type\": \"integer\",\n      \"minimum\": 2,\n      \"maximum\": 9") &&
		      strstr(buf, "\"required\": [\"ok\"]") && strstr(buf, "\"description\": \"A count. Default: 3.\""),
	      "schema words: %s", buf);
	free(buf);
}

/* Unlike kinds are never compared: a rigid body whose pitch (rad) is
 * numerically larger than its bounce (m) vibrates most in its bounce; a
 * torsional shaft's study parameters carry the rotation's units. */
static void test_kinds(const char *root)
{
	static const char y[] = "title: body\n"
				"bodies: [{name: b, mass: 10, inertia: 0.01}]\n"
				"springs: [{between: [{body: b, offset: -0.5}, ground], stiffness: 1e4},\n"
				"  {between: [{body: b, offset: 0.5}, ground], stiffness: 1e4}]\n"
				"damping: {ratio: 0.05}\n"
				"excitation: {omega: 10, forces: [{at: b, amplitude: 1, offset: 0.4}]}\n";
	struct vr_run *run = pipeline_text("body.yaml", y, 0);
	struct vr_diag d = {0};
	if (run) {
		CHECK(run->h->amp[1] > run->h->amp[0], "the pitch's radians outnumber the bounce's metres (%g, %g)",
		      run->h->amp[1], run->h->amp[0]);
		CHECK(vr_results_largest(&run->r) == 0, "the largest vibration is a translation's");
	}
	vr_run_free(run);
	char path[1024];
	snprintf(path, sizeof path, "%s/cases/torsional-shaft.yaml", root);
	struct vr_case *c = NULL;
	CHECK(vr_caseload_file(path, &c, &d) == VR_OK, "%s", d.msg);
	static const char *const want[][2] = {{"springs.s1.stiffness", "N·m/rad"},
					      {"springs.s1.damping", "N·m·s/rad"},
					      {"masses.d1.mass", "kg·m²"},
					      {"forces[0].amplitude", "N·m"}};
	for (size_t i = 0; c && i < 4; i++) {
		struct vr_param p;
		char why[200];
		CHECK(vr_caseset_resolve(c, want[i][0], &p, why, sizeof why) && !strcmp(p.unit, want[i][1]),
		      "%s in %s (%s)", want[i][0], want[i][1], p.unit);
	}
	vr_case_free(c);
	vr_diag_free(&d);
}

/* One validation whatever the path a value comes by: --set and a study
 * meet the case file's limits (masses and every physical value within
 * 1e-30 to 1e30 in SI, damping ratios up to 1000), with the same words. */
static void test_set_limits(const char *root)
{
	char path[1024];
	snprintf(path, sizeof path, "%s/tests/data/one-mass-reference.yaml", root);
	static const char *const sets[][2] = {
		{"masses.m.mass=1e-310", "outside 1e-30 to 1e30 (expected a physical value"},
		{"forces[0].amplitude=1e300", "outside 1e-30 to 1e30 (expected a physical value"},
		{"damping.ratio=1e300", "is above 1000 (expected a ratio of critical damping"},
		{"excitation.omega=1e31", "outside 1e-30 to 1e30 (expected a physical value"},
	};
	for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++) {
		struct vr_case *c = NULL;
		struct vr_diag d = {0};
		CHECK(vr_caseload_file(path, &c, &d) == VR_OK, "%s", d.msg);
		enum vr_status s = c ? vr_caseset_assign(c, sets[i][0], &d) : VR_E_INTERNAL;
		CHECK(s == VR_E_USAGE && strstr(d.msg, sets[i][1]), "--set %s refused as the case file would (%s)",
		      sets[i][0], d.msg);
		vr_case_free(c);
		vr_diag_free(&d);
	}
	static const char y[] = "title: study beyond the limits\n"
				"masses: [{name: m, mass: 2}]\n"
				"springs: [{name: k, between: [m, ground], stiffness: 800}]\n"
				"damping: {ratio: 0.1}\n"
				"excitation: {omega: 30, forces: [{at: m, amplitude: 3}]}\n"
				"study: {parameter: masses.m.mass, values: [1, 1e-40]}\n";
	struct vr_analyse_opts o = {0};
	struct vr_run *run = NULL;
	struct vr_diag d = {0};
	enum vr_status s = vr_analyse("study.yaml", (const unsigned char *)y, strlen(y), &o, &run, &d);
	CHECK(s == VR_E_DATA && d.line == 6 && strstr(d.msg, "outside 1e-30 to 1e30"),
	      "a study value beyond the limits is refused at the study's values (%zu: %s)", d.line, d.msg);
	vr_run_free(run);
	vr_diag_free(&d);
}

/* The cost estimate (cost.h) against its formula: a 10^4-value study of a
 * 500-mass chain is 10^4 x (10 n^3 + 11 n^3 + 8 n^2) operations beside the
 * run's own, refused above the ceiling unless analysis.allow_cost is true. */
static void test_cost(void)
{
	size_t cap = 200000, o = 0;
	char *y = malloc(cap);
	if (!y)
		abort();
	o += (size_t)snprintf(y + o, cap - o, "title: costly\nmasses:\n");
	for (int i = 0; i < 500; i++)
		o += (size_t)snprintf(y + o, cap - o, "  - {name: m%d, mass: 1}\n", i);
	o += (size_t)snprintf(y + o, cap - o, "springs:\n  - {name: k0, between: [m0, ground], stiffness: 1000}\n");
	for (int i = 1; i < 500; i++)
		o += (size_t)snprintf(y + o, cap - o, "  - {between: [m%d, m%d], stiffness: 1000}\n", i - 1, i);
	o += (size_t)snprintf(
		y + o, cap - o,
		"excitation: {omega: 10, forces: [{at: m0, amplitude: 1}]}\nanalysis: {allow_cost: true}\n"
		"study: {parameter: springs.k0.stiffness, values: [");
	for (int i = 0; i < 10000; i++)
		o += (size_t)snprintf(y + o, cap - o, "%s%d", i ? ", " : "", 1000 + i);
	o += (size_t)snprintf(y + o, cap - o, "]}\n");
	struct vr_case *c = NULL;
	struct vr_diag d = {0};
	CHECK(vr_caseload_bytes("costly.yaml", (const unsigned char *)y, o, &c, &d) == VR_OK, "%s", d.msg);
	if (c) {
		struct vr_cost k;
		vr_cost_estimate(c, 0, &k);
		double n = 500, run = 10 * n * n * n + 11 * n * n * n + 8 * n * n;
		CHECK_CLOSE(k.study, 1e4 * run, 1e-12, 0, "the study's operations");
		CHECK_CLOSE(k.total, 1e4 * run + run, 1e-12, 0, "the case's operations");
		CHECK(c->allow_cost && vr_cost_check(c, 0, &d) == VR_OK, "allow_cost: true lets it run");
		c->allow_cost = false;
		CHECK(vr_cost_check(c, 0, &d) == VR_E_DATA && strstr(d.msg, "for the study's values"), "refused: %s",
		      d.msg);
	}
	vr_case_free(c);
	vr_diag_free(&d);
	free(y);
}

int main(int argc, char **argv)
{
	test_cost();
	const char *root = argc > 1 ? argv[1] : ".";
	test_matrix_labels();
	test_mtx_reading();
	test_numbers();
	test_schema_generator();
	test_assembly(root);
	test_results_json(root);
	test_base_excitation(root);
	test_floor_what_ifs(root);
	test_kinds(root);
	test_set_limits(root);
	return check_summary("case");
}
