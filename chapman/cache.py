"""On-disk cache of exact derivations, keyed by the specification and the engine version.

Entries are JSON files named by ``sha256(spec, options, version)``; each stores its own
key and a checksum of its payload, so a corrupted or truncated entry is detected, removed
and rebuilt. Writes are atomic (``chapman.atomic``). The folder is ``$CHAPMAN_CACHE`` or
``~/.cache/chapman``; ``CHAPMAN_CACHE=off`` disables the cache.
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
from chapman.mono import derive_exact
from chapman.spec import MonoSpec


def cache_dir() -> Path | None:
    setting = os.environ.get("CHAPMAN_CACHE", "")
    if setting.lower() == "off":
        return None
    return Path(setting) if setting else Path.home() / ".cache" / "chapman"


def _key(spec: MonoSpec, a2_terms: str) -> str:
    text = json.dumps(
        {"spec": spec.as_dict(), "a2_terms": a2_terms, "engine": __version__}, sort_keys=True
    )
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _encode(poly: fmpq_poly) -> list[str]:
    return [str(c) for c in poly.coeffs()]


def _decode(coeffs: list[str]) -> fmpq_poly:
    out = []
    for c in coeffs:
        num, _, den = c.partition("/")
        out.append(fmpq(int(num), int(den or 1)))
    return fmpq_poly(out)


def _checksum(payload: dict) -> str:
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


def cached_exact(spec: MonoSpec, a2_terms: str = "linear") -> dict[str, RationalFunction]:
    """``derive_exact`` through the cache."""
    folder = cache_dir()
    key = _key(spec, a2_terms)
    path = folder / f"{key}.json" if folder else None
    if path is not None and path.exists():
        loaded = _load(path, key)
        if loaded is not None:
            return loaded
    result = derive_exact(spec, a2_terms)
    if path is not None:
        payload = {k: [_encode(v.num), _encode(v.den)] for k, v in sorted(result.items())}
        entry = {"key": key, "payload": payload, "checksum": _checksum(payload)}
        try:
            write_text_atomic(path, json.dumps(entry, sort_keys=True))
        except OSError as err:  # a read-only home must not break a derivation
            warnings.warn(f"chapman cache not written ({err})", stacklevel=2)
    return result


def _load(path: Path, key: str) -> dict[str, RationalFunction] | None:
    try:
        entry = json.loads(path.read_text())
        payload = entry["payload"]
        if entry.get("key") != key or entry.get("checksum") != _checksum(payload):
            raise ValueError("checksum mismatch")
        return {
            k: RationalFunction.make(_decode(num), _decode(den))
            for k, (num, den) in payload.items()
        }
    except (ValueError, KeyError, TypeError, OSError):
        warnings.warn(f"corrupted chapman cache entry {path.name} rebuilt", stacklevel=3)
        path.unlink(missing_ok=True)
        return None
