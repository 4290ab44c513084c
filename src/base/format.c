/* format — display numbers, SI prefixes, markup escaping, subscripts, and
 * the shortest round-trip writer; see format.h for the contract. */
#include "format.h"
#include "format_pow5.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const subs[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
static const char *const sups[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

unsigned vr_format_control(const char *s, size_t *len)
{
	const unsigned char *p = (const unsigned char *)s;
	*len = 1;
	if (*p && (*p < 0x20 || *p == 0x7f))
		return *p;
	*len = 2;
	if (p[0] == 0xc2 && p[1] >= 0x80 && p[1] <= 0x9f) /* C1 controls: U+009B is a CSI as ESC [ is */
		return p[1];
	*len = 3;
	if (p[0] == 0xe2 && p[1] == 0x80 && p[2] >= 0xaa && p[2] <= 0xae)
		return 0x2000u + (p[2] - 0x80u);
	if (p[0] == 0xe2 && p[1] == 0x81 && p[2] >= 0xa6 && p[2] <= 0xa9)
		return 0x2040u + (p[2] - 0x80u);
	*len = 0;
	return 0;
}

size_t vr_format_utf8_len(const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	size_t n = p[0] < 0x80		   ? 1
		   : (p[0] & 0xe0) == 0xc0 ? 2
		   : (p[0] & 0xf0) == 0xe0 ? 3
		   : (p[0] & 0xf8) == 0xf0 ? 4
					   : 0;
	if (!n || (n == 2 && p[0] < 0xc2) || (n == 4 && p[0] > 0xf4))
		return 0; /* a continuation byte, an overlong lead, or beyond U+10FFFF */
	for (size_t i = 1; i < n; i++)
		if ((p[i] & 0xc0) != 0x80)
			return 0;
	unsigned cp = n == 1 ? p[0] : n == 2 ? 0 : n == 3 ? ((p[0] & 0x0fu) << 12 | (p[1] & 0x3fu) << 6) : 0;
	if (n == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff)))
		return 0; /* overlong, or a surrogate */
	if (n == 4 && ((p[0] == 0xf0 && p[1] < 0x90) || (p[0] == 0xf4 && p[1] > 0x8f)))
		return 0;
	return n;
}

void vr_format_escape(char *buf, size_t size, const char *s)
{
	size_t o = 0;
	while (*s) {
		const char *rep = *s == '&' ? "&amp;" : *s == '<' ? "&lt;" : *s == '>' ? "&gt;" : NULL;
		size_t n = vr_format_utf8_len(s), w = rep ? strlen(rep) : n ? n : 3;
		if (o + w + 1 > size)
			break; /* whole characters only: a cut one would void the whole text in Pango */
		if (rep)
			memcpy(buf + o, rep, w);
		else if (n)
			memcpy(buf + o, s, n);
		else
			memcpy(buf + o, "\xef\xbf\xbd", 3); /* U+FFFD for a byte that is not UTF-8 (a path) */
		o += w;
		s += n ? n : 1;
	}
	buf[o] = 0;
}

void vr_format_subscript(char *buf, size_t size, const char *base, size_t k)
{
	char digits[32];
	snprintf(digits, sizeof digits, "%zu", k);
	int o = snprintf(buf, size, "%s", base);
	for (const char *p = digits; *p && o >= 0 && (size_t)o < size; p++)
		o += snprintf(buf + o, size - (size_t)o, "%s", subs[*p - '0']);
}

static void minus(char *buf, size_t size)
{
	if (buf[0] != '-')
		return;
	size_t len = strlen(buf);
	if (len + 3 >= size)
		return;
	memmove(buf + 3, buf + 1, len);
	memcpy(buf, "\xe2\x88\x92", 3); /* U+2212 MINUS SIGN */
}

void vr_format_num(char *buf, size_t size, double v, double step, int sig)
{
	if (v == 0 || !isfinite(v)) {
		snprintf(buf, size, isfinite(v) ? "0" : "n/a");
		return;
	}
	if (step > 0) {
		int dec = (int)ceil(-log10(step) - 1e-9);
		if (dec < 0)
			dec = 0;
		snprintf(buf, size, "%.*f", dec, v);
		if (!strcmp(buf, "-0") || strspn(buf, "-0.") == strlen(buf))
			snprintf(buf, size, "0");
		minus(buf, size);
		return;
	}
	double a = fabs(v);
	int e = (int)floor(log10(a));
	bool trim = sig < 0; /* negative sig: drop trailing zeros (labels, not tables) */
	if (trim)
		sig = -sig;
	if (a >= 1e-3 && a < 1e5) {
		int dec = sig - 1 - e;
		snprintf(buf, size, "%.*f", dec < 0 ? 0 : dec, v);
		if (trim && strchr(buf, '.')) {
			char *z = buf + strlen(buf) - 1;
			while (*z == '0')
				*z-- = 0;
			if (*z == '.')
				*z = 0;
		}
		minus(buf, size);
		return;
	}
	vr_format_sci(buf, size, v, trim ? -sig : sig);
}

void vr_format_sci(char *buf, size_t size, double v, int sig)
{
	if (v == 0 || !isfinite(v)) {
		snprintf(buf, size, isfinite(v) ? "0" : "n/a");
		return;
	}
	bool trim = sig < 0;
	if (trim)
		sig = -sig;
	int e = (int)floor(log10(fabs(v)));
	double mant = v / pow(10, e);
	if (fabs(mant) >= 10 - 0.5 * pow(10, 1 - sig)) { /* 9.9996 rounds up to 10.00 */
		mant /= 10;
		e++;
	}
	snprintf(buf, size, "%.*f", sig - 1, mant);
	if (trim && strchr(buf, '.')) {
		char *z = buf + strlen(buf) - 1;
		while (*z == '0')
			*z-- = 0;
		if (*z == '.')
			*z = 0;
	}
	snprintf(buf + strlen(buf), size - strlen(buf), "×10");
	minus(buf, size);
	int o = (int)strlen(buf);
	char ed[16];
	snprintf(ed, sizeof ed, "%d", e);
	for (const char *p = ed; *p && (size_t)o + 4 < size; p++)
		o += snprintf(buf + o, size - (size_t)o, "%s", *p == '-' ? "⁻" : sups[*p - '0']);
}

double vr_format_si(double maxabs, const char **prefix)
{
	static const char *const names[] = {"n", "µ", "m", "", "k", "M"};
	if (!(maxabs > 0) || !isfinite(maxabs)) {
		*prefix = "";
		return 1;
	}
	int k = (int)floor(log10(maxabs) / 3 + 1e-9);
	if (k < -3)
		k = -3;
	if (k > 2)
		k = 2;
	*prefix = names[k + 3];
	return pow(10, -3 * k);
}

void vr_format_pow10(char *buf, size_t size, long e)
{
	char ed[24];
	snprintf(ed, sizeof ed, "%ld", e);
	int o = snprintf(buf, size, "10");
	for (const char *p = ed; *p && o >= 0 && (size_t)o + 4 < size; p++)
		o += snprintf(buf + o, size - (size_t)o, "%s", *p == '-' ? "⁻" : sups[*p - '0']);
}

/* ---- numbers ----------------------------------------------------------
 * glibc's printf("%.17g") costs about half a microsecond a number: more than
 * the eigen-solve once a model's CSVs hold 10^7 of them.  Ryu (Adams, "Ryu:
 * fast float-to-string conversion", PLDI 2018) gives the shortest digits
 * that read back to the same double, the nearest of them to it (ties to
 * even), in integer arithmetic against a table of powers of 5; no C library
 * on Debian provides it.  This follows the reference implementation's d2d
 * (github.com/ulfjack/ryu); tests/gen-pow5.py makes its tables. */

__extension__ typedef unsigned __int128 vr_u128;

/* 10^0 to 10^18: the shortest digits' count, vr_format_fixed's scale */
static const uint64_t pow10_u64[19] = {1ull,
				       10ull,
				       100ull,
				       1000ull,
				       10000ull,
				       100000ull,
				       1000000ull,
				       10000000ull,
				       100000000ull,
				       1000000000ull,
				       10000000000ull,
				       100000000000ull,
				       1000000000000ull,
				       10000000000000ull,
				       100000000000000ull,
				       1000000000000000ull,
				       10000000000000000ull,
				       100000000000000000ull,
				       1000000000000000000ull};

/* (m x mul) >> j, mul the 128 bits {low, high}, for 64 <= j < 192. */
static uint64_t ryu_mul_shift(uint64_t m, const uint64_t *mul, int j)
{
	vr_u128 b0 = (vr_u128)m * mul[0], b2 = (vr_u128)m * mul[1];
	return (uint64_t)(((b0 >> 64) + b2) >> (j - 64));
}

static unsigned ryu_pow5_factor(uint64_t v)
{
	unsigned n = 0;
	for (; v % 5 == 0; v /= 5)
		n++;
	return n;
}

/* ceil(log2(5^e)) (1 for e = 0), floor(log10(2^e)), floor(log10(5^e)), for
 * the exponents a double has */
static int ryu_pow5_bits(int e)
{
	return (int)(((uint32_t)e * 1217359) >> 19) + 1;
}

static int ryu_log10_pow2(int e)
{
	return (int)(((uint32_t)e * 78913) >> 18);
}

static int ryu_log10_pow5(int e)
{
	return (int)(((uint32_t)e * 732923) >> 20);
}

/* The interval of decimals that read back to the double mv 2^e2 (mv = 4
 * m2: two bits more, for the halfway points to its neighbours): its ends
 * vm, vp and the value vr as integers times 10^e10, and whether what the
 * scaling dropped of vm and vr was all zeros. */
struct ryu_scaled {
	uint64_t vr, vp, vm;
	int e10;
	bool vm_zeros, vr_zeros;
};

static struct ryu_scaled ryu_scale(uint64_t m2, int e2, unsigned mm_shift, bool accept)
{
	struct ryu_scaled s = {0};
	uint64_t mv = 4 * m2;
	const uint64_t *mul;
	int shift;
	if (e2 >= 0) {
		int q = ryu_log10_pow2(e2) - (e2 > 3);
		s.e10 = q;
		mul = pow5_inv[q]; /* 2^(bits(5^q) - 1 + 125) / 5^q */
		shift = -e2 + q + 124 + ryu_pow5_bits(q);
	} else {
		int q = ryu_log10_pow5(-e2) - (-e2 > 1), i = -e2 - q;
		s.e10 = q + e2;
		mul = pow5[i]; /* the top 125 bits of 5^i */
		shift = q - (ryu_pow5_bits(i) - 125);
	}
	s.vr = ryu_mul_shift(mv, mul, shift);
	s.vp = ryu_mul_shift(mv + 2, mul, shift);
	s.vm = ryu_mul_shift(mv - 1 - mm_shift, mul, shift);
	if (e2 >= 0) {
		unsigned q = (unsigned)s.e10;
		if (q <= 21) { /* only one of mv, mp, mm can be a multiple of 5 */
			if (mv % 5 == 0)
				s.vr_zeros = ryu_pow5_factor(mv) >= q;
			else if (accept)
				s.vm_zeros = ryu_pow5_factor(mv - 1 - mm_shift) >= q;
			else
				s.vp -= ryu_pow5_factor(mv + 2) >= q;
		}
	} else {
		unsigned q = (unsigned)(s.e10 - e2);
		if (q <= 1) { /* mv = 4 m2 has two zero bits at least */
			s.vr_zeros = true;
			if (accept)
				s.vm_zeros = mm_shift == 1;
			else
				s.vp--;
		} else if (q < 63) {
			s.vr_zeros = (mv & ((1ull << q) - 1)) == 0;
		}
	}
	return s;
}

/* The shortest in the interval: digits dropped while vp and vm still differ
 * above them, vr rounded by what was dropped.  Returns the digits, their
 * power of 10 in *e10. */
static uint64_t ryu_shortest(struct ryu_scaled s, bool accept, int *e10)
{
	int removed = 0;
	unsigned last = 0;
	uint64_t out;
	if (s.vm_zeros || s.vr_zeros) { /* rare: exact ties to mind */
		for (; s.vp / 10 > s.vm / 10; removed++) {
			s.vm_zeros &= s.vm % 10 == 0;
			s.vr_zeros &= last == 0;
			last = (unsigned)(s.vr % 10);
			s.vr /= 10, s.vp /= 10, s.vm /= 10;
		}
		for (; s.vm_zeros && s.vm % 10 == 0; removed++) {
			s.vr_zeros &= last == 0;
			last = (unsigned)(s.vr % 10);
			s.vr /= 10, s.vp /= 10, s.vm /= 10;
		}
		if (s.vr_zeros && last == 5 && s.vr % 2 == 0)
			last = 4; /* exactly ...50...0: to even */
		out = s.vr + ((s.vr == s.vm && (!accept || !s.vm_zeros)) || last >= 5);
	} else {
		bool up = false;
		if (s.vp / 100 > s.vm / 100) { /* two at once, most of the time */
			up = s.vr % 100 >= 50;
			s.vr /= 100, s.vp /= 100, s.vm /= 100;
			removed += 2;
		}
		for (; s.vp / 10 > s.vm / 10; removed++) {
			up = s.vr % 10 >= 5;
			s.vr /= 10, s.vp /= 10, s.vm /= 10;
		}
		out = s.vr + (s.vr == s.vm || up);
	}
	*e10 = s.e10 + removed;
	return out;
}

/* The digits of v > 0 (finite) into buf, v = digits x 10^*K; returns their count. */
static int shortest_digits(double v, char *buf, int *K)
{
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	uint64_t frac = bits & ((1ull << 52) - 1);
	unsigned bexp = (unsigned)(bits >> 52 & 0x7ff);
	/* two more bits, for the interval's ends */
	int e2 = bexp ? (int)bexp - 1023 - 52 - 2 : 1 - 1023 - 52 - 2;
	uint64_t m2 = bexp ? frac | 1ull << 52 : frac;
	bool accept = (m2 & 1) == 0;		    /* an even mantissa owns its ties */
	unsigned mm_shift = frac != 0 || bexp <= 1; /* 0: a power of 2, whose gap below is half */
	uint64_t d = ryu_shortest(ryu_scale(m2, e2, mm_shift, accept), accept, K);
	int t = (64 - __builtin_clzll(d | 1)) * 1233 >> 12; /* log10 from log2: the count or one less */
	int len = t + (t < 18 && d >= pow10_u64[t]);
	/* two digits a step, in two independent halves */
	static const char pairs[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
				    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
				    "8081828384858687888990919293949596979899";
	uint32_t lo = (uint32_t)(d % 100000000), hi = (uint32_t)(d / 100000000);
	char tmp[24];
	for (int i = 0; i < 4; i++, lo /= 100)
		memcpy(tmp + 22 - 2 * i, pairs + 2 * (lo % 100), 2);
	for (int i = 4; i < 8; i++, hi /= 100)
		memcpy(tmp + 22 - 2 * i, pairs + 2 * (hi % 100), 2);
	tmp[7] = (char)('0' + hi % 10); /* the 17th: d < 10^17 */
	memcpy(buf, tmp + 24 - len, (size_t)len);
	return len;
}

size_t vr_format_shortest(char *out, double v)
{
	char *o = out, digits[24];
	if (!isfinite(v))
		return (size_t)snprintf(out, 32, "%g", v); /* never written: the caller flags it */
	if (v == 0) {					   /* -0 too: a sign on nothing reads as a defect */
		memcpy(out, "0", 2);
		return 1;
	}
	if (v < 0) {
		*o++ = '-';
		v = -v;
	}
	int K, len = shortest_digits(v, digits, &K), point = len + K; /* value = 0.digits x 10^point */
	if (point > 0 && point <= 17) {				      /* 1234.5, 12000 */
		for (int i = 0; i < point; i++)
			*o++ = i < len ? digits[i] : '0';
		if (len > point) {
			*o++ = '.';
			for (int i = point; i < len; i++)
				*o++ = digits[i];
		}
	} else if (point <= 0 && point > -5) { /* 0.00123 */
		*o++ = '0';
		*o++ = '.';
		for (int i = point; i < 0; i++)
			*o++ = '0';
		for (int i = 0; i < len; i++)
			*o++ = digits[i];
	} else { /* 1.2345e-07, 1e+20 */
		*o++ = digits[0];
		if (len > 1) {
			*o++ = '.';
			for (int i = 1; i < len; i++)
				*o++ = digits[i];
		}
		int e = point - 1; /* as "e%+03d" writes it, without sprintf's 500 instructions */
		*o++ = 'e';
		*o++ = e < 0 ? '-' : '+';
		e = e < 0 ? -e : e;
		if (e >= 100)
			*o++ = (char)('0' + e / 100);
		*o++ = (char)('0' + e / 10 % 10);
		*o++ = (char)('0' + e % 10);
	}
	*o = 0;
	return (size_t)(o - out);
}

double vr_format_round_digits(double v, int sig)
{
	static const double p10[23] = {1e0,  1e1,  1e2,	 1e3,  1e4,  1e5,  1e6,	 1e7,  1e8,  1e9,  1e10, 1e11,
				       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
	if (!isfinite(v) || v == 0)
		return v;
	char digits[24], buf[40];
	int K, len = sig >= 1 && sig <= 15 ? shortest_digits(fabs(v), digits, &K) : 0;
	if (len && len <= sig)
		return v; /* v's own digits are fewer: the nearest sig digits are they */
	/* the first sig, rounded by the rest, where no decimal of sig + 1 digits
	 * can lie between v and its shortest digits (it would be shorter, or
	 * nearer), but for a tie in those digits: v's exact value decides it */
	bool tie = len && digits[sig] == '5';
	for (int i = sig + 1; tie && i < len; i++)
		tie = digits[i] == '0';
	int e = K + len - sig;
	if (len && !tie && e >= -22 && e <= 22) {
		uint64_t m = 0; /* at most 10^15: a double, as is 10^|e|, so one rounding */
		for (int i = 0; i < sig; i++)
			m = m * 10 + (uint64_t)(digits[i] - '0');
		m += digits[sig] >= '5';
		return copysign(e < 0 ? (double)m / p10[-e] : (double)m * p10[e], v);
	}
	snprintf(buf, sizeof buf, "%.*g", sig, v);
	return strtod(buf, NULL);
}

/* The exact binary value scaled by 10^prec and rounded half to even, as
 * glibc's printf rounds: |d| = m 2^-sh with m < 2^53, and m 10^18 < 2^113
 * fits the 128 bits. */
size_t vr_format_fixed(char *out, double d, int prec)
{
	if (!(fabs(d) < 0x1p53) || prec < 0 || prec > 18)
		return 0;
	int e;
	uint64_t m = (uint64_t)ldexp(frexp(fabs(d), &e), 53);
	int sh = 53 - e; /* >= 0: |d| < 2^53 */
	uint64_t p10 = pow10_u64[prec];
	vr_u128 n = (vr_u128)m * p10, q = 0;
	if (sh == 0) {
		q = n; /* an integer, 2^52 <= |d| < 2^53 */
	} else if (sh < 128) {
		q = n >> sh;
		vr_u128 r = n - (q << sh), half = (vr_u128)1 << (sh - 1);
		q += r > half || (r == half && (q & 1));
	} /* else n < 2^113 < half: 0 */
	char digits[48], *o = out;
	int len = 0;
	uint64_t ip = (uint64_t)(q / p10), fp = (uint64_t)(q % p10);
	for (int i = 0; i < prec; i++, fp /= 10)
		digits[len++] = (char)('0' + fp % 10);
	if (prec)
		digits[len++] = '.';
	do
		digits[len++] = (char)('0' + ip % 10);
	while (ip /= 10);
	if (signbit(d))
		*o++ = '-';
	while (len)
		*o++ = digits[--len];
	*o = 0;
	return (size_t)(o - out);
}

void vr_format_json_string(FILE *f, const char *s)
{
	fputc('"', f);
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		if (*p == '"' || *p == '\\')
			fprintf(f, "\\%c", *p);
		else if (*p < 0x20)
			fprintf(f, "\\u%04x", *p);
		else if (*p < 0x80)
			fputc(*p, f);
		else if (vr_format_utf8_len((const char *)p)) { /* JSON is UTF-8: a character whole */
			size_t n = vr_format_utf8_len((const char *)p);
			fwrite(p, 1, n, f);
			p += n - 1;
		} else {
			fputs("\\ufffd", f); /* a byte that is not UTF-8 (a path): the replacement character */
		}
	}
	fputc('"', f);
}
