/* SPDX-License-Identifier: BSD-2-Clause */
/* fuzz_model_description.c: libFuzzer target for the modelDescription.xml reader, the FMI 2.0
 * rule checks and the display-unit conversions. */
#include "model_description.h"
#include "units.h"
#include "util.h"
#include "validate.h"

#include <stddef.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    model_description md;
    char err[DS_ERRLEN];
    if (md_parse((const char *)data, size, &md, err) != 0) {
        if (strchr(err, '\n')) __builtin_trap();
        return 0;
    }
    ds_diag d = {0};
    ds_validate_rules(&md, &d);
    for (size_t i = 0; i < md.nvars; i++) {
        char buf[96];
        ds_format_display(&md, &md.vars[i], md.vars[i].start_num, buf, sizeof buf);
        ds_quantity q = {31, "mm"};
        double v;
        ds_quantity_to_value(&md, &md.vars[i], &q, &v, err);
        md_find(&md, md.vars[i].name);
    }
    ds_diag_free(&d);
    md_free(&md);
    return 0;
}
