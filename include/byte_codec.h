/* SPDX-License-Identifier: BSD-2-Clause */
/* Little-endian, fixed-width fields written and read one byte at a time, so that the model's
 * serialized state (src/drum_state.c) and the FMU's (fmu/fmu_serialize.c) mean the same on
 * every host whatever its endianness, padding or locale. Bounds-checked both ways: a writer
 * without a buffer only counts and one past its end writes nothing (pos still counts, so
 * pos > len tells it ran over); a reader past the end sets short_read and yields 0. */
#ifndef DRUMFMU_BYTE_CODEC_H
#define DRUMFMU_BYTE_CODEC_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

typedef struct {
    unsigned char *buf; /* NULL: measure only */
    size_t len, pos;
} byte_writer;

typedef struct {
    const unsigned char *buf;
    size_t len, pos;
    int short_read;
} byte_reader;

static inline void put_u8(byte_writer *w, unsigned v)
{
    if (w->buf && w->pos < w->len) w->buf[w->pos] = (unsigned char)(v & 0xFFu);
    w->pos++;
}

static inline void put_u32(byte_writer *w, uint32_t v)
{
    for (int i = 0; i < 4; i++) put_u8(w, (unsigned)(v >> (8 * i)));
}

static inline void put_u64(byte_writer *w, uint64_t v)
{
    for (int i = 0; i < 8; i++) put_u8(w, (unsigned)(v >> (8 * i)));
}

/* IEEE 754 binary64 bit pattern; the memcpy moves one scalar, not a struct. */
static inline void put_f64(byte_writer *w, double d)
{
    uint64_t v;
    memcpy(&v, &d, sizeof v);
    put_u64(w, v);
}

static inline void put_bytes(byte_writer *w, const void *p, size_t n)
{
    for (size_t i = 0; i < n; i++) put_u8(w, ((const unsigned char *)p)[i]);
}

static inline unsigned get_u8(byte_reader *r)
{
    if (r->pos >= r->len) {
        r->short_read = 1;
        return 0;
    }
    return r->buf[r->pos++];
}

static inline uint32_t get_u32(byte_reader *r)
{
    uint32_t v = 0;
    for (int i = 0; i < 4; i++) v |= (uint32_t)get_u8(r) << (8 * i);
    return v;
}

static inline uint64_t get_u64(byte_reader *r)
{
    uint64_t v = 0;
    for (int i = 0; i < 8; i++) v |= (uint64_t)get_u8(r) << (8 * i);
    return v;
}

static inline double get_f64(byte_reader *r)
{
    uint64_t v = get_u64(r);
    double d;
    memcpy(&d, &v, sizeof d);
    return d;
}

/* FNV-1a, 64 bit: cheap, and enough to catch a damaged or truncated buffer. */
static inline uint64_t byte_fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

#endif
