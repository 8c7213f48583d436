/* SPDX-License-Identifier: BSD-2-Clause */
/* drum_root5 (src/drum_root5.h) against long-double powl: within 2 ulp of r^(1/5) over the
 * whole range the model feeds it (U^2 + u_reg^2 from 1e-18 to far beyond any flow), on
 * every exponent residue e mod 5 and at the ends of the mantissa interval [1, 2) where the
 * fit is weakest. 2 ulp: about ten roundings of 0.5 ulp, most of them damped by the
 * correction step (its header).
 *
 * drum_root5_start is written without a table or an integer division so that the projection
 * stepper's loops vectorize; it must give the bits of the plain formulation (the exponent
 * split by integer arithmetic, 2^(k/5) from a table), kept here as the reference, on every
 * biased exponent from the subnormals' 0 to 2046, or the stepper's results would move. */
#include "drum_root5.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static double worst_ulp, worst_r;
static long count, start_mismatch, start_count;

static double start_by_table(double r)
{
    static const double two_k5[5] = {1.0, 1.1486983549970351, 1.3195079107728942, 1.515716566510398,
                                     1.7411011265922482};
    uint64_t b;
    memcpy(&b, &r, sizeof b);
    const int e = (int)((b >> 52) & 0x7ff) - 1023;
    b = (b & UINT64_C(0x000fffffffffffff)) | UINT64_C(0x3ff0000000000000);
    double m;
    memcpy(&m, &b, sizeof m);
    const int q = (e + 1025) / 5 - 205;
    const int k = e - 5 * q;
    const double t = m - 1.5;
    double y = 0.0041277875176758847;
    y = y * t - 0.0079218799956158725;
    y = y * t + 0.015367067444867434;
    y = y * t - 0.038496867492678027;
    y = y * t + 0.14459783337661977;
    y = y * t + 1.0844710206605761;
    y *= two_k5[k];
    uint64_t s = (uint64_t)(q + 1023) << 52;
    double p2;
    memcpy(&p2, &s, sizeof p2);
    return y * p2;
}

static void check_start(double r)
{
    const double a = drum_root5_start(r), b = start_by_table(r);
    if (memcmp(&a, &b, sizeof a) != 0) {
        if (start_mismatch++ < 5) printf("FAIL: drum_root5_start(%.17g) = %.17g, the table gives %.17g\n", r, a, b);
    }
    start_count++;
}

static void check(double r)
{
    const double got = drum_root5(r);
    const long double ref = powl((long double)r, 0.2L);
    const double refd = (double)ref;
    const double ulp = nextafter(refd, INFINITY) - refd;
    const double err = (double)(fabsl((long double)got - ref) / ulp);
    if (!(err <= worst_ulp)) {
        worst_ulp = err;
        worst_r = r;
    }
    count++;
}

int main(void)
{
    for (double r = 1e-18; r < 1e6; r *= 1.0000137) check(r);
    for (int e = -70; e <= 20; e++) {
        const double p = ldexp(1.0, e);
        check(p);
        check(nextafter(p, 0.0));
        check(nextafter(p, INFINITY));
        check(p * (2.0 - DBL_EPSILON));
    }
    check(DBL_MIN);
    check(1e300);
    /* every biased exponent, each with mantissas across [1, 2) and at its ends */
    for (uint64_t E = 0; E <= 2046; E++)
        for (uint64_t k = 0; k <= 64; k++) {
            const uint64_t mant = k == 64 ? UINT64_C(0x000fffffffffffff) : (k << 46) | (E * 2654435761u % 4096u);
            const uint64_t bits = (E << 52) | mant;
            double r;
            memcpy(&r, &bits, sizeof r);
            if (r > 0.0) check_start(r);
        }
    for (double r = 1e-18; r < 1e6; r *= 1.0001) check_start(r);
    printf("drum_root5_start: %ld values, %ld differ from the table's bits\n", start_count, start_mismatch);
    if (start_mismatch) return 1;
    printf("drum_root5: %ld values, worst %.3f ulp at r = %.17g\n", count, worst_ulp, worst_r);
    if (!(worst_ulp <= 2.0)) {
        printf("FAIL: worst error %.3f ulp above 2 ulp\n", worst_ulp);
        return 1;
    }
    return 0;
}
