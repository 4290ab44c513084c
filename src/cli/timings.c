/* timings — the --timings line (see timings.h). */
#include "timings.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>

#include "diag.h"
#include "format.h"
#include "model.h"
#include "modal.h"

char *vr_timings_line(bool json, const char *path, const struct vr_run *run, double data, bool beside, double report)
{
	static const char *const names[] = {"load",	"solve", "response", "analyses (with their CSVs)",
					    "json+csv", "report"};
	static const char *const keys[] = {"load", "solve", "response", "analyses", "json_csv", "report"};
	double t[6] = {run->stage[VR_ST_LOAD],
		       run->stage[VR_ST_SOLVE],
		       run->stage[VR_ST_RESPONSE],
		       run->stage[VR_ST_ANALYSES],
		       data,
		       report},
	       total = 0;
	for (int i = 0; i < 6; i++)
		total += i == 4 && beside ? 0 : t[i];
	struct rusage ru;
	getrusage(RUSAGE_SELF, &ru);
	const struct vr_model *m = run->model;
	double n = (double)m->n, dense = 8 * n * (n * (m->C ? 3 : 2) + (double)run->modes->count) / 1048576,
	       peak = (double)ru.ru_maxrss / 1024;
	char *buf = NULL;
	size_t size = 0;
	FILE *f = open_memstream(&buf, &size);
	if (!f)
		return NULL;
	if (json) {
		fputs("{\"file\": ", f);
		vr_format_json_string(f, path);
		fputs(", \"severity\": \"note\", \"timings_s\": {", f);
		for (int i = 0; i < 6; i++)
			fprintf(f, "\"%s\": %.6f, ", keys[i], t[i]);
		fprintf(f,
			"\"total\": %.6f}, \"json_csv_beside_figures\": %s, \"peak_memory_mib\": %.1f, "
			"\"dense_matrices_mib\": %.3f}\n",
			total, beside ? "true" : "false", peak, dense);
	} else {
		vr_diag_put_safe(f, path); /* a path's terminal controls escaped, as in diagnostics */
		fputs(": timings:", f);
		for (int i = 0; i < 6; i++)
			fprintf(f, " %s %.3f s%s%s", names[i], t[i], i == 4 && beside ? " (beside the figures)" : "",
				i + 1 < 6 ? "," : "");
		fprintf(f,
			"; total %.3f s, solve %.1f %%; peak memory %.0f MiB, %.2f x the dense matrices (%.0f MiB)\n",
			total, total > 0 ? 100 * t[VR_ST_SOLVE] / total : 0, peak, dense > 0 ? peak / dense : 0, dense);
	}
	if (fclose(f)) {
		free(buf);
		return NULL;
	}
	return buf;
}
