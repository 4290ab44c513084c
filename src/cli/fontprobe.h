/* fontprobe — whether drawing has a font, asked beside the first case.
 *
 * fontconfig without a font (a FONTCONFIG_FILE naming a config without
 * fonts) crashes HarfBuzz mid-report, so a run that draws asks first.
 * fontconfig's first call reads its configuration and caches: it is asked
 * on a thread of its own while the first case is read, solved and
 * analysed, and the answer is waited for before anything is drawn or
 * forked.  The thread only calls fontconfig; the caller owns the struct.
 */
#ifndef VR_FONTPROBE_H
#define VR_FONTPROBE_H

#include <pthread.h>
#include <stdbool.h>

#include "diag.h"

struct vr_fontprobe {
	pthread_t thread;
	bool started, joined;
	int nfonts;
};

/* Ask beside the caller when needed (something is drawn); otherwise
 * answered at once, as if a font were found. */
void vr_fontprobe_start(struct vr_fontprobe *fp, bool needed);

/* The answer in fp->nfonts: waited for, or asked here. */
void vr_fontprobe_wait(struct vr_fontprobe *fp);

/* Whether drawing has a font; *d says why not (VR_E_NOINPUT). */
enum vr_status vr_fontprobe_usable(struct vr_fontprobe *fp, struct vr_diag *d);

#endif
