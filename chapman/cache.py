"""On-disk cache of exact derivations, keyed by the inputs and the engine version.

Two kinds of entries: exact coefficients of a ``MonoSpec`` (``cached_exact``) and the exact
matrices of one Sonine system (``cached_system``). Entries are JSON files named by a hash of
their inputs; each stores its key and a checksum of its payload, so a corrupted or
truncated entry is detected, removed and rebuilt. Writes are atomic (``chapman.atomic``).
The folder is ``$CHAPMAN_CACHE`` or ``~/.cache/chapman``; ``CHAPMAN_CACHE=off`` disables it.
"""

from __future__ import annotations

import hashlib
import json
import os
import warnings
from pathlib import Path

from flint import fmpq, fmpq_poly

from chapman import __version__
from chapman.atomic import write_text_atomic
from chapman.linalg import RationalFunction
from chapman.spec import MonoSpec

SYSTEM_FIELDS = ("collision_matrix", "drift_matrix", "mass_matrix", "source")


def cache_dir() -> Path | None:
    setting = os.environ.get("CHAPMAN_CACHE", "")
    if setting.lower() == "off":
        return None
    return Path(setting) if setting else Path.home() / ".cache" / "chapman"


def _hash(inputs: dict) -> str:
    text = json.dumps({**inputs, "engine": __version__}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _key(spec: MonoSpec, a2_terms: str) -> str:
    return _hash({"spec": spec.as_dict(), "a2_terms": a2_terms})


def cached_exact(spec: MonoSpec, a2_terms: str = "linear") -> dict[str, RationalFunction]:
    """``mono.derive_exact`` through the cache."""
    from chapman.mono import derive_exact

    key = _key(spec, a2_terms)
    payload = _read(key)
    if payload is not None:
        return {
            k: RationalFunction.make(_decode(num), _decode(den))
            for k, (num, den) in payload.items()
        }
    result = derive_exact(spec, a2_terms)
    _write(key, {k: [_encode(v.num), _encode(v.den)] for k, v in sorted(result.items())})
    return result


def cached_system(d: int, order: int, weight: str, problem: str):
    """A ``transport.SonineSystem`` whose exact matrices come from the cache when present."""
    from chapman.transport import SonineSystem

    system = SonineSystem(d, order, weight, problem)
    key = _hash({"system": [d, order, weight, problem]})
    payload = _read(key)
    if payload is not None:
        for name in SYSTEM_FIELDS:  # fill the cached_property slots
            system.__dict__[name] = _decode_nested(payload[name])
        return system
    _write(key, {name: _encode_nested(getattr(system, name)) for name in SYSTEM_FIELDS})
    return system


def _encode(poly: fmpq_poly) -> list[str]:
    return [str(c) for c in poly.coeffs()]


def _decode(coeffs: list[str]) -> fmpq_poly:
    out = []
    for c in coeffs:
        num, _, den = c.partition("/")
        out.append(fmpq(int(num), int(den or 1)))
    return fmpq_poly(out)


def _encode_nested(value):
    if isinstance(value, list):
        return [_encode_nested(v) for v in value]
    return {str(e): _encode(p) for e, p in sorted(value.items())}  # a Series


def _decode_nested(value):
    if isinstance(value, list):
        return [_decode_nested(v) for v in value]
    return {int(e): _decode(p) for e, p in value.items()}


def _checksum(payload: dict) -> str:
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


def _read(key: str) -> dict | None:
    folder = cache_dir()
    if folder is None:
        return None
    path = folder / f"{key}.json"
    if not path.exists():
        return None
    try:
        entry = json.loads(path.read_text())
        payload = entry["payload"]
        if entry.get("key") != key or entry.get("checksum") != _checksum(payload):
            raise ValueError("checksum mismatch")
        return payload
    except (ValueError, KeyError, TypeError, OSError):
        warnings.warn(f"corrupted chapman cache entry {path.name} rebuilt", stacklevel=3)
        path.unlink(missing_ok=True)
        return None


def _write(key: str, payload: dict) -> None:
    folder = cache_dir()
    if folder is None:
        return
    entry = {"key": key, "payload": payload, "checksum": _checksum(payload)}
    try:
        write_text_atomic(folder / f"{key}.json", json.dumps(entry, sort_keys=True))
    except OSError as err:  # a read-only home must not break a derivation
        warnings.warn(f"chapman cache not written ({err})", stacklevel=3)
