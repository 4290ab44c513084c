/* places — where the program's installed files are (see places.h). */
#include "places.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config.h"

static bool is_dir(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

void vr_places_templates(char *dir, size_t size)
{
	const char *env = getenv("VIBREPORT_TEMPLATES");
	char exe[4096], build[4096];
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
	exe[n > 0 ? n : 0] = 0;
	char *slash = strrchr(exe, '/');
	if (slash)
		*slash = 0;
	if (env && *env)
		snprintf(dir, size, "%s", env);
	else if (*exe && realpath(VR_BUILD_DIR, build) && !strcmp(exe, build))
		snprintf(dir, size, "%s", VR_TEMPLATE_DIR);
	else if (*exe && snprintf(dir, size, "%s/%s", exe, VR_REL_TEMPLATE_DIR) > 0 && is_dir(dir))
		return;
	else if (is_dir(VR_DATA_TEMPLATE_DIR))
		snprintf(dir, size, "%s", VR_DATA_TEMPLATE_DIR);
	else
		snprintf(dir, size, "%s", VR_TEMPLATE_DIR);
}

bool vr_places_schema(char *path, size_t size)
{
	char dir[4096], parent[4200], found[PATH_MAX];
	vr_places_templates(dir, sizeof dir);
	char *slash = strrchr(dir, '/');
	if (!slash || strcmp(slash, "/templates"))
		return false;
	*slash = 0;
	static const char *const where[] = {"case.schema.json", "docs/case.schema.json"};
	for (size_t i = 0; i < 2; i++) {
		snprintf(parent, sizeof parent, "%s/%s", dir, where[i]);
		if (realpath(parent, found) && strlen(found) < size) {
			snprintf(path, size, "%s", found);
			return true;
		}
	}
	return false;
}
