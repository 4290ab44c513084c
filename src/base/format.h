/* format — the one place numbers and texts become characters.
 *
 * Display numbers for figures, tables and prose (significant digits or a
 * tick step, typeset ×10ⁿ, a real minus sign), SI prefixes, Pango-markup
 * escaping and Unicode subscripts; and the round-trip number writer of
 * results.json and the CSVs (shortest digits that read back to the same
 * double).  Plain functions of their arguments into caller buffers: no
 * allocation, no state, no Cairo, so the solver layer may word numbers too.
 */
#ifndef VR_FORMAT_H
#define VR_FORMAT_H

#include <stddef.h>
#include <stdio.h>

/* The display number formatter.  With step > 0: as many decimals as the step
 * needs (tick labels).  With step == 0: sig significant digits, switching to
 * "1.23×10⁻⁵" outside [1e-3, 1e5); a negative sig trims trailing zeros.
 * Negative numbers get a real minus sign. */
void vr_format_num(char *buf, size_t size, double v, double step, int sig);

/* v always as m×10ⁿ with sig significant digits (negative sig: trailing
 * zeros dropped), as vr_format_num writes it outside [1e-3, 1e5). */
void vr_format_sci(char *buf, size_t size, double v, int sig);

/* Scale for an SI prefix so max |v| * scale falls in [1, 1000); *prefix is
 * "", "m", "µ", "n", "k" or "M". */
double vr_format_si(double maxabs, const char **prefix);

/* "10" followed by the superscript digits of e ("10⁻³"), into buf. */
void vr_format_pow10(char *buf, size_t size, long e);

/* Escape text for Pango markup into buf. */
void vr_format_escape(char *buf, size_t size, const char *s);

/* What a terminal or a PDF viewer acts on, at s: a C0 control, DEL, or
 * a bidi override or isolate (U+202A-202E, U+2066-2069).  Its code point,
 * and its bytes into *len; 0 for anything else. */
unsigned vr_format_control(const char *s, size_t *len);

/* The bytes of the UTF-8 character at s (1 to 4), or 0 where s is not
 * valid UTF-8. */
size_t vr_format_utf8_len(const char *s);

/* Digits to Unicode subscripts ("x" + 12 -> "x₁₂"). */
void vr_format_subscript(char *buf, size_t size, const char *base, size_t k);

/* A finite double as the shortest decimal that reads back to it, in the
 * plain or the e-notation that JSON and CSV accept ("0.05", "1.25e-07");
 * out needs 32 bytes.  Returns the length. */
size_t vr_format_shortest(char *out, double v);

/* v rounded to sig significant digits, the double that strtod reads from
 * printf's "%.{sig}g" of v, without printf for sig up to 15; v itself when
 * not finite or 0. */
double vr_format_round_digits(double v, int sig);

/* d with prec (0 to 18) digits after the point, byte for byte as printf's
 * "%.*f" writes it in the C locale; out needs 48 bytes.  Returns the
 * length, or 0 where |d| >= 2^53 or d is not finite (printf's to write). */
size_t vr_format_fixed(char *out, double d, int prec);

/* s as a JSON string, quotes included: UTF-8 kept whole, controls as
 * \u00XX, a byte that is not UTF-8 as U+FFFD. */
void vr_format_json_string(FILE *f, const char *s);

#endif
