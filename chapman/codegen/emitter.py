"""Source text of the generated modules: one module per spec, the registry, the package init.

Everything here is a pure function of its arguments (spec, exact expressions, version
strings): no time stamps, no paths, no dict/set iteration order (names are sorted, factors
are sorted by degree and exact coefficients), so two runs produce identical bytes.
"""

from __future__ import annotations

import json
import keyword
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction

import sympy

from chapman.codegen.printer import cse_assignments, float_literal, horner_lines, horner_source
from chapman.codegen.rational import Decomposition, Factor, alpha_symbol, decompose, factor_mode
from chapman.spec import MonoSpec

__all__ = [
    "FORMAT_VERSION",
    "ModuleSource",
    "default_spec_labels",
    "module_name",
    "regenerate_command",
    "render_init",
    "render_module",
    "render_registry",
]

#: Bumped whenever the layout of the generated code changes (stated in every header).
FORMAT_VERSION = 1
#: Line length of the generated code (the project's ruff configuration allows 100).
WIDTH = 99

#: Names the generated module defines itself; a coefficient may not use them.
RESERVED = frozenset(
    {"SPEC", "KEY", "COEFFICIENTS", "all_coefficients", "numba", "np", "e", "e_lo", "alpha"}
)

DESCRIPTIONS = {
    "cooling_rate": "Reduced cooling rate zeta* of the homogeneous cooling state.",
    "hcs_a2": "Fourth cumulant a2 of the homogeneous cooling state distribution.",
    "hcs_a3": "Sixth cumulant a3 of the homogeneous cooling state distribution.",
    "shear_viscosity": "Reduced shear viscosity eta*.",
    "thermal_conductivity": "Reduced thermal conductivity kappa*.",
    "heat_flux_density_coefficient": "Reduced heat-flux (density gradient) coefficient mu*.",
    "self_diffusion": "Reduced self-diffusion coefficient D*.",
}

DEFAULT_DIMENSIONS = (2, 3)
DEFAULT_WEIGHTS = ("maxwell", "hcs")
DEFAULT_ORDERS = (1, 2, 3, 4)


def module_name(spec: MonoSpec) -> str:
    """File stem of the module of ``spec``: its label, plus the non-default HCS options."""
    name = spec.label()
    if spec.hcs_cumulants != 1:
        name += f"_k{spec.hcs_cumulants}"
    if spec.hcs_truncation != "linear":
        name += f"_{spec.hcs_truncation}"
    return name


def default_spec_labels() -> tuple[str, ...]:
    """Module names of the default set (d = 2, 3; maxwell and hcs; N = 1..4)."""
    return tuple(
        sorted(
            module_name(MonoSpec(d, order, weight))
            for d in DEFAULT_DIMENSIONS
            for weight in DEFAULT_WEIGHTS
            for order in DEFAULT_ORDERS
        )
    )


def regenerate_command(spec: MonoSpec) -> str:
    """The ``chapman generate`` command that writes exactly this module into DIR."""
    parts = [
        "chapman generate --family mono",
        f"--dim {spec.d} --order {spec.order} --weight {spec.weight}",
    ]
    if spec.hcs_cumulants != 1:
        parts.append(f"--hcs-cumulants {spec.hcs_cumulants}")
    if spec.hcs_truncation != "linear":
        parts.append(f"--hcs-truncation {spec.hcs_truncation}")
    parts.append("--out DIR")
    return " ".join(parts)


@dataclass(frozen=True)
class ModuleSource:
    """The rendered module and what is needed to check it against the exact expressions."""

    name: str
    text: str
    coefficients: tuple[str, ...]
    decompositions: Mapping[str, Decomposition]
    dd_factors: int
    plain_factors: int


def _check_names(names: Sequence[str]) -> None:
    if not names:
        raise ValueError("the provider returned no coefficients")
    for name in names:
        if (
            not isinstance(name, str)
            or not name.isidentifier()
            or keyword.iskeyword(name)
            or name.startswith("_")
            or name in RESERVED
        ):
            raise ValueError(f"coefficient name {name!r} cannot be a generated function name")


def _wrap(head: str, expression: str, indent: str) -> list[str]:
    """``head + expression`` split at top-level ``*`` and ``/`` to fit the line width."""
    line = f"{indent}{head}{expression}"
    if len(line) <= WIDTH:
        return [line]
    tokens: list[str] = []
    depth = 0
    current = ""
    for char in expression:
        if char in "*/" and depth == 0 and current and not current.endswith(("*", "/")):
            tokens.append(current)
            current = char
            continue
        depth += char == "("
        depth -= char == ")"
        current += char
    tokens.append(current)
    lines = [f"{indent}{head}("]
    inner = indent + "    "
    row = inner
    for token in tokens:
        if len(row) + len(token) > WIDTH and row.strip():
            lines.append(row)
            row = inner
        row += token
    lines.append(row)
    lines.append(f"{indent})")
    return lines


def _literal(value: object, indent: str = "", head: str = "") -> list[str]:
    """Python literal of nested dicts/tuples/str/int, wrapped one item per line if long."""
    flat = f"{indent}{head}{_repr(value)}"
    if len(flat) <= WIDTH or not isinstance(value, dict | tuple | list):
        return [flat]
    opening, closing = ("{", "}") if isinstance(value, dict) else ("(", ")")
    lines = [f"{indent}{head}{opening}"]
    inner = indent + "    "
    if isinstance(value, dict):
        for key, item in value.items():
            item_lines = _literal(item, inner, f"{_repr(key)}: ")
            item_lines[-1] += ","
            lines.extend(item_lines)
    else:
        for item in value:
            item_lines = _literal(item, inner)
            item_lines[-1] += ","
            lines.extend(item_lines)
    lines.append(f"{indent}{closing}")
    return lines


def _repr(value: object) -> str:
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_repr(k)}: {_repr(v)}" for k, v in value.items()) + "}"
    if isinstance(value, tuple | list):
        items = [_repr(v) for v in value]
        if len(items) == 1:
            return f"({items[0]},)"
        return "(" + ", ".join(items) + ")"
    if isinstance(value, bool | int):
        return repr(value)
    raise TypeError(f"cannot write {type(value).__name__} as a literal")


def _pack(values: Sequence[str], head: str) -> list[str]:
    """A tuple literal of float literals, several per line."""
    lines = [f"{head}("]
    row = "   "
    for value in values:
        if len(row) + len(value) + 2 > WIDTH:
            lines.append(row)
            row = "   "
        row += f" {value},"
    lines.append(row)
    lines.append(")")
    return lines


_HELPERS = '''

@numba.njit(cache=True)
def _two_sum(a, b):
    """s + t == a + b exactly (Knuth's TwoSum)."""
    s = a + b
    z = s - a
    t = (a - (s - z)) + (b - z)
    return s, t


@numba.njit(cache=True)
def _two_prod(a, b):
    """p + t == a * b exactly (Dekker's product; no FMA needed)."""
    p = a * b
    # 2**27 + 1 splits a 53-bit mantissa into two 26-bit halves.
    c = 134217729.0 * a
    a_hi = c - (c - a)
    a_lo = a - a_hi
    c = 134217729.0 * b
    b_hi = c - (c - b)
    b_lo = b - b_hi
    t = ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo
    return p, t


@numba.njit(cache=True)
def _horner_dd(hi, lo, e_hi, e_lo):
    """Polynomial with coefficients hi + lo (highest degree first) at e_hi + e_lo.

    Double-double Horner: each step r <- r * e + c keeps about 104 bits, so the result is
    accurate to a few ulps even where double-precision Horner would cancel.
    """
    r_hi = hi[0]
    r_lo = lo[0]
    for i in range(1, len(hi)):
        p, p_err = _two_prod(r_hi, e_hi)
        p_err += r_hi * e_lo + r_lo * e_hi
        s, s_err = _two_sum(p, hi[i])
        s_err += p_err + lo[i]
        r_hi = s + s_err
        r_lo = s_err - (r_hi - s)
    return r_hi + r_lo
'''


def _dd_split(value: Fraction) -> tuple[str, str]:
    hi = float(value)
    lo = value - Fraction(hi)
    return float_literal(Fraction(hi)), float_literal(lo)


def _factor_code(index: int, factor: Factor, mode: str) -> tuple[list[str], list[str]]:
    """(module-level constants, kernel statements) computing ``f{index}``."""
    name = f"f{index}"
    if mode == "dd":
        pairs = [_dd_split(c) for c in reversed(factor.coefficients)]
        constants = _pack([hi for hi, _ in pairs], f"_F{index}_HI = ")
        constants += _pack([lo for _, lo in pairs], f"_F{index}_LO = ")
        return constants, [f"{name} = _horner_dd(_F{index}_HI, _F{index}_LO, e, e_lo)"]
    single = f"{name} = {horner_source(factor.coefficients, 'e')}"
    if len(single) + 4 <= WIDTH:
        return [], [single]
    return [], horner_lines(name, factor.coefficients, "e")


def _combination(decomposition: Decomposition, factor_index: Mapping[Factor, int]) -> sympy.Expr:
    """C * e**k * prod f_j**m_j with symbols e, f_j (the printer spells powers as products)."""
    if decomposition.constant == 0:
        return sympy.Integer(0)
    constant = sympy.Rational(decomposition.constant.numerator, decomposition.constant.denominator)
    parts: list[sympy.Expr] = [constant]
    if decomposition.eps_power:
        parts.append(sympy.Symbol("e") ** decomposition.eps_power)
    for factor, power in decomposition.factors:
        parts.append(sympy.Symbol(f"f{factor_index[factor]}") ** power)
    return sympy.Mul(*parts)


def _kernel(
    name: str,
    exprs: Sequence[sympy.Expr],
    used: Sequence[int],
    factor_lines: Mapping[int, list[str]],
    dd: bool,
    tuple_result: bool,
    doc: str,
) -> list[str]:
    lines = ["", "", "@numba.njit(cache=True)", f"def {name}(alpha):", f'    """{doc}"""']
    lines.append("    e = 1.0 - alpha")
    if dd:
        lines.append("    # exact rounding error of e (TwoSum with |1| >= |alpha|)")
        lines.append("    e_lo = (1.0 - e) - alpha")
    for index in used:
        lines.extend("    " + line for line in factor_lines[index])
    assignments, results = cse_assignments(exprs, prefix="x")
    for target, value in assignments:
        lines.extend(_wrap(f"{target} = ", value, "    "))
    if tuple_result:
        lines.append("    return (")
        lines.extend(f"        {result}," for result in results)
        lines.append("    )")
    else:
        lines.extend(_wrap("return ", results[0], "    "))
    return lines


def render_module(
    spec: MonoSpec,
    exprs: Mapping[str, sympy.Expr],
    chapman_version: str,
    sympy_version: str,
    default_set: bool,
) -> ModuleSource:
    """The source of the module for ``spec`` (deterministic in its arguments)."""
    names = sorted(exprs)
    _check_names(names)
    alpha = alpha_symbol(dict(exprs))
    decompositions = {name: decompose(exprs[name], alpha, name) for name in names}
    factors = sorted(
        {factor for dec in decompositions.values() for factor, _ in dec.factors},
        key=Factor.sort_key,
    )
    factor_index = {factor: i for i, factor in enumerate(factors)}
    modes = {factor_index[f]: factor_mode(f)[0] for f in factors}
    constants: list[str] = []
    factor_lines: dict[int, list[str]] = {}
    for factor in factors:
        index = factor_index[factor]
        const_lines, lines = _factor_code(index, factor, modes[index])
        constants.extend(const_lines)
        factor_lines[index] = lines

    label = module_name(spec)
    spec_dict = spec.as_dict()
    header = [
        f'"""Navier-Stokes coefficients for {label} (generated code: do not edit).',
        "",
        f"Generator: chapman {chapman_version} (chapman.codegen, format {FORMAT_VERSION})",
        f"SymPy: {sympy_version}",
        "Spec (as_dict):",
        *_literal(spec_dict, indent="    "),
        f"Key: {spec.key()}",
        f"Regenerate: {regenerate_command(spec)}",
        "    (DIR is the folder holding this file.)",
    ]
    if default_set:
        header += [
            "    This module belongs to the default set, which `chapman generate` (no arguments)",
            "    rewrites in the package folder coeffs_generated/.",
        ]
    header += [
        "",
        "Each coefficient is f(alpha) = C * e**k * prod_j f_j(e)**m_j with e = 1 - alpha and",
        "irreducible polynomials f_j (see chapman/codegen/rational.py): the zero or pole at",
        "alpha = 1 is the exact power e**k, and the f_j are evaluated by Horner's rule, in",
        "double-double arithmetic (_horner_dd) where double precision could lose digits.",
        "Every public function accepts a float or a numpy array of alpha in (0, 1].",
        '"""',
        "",
        "import numba",
        "import numpy as np",
        "",
    ]
    lines = list(header)
    lines += _literal(spec_dict, head="SPEC = ")
    lines.append(f'KEY = "{spec.key()}"')
    lines += _literal(tuple(names), head="COEFFICIENTS = ")
    if constants:
        lines += ["", "# Double-double coefficients of ill-conditioned factors, highest first."]
        lines += constants
    lines += _HELPERS.rstrip("\n").split("\n")

    any_dd = any(mode == "dd" for mode in modes.values())
    combos = {name: _combination(decompositions[name], factor_index) for name in names}
    for name in names:
        used = [factor_index[f] for f, _ in decompositions[name].factors]
        dd = any(modes[i] == "dd" for i in used)
        lines += _kernel(f"_{name}", [combos[name]], used, factor_lines, dd, False,
                         f"Scalar kernel of {name}.")
    lines += _kernel(
        "_all",
        [combos[name] for name in names],
        list(range(len(factors))),
        factor_lines,
        any_dd,
        True,
        "Scalar kernel of all_coefficients: factors shared between coefficients once.",
    )
    for name in names:
        doc = DESCRIPTIONS.get(name, f"Coefficient {name}.")
        lines += [
            "",
            "",
            "@numba.njit(cache=True)",
            f"def {name}(alpha):",
            f'    """{doc}',
            "",
            "    alpha: float or numpy array (any shape) of restitution coefficients in (0, 1].",
            '    """',
            "    if isinstance(alpha, (float, int)):",
            f"        return _{name}(float(alpha))",
            "    out = np.empty(alpha.shape)",
            "    for index, value in np.ndenumerate(alpha):",
            f"        out[index] = _{name}(float(value))",
            "    return out",
        ]
    lines += [
        "",
        "",
        "@numba.njit(cache=True)",
        "def all_coefficients(alpha):",
        '    """All coefficients in COEFFICIENTS order.',
        "",
        "    A tuple of floats for a float alpha; for an array, an array of shape",
        "    (len(COEFFICIENTS),) + alpha.shape.",
        '    """',
        "    if isinstance(alpha, (float, int)):",
        "        return _all(float(alpha))",
        f"    out = np.empty(({len(names)},) + alpha.shape)",
        "    for index, value in np.ndenumerate(alpha):",
        "        values = _all(float(value))",
        f"        for k in range({len(names)}):",
        "            out[(k,) + index] = values[k]",
        "    return out",
    ]
    text = "\n".join(lines) + "\n"
    dd_count = sum(mode == "dd" for mode in modes.values())
    return ModuleSource(
        name=label,
        text=text,
        coefficients=tuple(names),
        decompositions=decompositions,
        dd_factors=dd_count,
        plain_factors=len(factors) - dd_count,
    )


def render_registry(entries: Sequence[Mapping[str, object]]) -> str:
    """``_registry.py``: the generated modules of a folder, sorted by module name."""
    ordered = sorted(entries, key=lambda entry: str(entry["module"]))
    lines = [
        '"""Index of the generated modules in this folder (generated code: do not edit).',
        "",
        "Rewritten by every `chapman generate` run into this folder, from the SPEC, KEY and",
        "COEFFICIENTS constants of the mono_*.py modules present, sorted by module name.",
        '"""',
        "",
    ]
    payload = tuple(
        {
            "module": entry["module"],
            "key": entry["key"],
            "spec": entry["spec"],
            "coefficients": tuple(entry["coefficients"]),  # type: ignore[arg-type]
        }
        for entry in ordered
    )
    if payload:
        lines += _literal(payload, head="ENTRIES = ")
    else:
        lines.append("ENTRIES = ()")
    return "\n".join(lines) + "\n"


def render_init() -> str:
    """``__init__.py`` of a generated folder: the registry API (static text)."""
    from chapman.codegen import _init_template

    return _init_template.TEXT
