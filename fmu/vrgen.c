/* SPDX-License-Identifier: BSD-2-Clause */
/* fmu_vrgen: modelDescription.xml -> fmu_vr_table.c, the glue's variable table.
 * Runs at build time. Each variable's model index is written as the symbol DRUM_P_<name>,
 * DRUM_Y_<name> or FMU_IN_<name>, so the C compiler, not this program, decides whether the
 * model API has it; the static assertions and the switch below make "every id exactly once"
 * a compile error too. Usage: fmu_vrgen modelDescription.xml out.c */
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_VARS 1024

typedef struct {
    char *name;
    unsigned long vr;
    const char *type, *causality, *variability;
    char *cau_attr, *var_attr; /* owned; causality and variability point here or to defaults */
    char *start, *min, *max;
    int line;
} var;

static const char *xml_path;
static int failed;

static void fail(int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s:%d: error: ", xml_path, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    failed = 1;
}

static char *attr(xmlNode *n, const char *name) { return (char *)xmlGetProp(n, (const xmlChar *)name); }

static int is_elem(xmlNode *n, const char *name)
{
    return n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0;
}

static xmlNode *child(xmlNode *n, const char *name)
{
    for (xmlNode *c = n ? n->children : NULL; c; c = c->next)
        if (is_elem(c, name)) return c;
    return NULL;
}

/* The name becomes part of a C identifier. */
static int is_c_identifier(const char *s)
{
    if (!s || !*s || !((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') || *s == '_')) return 0;
    for (; *s; s++)
        if (!((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_')) return 0;
    return 1;
}

/* Re-prints a number so that the C file holds exactly the double the xml text denotes
 * (this program never calls setlocale, so strtod and printf use '.'). */
static int number(const char *text, int line, const char *what, const char *name, char out[64])
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE) {
        fail(line, "%s of %s is not a number: \"%s\"", what, name, text);
        return 0;
    }
    snprintf(out, 64, "%.17g", v);
    return 1;
}

static const char *enum_of(const char *s, const char *const names[], const char *const enums[], int line,
                           const char *what)
{
    for (int i = 0; names[i]; i++)
        if (strcmp(s, names[i]) == 0) return enums[i];
    fail(line, "%s \"%s\" is not supported by the glue", what, s);
    return "0";
}

static int read_vars(xmlNode *mv, var *vars)
{
    int n = 0;
    for (xmlNode *sv = mv ? mv->children : NULL; sv; sv = sv->next) {
        if (!is_elem(sv, "ScalarVariable")) continue;
        if (n == MAX_VARS) {
            fail(sv->line, "more than %d variables", MAX_VARS);
            break;
        }
        var *v = &vars[n++];
        v->line = sv->line;
        v->name = attr(sv, "name");
        char *vr = attr(sv, "valueReference");
        v->cau_attr = attr(sv, "causality");
        v->var_attr = attr(sv, "variability");
        v->causality = v->cau_attr ? v->cau_attr : "local";
        v->variability = v->var_attr ? v->var_attr : "continuous";
        if (!is_c_identifier(v->name))
            fail(v->line, "variable name \"%s\" is not a C identifier", v->name ? v->name : "");
        char *end = NULL;
        errno = 0;
        v->vr = vr ? strtoul(vr, &end, 10) : 0;
        if (!vr || end == vr || *end || errno || v->vr > 0xFFFFFFFFul || vr[0] == '-')
            fail(v->line, "variable %s: bad valueReference \"%s\"", v->name, vr ? vr : "");
        xmlFree(vr);
        xmlNode *t = NULL;
        for (xmlNode *c = sv->children; c; c = c->next)
            if (c->type == XML_ELEMENT_NODE && !is_elem(c, "Annotations")) {
                t = c;
                break;
            }
        if (!t) {
            fail(v->line, "variable %s has no type element", v->name);
            continue;
        }
        v->type = (const char *)t->name;
        v->start = attr(t, "start");
        v->min = attr(t, "min");
        v->max = attr(t, "max");
    }
    return n;
}

static void write_table(FILE *f, var *vars, int n, const char *guid, const char *ident)
{
    static const char *const types[] = {"Real", "Integer", "Boolean", NULL};
    static const char *const type_enums[] = {"FMU_REAL", "FMU_INTEGER", "FMU_BOOLEAN"};
    static const char *const caus[] = {"parameter", "input", "output", "local", NULL};
    static const char *const caus_enums[] = {"FMU_PARAMETER", "FMU_INPUT", "FMU_OUTPUT", "FMU_LOCAL"};
    static const char *const vars_[] = {"fixed", "tunable", "discrete", "continuous", NULL};
    static const char *const var_enums[] = {"FMU_FIXED", "FMU_TUNABLE", "FMU_DISCRETE", "FMU_CONTINUOUS"};

    fprintf(f, "/* Generated by fmu_vrgen from %s. Do not edit: change the xml. */\n", xml_path);
    fprintf(f, "#include \"fmu_vars.h\"\n\n");
    fprintf(f, "const char fmu_guid[] = \"%s\";\n", guid);
    fprintf(f, "const char fmu_model_identifier[] = \"%s\";\n\n", ident);
    fprintf(f, "const fmu_var fmu_vars[] = {\n");
    int n_par = 0, n_res = 0, n_in = 0;
    unsigned long limit = 0;
    for (int i = 0; i < n; i++) {
        var *v = &vars[i];
        const char *prefix = "";
        if (strcmp(v->causality, "parameter") == 0)
            prefix = "DRUM_P_", n_par++;
        else if (strcmp(v->causality, "input") == 0)
            prefix = "FMU_IN_", n_in++;
        else
            prefix = "DRUM_Y_", n_res++;
        char start[64] = "0", min[64] = "0", max[64] = "0";
        int is_bool = strcmp(v->type, "Boolean") == 0;
        if (v->start && is_bool)
            snprintf(start, sizeof start, "%d", strcmp(v->start, "true") == 0 || strcmp(v->start, "1") == 0);
        else if (v->start)
            number(v->start, v->line, "start", v->name, start);
        if (v->min) number(v->min, v->line, "min", v->name, min);
        if (v->max) number(v->max, v->line, "max", v->name, max);
        if (strcmp(v->causality, "parameter") == 0 && (!v->start || !v->min || !v->max))
            fail(v->line, "parameter %s needs start, min and max (the glue checks ranges against them)", v->name);
        if (strcmp(v->causality, "input") == 0 && !v->start) fail(v->line, "input %s needs a start value", v->name);
        fprintf(f, "    {%luu, \"%s\", %s, %s, %s, %s%s, %d, %d, %d, %s, %s, %s},\n", v->vr, v->name,
                enum_of(v->type, types, type_enums, v->line, "type"),
                enum_of(v->causality, caus, caus_enums, v->line, "causality"),
                enum_of(v->variability, vars_, var_enums, v->line, "variability"), prefix, v->name, v->start != NULL,
                v->min != NULL, v->max != NULL, start, min, max);
        if (v->vr + 1 > limit) limit = v->vr + 1;
        for (int j = 0; j < i; j++)
            if (vars[j].vr == v->vr) fail(v->line, "%s has the value reference of %s", v->name, vars[j].name);
    }
    fprintf(f, "};\nconst int fmu_var_count = %d;\n\n", n);

    if (limit > 4096) fail(0, "value references above 4095 would make the lookup table large; renumber");
    fprintf(f, "const unsigned fmu_vr_limit = %luu;\nconst int fmu_vr_index[] = {", limit);
    for (unsigned long r = 0; r < limit; r++) {
        int at = -1;
        for (int i = 0; i < n; i++)
            if (vars[i].vr == r) at = i;
        fprintf(f, "%s%d", r ? ", " : "", at);
    }
    fprintf(f, "};\n\n");

    fprintf(f, "const int fmu_param_index[DRUM_P_COUNT] = {\n");
    for (int i = 0; i < n; i++)
        if (strcmp(vars[i].causality, "parameter") == 0) fprintf(f, "    [DRUM_P_%s] = %d,\n", vars[i].name, i);
    fprintf(f, "};\nconst int fmu_input_index[FMU_IN_COUNT] = {\n");
    for (int i = 0; i < n; i++)
        if (strcmp(vars[i].causality, "input") == 0) fprintf(f, "    [FMU_IN_%s] = %d,\n", vars[i].name, i);
    fprintf(f, "};\n\n");

    fprintf(f, "_Static_assert(%d == DRUM_P_COUNT, \"modelDescription.xml must hold one parameter per DRUM_P_ id\");\n",
            n_par);
    fprintf(
        f,
        "_Static_assert(%d == DRUM_Y_COUNT, \"modelDescription.xml must hold one output or local per DRUM_Y_ id\");\n",
        n_res);
    fprintf(f, "_Static_assert(%d == FMU_IN_COUNT, \"modelDescription.xml must hold one input per FMU_IN_ id\");\n\n",
            n_in);
    fprintf(f, "/* With the counts above, a duplicate case label (a compile error) is the only way an id\n"
               " * could be missing, so each id appears exactly once. Never called. */\n");
    fprintf(f, "__attribute__((unused)) static void fmu_ids_appear_once(int p, int y, int in)\n{\n");
    const char *groups[3][2] = {{"p", "DRUM_P_"}, {"y", "DRUM_Y_"}, {"in", "FMU_IN_"}};
    for (int g = 0; g < 3; g++) {
        fprintf(f, "    switch (%s) {\n", groups[g][0]);
        for (int i = 0; i < n; i++) {
            const char *c = vars[i].causality;
            int in_group = g == 0   ? strcmp(c, "parameter") == 0
                           : g == 2 ? strcmp(c, "input") == 0
                                    : strcmp(c, "parameter") != 0 && strcmp(c, "input") != 0;
            if (in_group) fprintf(f, "    case %s%s:\n", groups[g][1], vars[i].name);
        }
        fprintf(f, "    default: break;\n    }\n");
    }
    fprintf(f, "}\n");
}

static void free_vars(var *vars, int n)
{
    for (int i = 0; i < n; i++) {
        xmlFree(vars[i].name);
        xmlFree(vars[i].cau_attr);
        xmlFree(vars[i].var_attr);
        xmlFree(vars[i].start);
        xmlFree(vars[i].min);
        xmlFree(vars[i].max);
    }
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s modelDescription.xml out.c\n", argv[0]);
        return 2;
    }
    xml_path = argv[1];
    xmlDoc *doc = xmlReadFile(xml_path, NULL, XML_PARSE_NONET);
    if (!doc) {
        fprintf(stderr, "%s: cannot parse\n", xml_path);
        return 1;
    }
    xmlNode *root = xmlDocGetRootElement(doc);
    if (!root || !is_elem(root, "fmiModelDescription")) {
        fprintf(stderr, "%s: root element is not fmiModelDescription\n", xml_path);
        xmlFreeDoc(doc);
        return 1;
    }
    char *version = attr(root, "fmiVersion");
    char *guid = attr(root, "guid");
    xmlNode *cs = child(root, "CoSimulation");
    char *ident = cs ? attr(cs, "modelIdentifier") : NULL;
    if (!version || strcmp(version, "2.0") != 0) fail(root->line, "fmiVersion must be 2.0");
    if (!guid || strpbrk(guid, "\"\\")) fail(root->line, "guid missing or holds a quote or backslash");
    if (!ident || !is_c_identifier(ident))
        fail(root->line, "CoSimulation modelIdentifier missing or not an identifier");

    static var vars[MAX_VARS];
    int n = failed ? 0 : read_vars(child(root, "ModelVariables"), vars);
    FILE *f = failed ? NULL : fopen(argv[2], "w");
    if (!failed && !f) {
        fprintf(stderr, "%s: %s\n", argv[2], strerror(errno));
        failed = 1;
    }
    if (f) {
        write_table(f, vars, n, guid, ident);
        if (fclose(f) != 0) failed = 1;
        if (failed) remove(argv[2]);
    }
    free_vars(vars, n);
    xmlFree(version);
    xmlFree(guid);
    xmlFree(ident);
    xmlFreeDoc(doc);
    xmlCleanupParser();
    return failed ? 1 : 0;
}
