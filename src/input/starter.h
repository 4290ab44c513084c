/* starter — the commented case vibreport --init writes (see starter.c). */
#ifndef VR_STARTER_H
#define VR_STARTER_H

#include <stddef.h>

/* The starting case for a file called name (its stem; a name that is not
 * plain letters, digits, '-', '_' or '.' reads "new-case"), into buf as
 * snprintf does: the length it needs, NUL-terminated within size. */
size_t vr_starter_case(const char *name, char *buf, size_t size);

#endif
