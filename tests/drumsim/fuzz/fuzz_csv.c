/* SPDX-License-Identifier: BSD-2-Clause */
/* fuzz_csv.c: libFuzzer target for the CSV reader, the time check and table signals. */
#include "csv.h"
#include "input_signal.h"
#include "util.h"

#include <stddef.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ds_table t;
    char err[DS_ERRLEN];
    if (ds_csv_parse((const char *)data, size, "fuzz.csv", &t, err) != 0) {
        if (strchr(err, '\n')) __builtin_trap();
        return 0;
    }
    if (t.nrow && t.ncol >= 2 && ds_csv_check_time(&t, "fuzz.csv", err) == 0) {
        ds_signal s;
        ds_signal_from_table(&DS_CELL(&t, 0, 0), &DS_CELL(&t, 0, 1), t.nrow, t.ncol, 0, &s);
        double lo = DS_CELL(&t, 0, 0), hi = DS_CELL(&t, t.nrow - 1, 0);
        for (int k = -1; k <= 9; k++) {
            double v = ds_signal_eval(&s, lo + (hi - lo) * k / 8.0);
            (void)v;
        }
        ds_signal_free(&s);
    }
    ds_table_free(&t);
    return 0;
}
