/* format — display numbers, SI prefixes, markup escaping, subscripts, and
 * the shortest round-trip writer; see format.h for the contract. */
#include "format.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const char *const subs[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
static const char *const sups[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

unsigned vr_format_control(const char *s, size_t *len)
{
	const unsigned char *p = (const unsigned char *)s;
	*len = 1;
	if (*p && (*p < 0x20 || *p == 0x7f))
		return *p;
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
 * the eigen-solve once a model's CSVs hold 10^7 of them.  Grisu2 (Loitsch,
 * "Printing floating-point numbers quickly and accurately", PLDI 2010) gives
 * digits that always read back to the same double, almost always the
 * shortest such, in integer arithmetic against a table of 10^k; no C library
 * on Debian provides it. */

struct diyfp {
	uint64_t f;
	int e;
};

/* 10^k for k = -348, -340, ..., 340: 64-bit normalised significand and
 * binary exponent, rounded to nearest (computed exactly with rationals) */
static const struct diyfp cached_pow10[87] = {
	{0xfa8fd5a0081c0288ull, -1220}, /* 10^-348 */
	{0xbaaee17fa23ebf76ull, -1193}, /* 10^-340 */
	{0x8b16fb203055ac76ull, -1166}, /* 10^-332 */
	{0xcf42894a5dce35eaull, -1140}, /* 10^-324 */
	{0x9a6bb0aa55653b2dull, -1113}, /* 10^-316 */
	{0xe61acf033d1a45dfull, -1087}, /* 10^-308 */
	{0xab70fe17c79ac6caull, -1060}, /* 10^-300 */
	{0xff77b1fcbebcdc4full, -1034}, /* 10^-292 */
	{0xbe5691ef416bd60cull, -1007}, /* 10^-284 */
	{0x8dd01fad907ffc3cull, -980},	/* 10^-276 */
	{0xd3515c2831559a83ull, -954},	/* 10^-268 */
	{0x9d71ac8fada6c9b5ull, -927},	/* 10^-260 */
	{0xea9c227723ee8bcbull, -901},	/* 10^-252 */
	{0xaecc49914078536dull, -874},	/* 10^-244 */
	{0x823c12795db6ce57ull, -847},	/* 10^-236 */
	{0xc21094364dfb5637ull, -821},	/* 10^-228 */
	{0x9096ea6f3848984full, -794},	/* 10^-220 */
	{0xd77485cb25823ac7ull, -768},	/* 10^-212 */
	{0xa086cfcd97bf97f4ull, -741},	/* 10^-204 */
	{0xef340a98172aace5ull, -715},	/* 10^-196 */
	{0xb23867fb2a35b28eull, -688},	/* 10^-188 */
	{0x84c8d4dfd2c63f3bull, -661},	/* 10^-180 */
	{0xc5dd44271ad3cdbaull, -635},	/* 10^-172 */
	{0x936b9fcebb25c996ull, -608},	/* 10^-164 */
	{0xdbac6c247d62a584ull, -582},	/* 10^-156 */
	{0xa3ab66580d5fdaf6ull, -555},	/* 10^-148 */
	{0xf3e2f893dec3f126ull, -529},	/* 10^-140 */
	{0xb5b5ada8aaff80b8ull, -502},	/* 10^-132 */
	{0x87625f056c7c4a8bull, -475},	/* 10^-124 */
	{0xc9bcff6034c13053ull, -449},	/* 10^-116 */
	{0x964e858c91ba2655ull, -422},	/* 10^-108 */
	{0xdff9772470297ebdull, -396},	/* 10^-100 */
	{0xa6dfbd9fb8e5b88full, -369},	/* 10^-92 */
	{0xf8a95fcf88747d94ull, -343},	/* 10^-84 */
	{0xb94470938fa89bcfull, -316},	/* 10^-76 */
	{0x8a08f0f8bf0f156bull, -289},	/* 10^-68 */
	{0xcdb02555653131b6ull, -263},	/* 10^-60 */
	{0x993fe2c6d07b7facull, -236},	/* 10^-52 */
	{0xe45c10c42a2b3b06ull, -210},	/* 10^-44 */
	{0xaa242499697392d3ull, -183},	/* 10^-36 */
	{0xfd87b5f28300ca0eull, -157},	/* 10^-28 */
	{0xbce5086492111aebull, -130},	/* 10^-20 */
	{0x8cbccc096f5088ccull, -103},	/* 10^-12 */
	{0xd1b71758e219652cull, -77},	/* 10^-4 */
	{0x9c40000000000000ull, -50},	/* 10^4 */
	{0xe8d4a51000000000ull, -24},	/* 10^12 */
	{0xad78ebc5ac620000ull, 3},	/* 10^20 */
	{0x813f3978f8940984ull, 30},	/* 10^28 */
	{0xc097ce7bc90715b3ull, 56},	/* 10^36 */
	{0x8f7e32ce7bea5c70ull, 83},	/* 10^44 */
	{0xd5d238a4abe98068ull, 109},	/* 10^52 */
	{0x9f4f2726179a2245ull, 136},	/* 10^60 */
	{0xed63a231d4c4fb27ull, 162},	/* 10^68 */
	{0xb0de65388cc8ada8ull, 189},	/* 10^76 */
	{0x83c7088e1aab65dbull, 216},	/* 10^84 */
	{0xc45d1df942711d9aull, 242},	/* 10^92 */
	{0x924d692ca61be758ull, 269},	/* 10^100 */
	{0xda01ee641a708deaull, 295},	/* 10^108 */
	{0xa26da3999aef774aull, 322},	/* 10^116 */
	{0xf209787bb47d6b85ull, 348},	/* 10^124 */
	{0xb454e4a179dd1877ull, 375},	/* 10^132 */
	{0x865b86925b9bc5c2ull, 402},	/* 10^140 */
	{0xc83553c5c8965d3dull, 428},	/* 10^148 */
	{0x952ab45cfa97a0b3ull, 455},	/* 10^156 */
	{0xde469fbd99a05fe3ull, 481},	/* 10^164 */
	{0xa59bc234db398c25ull, 508},	/* 10^172 */
	{0xf6c69a72a3989f5cull, 534},	/* 10^180 */
	{0xb7dcbf5354e9beceull, 561},	/* 10^188 */
	{0x88fcf317f22241e2ull, 588},	/* 10^196 */
	{0xcc20ce9bd35c78a5ull, 614},	/* 10^204 */
	{0x98165af37b2153dfull, 641},	/* 10^212 */
	{0xe2a0b5dc971f303aull, 667},	/* 10^220 */
	{0xa8d9d1535ce3b396ull, 694},	/* 10^228 */
	{0xfb9b7cd9a4a7443cull, 720},	/* 10^236 */
	{0xbb764c4ca7a44410ull, 747},	/* 10^244 */
	{0x8bab8eefb6409c1aull, 774},	/* 10^252 */
	{0xd01fef10a657842cull, 800},	/* 10^260 */
	{0x9b10a4e5e9913129ull, 827},	/* 10^268 */
	{0xe7109bfba19c0c9dull, 853},	/* 10^276 */
	{0xac2820d9623bf429ull, 880},	/* 10^284 */
	{0x80444b5e7aa7cf85ull, 907},	/* 10^292 */
	{0xbf21e44003acdd2dull, 933},	/* 10^300 */
	{0x8e679c2f5e44ff8full, 960},	/* 10^308 */
	{0xd433179d9c8cb841ull, 986},	/* 10^316 */
	{0x9e19db92b4e31ba9ull, 1013},	/* 10^324 */
	{0xeb96bf6ebadf77d9ull, 1039},	/* 10^332 */
	{0xaf87023b9bf0ee6bull, 1066},	/* 10^340 */
};

static struct diyfp diy_mul(struct diyfp a, struct diyfp b)
{
	/* the upper 64 bits of the 128-bit product, rounded, from 32-bit halves */
	const uint64_t m32 = 0xffffffffu;
	uint64_t ah = a.f >> 32, al = a.f & m32, bh = b.f >> 32, bl = b.f & m32;
	uint64_t hh = ah * bh, lh = al * bh, hl = ah * bl, ll = al * bl;
	uint64_t mid = (ll >> 32) + (hl & m32) + (lh & m32) + (1ull << 31);
	return (struct diyfp){hh + (hl >> 32) + (lh >> 32) + (mid >> 32), a.e + b.e + 64};
}

static struct diyfp diy_normalize(struct diyfp x)
{
	int s = __builtin_clzll(x.f);
	return (struct diyfp){x.f << s, x.e - s};
}

static void grisu_round(char *buf, int len, uint64_t delta, uint64_t rest, uint64_t ten_kappa, uint64_t wp_w)
{
	while (rest < wp_w && delta - rest >= ten_kappa &&
	       (rest + ten_kappa < wp_w || wp_w - rest > rest + ten_kappa - wp_w)) {
		buf[len - 1]--;
		rest += ten_kappa;
	}
}

/* The digits of v > 0 (finite) into buf, v = digits x 10^*K; returns their count. */
static int grisu2(double v, char *buf, int *K)
{
	static const uint64_t pow10[20] = {1ull,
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
					   1000000000000000000ull,
					   10000000000000000000ull};
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	uint64_t frac = bits & ((1ull << 52) - 1);
	int bexp = (int)(bits >> 52 & 0x7ff);
	struct diyfp w = bexp ? (struct diyfp){frac | 1ull << 52, bexp - 1075} : (struct diyfp){frac, -1074};
	/* the boundaries halfway to the neighbouring doubles */
	struct diyfp plus = diy_normalize((struct diyfp){(w.f << 1) + 1, w.e - 1});
	struct diyfp minus = w.f == 1ull << 52 && bexp > 1 ? (struct diyfp){(w.f << 2) - 1, w.e - 2}
							   : (struct diyfp){(w.f << 1) - 1, w.e - 1};
	minus.f <<= minus.e - plus.e;
	minus.e = plus.e;
	/* a cached power bringing the exponent into [-60, -32] */
	double dk = (-61 - plus.e) * 0.30102999566398114 + 347;
	int k = (int)dk;
	if (dk - k > 0)
		k++;
	unsigned index = (unsigned)((k >> 3) + 1);
	*K = -(-348 + (int)index * 8);
	struct diyfp c = cached_pow10[index];
	struct diyfp W = diy_mul(diy_normalize(w), c), Wp = diy_mul(plus, c), Wm = diy_mul(minus, c);
	Wm.f++;
	Wp.f--;
	uint64_t delta = Wp.f - Wm.f, wp_w = Wp.f - W.f;
	int shift = -Wp.e;
	uint64_t one = 1ull << shift;
	uint32_t p1 = (uint32_t)(Wp.f >> shift);
	uint64_t p2 = Wp.f & (one - 1);
	int kappa = 10, len = 0;
	while (kappa > 0 && pow10[kappa - 1] > p1)
		kappa--;
	while (kappa > 0) {
		uint32_t d = (uint32_t)(p1 / pow10[kappa - 1]);
		p1 %= (uint32_t)pow10[kappa - 1];
		if (d || len)
			buf[len++] = (char)('0' + d);
		kappa--;
		uint64_t rest = ((uint64_t)p1 << shift) + p2;
		if (rest <= delta) {
			*K += kappa;
			grisu_round(buf, len, delta, rest, pow10[kappa] << shift, wp_w);
			return len;
		}
	}
	for (;;) {
		p2 *= 10;
		delta *= 10;
		char d = (char)(p2 >> shift);
		if (d || len)
			buf[len++] = (char)('0' + d);
		p2 &= one - 1;
		kappa--;
		if (p2 < delta) {
			*K += kappa;
			grisu_round(buf, len, delta, p2, one, -kappa < 20 ? wp_w * pow10[-kappa] : 0);
			return len;
		}
	}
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
	int K, len = grisu2(v, digits, &K), point = len + K; /* value = 0.digits x 10^point */
	if (point > 0 && point <= 17) {			     /* 1234.5, 12000 */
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

/* The exact binary value scaled by 10^prec and rounded half to even, as
 * glibc's printf rounds: |d| = m 2^-sh with m < 2^53, and m 10^18 < 2^113
 * fits the 128 bits. */
__extension__ typedef unsigned __int128 vr_u128;

size_t vr_format_fixed(char *out, double d, int prec)
{
	if (!(fabs(d) < 0x1p53) || prec < 0 || prec > 18)
		return 0;
	int e;
	uint64_t m = (uint64_t)ldexp(frexp(fabs(d), &e), 53);
	int sh = 53 - e; /* >= 0: |d| < 2^53 */
	uint64_t p10 = 1;
	for (int i = 0; i < prec; i++)
		p10 *= 10;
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
