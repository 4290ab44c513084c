/* genopts — the build's writer of what the options table makes outside the program.
 *
 * vibreport(1) from its hand-written page, the line @OPTIONS@ replaced by
 * the OPTIONS section cliopts writes, and the bash, zsh and fish
 * completions, all from src/cli/cliopts.c's one table.  Not installed;
 * meson runs it.  Writes OUT whole or not at all.
 * usage: genopts man IN OUT | genopts bash|zsh|fish OUT
 */
#include <stdio.h>
#include <string.h>

#include "cliopts.h"

static int fail(const char *what, const char *file)
{
	fprintf(stderr, "genopts: %s%s%s\n", file ? file : "", file ? ": " : "", what);
	return 1;
}

int main(int argc, char **argv)
{
	const char *kind = argc > 1 ? argv[1] : "";
	bool man = !strcmp(kind, "man");
	if (argc != (man ? 4 : 3) || (!man && strcmp(kind, "bash") && strcmp(kind, "zsh") && strcmp(kind, "fish")))
		return fail("usage: genopts man IN OUT | genopts bash|zsh|fish OUT", NULL);
	const char *path = argv[argc - 1];
	FILE *in = man ? fopen(argv[2], "r") : NULL;
	if (man && !in)
		return fail("cannot open", argv[2]);
	char tmp[4200];
	snprintf(tmp, sizeof tmp, "%s.tmp", path);
	FILE *out = fopen(tmp, "w");
	if (!out) {
		if (in)
			fclose(in);
		return fail("cannot create", tmp);
	}
	if (man) {
		char line[1024];
		while (fgets(line, sizeof line, in))
			if (!strcmp(line, "@OPTIONS@\n"))
				vr_cliopts_roff(out);
			else
				fputs(line, out);
	} else if (!strcmp(kind, "bash")) {
		vr_cliopts_bash(out);
	} else if (!strcmp(kind, "zsh")) {
		vr_cliopts_zsh(out);
	} else {
		vr_cliopts_fish(out);
	}
	int bad = (in && ferror(in)) | fclose(out);
	if (in)
		fclose(in);
	if (bad) {
		remove(tmp);
		return fail("cannot write", path);
	}
	return rename(tmp, path) ? fail("cannot rename into place", path) : 0;
}
