/* SPDX-License-Identifier: BSD-2-Clause */
/* model_description.h: the content of an FMI 2.0 modelDescription.xml, read with libxml2.
 * The reader checks syntax only (well-formed XML, known attribute values, numbers that parse,
 * required attributes present); the rules of the standard are checked by validate.h. */
#ifndef DRUMSIM_MODEL_DESCRIPTION_H
#define DRUMSIM_MODEL_DESCRIPTION_H

#include <stddef.h>

typedef enum { MD_REAL, MD_INTEGER, MD_BOOLEAN, MD_STRING, MD_ENUMERATION } md_type;
typedef enum { MD_PARAMETER, MD_CALCULATED_PARAMETER, MD_INPUT, MD_OUTPUT, MD_LOCAL, MD_INDEPENDENT } md_causality;
typedef enum { MD_CONSTANT, MD_FIXED, MD_TUNABLE, MD_DISCRETE, MD_CONTINUOUS } md_variability;
typedef enum { MD_INITIAL_NONE, MD_EXACT, MD_APPROX, MD_CALCULATED } md_initial;

typedef struct {
    char *name;
    double factor, offset; /* display value = factor * value + offset */
} md_display_unit;

typedef struct {
    char *name;
    int has_base;
    int exponent[8]; /* kg m s A K mol cd rad */
    double factor, offset;
    md_display_unit *display;
    size_t ndisplay, cap_display;
    struct ds_name_ref *display_refs; /* sorted, for md_find_display_unit */
    long line;
} md_unit;

typedef struct {
    char *name;
    long value;
    char *description;
} md_item;

/* Attributes a SimpleType and a ScalarVariable's type element share. */
typedef struct {
    char *quantity, *unit, *display_unit;
    int has_min, has_max, has_nominal;
    double min, max, nominal; /* Integer and Enumeration bounds are held as doubles too */
    int relative_quantity, unbounded;
} md_type_attrs;

typedef struct {
    char *name, *description;
    md_type type;
    md_type_attrs a;
    md_item *items;
    size_t nitems, cap_items;
    long *sorted_values;           /* the items' values in ascending order, for md_enum_has_value */
    struct ds_name_ref *item_refs; /* sorted, for md_enum_find_item */
    long line;
} md_simple_type;

typedef struct {
    char *name, *description;
    unsigned vr;
    md_type type;
    md_causality causality;
    md_variability variability;
    md_initial initial; /* as written, or the standard's default when absent */
    int initial_given;
    char *declared_type; /* name as written */
    int type_index;      /* into md->types, -1 when none or unresolved */
    md_type_attrs a;     /* own attributes merged over the declared type's */
    char *start;         /* the start attribute as written, NULL when absent */
    double start_num;    /* start as a number (Real, Integer, Boolean as 0/1, Enumeration) */
    unsigned derivative; /* 1-based index of the state this is the derivative of, 0 for none */
    int reinit;
    long line;
} md_variable;

typedef struct {
    unsigned index; /* 1-based into the variables */
    unsigned *deps;
    size_t ndeps;
    int deps_given;
    size_t nkinds;
    int kinds_given;
    long line;
} md_unknown;

typedef struct {
    int present;
    char *model_identifier;
    int needs_execution_tool, can_handle_variable_step, can_interpolate_inputs, can_run_asynchronuously,
        can_be_instantiated_only_once, can_not_use_memory_management, can_get_and_set_state, can_serialize_state,
        provides_directional_derivative;
    unsigned max_output_derivative_order;
    int completed_integrator_step_not_needed; /* ModelExchange only */
    long line;
} md_interface;

typedef struct {
    char *fmi_version, *model_name, *guid, *description, *author, *version, *copyright, *license, *generation_tool,
        *generation_date, *naming_convention;
    unsigned number_of_event_indicators;
    md_interface cs, me;
    md_unit *units;
    size_t nunits, cap_units;
    md_simple_type *types;
    size_t ntypes, cap_types;
    char **log_categories;
    size_t nlog_categories, cap_log;
    struct {
        int present, has_start, has_stop, has_tolerance, has_step;
        double start, stop, tolerance, step;
    } de;
    md_variable *vars;
    size_t nvars, cap_vars;
    int has_model_structure;
    md_unknown *outputs, *derivatives, *initial_unknowns;
    size_t noutputs, nderivatives, ninitial_unknowns, cap_o, cap_d, cap_i;
    long line_model_variables, line_model_structure;
    /* Sorted names for the look-ups, so that a model with n variables, units or types costs
     * O(n log n) to read and check, not O(n^2). */
    struct ds_name_ref *unit_refs, *type_refs, *var_refs;
    size_t ntype_refs;
} model_description;

/* Reads a modelDescription.xml held in memory. On error fills err with one line that names the
 * element, its line and the expected form, and frees whatever was read. */
int md_parse(const char *xml, size_t len, model_description *md, char *err);
int md_parse_file(const char *path, model_description *md, char *err);
void md_free(model_description *md);

/* Look-ups; NULL when absent. */
const md_variable *md_find(const model_description *md, const char *name);
const md_unit *md_find_unit(const model_description *md, const char *name);
const md_display_unit *md_find_display_unit(const md_unit *u, const char *name);
int md_enum_has_value(const md_simple_type *t, long value);
/* The first item named name (validation warns of a name used twice), or NULL. */
const md_item *md_enum_find_item(const md_simple_type *t, const char *name);
const md_simple_type *md_var_type(const model_description *md, const md_variable *v);

/* The standard's default for initial, or MD_INITIAL_NONE where initial is not allowed. */
md_initial md_default_initial(md_causality c, md_variability v);

const char *md_type_name(md_type t);
const char *md_causality_name(md_causality c);
const char *md_variability_name(md_variability v);
const char *md_initial_name(md_initial i);

#endif
