/* fontprobe — whether drawing has a font (see fontprobe.h). */
#include "fontprobe.h"
#include "threads.h"

#include <fontconfig/fontconfig.h>

static int fonts_found(void)
{
	FcPattern *p = FcPatternCreate();
	FcObjectSet *os = FcObjectSetBuild(FC_FAMILY, (char *)NULL);
	FcFontSet *fs = p && os ? FcFontList(NULL, p, os) : NULL;
	int n = fs ? fs->nfont : 0;
	if (fs)
		FcFontSetDestroy(fs);
	if (os)
		FcObjectSetDestroy(os);
	if (p)
		FcPatternDestroy(p);
	return n;
}

static void *probe_run(void *arg)
{
	struct vr_fontprobe *fp = arg;
	fp->nfonts = fonts_found();
	return NULL;
}

void vr_fontprobe_start(struct vr_fontprobe *fp, bool needed)
{
	*fp = (struct vr_fontprobe){.joined = !needed, .nfonts = 1};
	if (needed)
		fp->started = vr_threads_start(&fp->thread, probe_run, fp);
}

void vr_fontprobe_wait(struct vr_fontprobe *fp)
{
	if (fp->joined)
		return;
	if (fp->started)
		pthread_join(fp->thread, NULL);
	else
		fp->nfonts = fonts_found();
	fp->joined = true;
}

enum vr_status vr_fontprobe_usable(struct vr_fontprobe *fp, struct vr_diag *d)
{
	vr_fontprobe_wait(fp);
	return fp->nfonts > 0 ? VR_OK
			      : vr_fail(d, VR_E_NOINPUT, NULL, 0, 0,
					"no font to draw with: fontconfig finds none (expected fonts-dejavu-core "
					"installed and FONTCONFIG_FILE, if set, naming a config with fonts; -f "
					"json,csv needs no font)");
}
