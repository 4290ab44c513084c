# Words of a PDF (poppler's `pdftotext -bbox` output) that overprint other
# words or leave the margins: the rule of ../shared/tools/pdf-layout-check.py
# (overlap more than 1 pt across and 2 pt down; margins 56 pt, bottom 62 pt,
# with room for the running head above and the footer below), and, beyond
# that tool, words across the footer's rule (text run into it).  Prints one
# line per defect; the caller counts them.
# usage: pdftotext -bbox FILE.pdf - | awk -v name=FILE -f layout-check.awk
function flush(   i, j, ox, oy) {
	for (i = 1; i <= n; i++) {
		if (x0[i] < 56 - 1 || x1[i] > pw - 56 + 1 || y0[i] < 56 - 1 - 12 || y1[i] > ph - 62 + 30)
			printf "%s p%d outside the margins at (%.0f,%.0f)-(%.0f,%.0f): '%s'\n", name, page, x0[i], y0[i], x1[i], y1[i], w[i]
		else if (y0[i] < ph - 62 + 14 && y1[i] > ph - 62 + 14 + 1) # the footer's rule, 14 pt below the text
			printf "%s p%d across the footer rule at (%.0f,%.0f)-(%.0f,%.0f): '%s'\n", name, page, x0[i], y0[i], x1[i], y1[i], w[i]
		for (j = i + 1; j <= n; j++) {
			ox = (x1[i] < x1[j] ? x1[i] : x1[j]) - (x0[i] > x0[j] ? x0[i] : x0[j])
			oy = (y1[i] < y1[j] ? y1[i] : y1[j]) - (y0[i] > y0[j] ? y0[i] : y0[j])
			if (ox > 1 && oy > 2)
				printf "%s p%d overlap '%s'@(%.0f,%.0f) '%s'@(%.0f,%.0f)\n", name, page, w[i], x0[i], y0[i], w[j], x0[j], y0[j]
		}
	}
	n = 0
}
function attr(s, key,   m) {
	if (match(s, key "=\"[-0-9.]+\"")) {
		m = substr(s, RSTART + length(key) + 2, RLENGTH - length(key) - 3)
		return m + 0
	}
	return 0
}
/<page / { flush(); page++; pw = attr($0, "width"); ph = attr($0, "height") }
/<word / {
	n++
	x0[n] = attr($0, "xMin"); y0[n] = attr($0, "yMin"); x1[n] = attr($0, "xMax"); y1[n] = attr($0, "yMax")
	t = $0; sub(/.*">/, "", t); sub(/<\/word>.*/, "", t); w[n] = t
}
END { flush() }
