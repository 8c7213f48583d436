/* SPDX-License-Identifier: BSD-2-Clause */
/* fuzz_scene.c: libFuzzer target for the scene reader, its signals and quantities. */
#include "input_signal.h"
#include "scene.h"
#include "units.h"
#include "util.h"

#include <stddef.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ds_scene sc;
    char err[DS_ERRLEN];
    if (ds_scene_parse((const char *)data, size, "fuzz.scene", &sc, err) != 0) {
        if (!memchr(err, '\0', sizeof err) || strchr(err, '\n')) __builtin_trap(); /* one line, terminated */
        return 0;
    }
    for (size_t i = 0; i < sc.nparams; i++) {
        ds_quantity q;
        ds_parse_quantity(sc.params[i].value, &q, err);
    }
    for (size_t i = 0; i < sc.ninputs; i++) {
        const ds_sigspec *s = &sc.inputs[i].sig;
        if (s->kind == DS_SIG_TABLE && s->n > 0 && !(s->pts[0].v.num == s->pts[0].v.num)) __builtin_trap();
    }
    ds_scene_add_set(&sc, "W=31mm", err);
    ds_scene_free(&sc);
    return 0;
}
