# SPDX-License-Identifier: BSD-2-Clause
"""What a sweep runs: the FMU's variables, the points of the grid, and the checks of both.

Everything here runs in the process that starts the sweep, before any point is simulated, so
that bad input stops the sweep with one line naming the value instead of failing 200 points.
"""
import itertools
import math

from fmpy import read_model_description


class SpecError(Exception):
    """Bad input: the message is the whole one-line error."""


class Variable:
    def __init__(self, name, vtype, causality, start, lo, hi, unit):
        self.name, self.type, self.causality = name, vtype, causality
        self.start, self.min, self.max, self.unit = start, lo, hi, unit

    def range_text(self):
        def text(v):
            return repr(int(v)) if self.type == "Integer" else repr(v)
        lo = "-inf" if self.min is None else text(self.min)
        hi = "inf" if self.max is None else text(self.max)
        return "[%s, %s]%s" % (lo, hi, " " + self.unit if self.unit else "")


def _number(text):
    return None if text is None else float(text)


def read_variables(fmu_path):
    """The settable variables of the FMU (parameters and inputs), by name."""
    try:
        md = read_model_description(fmu_path)
    except Exception as e:  # fmpy raises plain exceptions for a missing or broken file
        raise SpecError("cannot read the model description of %s: %s" % (fmu_path, e))
    out = {}
    for v in md.modelVariables:
        if v.causality not in ("parameter", "input") or v.type not in ("Real", "Integer", "Boolean"):
            continue
        dt = v.declaredType
        lo = v.min if v.min is not None else (dt.min if dt is not None else None)
        hi = v.max if v.max is not None else (dt.max if dt is not None else None)
        unit = v.unit or (dt.unit if dt is not None else None)
        start = v.start
        if v.type == "Boolean":
            start = None if start is None else str(start).lower() in ("true", "1")
        elif start is not None:
            start = int(start) if v.type == "Integer" else float(start)
        out[v.name] = Variable(v.name, v.type, v.causality, start, _number(lo), _number(hi), unit)
    return out


def parse_value(var, text):
    """One value for VAR, checked against its type and its range in modelDescription.xml."""
    t = text.strip()
    if var.type == "Boolean":
        if t.lower() not in ("true", "false", "1", "0"):
            raise SpecError("%s=%s: %s is a Boolean, true or false" % (var.name, text, var.name))
        return t.lower() in ("true", "1")
    try:
        value = float(t)
    except ValueError:
        raise SpecError("%s=%s: not a number (plain numbers in %s)" % (var.name, text, var.unit or "the variable's unit"))
    if not math.isfinite(value):
        raise SpecError("%s=%s: the value must be finite" % (var.name, text))
    if var.type == "Integer":
        if value != int(value):
            raise SpecError("%s=%s: %s is an Integer" % (var.name, text, var.name))
        value = int(value)
    if (var.min is not None and value < var.min) or (var.max is not None and value > var.max):
        raise SpecError("%s=%s is outside the range %s of modelDescription.xml"
                        % (var.name, text, var.range_text()))
    return value


def parse_list(var, text):
    """The values of a --vary list: "a,b,c", "lin:A:B:N" (N values from A to B) or "geom:A:B:N"."""
    if text.startswith(("lin:", "geom:")):
        parts = text.split(":")
        if len(parts) != 4:
            raise SpecError("%s=%s: a range is lin:FIRST:LAST:COUNT or geom:FIRST:LAST:COUNT" % (var.name, text))
        try:
            a, b, n = float(parts[1]), float(parts[2]), int(parts[3])
        except ValueError:
            raise SpecError("%s=%s: FIRST and LAST must be numbers and COUNT a whole number" % (var.name, text))
        if n < 1:
            raise SpecError("%s=%s: COUNT must be at least 1" % (var.name, text))
        if parts[0] == "geom" and (a <= 0 or b <= 0):
            raise SpecError("%s=%s: a geometric range needs FIRST and LAST above 0" % (var.name, text))
        if n == 1:
            raw = [a]
        elif parts[0] == "lin":
            # Each value from its index, not by summing steps, so that the list is reproducible.
            raw = [a + (b - a) * i / (n - 1) for i in range(n)]
        else:
            raw = [a * (b / a) ** (i / (n - 1)) for i in range(n)]
        return [parse_value(var, repr(v)) for v in raw]
    items = [s for s in text.split(",")]
    if not items or any(not s.strip() for s in items):
        raise SpecError("%s=%s: an empty value in the list" % (var.name, text))
    return [parse_value(var, s) for s in items]


def split_assignment(text, option):
    name, sep, value = text.partition("=")
    if not sep or not name.strip() or not value.strip():
        raise SpecError("%s %s: expected NAME=VALUE" % (option, text))
    return name.strip(), value.strip()


def lookup(variables, name, option):
    if name not in variables:
        settable = ", ".join(sorted(variables))
        raise SpecError("%s %s: no parameter or input named '%s' (the FMU has: %s)" % (option, name, name, settable))
    return variables[name]


def build_points(variables, vary, fixed):
    """The grid: the cartesian product of the --vary lists (the first varies slowest), each point
    a dict of every value set, the fixed ones included."""
    fixed_values = {}
    for text in fixed:
        name, value = split_assignment(text, "--set")
        fixed_values[name] = parse_value(lookup(variables, name, "--set"), value)
    axes = []
    for text in vary:
        name, value = split_assignment(text, "--vary")
        var = lookup(variables, name, "--vary")
        if name in fixed_values or any(name == a for a, _ in axes):
            raise SpecError("--vary %s: %s is given twice" % (text, name))
        axes.append((name, parse_list(var, value)))
    if not axes:
        raise SpecError("nothing to sweep: give at least one --vary NAME=LIST")
    names = [a for a, _ in axes]
    points = []
    for combo in itertools.product(*(vals for _, vals in axes)):
        p = dict(fixed_values)
        p.update(zip(names, combo))
        points.append(p)
    return names, points
