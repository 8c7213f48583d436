/* SPDX-License-Identifier: BSD-2-Clause */
/* test_parsers.c: unit tests of drumsim's parsers and helpers: numbers (also under a decimal-comma
 * locale), quantities and display units, scenes, CSV, input signals and archive entry names. */
#define _GNU_SOURCE
#include "csv.h"
#include "fmu_archive.h"
#include "input_signal.h"
#include "model_description.h"
#include "numparse.h"
#include "plan.h"
#include "scene.h"
#include "units.h"
#include "util.h"
#include "validate.h"

#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testkit.h"

static void test_numbers(void)
{
    double v;
    CHECK(ds_parse_double("0.5", &v, 0) == 0 && v == 0.5);
    CHECK(ds_parse_double(" -1.25e-3 ", &v, 0) == 0 && v == -1.25e-3);
    CHECK(ds_parse_double("1e999", &v, 1) != 0);
    CHECK(ds_parse_double("0,5", &v, 0) != 0);
    CHECK(ds_parse_double("0x10", &v, 0) != 0);
    CHECK(ds_parse_double("", &v, 0) != 0);
    CHECK(ds_parse_double("inf", &v, 0) != 0);
    CHECK(ds_parse_double("inf", &v, 1) == 0 && isinf(v));
    CHECK(ds_parse_double("1.5 2", &v, 0) != 0);
    long l;
    CHECK(ds_parse_long("42", &l) == 0 && l == 42);
    CHECK(ds_parse_long("4.2", &l) != 0);
    unsigned u;
    CHECK(ds_parse_uint("-1", &u) != 0);
    CHECK(ds_parse_uint("4294967295", &u) == 0 && u == 4294967295u);
}

/* A host or an FMU may switch the global locale to one with a decimal comma: parsing must not
 * care, and drumsim's own output must keep the point (it runs under uselocale("C")). */
static void test_locale(void)
{
    const char *got = setlocale(LC_ALL, "de_DE.UTF-8");
    char loc[64];
    snprintf(loc, sizeof loc, "%s", got ? got : "");
    if (!got) test_skip("test_parsers --locale", "locale de_DE.UTF-8 not available (set LOCPATH)");
    char buf[32];
    snprintf(buf, sizeof buf, "%.1f", 0.5);
    CHECK(strcmp(buf, "0,5") == 0); /* the locale is really in effect */
    double v;
    CHECK(ds_parse_double("0.5", &v, 0) == 0 && v == 0.5);
    CHECK(ds_parse_double("0,5", &v, 0) != 0);
    ds_quantity q;
    CHECK(ds_parse_quantity("35.5deg", &q, NULL) == 0 && q.num == 35.5 && strcmp(q.unit, "deg") == 0);
    ds_table t;
    const char csv[] = "time,u\n0,0.25\n1.5,2.5\n";
    CHECK(ds_csv_parse(csv, sizeof csv - 1, "csv", &t, NULL) == 0 && t.nrow == 2 && DS_CELL(&t, 1, 0) == 1.5);
    ds_table_free(&t);
    ds_use_c_locale();
    snprintf(buf, sizeof buf, "%.1f", 0.5);
    CHECK(strcmp(buf, "0.5") == 0);
    uselocale(LC_GLOBAL_LOCALE);
    setlocale(LC_ALL, "C");
    printf("locale case ran under %s\n", loc);
}

static const char md_xml[] =
    "<?xml version=\"1.0\"?>\n"
    "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"{g}\">\n"
    " <CoSimulation modelIdentifier=\"M\"/>\n"
    " <UnitDefinitions><Unit name=\"m\"><BaseUnit m=\"1\"/><DisplayUnit name=\"mm\" factor=\"1000\"/></Unit>\n"
    "  <Unit name=\"K\"><BaseUnit K=\"1\"/><DisplayUnit name=\"degC\" offset=\"-273.15\"/></Unit></UnitDefinitions>\n"
    " <TypeDefinitions><SimpleType name=\"Length\"><Real unit=\"m\" displayUnit=\"mm\" min=\"0\"/></SimpleType></TypeDefinitions>\n"
    " <ModelVariables>\n"
    "  <ScalarVariable name=\"W\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\">\n"
    "   <Real declaredType=\"Length\" max=\"1\" start=\"0.11\"/></ScalarVariable>\n"
    "  <ScalarVariable name=\"T\" valueReference=\"2\" causality=\"parameter\" variability=\"fixed\">\n"
    "   <Real unit=\"K\" displayUnit=\"degC\" start=\"300\"/></ScalarVariable>\n"
    "  <ScalarVariable name=\"y\" valueReference=\"3\" causality=\"output\"><Real/></ScalarVariable>\n"
    " </ModelVariables>\n"
    " <ModelStructure><Outputs><Unknown index=\"3\"/></Outputs><InitialUnknowns><Unknown index=\"3\"/></InitialUnknowns></ModelStructure>\n"
    "</fmiModelDescription>\n";

static void test_model_description_and_units(void)
{
    model_description md;
    char err[DS_ERRLEN];
    CHECK(md_parse(md_xml, sizeof md_xml - 1, &md, err) == 0);
    if (test_failures) {
        fprintf(stderr, "%s\n", err);
        return;
    }
    ds_diag d = {0};
    ds_validate_rules(&md, &d);
    for (size_t i = 0; i < d.n; i++) fprintf(stderr, "finding: %s\n", d.items[i].msg);
    CHECK(d.n == 0);
    ds_diag_free(&d);
    const md_variable *w = md_find(&md, "W");
    CHECK(w && w->a.has_min && w->a.min == 0 && w->a.has_max && w->a.max == 1 && strcmp(w->a.display_unit, "mm") == 0);
    ds_quantity q;
    double v;
    CHECK(ds_parse_quantity("31mm", &q, err) == 0 && ds_quantity_to_value(&md, w, &q, &v, err) == 0 && v == 0.031);
    CHECK(ds_parse_quantity("0.2 m", &q, err) == 0 && ds_quantity_to_value(&md, w, &q, &v, err) == 0 && v == 0.2);
    CHECK(ds_parse_quantity("3 deg", &q, err) == 0 && ds_quantity_to_value(&md, w, &q, &v, err) != 0);
    CHECK(strstr(err, "expected one of m, mm") != NULL);
    const md_variable *t = md_find(&md, "T");
    CHECK(ds_parse_quantity("26.85degC", &q, err) == 0 && ds_quantity_to_value(&md, t, &q, &v, err) == 0 &&
          fabs(v - 300.0) < 1e-12);
    char buf[64];
    ds_format_display(&md, w, 0.11, buf, sizeof buf);
    CHECK(strcmp(buf, "110 mm") == 0);
    CHECK(ds_parse_quantity("12 mm m", &q, err) != 0);
    md_free(&md);

    /* Structural errors name what is wrong. */
    const char bad[] = "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\"><ModelVariables>"
                       "<ScalarVariable name=\"a\" valueReference=\"x\"><Real/></ScalarVariable></ModelVariables>"
                       "<ModelStructure/></fmiModelDescription>";
    CHECK(md_parse(bad, sizeof bad - 1, &md, err) != 0 && strstr(err, "valueReference=\"x\"") != NULL);
    const char bad2[] =
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\"><ModelVariables>"
        "<ScalarVariable name=\"a\" valueReference=\"1\" causality=\"parameter\" variability=\"continuous\">"
        "<Real start=\"1\"/></ScalarVariable><ScalarVariable name=\"b\" valueReference=\"2\" causality=\"output\">"
        "<Integer/></ScalarVariable></ModelVariables><ModelStructure/></fmiModelDescription>";
    CHECK(md_parse(bad2, sizeof bad2 - 1, &md, err) == 0);
    ds_diag_free(&d);
    ds_validate_rules(&md, &d);
    int combo = 0, integer_continuous = 0, output_missing = 0;
    for (size_t i = 0; i < d.n; i++) {
        combo |= strstr(d.items[i].msg, "variability=\"continuous\" is not allowed") != NULL;
        integer_continuous |= strstr(d.items[i].msg, "only Real variables may be continuous") != NULL;
        output_missing |= strstr(d.items[i].msg, "missing from ModelStructure/Outputs") != NULL;
    }
    CHECK(combo && integer_continuous && output_missing);
    ds_diag_free(&d);
    md_free(&md);
}

/* A DTD is refused before any attribute is read: xmlGetNoNsProp would expand its entities on
 * every call (x_quadratic_blowup.fmu hung drumsim info). */
static void test_md_refuses_dtd(void)
{
    model_description md;
    char err[DS_ERRLEN];
    const char dtd[] = "<?xml version=\"1.0\"?>\n<!DOCTYPE fmiModelDescription [<!ENTITY a \"AAAA\">]>\n"
                       "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\" description=\"&a;&a;\">"
                       "<ModelVariables/><ModelStructure/></fmiModelDescription>";
    CHECK(md_parse(dtd, sizeof dtd - 1, &md, err) != 0 && strstr(err, "<!DOCTYPE fmiModelDescription") &&
          strstr(err, "expected none"));
    const char ext[] = "<!DOCTYPE fmiModelDescription SYSTEM \"x.dtd\"><fmiModelDescription fmiVersion=\"2.0\" "
                       "modelName=\"M\" guid=\"g\"><ModelVariables/><ModelStructure/></fmiModelDescription>";
    CHECK(md_parse(ext, sizeof ext - 1, &md, err) != 0 && strstr(err, "DOCTYPE"));
}

/* A second <CoSimulation> replaced the first's modelIdentifier without freeing it. */
static void test_md_refuses_second_interface(void)
{
    model_description md;
    char err[DS_ERRLEN];
    const char two[] = "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">\n"
                       "<CoSimulation modelIdentifier=\"A\"/>\n<CoSimulation modelIdentifier=\"B\"/>\n"
                       "<ModelVariables/><ModelStructure/></fmiModelDescription>";
    CHECK(md_parse(two, sizeof two - 1, &md, err) != 0 &&
          strstr(err, "line 3: a second <CoSimulation> (the first is on line 2): expected at most one"));
    const char vars[] = "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\">"
                        "<ModelVariables/><ModelVariables/><ModelStructure/></fmiModelDescription>";
    CHECK(md_parse(vars, sizeof vars - 1, &md, err) != 0 && strstr(err, "a second <ModelVariables>"));
}

/* Every strcmp of the code under test, counted (this test links with -Wl,--wrap=strcmp): a bound
 * on the work done that does not depend on the machine's speed. */
static unsigned long strcmp_calls;
int __real_strcmp(const char *a, const char *b);
int __wrap_strcmp(const char *a, const char *b)
{
    strcmp_calls++;
    return __real_strcmp(a, b);
}

static void append(char **buf, size_t *len, size_t *cap, const char *fmt, int i)
{
    char piece[300];
    int n = snprintf(piece, sizeof piece, fmt, i, i);
    ds_grow((void **)buf, cap, *len + (size_t)n + 1, 1);
    memcpy(*buf + *len, piece, (size_t)n + 1);
    *len += (size_t)n;
}

/* Units, types, display units, enumeration items and variables by the thousand: reading and
 * checking them compared every name with every other one (x_many_units_120000.fmu took 51 s). */
static void test_md_many_names(void)
{
    enum { N = 5000 };
    char *x = NULL;
    size_t len = 0, cap = 0;
    append(&x, &len, &cap,
           "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g%d\">"
           "<CoSimulation modelIdentifier=\"M\"/><UnitDefinitions><Unit name=\"m\">",
           0);
    for (int i = 0; i < N; i++) append(&x, &len, &cap, "<DisplayUnit name=\"d%d\" factor=\"2\"/>", i);
    append(&x, &len, &cap, "<DisplayUnit name=\"d%d\"/></Unit>", 17);
    for (int i = 0; i < N; i++) append(&x, &len, &cap, "<Unit name=\"u%d\"/>", i);
    append(&x, &len, &cap, "<Unit name=\"u%d\"/></UnitDefinitions><TypeDefinitions>", 17);
    for (int i = 0; i < N; i++) append(&x, &len, &cap, "<SimpleType name=\"t%d\"><Real/></SimpleType>", i);
    append(&x, &len, &cap, "<SimpleType name=\"t%d\"><Real/></SimpleType><SimpleType name=\"E\"><Enumeration>", 17);
    for (int i = 0; i < N; i++) append(&x, &len, &cap, "<Item name=\"i%d\" value=\"%d\"/>", i);
    append(&x, &len, &cap,
           "<Item name=\"i%d\" value=\"-1\"/></Enumeration></SimpleType></TypeDefinitions><ModelVariables>", 17);
    for (int i = 0; i < N; i++)
        append(&x, &len, &cap,
               "<ScalarVariable name=\"l%d\" valueReference=\"%d\" causality=\"local\" initial=\"exact\">"
               "<Real declaredType=\"t4999\" unit=\"u4999\" start=\"0\"/></ScalarVariable>",
               i);
    append(&x, &len, &cap,
           "<ScalarVariable name=\"e\" valueReference=\"%d\" causality=\"local\" variability=\"discrete\" "
           "initial=\"exact\"><Enumeration declaredType=\"E\" start=\"4999\"/></ScalarVariable></ModelVariables>"
           "<ModelStructure/></fmiModelDescription>",
           N);
    model_description md;
    char err[DS_ERRLEN];
    strcmp_calls = 0;
    int rc = md_parse(x, len, &md, err);
    CHECK(rc == 0);
    free(x);
    if (rc) {
        fprintf(stderr, "%s\n", err);
        return;
    }
    ds_diag d = {0};
    ds_validate_rules(&md, &d);
    unsigned long calls = strcmp_calls;
    const char *want[] = {"unit \"u17\" (line 1) is declared twice", "type \"t17\" (line 1) is defined twice",
                          "DisplayUnit \"d17\" is declared twice", "item name \"i17\" is used twice", "item value"};
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
        int found = 0;
        for (size_t i = 0; i < d.n; i++) found += strstr(d.items[i].msg, want[k]) != NULL;
        CHECK(found == (k == 4 ? 0 : 1));
    }
    CHECK(d.n == 4);
    /* About 105 * N strcmp calls now (the reader's element names, sorts, binary searches); the
     * pairwise checks made N * N / 2 for the units alone, and as many for each other list. */
    printf("many names: %lu strcmp calls for %d of each\n", calls, N);
    CHECK(calls < 300ul * N);
    ds_diag_free(&d);
    md_free(&md);
}

static const char plan_xml[] =
    "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"P\" guid=\"g\">"
    "<CoSimulation modelIdentifier=\"P\" canHandleVariableCommunicationStepSize=\"true\"/>"
    "<TypeDefinitions><SimpleType name=\"Mode\"><Enumeration><Item name=\"a\" value=\"1\"/></Enumeration></SimpleType>"
    "</TypeDefinitions><ModelVariables>"
    "<ScalarVariable name=\"mode\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\">"
    "<Enumeration declaredType=\"Mode\" start=\"1\"/></ScalarVariable>"
    "<ScalarVariable name=\"n\" valueReference=\"2\" causality=\"input\" variability=\"discrete\"><Integer start=\"0\"/>"
    "</ScalarVariable><ScalarVariable name=\"u\" valueReference=\"3\" causality=\"input\"><Real start=\"0\" min=\"-1\" max=\"1\"/>"
    "</ScalarVariable></ModelVariables><ModelStructure/></fmiModelDescription>";

/* Whether validating xml gives an error containing want, essential as asked. */
static int has_finding(const char *xml, const char *want, int essential)
{
    model_description md;
    char err[DS_ERRLEN];
    if (md_parse(xml, strlen(xml), &md, err)) {
        fprintf(stderr, "%s\n", err);
        return 0;
    }
    ds_diag d = {0};
    ds_validate_rules(&md, &d);
    int found = 0;
    for (size_t i = 0; i < d.n; i++)
        found |=
            d.items[i].sev == DS_ERROR && d.items[i].essential == essential && strstr(d.items[i].msg, want) != NULL;
    ds_diag_free(&d);
    md_free(&md);
    return found;
}

/* NaN and infinite factors, offsets and bounds passed every check, and --set x0=5mm became NaN. */
static void test_md_nonfinite(void)
{
    static const char head[] =
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\"><CoSimulation modelIdentifier=\"M\"/>"
        "<UnitDefinitions><Unit name=\"m\"><DisplayUnit name=\"mm\" %s/></Unit></UnitDefinitions><ModelVariables>"
        "<ScalarVariable name=\"x\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\">"
        "<Real unit=\"m\" %s/></ScalarVariable></ModelVariables><ModelStructure/></fmiModelDescription>";
    char xml[1000];
    snprintf(xml, sizeof xml, head, "factor=\"NaN\"", "start=\"1\"");
    CHECK(has_finding(xml, "DisplayUnit \"mm\": factor=nan, expected a finite number", 1));
    snprintf(xml, sizeof xml, head, "offset=\"-INF\"", "start=\"1\"");
    CHECK(has_finding(xml, "DisplayUnit \"mm\": offset=-inf, expected a finite number", 1));
    snprintf(xml, sizeof xml, head, "factor=\"2\"", "start=\"1\" min=\"NaN\"");
    CHECK(has_finding(xml, "variable 'x' (line 1): min=nan, expected a finite number", 1));
    snprintf(xml, sizeof xml, head, "factor=\"2\"", "start=\"1\" max=\"-INF\"");
    CHECK(has_finding(xml, "max=-inf, expected a finite number", 1));
    snprintf(xml, sizeof xml, head, "factor=\"2\"", "start=\"1\" min=\"INF\"");
    CHECK(has_finding(xml, "min=inf, expected a finite number", 1));
    /* unbounded on its own side is legal */
    snprintf(xml, sizeof xml, head, "factor=\"2\"", "start=\"1\" min=\"-INF\" max=\"INF\"");
    model_description unbounded;
    char perr[DS_ERRLEN];
    CHECK(md_parse(xml, strlen(xml), &unbounded, perr) == 0); /* or the next line passes by construction */
    md_free(&unbounded);
    CHECK(!has_finding(xml, "expected a finite number", 1) && !has_finding(xml, "", 1));
    snprintf(xml, sizeof xml, head, "factor=\"2\"", "start=\"NaN\" min=\"0\" max=\"1\"");
    CHECK(has_finding(xml, "start=NaN, expected a number (not NaN)", 0));
    snprintf(xml, sizeof xml, head, "factor=\"2\"", "start=\"1\" derivative=\"0\"");
    model_description md;
    char err[DS_ERRLEN];
    CHECK(md_parse(xml, strlen(xml), &md, err) != 0 && strstr(err, "derivative=\"0\""));
}

/* Builds a plan from scene text; 0 when it builds. */
static int plan_from(const model_description *md, const char *scene, char *err)
{
    ds_scene sc;
    ds_plan p;
    if (ds_scene_parse(scene, strlen(scene), "p.scene", &sc, err)) return -1;
    int rc = ds_plan_build(md, &sc, &p, err);
    if (!rc) ds_plan_free(&p);
    ds_scene_free(&sc);
    return rc;
}

/* Values that become a C int, and step counts that become a long, are range-checked first: the
 * casts of larger doubles were undefined (--set mode=99999999999, --output-interval 1e30). */
static void test_plan_int_ranges(void)
{
    model_description md;
    char err[DS_ERRLEN];
    CHECK(md_parse(plan_xml, sizeof plan_xml - 1, &md, err) == 0);
    ds_setting st;
    CHECK(ds_resolve_setting(&md, "mode", "99999999999", "--set", &st, err) != 0 &&
          strstr(err, "outside the 32-bit range"));
    CHECK(ds_resolve_setting(&md, "mode", "a", "--set", &st, err) == 0 && st.num == 1);
    /* an interval longer than any run records the start and the end only, as it did before */
    const char *long_oi = "[run]\nstep = 0.1\nstop_time = 2\noutput_interval = 1e30\n";
    ds_scene sc;
    ds_plan pl;
    CHECK(ds_scene_parse(long_oi, strlen(long_oi), "p.scene", &sc, err) == 0);
    CHECK(ds_plan_build(&md, &sc, &pl, err) == 0);
    CHECK(ds_plan_records(&pl, 0) && !ds_plan_records(&pl, 1) && ds_plan_records(&pl, ds_plan_steps(&pl)));
    ds_plan_free(&pl);
    ds_scene_free(&sc);
    char path[] = "/tmp/drumsim-test-XXXXXX";
    int fd = mkstemp(path);
    CHECK(fd >= 0);
    if (fd >= 0) {
        const char csv[] = "time,n\n0,0\n1,1e12\n";
        CHECK(write(fd, csv, sizeof csv - 1) == (ssize_t)(sizeof csv - 1));
        close(fd);
        char scene[200];
        snprintf(scene, sizeof scene, "[run]\ninput_file = %s\n", path);
        CHECK(plan_from(&md, scene, err) != 0 && strstr(err, "line 3: n = 1000000000000 is outside the 32-bit range"));
        unlink(path);
    }
    md_free(&md);
}

/* A scene's [input] signals get the range checks of --set and input files (they had none). */
static void test_plan_scene_input_ranges(void)
{
    model_description md;
    char err[DS_ERRLEN];
    CHECK(md_parse(plan_xml, sizeof plan_xml - 1, &md, err) == 0);
    CHECK(plan_from(&md, "[input]\nu = table 0: 0, 1: 0.5\n", err) == 0);
    CHECK(plan_from(&md, "[input]\nu = table 0: 0, 1: 5\n", err) != 0 &&
          strstr(err, "p.scene line 2: input 'u' at t = 1 s: u = 5 is out of range: expected -1 <= u <= 1"));
    /* only the values of the run count: a ramp past the stop time, a sine not yet at its peak */
    CHECK(plan_from(&md, "[run]\nstop_time = 0.5\n[input]\nu = ramp 0: 0, 100: 100\n", err) == 0);
    CHECK(plan_from(&md, "[run]\nstop_time = 3\n[input]\nu = ramp 0: 0, 100: 100\n", err) != 0 &&
          strstr(err, "at t = 3 s: u = 3") && strstr(err, "is out of range"));
    CHECK(plan_from(&md, "[run]\nstop_time = 1\n[input]\nu = sine amplitude=20, period=1000\n", err) == 0);
    CHECK(plan_from(&md, "[run]\nstop_time = 10\n[input]\nu = sine amplitude=20, period=1000\n", err) != 0 &&
          strstr(err, "largest value in the run"));
    CHECK(plan_from(&md, "[run]\nstop_time = 1\n[input]\nu = steps 0, 1: 5, 2: 6, 3: 7, 4: 50\n", err) != 0 &&
          strstr(err, "at t = 1 s: u = 5"));
    CHECK(plan_from(&md, "[input]\nu = constant 100\n", err) != 0 && strstr(err, "u = 100 is out of range"));
    CHECK(plan_from(&md, "[input]\nu = sine amplitude=2, period=1\n", err) != 0 &&
          strstr(err, "the sine's largest value in the run"));
    CHECK(plan_from(&md, "[input]\nu = sine mean=1e308, amplitude=1e308, period=1\n", err) != 0 &&
          strstr(err, "finite"));
    CHECK(plan_from(&md, "[input]\nn = steps 0, 1: 1e12\n", err) != 0 && strstr(err, "outside the 32-bit range"));
    md_free(&md);
}

/* Thousands of settings and inputs: each setting was compared with every earlier one and with
 * every input, each input with every earlier one, and an Enumeration value with every item name
 * of its type. Those look-ups are by position now; the strcmp calls counted here are the item
 * names' (N * N before), the pointer comparisons of the other loops leave nothing to count. */
static void test_plan_many_names(void)
{
    enum { N = 3000 };
    char *x = NULL, *scene = NULL;
    size_t len = 0, cap = 0, slen = 0, scap = 0;
    append(&x, &len, &cap,
           "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g%d\"><CoSimulation "
           "modelIdentifier=\"M\" canHandleVariableCommunicationStepSize=\"true\"/><TypeDefinitions>"
           "<SimpleType name=\"E\"><Enumeration>",
           0);
    for (int i = 0; i < N; i++) append(&x, &len, &cap, "<Item name=\"i%d\" value=\"%d\"/>", i);
    append(&x, &len, &cap, "</Enumeration></SimpleType></TypeDefinitions><ModelVariables>%.0d", 0);
    for (int i = 0; i < N; i++)
        append(&x, &len, &cap,
               "<ScalarVariable name=\"e%d\" valueReference=\"%d\" causality=\"parameter\" "
               "variability=\"fixed\"><Enumeration declaredType=\"E\" start=\"0\"/></ScalarVariable>",
               i);
    for (int i = 0; i < N; i++)
        append(&x, &len, &cap,
               "<ScalarVariable name=\"u%d\" valueReference=\"%d\" causality=\"input\">"
               "<Real start=\"0\"/></ScalarVariable>",
               i);
    append(&x, &len, &cap, "</ModelVariables><ModelStructure/></fmiModelDescription>%.0d", 0);
    append(&scene, &slen, &scap, "[parameters%.0d]\n", 0);
    for (int i = 0; i < N; i++) append(&scene, &slen, &scap, "e%d = i%d\n", i);
    append(&scene, &slen, &scap, "[input%.0d]\n", 0);
    for (int i = 0; i < N; i++) append(&scene, &slen, &scap, "u%d = constant 0\n", i);
    model_description md;
    ds_scene sc;
    ds_plan p;
    char err[DS_ERRLEN];
    int ok = md_parse(x, len, &md, err) == 0;
    CHECK(ok);
    free(x);
    if (!ok || ds_scene_parse(scene, slen, "many.scene", &sc, err) != 0) {
        CHECK(0);
        fprintf(stderr, "%s\n", err);
        free(scene);
        if (ok) md_free(&md);
        return;
    }
    free(scene);
    CHECK(ds_scene_add_set(&sc, "e17=i5", err) == 0); /* as --set: replaces the scene's e17 = i17 */
    strcmp_calls = 0;
    int rc = ds_plan_build(&md, &sc, &p, err);
    unsigned long calls = strcmp_calls;
    CHECK(rc == 0);
    if (rc == 0) {
        CHECK(p.nsets == N && p.ninputs == N);
        int values = 1;
        for (size_t i = 0; i < p.nsets && i < N; i++) values &= p.sets[i].num == (i == 17 ? 5 : (double)i);
        CHECK(values && p.sets[17].v == md_find(&md, "e17") && p.inputs[N - 1].v == md_find(&md, "u2999"));
        ds_plan_free(&p);
    }
    /* about 41 * N now: two binary searches a setting (its name, its item), one an input */
    printf("many plan names: %lu strcmp calls for %d settings and %d inputs\n", calls, N, N);
    CHECK(calls < 100ul * N);
    CHECK(ds_scene_add_set(&sc, "u2042=1", err) == 0);
    CHECK(ds_plan_build(&md, &sc, &p, err) != 0 &&
          strstr(err,
                 "input 'u2042' is both set to a value and driven by many.scene line 5045: expected one of the two"));
    ds_scene_free(&sc);
    md_free(&md);
}

static void test_scene(void)
{
    const char text[] = "# a scene\n"
                        "[run]\n"
                        "stop_time = 2min   # two minutes\n"
                        "step = 0.05\n"
                        "outputs = theta, flux\n"
                        "[parameters]\n"
                        "W = 31mm\n"
                        "name = \"a # b\"\n"
                        "[input]\n"
                        "Omega = steps 0.005, 60: 0.3, 90s: 0.005\n"
                        "u = sine mean=1, amplitude=0.5, period=10, phase=90deg\n";
    ds_scene sc;
    char err[DS_ERRLEN];
    CHECK(ds_scene_parse(text, sizeof text - 1, "t.scene", &sc, err) == 0);
    if (test_failures) {
        fprintf(stderr, "%s\n", err);
        return;
    }
    CHECK(sc.has_stop && sc.stop_time == 120 && sc.has_step && sc.step == 0.05 && !sc.has_start);
    CHECK(sc.noutputs == 2 && strcmp(sc.outputs[1], "flux") == 0);
    CHECK(sc.nparams == 2 && strcmp(sc.params[0].value, "31mm") == 0 && strcmp(sc.params[1].value, "a # b") == 0);
    CHECK(sc.ninputs == 2 && sc.inputs[0].sig.n == 3 && sc.inputs[0].sig.pts[2].t == 90);
    CHECK(sc.inputs[1].sig.kind == DS_SIG_SINE && fabs(sc.inputs[1].sig.phase - M_PI / 2) < 1e-15);
    ds_scene_free(&sc);

    const char *bad[] = {
        "x = 1\n",                     /* before any section */
        "[runs]\n",                    /* unknown section */
        "[run]\nstop_time = soon\n",   /* not a time */
        "[run]\nstep = 1\nstep = 2\n", /* twice */
        "[run]\nstart_time = 5\nstop_time = 1\n",
        "[input]\nOmega = wobble 3\n",         /* unknown signal */
        "[input]\nOmega = ramp 0: 0\n",        /* one point */
        "[input]\nOmega = table 5: 0, 1: 1\n", /* decreasing time */
        "[input]\nOmega = sine amplitude=1\n", /* no period */
        "[parameters]\nW =\n",
        "[parameters]\nW = \"open\n",
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = ds_scene_parse(bad[i], strlen(bad[i]), "bad.scene", &sc, err);
        CHECK(rc != 0);
        if (rc == 0) {
            fprintf(stderr, "accepted: %s", bad[i]);
            ds_scene_free(&sc);
        } else {
            CHECK(strstr(err, "bad.scene") != NULL && strchr(err, '\n') == NULL);
        }
    }
}

/* Thousands of parameters and inputs: each line was compared with every earlier one. */
static void test_scene_many_names(void)
{
    enum { N = 5000 };
    char *x = NULL;
    size_t len = 0, cap = 0;
    append(&x, &len, &cap, "[parameters%.0d]\n", 0);
    for (int i = 0; i < N; i++) append(&x, &len, &cap, "p%d = %d\n", i);
    append(&x, &len, &cap, "[input%.0d]\n", 0);
    for (int i = 0; i < N; i++) append(&x, &len, &cap, "i%d = constant %d\n", i);
    ds_scene sc;
    char err[DS_ERRLEN];
    strcmp_calls = 0;
    CHECK(ds_scene_parse(x, len, "many.scene", &sc, err) == 0);
    unsigned long calls = strcmp_calls;
    printf("many scene names: %lu strcmp calls for %d of each\n", calls, N);
    CHECK(calls < 300ul * N); /* about 60 * N now; N * N / 2 for each list before */
    ds_scene_free(&sc);
    append(&x, &len, &cap, "i%d = constant 1\n", 17);
    CHECK(ds_scene_parse(x, len, "many.scene", &sc, err) != 0 &&
          strstr(err,
                 "many.scene line 10003: input 'i17' is given twice (first at many.scene line 5020), expected once"));
    free(x);
    const char twice[] = "[parameters]\nb = 1\na = 1\nb = 2\na = 2\n";
    CHECK(ds_scene_parse(twice, sizeof twice - 1, "t.scene", &sc, err) != 0 &&
          strstr(err, "t.scene line 4: parameter 'b' is set twice (first at t.scene line 2), expected once"));
}

static void test_csv(void)
{
    const char text[] = "\xEF\xBB\xBF\"time\",\"a, b\",c\r\n# comment\n0,1,2\n\n1, 3 ,\"4\"\n";
    ds_table t;
    char err[DS_ERRLEN];
    CHECK(ds_csv_parse(text, sizeof text - 1, "x.csv", &t, err) == 0);
    CHECK(t.ncol == 3 && t.nrow == 2 && strcmp(t.names[1], "a, b") == 0 && DS_CELL(&t, 1, 1) == 3 &&
          DS_CELL(&t, 1, 2) == 4);
    CHECK(t.lines[1] == 5);
    ds_table_free(&t);
    const char bad_num[] = "time,u\n0,1\n1,0,5\n";
    CHECK(ds_csv_parse(bad_num, sizeof bad_num - 1, "x.csv", &t, err) != 0 && strstr(err, "line 3: 3 fields"));
    const char bad_num2[] = "time,u\n0,1\n1,1.2.3\n";
    CHECK(ds_csv_parse(bad_num2, sizeof bad_num2 - 1, "x.csv", &t, err) != 0 && strstr(err, "'1.2.3' is not a number"));
    const char back[] = "time,u\n0,1\n2,1\n1,1\n";
    CHECK(ds_csv_parse(back, sizeof back - 1, "x.csv", &t, err) == 0);
    CHECK(ds_csv_check_time(&t, "x.csv", err) != 0 && strstr(err, "line 4: time 1 is before"));
    ds_table_free(&t);
    const char cr[] = "time,u\r0,0\r1,1\r";
    CHECK(ds_csv_parse(cr, sizeof cr - 1, "cr.csv", &t, err) != 0 && strstr(err, "cr.csv: its lines end in CR alone"));
    /* CR CR LF, a CR inside a comment and a CR before trailing blanks read as before */
    const char crcrlf[] = "time,u\r\r\n# exported\rby tool\n0,0.5\r\r\n1,0.5\r \n";
    CHECK(ds_csv_parse(crcrlf, sizeof crcrlf - 1, "crcrlf.csv", &t, err) == 0 && t.nrow == 2 &&
          DS_CELL(&t, 1, 1) == 0.5);
    ds_table_free(&t);
}

static void test_signals(void)
{
    double t[] = {0, 1, 1, 3}, v[] = {0, 2, 10, 14};
    ds_signal s;
    ds_signal_from_table(t, v, 4, 1, 0, &s);
    CHECK(ds_signal_eval(&s, -1) == 0);
    CHECK(ds_signal_eval(&s, 0.5) == 1);
    CHECK(ds_signal_eval(&s, 1) == 10); /* at a jump, the value after it */
    CHECK(ds_signal_eval(&s, 2) == 12);
    CHECK(ds_signal_eval(&s, 5) == 14);
    ds_signal_free(&s);
    ds_signal_from_table(t, v, 4, 1, 1, &s);
    CHECK(ds_signal_eval(&s, 0.5) == 0 && ds_signal_eval(&s, 2) == 10);
    ds_signal_free(&s);
    double tm;
    CHECK(ds_parse_time("1.5h", &tm, NULL) == 0 && tm == 5400);
    CHECK(ds_parse_time("3 days", &tm, NULL) != 0);
    /* Finite hours, infinite seconds: refused, not passed on as inf (then NaN in fmi2DoStep). */
    char err[DS_ERRLEN];
    CHECK(ds_parse_time("1e308h", &tm, err) != 0 && strstr(err, "'1e308h'") && strstr(err, "expected a finite time"));
    CHECK(ds_parse_time("-1e307min", &tm, err) != 0);
    CHECK(ds_parse_time("1e300h", &tm, err) == 0 && tm == 1e300 * 3600);
    ds_sigspec sp;
    CHECK(ds_sigspec_parse("sine amplitude=1, period=1e308h", &sp, err) != 0 && strstr(err, "1e308h"));
    CHECK(ds_sigspec_parse("ramp 0: 0, 1e308h: 1", &sp, err) != 0 && strstr(err, "1e308h"));
    CHECK(ds_sigspec_parse("sine amplitude=1, period=1e-320", &sp, err) != 0 && strstr(err, "too short"));
    /* 2 pi t / period overflows for period 1e-307 at t = 5 s: the value stays finite */
    const ds_signal sn = {.kind = DS_SIG_SINE, .amplitude = 1.0, .period = 1e-307};
    CHECK(isfinite(ds_signal_eval(&sn, 5.0)) && fabs(ds_signal_eval(&sn, 5.0)) <= 1.0);
}

static void test_entry_names(void)
{
    char err[DS_ERRLEN];
    CHECK(fmu_archive_check_name("binaries/linux64/M.so", err) == 0);
    CHECK(fmu_archive_check_name("resources/a..b", err) == 0);
    CHECK(fmu_archive_check_name("../x", err) != 0 && strstr(err, "zip slip"));
    CHECK(fmu_archive_check_name("a/../../x", err) != 0);
    CHECK(fmu_archive_check_name("a\\..\\x", err) != 0);
    CHECK(fmu_archive_check_name("/etc/passwd", err) != 0 && strstr(err, "absolute"));
    CHECK(fmu_archive_check_name("C:/x", err) != 0);
    CHECK(fmu_archive_check_name("", err) != 0);
    CHECK(fmu_archive_check_name(".", err) != 0 && strstr(err, "names the FMU's top folder itself"));
    CHECK(fmu_archive_check_name("./", err) == 0); /* a folder entry for the top folder: harmless */
    CHECK(fmu_archive_check_name("./a", err) == 0);
}

/* Without arguments every parser test but the decimal-comma one; with --locale that one alone,
 * which is skipped (exit 77) where no de_DE.UTF-8 locale can be had. */
int main(int argc, char **argv)
{
    if (argc > 1 && strncmp(argv[1], "--locale", 9) == 0) {
        test_locale();
        return test_done("test_parsers --locale");
    }
    test_numbers();
    test_model_description_and_units();
    test_md_refuses_dtd();
    test_md_refuses_second_interface();
    test_md_many_names();
    test_plan_int_ranges();
    test_md_nonfinite();
    test_plan_scene_input_ranges();
    test_plan_many_names();
    test_scene();
    test_scene_many_names();
    test_csv();
    test_signals();
    test_entry_names();
    return test_done("test_parsers");
}
