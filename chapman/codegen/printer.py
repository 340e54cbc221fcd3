"""SymPy -> plain Python/numba source, with deterministic common-subexpression elimination.

The printer only has to handle what the emitter gives it: products and quotients of
symbols with rational coefficients and integer powers, plus polynomials printed in Horner
form.  Numbers are printed as float literals that round-trip exactly (``repr`` of the
correctly rounded double), so the generated source never does integer arithmetic at run
time (numba would overflow on big integers) and never depends on the printing precision.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from fractions import Fraction

import sympy
from sympy.printing.pycode import PythonCodePrinter

__all__ = [
    "SourcePrinter",
    "cse_assignments",
    "cse_program",
    "float_literal",
    "horner_lines",
    "horner_source",
    "numbered_symbols",
    "program_slice",
]


def float_literal(value: Fraction | int | sympy.Rational | float) -> str:
    """The source literal of the double nearest to ``value`` (exact rational input).

    ``float(Fraction)`` is correctly rounded, and ``repr`` of a float is the shortest string
    that reads back as the same double, so the literal is exact and platform independent.
    """
    if isinstance(value, sympy.Rational):
        value = Fraction(int(value.p), int(value.q))
    try:
        number = float(value)
    except OverflowError:
        raise ValueError(f"coefficient {value!r} does not fit in a double") from None
    if number != number or number in (float("inf"), float("-inf")):
        raise ValueError(f"coefficient {value!r} does not fit in a double")
    text = repr(number)
    if text == "-0.0":
        text = "0.0"
    return text


def numbered_symbols(prefix: str = "x") -> Iterator[sympy.Symbol]:
    """``x0, x1, ...``: the CSE temporaries, named by order of creation only."""
    index = 0
    while True:
        yield sympy.Symbol(f"{prefix}{index}")
        index += 1


class SourcePrinter(PythonCodePrinter):
    """Python printer for numba kernels: float literals, integer powers as products."""

    def __init__(self) -> None:
        super().__init__({"fully_qualified_modules": False, "standard": "python3"})

    def _print_Rational(self, expr: sympy.Rational) -> str:
        return float_literal(expr)

    def _print_Integer(self, expr: sympy.Integer) -> str:
        return float_literal(expr)

    def _print_Half(self, expr: sympy.Rational) -> str:
        return "0.5"

    def _print_One(self, expr: sympy.Integer) -> str:
        return "1.0"

    def _print_NegativeOne(self, expr: sympy.Integer) -> str:
        return "-1.0"

    def _print_Zero(self, expr: sympy.Integer) -> str:
        return "0.0"

    def _print_Float(self, expr: sympy.Float) -> str:
        # Floats are rejected upstream (exact input only); kept for completeness.
        return float_literal(Fraction(float(expr)))

    def _factor(self, base: sympy.Expr) -> str:
        text = self._print(base)
        return text if _is_atom(text) else f"({text})"

    def _print_Mul(self, expr: sympy.Mul) -> str:
        # coefficient * numerator / (denominator), integer powers spelled out as products,
        # so that the operation count (hence the rounding-error bound) is explicit.
        coeff, rest = expr.as_coeff_Mul()
        numerator: list[str] = []
        denominator: list[str] = []
        for factor in rest.as_ordered_factors():
            base, exponent = factor.as_base_exp()
            if not exponent.is_Integer:
                raise ValueError(f"only integer powers are supported by the printer: {expr}")
            power = int(exponent)
            (numerator if power > 0 else denominator).extend([self._factor(base)] * abs(power))
        text = "*".join(numerator)
        if coeff == -1:
            text = "-" + (text or "1.0")
        elif coeff != 1 or not text:
            text = float_literal(coeff) + (f"*{text}" if text else "")
        if denominator:
            den = denominator[0] if len(denominator) == 1 else "(" + "*".join(denominator) + ")"
            text = f"{text}/{den}"
        return text

    def _print_Pow(self, expr: sympy.Pow, rational: bool = False) -> str:
        base, exponent = expr.args
        if exponent.is_Integer:
            power = int(exponent)
            if power == 0:
                return "1.0"
            # Repeated products: exact operation count and rounding, no libm pow call.
            factor = self.parenthesize(base, sympy.printing.precedence.PRECEDENCE["Mul"] + 1)
            product = "*".join([factor] * abs(power))
            if power > 0:
                return product if abs(power) == 1 else f"({product})"
            return f"(1.0/{factor})" if abs(power) == 1 else f"(1.0/({product}))"
        raise ValueError(f"only integer powers are supported by the printer, got {expr}")


def cse_program(
    exprs: Sequence[sympy.Expr], prefix: str = "x"
) -> tuple[list[tuple[sympy.Symbol, sympy.Expr]], list[sympy.Expr]]:
    """``sympy.cse`` with deterministic temporaries ``x0, x1, ...`` (unprinted).

    ``order="canonical"`` sorts by SymPy's canonical key and the temporaries come from a
    fresh generator, so the result depends only on the expressions (not on hash seeds or
    on call history).
    """
    replacements, reduced = sympy.cse(
        list(exprs), symbols=numbered_symbols(prefix), order="canonical", optimizations=None
    )
    return list(replacements), list(reduced)


def cse_assignments(
    exprs: Sequence[sympy.Expr], prefix: str = "x"
) -> tuple[list[tuple[str, str]], list[str]]:
    """Common-subexpression elimination, printed.

    Returns the assignments ``[(name, source), ...]`` in dependency order and the source of
    each reduced expression (see ``cse_program``).
    """
    replacements, reduced = cse_program(exprs, prefix)
    printer = SourcePrinter()
    assignments = [(str(symbol), printer.doprint(value)) for symbol, value in replacements]
    return assignments, [printer.doprint(expr) for expr in reduced]


def program_slice(
    replacements: Sequence[tuple[sympy.Symbol, sympy.Expr]], outputs: Sequence[sympy.Expr]
) -> tuple[list[tuple[sympy.Symbol, sympy.Expr]], set[sympy.Symbol]]:
    """The assignments ``outputs`` depend on (in program order) and the inputs they read.

    Evaluating one output through its slice performs exactly the operations the full
    program performs for it, so the results agree bit for bit.
    """
    needed: set[sympy.Symbol] = set()
    for expr in outputs:
        needed |= expr.free_symbols
    kept = []
    for symbol, value in reversed(replacements):
        if symbol in needed:
            kept.append((symbol, value))
            needed |= value.free_symbols
    kept.reverse()
    defined = {symbol for symbol, _ in kept}
    return kept, needed - defined


def horner_source(coefficients: Sequence[Fraction], var: str) -> str:
    """Horner form of ``sum(c[i] * var**i)`` (ascending coefficients) as one expression.

    ``c0 + var*(c1 + var*(c2 + ...))``; zero coefficients inside the nesting are skipped so
    that sparse polynomials do not pay for additions of 0.0.
    """
    coeffs = _trim(coefficients)
    text = float_literal(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        factor = text if _is_atom(text) else f"({text})"
        text = f"{var}*{factor}" if c == 0 else f"{float_literal(c)} + {var}*{factor}"
    return text


def horner_lines(name: str, coefficients: Sequence[Fraction], var: str) -> list[str]:
    """Horner evaluation as statements ``name = c + var*name`` (no nesting-depth limit).

    Used for long polynomials: the Python parser limits nested parentheses, and one step
    per line keeps the generated code readable.
    """
    coeffs = _trim(coefficients)
    lines = [f"{name} = {float_literal(coeffs[-1])}"]
    for c in reversed(coeffs[:-1]):
        step = f"{var}*{name}" if c == 0 else f"{float_literal(c)} + {var}*{name}"
        lines.append(f"{name} = {step}")
    return lines


def _trim(coefficients: Sequence[Fraction]) -> list[Fraction]:
    coeffs = list(coefficients)
    while len(coeffs) > 1 and coeffs[-1] == 0:
        coeffs.pop()
    return coeffs or [Fraction(0)]


def _is_atom(text: str) -> bool:
    """True when ``text`` needs no parentheses as a factor of a product."""
    try:
        float(text)
    except ValueError:
        return text.isidentifier()
    return not text.startswith("-")
