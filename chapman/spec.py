"""What to derive: frozen, hashable specifications with a stable key.

A specification fixes every convention that changes a result, so that the on-disk
cache and the generated code can be keyed by it (``Spec.key()``), and so that a
generated module can state in its header exactly what it contains.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass

WEIGHTS = ("maxwell", "hcs")
HCS_TRUNCATIONS = ("linear", "quadratic")


def check_dimension(d: object) -> int:
    if isinstance(d, bool) or not isinstance(d, int) or d not in (2, 3):
        raise ValueError(f"d must be 2 (hard disks) or 3 (hard spheres), got {d!r}")
    return d


def check_order(order: object, name: str = "order") -> int:
    if isinstance(order, bool) or not isinstance(order, int) or order < 1:
        raise ValueError(f"{name} must be an integer >= 1, got {order!r}")
    return order


def check_alpha(alpha: object) -> float:
    try:
        value = float(alpha)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"alpha must be a number in (0, 1], got {alpha!r}") from None
    if not 0.0 < value <= 1.0:
        raise ValueError(f"alpha must be in (0, 1], got {alpha!r}")
    return value


def check_choice(value: object, allowed: tuple[str, ...], name: str) -> str:
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(allowed)}; got {value!r}")
    return value  # type: ignore[return-value]


@dataclass(frozen=True)
class MonoSpec:
    """Navier–Stokes coefficients of a monodisperse gas.

    d: 2 or 3.  order: number of Sonine terms N in each Chapman–Enskog function.
    weight: 'maxwell' (standard Sonine family) or 'hcs' (modified family, HCS weight).
    hcs_cumulants: number K of HCS Sonine coefficients a2..a_{K+1} kept (1: a2 only;
        0: Maxwellian reference state, a2 = 0, the "Maxwellian order" of the literature).
    hcs_truncation: 'linear' (van Noije–Ernst) or 'quadratic' (Brilliantov–Pöschel).
    """

    d: int
    order: int
    weight: str = "maxwell"
    hcs_cumulants: int = 1
    hcs_truncation: str = "linear"

    def __post_init__(self) -> None:
        check_dimension(self.d)
        check_order(self.order)
        check_choice(self.weight, WEIGHTS, "weight")
        if (
            isinstance(self.hcs_cumulants, bool)
            or not isinstance(self.hcs_cumulants, int)
            or self.hcs_cumulants < 0
        ):
            raise ValueError(f"hcs_cumulants must be an integer >= 0, got {self.hcs_cumulants!r}")
        check_choice(self.hcs_truncation, HCS_TRUNCATIONS, "hcs_truncation")

    def label(self) -> str:
        return f"mono_d{self.d}_o{self.order}_{self.weight}"

    def as_dict(self) -> dict[str, object]:
        return {"kind": "mono", **asdict(self)}

    def key(self) -> str:
        text = json.dumps(self.as_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:16]
