/* mancase — the build's generator of vibreport-case(5).
 *
 * Copies a hand-written roff page, replacing the line @CASE_KEYS@ with the
 * case file's keys and @TEMPLATE_KEYS@ with a template's, both listed by
 * caseschema from the tables the parsers walk, and @PLACEHOLDERS@ with the
 * placeholders' registry: the manual cannot describe a key the parser does
 * not know, nor miss one.  Not installed; meson runs
 * it.  Writes OUT whole or not at all.
 * usage: mancase IN OUT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "caseload.h"
#include "caseschema.h"
#include "placeholders.h"
#include "template.h"

static int fail(const char *what, const char *file)
{
	fprintf(stderr, "mancase: %s%s%s\n", file ? file : "", file ? ": " : "", what);
	return 1;
}

int main(int argc, char **argv)
{
	if (argc != 3)
		return fail("usage: mancase IN OUT", NULL);
	FILE *in = fopen(argv[1], "r");
	if (!in)
		return fail("cannot open", argv[1]);
	char tmp[4200];
	snprintf(tmp, sizeof tmp, "%s.tmp", argv[2]);
	FILE *out = fopen(tmp, "w");
	if (!out) {
		fclose(in);
		return fail("cannot create", tmp);
	}
	char line[1024];
	struct vr_diag d = {0};
	enum vr_status s = VR_OK;
	while (!s && fgets(line, sizeof line, in)) {
		if (!strcmp(line, "@CASE_KEYS@\n"))
			s = vr_caseschema_roff(out, &vr_caseload_type, &d);
		else if (!strcmp(line, "@TEMPLATE_KEYS@\n"))
			s = vr_caseschema_roff(out, &vr_template_type, &d);
		else if (!strcmp(line, "@PLACEHOLDERS@\n"))
			vr_placeholders_roff(out);
		else
			fputs(line, out);
	}
	int bad = s || ferror(in) || fclose(out);
	fclose(in);
	if (bad) {
		remove(tmp);
		fail(s ? d.msg : "cannot write", argv[2]);
		vr_diag_free(&d);
		return 1;
	}
	return rename(tmp, argv[2]) ? fail("cannot rename into place", argv[2]) : 0;
}
