/* starter — the case vibreport --init writes: two masses, two springs, a
 * dashpot, modal damping, a force and one analysis, every line commented,
 * that runs as written (tests/run-world.sh checks it with --check).  The
 * case file's own vocabulary, so it sits beside the case parser. */
#include "starter.h"

#include <stdio.h>
#include <string.h>

static const char text[] =
	"# NAME: a starting case for vibreport, written by vibreport --init.  Edit the\n"
	"# numbers and names, then run\n"
	"#   vibreport --check NAME.yaml    validate and solve, write nothing\n"
	"#   vibreport NAME.yaml            the report and data in out/NAME/\n"
	"# Values are SI unless they carry a unit: \"2 kN/m\", \"30 kg\", \"1450 rpm\".\n"
	"title: NAME, a machine on its mounts with an assembly above it\n"
	"description: Two masses, two springs, a dashpot in the mounts and modal damping, driven at the running "
	"speed.\n"
	"masses:                     # one translation each (kind: rotation makes a disc: inertia, N m/rad, torques)\n"
	"  - {name: body, label: Machine body, mass: 120}              # kg\n"
	"  - {name: top, label: Top assembly, mass: 30}                # kg\n"
	"springs:                    # between two masses, or a mass and the ground\n"
	"  - {name: mounts, between: [body, ground], stiffness: 4.0e5, damping: 800}  # N/m; the dashpot N s/m\n"
	"  - {name: link, between: [body, top], stiffness: 1.5e5}                     # N/m\n"
	"damping: {ratio: 0.02}      # the modal damping ratio of every mode, besides the dashpots\n"
	"excitation:\n"
	"  speed_rpm: 1450           # the running speed (or omega: rad/s, frequency_hz: Hz)\n"
	"  forces:\n"
	"    - {at: body, amplitude: 200}    # N: F sin(w t); unbalance: m e (kg m) for a rotating one\n"
	"analysis:\n"
	"  frequency_response: {from: 1, to: 100}   # Hz; the speed sweep, start-up and what-ifs run by default\n";

/* A name that reads the same in a YAML comment and a plain scalar. */
static int plain(const char *s)
{
	if (!*s || strlen(s) > 60)
		return 0;
	for (; *s; s++)
		if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') || *s == '-' ||
		      *s == '_' || *s == '.'))
			return 0;
	return 1;
}

size_t vr_starter_case(const char *name, char *buf, size_t size)
{
	const char *nm = plain(name) ? name : "new-case";
	size_t o = 0, ln = strlen(nm);
	for (const char *p = text; *p; p++) {
		if (!strncmp(p, "NAME", 4)) {
			if (o + ln < size)
				memcpy(buf + o, nm, ln);
			o += ln;
			p += 3;
			continue;
		}
		if (o + 1 < size)
			buf[o] = *p;
		o++;
	}
	if (size)
		buf[o < size ? o : size - 1] = 0;
	return o;
}
