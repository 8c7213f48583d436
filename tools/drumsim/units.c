/* SPDX-License-Identifier: BSD-2-Clause */
/* units.c: see units.h. */
#include "units.h"

#include "numparse.h"
#include "util.h"

#include <stdio.h>
#include <string.h>

static int unit_char_ok(unsigned char c)
{
    return c > 0x20 && c != 0x7f && c != ',' && c != ';' && c != ':' && c != '=' && c != '#' && c != '"';
}

int ds_parse_quantity(const char *s, ds_quantity *q, char *err)
{
    const char *p = s;
    while (ds_is_blank((unsigned char)*p)) p++;
    const char *end;
    if (ds_parse_double_prefix(p, &q->num, &end) != 0 || q->num != q->num)
        return ds_fail(err, "'%s' is not a number: expected a decimal like 0.02, optionally with a unit like 31mm",
                       ds_clip(s, 60));
    if (q->num - q->num != 0) /* infinite */
        return ds_fail(err, "'%s' is not finite: expected a finite number", ds_clip(s, 60));
    while (ds_is_blank((unsigned char)*end)) end++;
    size_t n = 0;
    while (end[n] && unit_char_ok((unsigned char)end[n])) n++;
    const char *rest = end + n;
    while (ds_is_blank((unsigned char)*rest)) rest++;
    if (*rest || n >= sizeof q->unit)
        return ds_fail(err, "'%s': expected a number followed by at most one unit name, like 31mm or 0.3 rad/s",
                       ds_clip(s, 60));
    memcpy(q->unit, end, n);
    q->unit[n] = '\0';
    return 0;
}

ds_display ds_display_of(const model_description *md, const md_variable *v)
{
    ds_display d = {v->a.unit, NULL, 1.0, 0.0};
    const md_unit *u = md_find_unit(md, v->a.unit);
    const char *want = v->a.display_unit;
    const md_display_unit *du = md_find_display_unit(u, want);
    if (du) {
        d.display = du->name;
        d.factor = du->factor;
        d.offset = du->offset;
    }
    return d;
}

double ds_to_display(const ds_display *d, double value) { return d->factor * value + d->offset; }

int ds_quantity_to_value(const model_description *md, const md_variable *v, const ds_quantity *q, double *value,
                         char *err)
{
    if (!q->unit[0] || (v->a.unit && strcmp(q->unit, v->a.unit) == 0)) {
        *value = q->num;
        return 0;
    }
    const md_unit *u = md_find_unit(md, v->a.unit);
    const md_display_unit *du = md_find_display_unit(u, q->unit);
    if (du) {
        if (du->factor == 0)
            return ds_fail(err, "display unit '%s' of '%s' has factor 0, expected a non-zero factor", du->name,
                           v->name);
        *value = (q->num - du->offset) / du->factor;
        return 0;
    }
    char known[256] = "";
    size_t k = 0;
    if (v->a.unit) k += (size_t)snprintf(known + k, sizeof known - k, "%s", v->a.unit);
    if (u)
        for (size_t i = 0; i < u->ndisplay && k < sizeof known; i++)
            k += (size_t)snprintf(known + k, sizeof known - k, "%s%s", k ? ", " : "", u->display[i].name);
    if (!v->a.unit)
        return ds_fail(err, "'%s' has no unit, so '%g%s' cannot be converted: expected a plain number", v->name, q->num,
                       q->unit);
    return ds_fail(err, "unit '%s' in '%g%s' is not a unit of '%s': expected one of %s, or a plain number in %s",
                   q->unit, q->num, q->unit, v->name, known, v->a.unit);
}

void ds_format_display(const model_description *md, const md_variable *v, double value, char *buf, size_t n)
{
    ds_display d = ds_display_of(md, v);
    const char *name = d.display ? d.display : d.unit;
    double shown = d.display ? ds_to_display(&d, value) : value;
    if (name && name[0])
        snprintf(buf, n, "%.10g %s", shown, name);
    else
        snprintf(buf, n, "%.10g", shown);
}
