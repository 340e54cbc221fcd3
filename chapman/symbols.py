"""The symbols of exact results: every expression the engine returns is in ``ALPHA``."""

import sympy

ALPHA = sympy.Symbol("alpha", positive=True)
"""Coefficient of normal restitution alpha in (0, 1]."""
