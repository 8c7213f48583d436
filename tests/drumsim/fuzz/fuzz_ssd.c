/* SPDX-License-Identifier: BSD-2-Clause */
/* fuzz_ssd.c: libFuzzer target for the SystemStructure.ssd reader (an SSP's system) and its
 * look-ups. */
#include "ssd.h"
#include "util.h"

#include <stddef.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ssd_system s;
    char err[DS_ERRLEN];
    if (ssd_parse((const char *)data, size, &s, err) != 0) {
        if (!memchr(err, '\0', sizeof err) || strchr(err, '\n')) __builtin_trap(); /* one line, terminated */
        return 0;
    }
    for (size_t i = 0; i < s.nlinks; i++) {
        const ssd_component *a = s.links[i].start_elem ? ssd_find_component(&s, s.links[i].start_elem) : NULL;
        /* The reader checked every connection: both ends must be found again. */
        if (s.links[i].start_elem && !a) __builtin_trap();
        if (!ssd_find_connector(&s, a, s.links[i].start_conn)) __builtin_trap();
    }
    for (size_t i = 0; i < s.ncomps; i++)
        for (size_t j = 0; j < s.comps[i].nconns; j++)
            if (s.comps[i].conns[j].unit) ssd_find_unit(&s, s.comps[i].conns[j].unit);
    ssd_free(&s);
    return 0;
}
