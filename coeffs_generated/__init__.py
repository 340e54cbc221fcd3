"""Generated Navier-Stokes coefficients of granular gases: registry and lookup.

Generated code: do not edit (written by `chapman generate`; see docs/codegen.md).

    import numpy as np
    import coeffs_generated

    coeffs = coeffs_generated.mono(d=3, order=2, weight="maxwell")
    coeffs.shear_viscosity(0.8)                        # float -> float
    coeffs.shear_viscosity(np.linspace(0.1, 1.0, 10))  # array -> array
    coeffs.all(0.8)                                    # {name: value}
    coeffs_generated.available()                       # specs that exist

The modules themselves (e.g. coeffs_generated.mono_d3_o2_maxwell) need only numpy and
numba, and their functions can be called from other numba-compiled code.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from ._registry import ENTRIES

__all__ = ["REGISTRY", "Coefficients", "NotGeneratedError", "available", "mono"]

#: Module name -> registry entry (module, key, spec, coefficients), sorted by module name.
REGISTRY: dict[str, dict[str, Any]] = {entry["module"]: entry for entry in ENTRIES}

_FOLDER = Path(__file__).resolve().parent


class NotGeneratedError(LookupError):
    """No generated module matches the request; the message says how to generate it."""


def available() -> list[dict[str, Any]]:
    """Specs of the generated modules (as in each module's SPEC), sorted by module name."""
    return [dict(entry["spec"]) for entry in ENTRIES]


class Coefficients:
    """The coefficients of one generated module, as attributes taking a float or an array.

    ``coeffs.shear_viscosity`` is the module's numba function itself (no wrapper cost);
    ``coeffs.all(alpha)`` returns every coefficient as a dict.
    """

    def __init__(self, module: ModuleType) -> None:
        self.module = module
        self.spec: dict[str, Any] = dict(module.SPEC)
        self.key: str = module.KEY
        self.names: tuple[str, ...] = tuple(module.COEFFICIENTS)
        for name in self.names:
            setattr(self, name, getattr(module, name))

    def all(self, alpha: Any) -> dict[str, Any]:
        """All coefficients at ``alpha`` (float or array-like): {name: float or array}."""
        if not isinstance(alpha, float | int | np.ndarray):
            alpha = np.asarray(alpha, dtype=np.float64)
        return dict(zip(self.names, self.module.all_coefficients(alpha), strict=True))

    def __repr__(self) -> str:
        return f"<Coefficients {self.module.__name__}: {', '.join(self.names)}>"


def _missing_message(spec: dict[str, Any]) -> str:
    options = f"--dim {spec['d']} --order {spec['order']} --weight {spec['weight']}"
    if spec["hcs_cumulants"] != 1:
        options += f" --hcs-cumulants {spec['hcs_cumulants']}"
    if spec["hcs_truncation"] != "linear":
        options += f" --hcs-truncation {spec['hcs_truncation']}"
    known = ", ".join(REGISTRY) or "none"
    return (
        f"no generated coefficients for mono d={spec['d']!r} order={spec['order']!r} "
        f"weight={spec['weight']!r} hcs_cumulants={spec['hcs_cumulants']!r} "
        f"hcs_truncation={spec['hcs_truncation']!r} in {_FOLDER} (available: {known}). "
        f"Generate them with: chapman generate --family mono {options} --out {_FOLDER} "
        "(or list the spec in a [[mono]] table of a TOML file and run "
        f"chapman generate --config FILE.toml --out {_FOLDER}; see docs/codegen.md)"
    )


def mono(
    d: int = 2,
    order: int = 2,
    weight: str = "maxwell",
    hcs_cumulants: int = 1,
    hcs_truncation: str = "linear",
) -> Coefficients:
    """The generated monodisperse coefficients for this spec.

    Raises NotGeneratedError (a LookupError) naming the command that would generate them.
    """
    for name, value in (("d", d), ("order", order), ("hcs_cumulants", hcs_cumulants)):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{name} must be an integer, got {value!r}")
    spec = {
        "kind": "mono",
        "d": d,
        "order": order,
        "weight": weight,
        "hcs_cumulants": hcs_cumulants,
        "hcs_truncation": hcs_truncation,
    }
    for entry in ENTRIES:
        if entry["spec"] == spec:
            return Coefficients(importlib.import_module(f"{__name__}.{entry['module']}"))
    raise NotGeneratedError(_missing_message(spec))
