/* SPDX-License-Identifier: BSD-2-Clause */
/* Serialized FMU state, format version 1. All integers little-endian, reals as IEEE 754
 * binary64 bit patterns (include/byte_codec.h):
 *
 *   8  magic "DRUMFMUS"
 *   4  format version (1)
 *   8  total length in bytes, this header and the checksum included
 *   4  guid length G, then G bytes of the guid of modelDescription.xml
 *   4  FMI state code (see state_codes)
 *   4  parameter count P, then P reals in drum_param_id order
 *   4  input count I, then I reals in fmu_input_id order
 *   8  start time, 8 stop time, 8 current time (reals), 1 stop time defined (0 or 1)
 *   8  model length M, then M bytes of drum_state_save (M = 0: no model was built yet)
 *   8  FNV-1a 64 of every byte before it
 *
 * Anything else (another magic, version, guid, count, length or checksum) is refused. */
#include "fmu_serialize.h"

#include "byte_codec.h"
#include "fmu_clock.h"
#include "fmu_log.h"
#include "fmu_snapshot.h"

#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const unsigned char magic[8] = {'D', 'R', 'U', 'M', 'F', 'M', 'U', 'S'};
enum { FORMAT_VERSION = 1, HEADER_LEN = 8 + 4 + 8, CHECKSUM_LEN = 8 };

/* Fixed codes so the format does not depend on how fmu_state is numbered. */
static const struct {
    fmu_state state;
    uint32_t code;
} state_codes[] = {
    {FMU_INSTANTIATED, 1}, {FMU_INITIALIZATION_MODE, 2}, {FMU_STEP_COMPLETE, 3},
    {FMU_STEP_FAILED, 4},  {FMU_TERMINATED, 5},          {FMU_ERROR, 6},
};

static uint32_t code_of(fmu_state st)
{
    for (size_t i = 0; i < sizeof state_codes / sizeof state_codes[0]; i++)
        if (state_codes[i].state == st) return state_codes[i].code;
    return 0;
}

static int state_of(uint32_t code, fmu_state *st)
{
    for (size_t i = 0; i < sizeof state_codes / sizeof state_codes[0]; i++)
        if (state_codes[i].code == code) {
            *st = state_codes[i].state;
            return 1;
        }
    return 0;
}

static void write_body(const fmu_snapshot *snap, byte_writer *w, uint64_t total)
{
    size_t guid_len = strlen(fmu_guid);
    put_bytes(w, magic, sizeof magic);
    put_u32(w, FORMAT_VERSION);
    put_u64(w, total);
    put_u32(w, (uint32_t)guid_len);
    put_bytes(w, fmu_guid, guid_len);
    put_u32(w, code_of(snap->state));
    put_u32(w, DRUM_P_COUNT);
    for (int i = 0; i < DRUM_P_COUNT; i++) put_f64(w, snap->p[i]);
    put_u32(w, FMU_IN_COUNT);
    for (int i = 0; i < FMU_IN_COUNT; i++) put_f64(w, snap->in[i]);
    put_f64(w, snap->t_start);
    put_f64(w, snap->t_stop);
    put_f64(w, snap->time);
    put_u8(w, snap->stop_defined ? 1u : 0u);
    put_u64(w, snap->model ? (uint64_t)snap->model_len : 0u);
    if (snap->model) put_bytes(w, snap->model, snap->model_len);
}

size_t fmu_snapshot_serialized_size(const fmu_snapshot *snap)
{
    byte_writer w = {NULL, 0, 0};
    write_body(snap, &w, 0);
    return w.pos + CHECKSUM_LEN;
}

void fmu_snapshot_write(const fmu_snapshot *snap, unsigned char *buf, size_t len)
{
    byte_writer w = {buf, len, 0};
    write_body(snap, &w, fmu_snapshot_serialized_size(snap));
    put_u64(&w, byte_fnv1a(buf, w.pos));
}

/* Checks that the fields before the body make this a version-1 state of this build. */
static int header_ok(fmu *s, const unsigned char *buf, size_t len)
{
    const char *fn = "fmi2DeSerializeFMUstate";
    byte_reader r = {buf, len, 0, 0};
    if (!buf || len < HEADER_LEN + CHECKSUM_LEN) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: %zu bytes is too short for an FMU state", fn, buf ? len : 0);
        return 0;
    }
    for (size_t i = 0; i < sizeof magic; i++)
        if (get_u8(&r) != magic[i]) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: not a serialized %s state (wrong magic)", fn,
                    fmu_model_identifier);
            return 0;
        }
    uint32_t version = get_u32(&r);
    if (version != FORMAT_VERSION) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: format version %" PRIu32 "; this build reads version %d", fn,
                version, FORMAT_VERSION);
        return 0;
    }
    uint64_t total = get_u64(&r);
    if (total != (uint64_t)len) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: the state says it is %" PRIu64 " bytes long, but %zu were given", fn, total, len);
        return 0;
    }
    byte_reader tail = {buf + len - CHECKSUM_LEN, CHECKSUM_LEN, 0, 0};
    if (get_u64(&tail) != byte_fnv1a(buf, len - CHECKSUM_LEN)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: checksum mismatch: the state is damaged", fn);
        return 0;
    }
    return 1;
}

/* The checksum only proves the bytes undamaged, not that an instance could have been in the
 * state they describe. These are the fields fmi2SetupExperiment, fmi2DoStep and the state table
 * keep consistent; a state they never allow would make every later step refused, or a step
 * start from a time the master never set up. */
static int experiment_ok(fmu *s, const fmu_snapshot *snap, int has_model)
{
    const char *fn = "fmi2DeSerializeFMUstate";
    const char *code = fmu_state_name(snap->state);
    char a[FMU_NUM_LEN], b[FMU_NUM_LEN], msg[512];
    if (snap->stop_defined && !(snap->t_stop >= snap->t_start)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: the state's stopTime = %s is before its startTime = %s, which fmi2SetupExperiment refuses", fn,
                fmu_num(a, snap->t_stop), fmu_num(b, snap->t_start));
        return 0;
    }
    if (!(snap->time >= snap->t_start)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: the state's time %s is before startTime = %s; the FMU's time only moves forward from it", fn,
                fmu_num(a, snap->time), fmu_num(b, snap->t_start));
        return 0;
    }
    if (snap->stop_defined && snap->time > snap->t_stop + fmu_stop_margin(snap->t_stop)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: the state's time %s is past stopTime = %s, which fmi2DoStep never steps past", fn,
                fmu_num(a, snap->time), fmu_num(b, snap->t_stop));
        return 0;
    }
    /* Until the first step the time is the start time: without a model the FMU's time is
     * startTime by definition, and a model built in initialization mode starts there. */
    const int before_stepping = (snap->state & (FMU_INSTANTIATED | FMU_INITIALIZATION_MODE)) != 0;
    if ((before_stepping || !has_model) && snap->time != snap->t_start) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: the state is %s%s at time %s, but such an FMU is at its startTime = %s", fn, code,
                has_model ? "" : " without a model", fmu_num(a, snap->time), fmu_num(b, snap->t_start));
        return 0;
    }
    /* fmi2SetupExperiment and fmi2Reset drop the model, and fmi2GetReal cannot build one yet */
    if (snap->state == FMU_INSTANTIATED && has_model) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: the state is instantiated at time %s but holds a model; an instantiated FMU has none", fn,
                fmu_num(a, snap->time));
        return 0;
    }
    /* A model exists only for a valid set, and fmi2ExitInitializationMode let none other through. */
    if ((has_model || (snap->state & (FMU_STEP_COMPLETE | FMU_STEP_FAILED | FMU_TERMINATED))) &&
        drum_params_check(snap->p, msg, sizeof msg) == DRUM_ERROR) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: the state is %s%s, but its parameters are not a valid set: %s",
                fn, code, has_model ? " with a model" : "", msg);
        return 0;
    }
    return 1;
}

static int body_ok(fmu *s, byte_reader *r, fmu_snapshot *snap)
{
    const char *fn = "fmi2DeSerializeFMUstate";
    char msg[512];
    size_t guid_len = strlen(fmu_guid);
    uint32_t n = get_u32(r);
    int same_guid = n == guid_len;
    for (uint32_t i = 0; i < n && !r->short_read; i++)
        same_guid &= i < guid_len && get_u8(r) == (unsigned char)fmu_guid[i];
    if (!same_guid || r->short_read) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR,
                "%s: the state was saved by another FMU or build (guid differs from %s)", fn, fmu_guid);
        return 0;
    }
    if (!state_of(get_u32(r), &snap->state)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: unknown FMI state code", fn);
        return 0;
    }
    if (get_u32(r) != DRUM_P_COUNT) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: the state holds another number of parameters than %d", fn,
                DRUM_P_COUNT);
        return 0;
    }
    for (int i = 0; i < DRUM_P_COUNT; i++) {
        snap->p[i] = get_f64(r);
        if (drum_param_check_one((drum_param_id)i, snap->p[i], msg, sizeof msg) != DRUM_OK) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: %s", fn, msg);
            return 0;
        }
    }
    if (get_u32(r) != FMU_IN_COUNT) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: the state holds another number of inputs than %d", fn,
                FMU_IN_COUNT);
        return 0;
    }
    for (int i = 0; i < FMU_IN_COUNT; i++) snap->in[i] = get_f64(r);
    snap->t_start = get_f64(r);
    snap->t_stop = get_f64(r);
    snap->time = get_f64(r);
    unsigned stop = get_u8(r);
    int finite = isfinite(snap->t_start) && isfinite(snap->t_stop) && isfinite(snap->time) && stop <= 1;
    for (int i = 0; i < FMU_IN_COUNT; i++) finite = finite && isfinite(snap->in[i]);
    if (!finite) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: the state holds a non-finite time or input", fn);
        return 0;
    }
    snap->stop_defined = (int)stop;
    uint64_t m = get_u64(r);
    if (r->short_read || m != (uint64_t)(r->len - r->pos)) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: the model part's length does not match the state's length",
                fn);
        return 0;
    }
    if (m > 0) {
        snap->model = malloc((size_t)m);
        if (!snap->model) {
            fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: out of memory", fn);
            return 0;
        }
        snap->model_len = (size_t)m;
        memcpy(snap->model, r->buf + r->pos, (size_t)m);
        r->pos += (size_t)m;
    }
    /* From stepComplete on the FMU has a model; a state that claims otherwise would leave
     * fmi2DoStep without one. */
    if (m == 0 && (snap->state & (FMU_STEP_COMPLETE | FMU_STEP_FAILED | FMU_TERMINATED))) {
        fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "%s: the state claims a running FMU but holds no model state", fn);
        return 0;
    }
    return experiment_ok(s, snap, m > 0);
}

fmu_snapshot *fmu_snapshot_read(fmu *s, const unsigned char *buf, size_t len)
{
    fmu_snapshot *snap = NULL;
    if (header_ok(s, buf, len)) {
        byte_reader body = {buf, len - CHECKSUM_LEN, HEADER_LEN, 0};
        snap = fmu_snapshot_new(s);
        if (!snap) fmu_log(s, fmi2Error, FMU_LOG_STATUS_ERROR, "fmi2DeSerializeFMUstate: out of memory");
        if (snap && !body_ok(s, &body, snap)) {
            fmu_snapshot_free(snap);
            snap = NULL;
        }
    }
    return snap;
}
