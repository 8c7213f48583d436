/* drum_root5 (src/drum_root5.h) against long-double powl: within 2 ulp of r^(1/5) over the
 * whole range the model feeds it (U^2 + u_reg^2 from 1e-18 to far beyond any flow), on
 * every exponent residue e mod 5 and at the ends of the mantissa interval [1, 2) where the
 * fit is weakest. 2 ulp: about ten roundings of 0.5 ulp, most of them damped by the
 * correction step (its header). */
#include "drum_root5.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

static double worst_ulp, worst_r;
static long count;

static void check(double r)
{
    const double got = drum_root5(r);
    const long double ref = powl((long double)r, 0.2L);
    const double refd = (double)ref;
    const double ulp = nextafter(refd, INFINITY) - refd;
    const double err = (double)(fabsl((long double)got - ref) / ulp);
    if (!(err <= worst_ulp)) { worst_ulp = err; worst_r = r; }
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
    printf("drum_root5: %ld values, worst %.3f ulp at r = %.17g\n", count, worst_ulp, worst_r);
    if (!(worst_ulp <= 2.0)) {
        printf("FAIL: worst error %.3f ulp above 2 ulp\n", worst_ulp);
        return 1;
    }
    return 0;
}
