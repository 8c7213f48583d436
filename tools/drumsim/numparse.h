/* SPDX-License-Identifier: BSD-2-Clause */
/* numparse.h: number parsing that ignores the process locale (a decimal point is always '.').
 * strtod_l with a "C" locale object does the conversion; the global locale is never touched. */
#ifndef DRUMSIM_NUMPARSE_H
#define DRUMSIM_NUMPARSE_H

/* The whole of s (blanks around it allowed) must be a number. 0 on success, -1 otherwise.
 * Infinity and NaN are refused unless allow_nonfinite; overflow is always refused. */
int ds_parse_double(const char *s, double *out, int allow_nonfinite);
/* A number at the start of s; *end is set past it. No leading blanks are skipped. */
int ds_parse_double_prefix(const char *s, double *out, const char **end);
int ds_parse_long(const char *s, long *out);
int ds_parse_uint(const char *s, unsigned *out);

/* Makes the calling thread format and parse numbers in the "C" locale (uselocale), whatever
 * the global locale is or becomes (an FMU may call setlocale). */
void ds_use_c_locale(void);

#endif
