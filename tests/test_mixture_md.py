"""Binary-mixture HCS temperature ratio gamma = T1/T2: event-driven MD vs theory.

(a) the committed data/md/hcs_binary.json (data/md/make_hcs_binary.py) against the
Maxwellian-order Garzó–Dufty theory (chapman.mixture.hcs) recomputed here; (b) a short MD
re-run.  Errors are one standard deviation.  Tolerance budget of a comparison:

* statistics: 3 sigma (independent runs) for the committed data;
* species fourth cumulants: the Maxwellian theory neglects a2_i.  The first-Sonine shift
  they imply, gamma_sonine(a2_i measured) - gamma_maxwell, is computed exactly from the
  measured a2_i; it is 0.35-0.8% of gamma in 3D and 0.5-1.2% in 2D here, i.e. several
  times the "order 1e-3" expected for these alphas, and it accounts for the measured
  deviations from the Maxwellian theory (0.46-0.83% in 3D, 0.7-1.8% in 2D).  The
  Maxwellian comparison allows 1.5 x |shift| (50% for the a2_i a2_j and higher Sonine
  terms dropped in the shift);
* finite N: with zero total momentum the elastic microcanonical gas has
  gamma_N = (1 - m1/M)/(1 - m2/M), M the total mass (exact); its deviation from 1
  (0.03-0.25% here) is allowed once.
"""

from __future__ import annotations

import importlib.util
import json
import math
import time
from pathlib import Path

import numpy as np
import pytest

from chapman.mixture.hcs import BinaryMixture, temperature_ratio

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "md"


def _script():
    spec = importlib.util.spec_from_file_location("make_hcs_binary",
                                                  DATA / "make_hcs_binary.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _rows() -> list[dict]:
    path = DATA / "hcs_binary.json"
    if not path.exists():
        pytest.fail(f"{path} missing: PYTHONPATH=. python data/md/make_hcs_binary.py")
    return json.loads(path.read_text())["rows"]


def _finite_n_bound(n: int, x1: float, m1: float, m2: float) -> float:
    """|1 - gamma_N| of the elastic gas with zero total momentum (module docstring)."""
    n1 = round(x1 * n)
    total = n1 * m1 + (n - n1) * m2
    return abs(1.0 - (1.0 - m1 / total) / (1.0 - m2 / total))


def _maxwell(d: int, q: float, alpha: float, x1: float = 0.5) -> float:
    return temperature_ratio(BinaryMixture(d, q, 1.0, 1.0, 1.0, x1, alpha, alpha, alpha)).gamma


def test_theory_reference_value() -> None:
    # Quoted value of the task (9 digits): m1/m2 = 4, x1 = 1/2, alpha = 0.8, equal sizes.
    assert _maxwell(3, 4.0, 0.8) == pytest.approx(1.34116874, abs=5e-9)


def test_sonine_shift_reduces_to_one_species_result() -> None:
    mod = _script()
    # a2 = 0: the Maxwellian root; equal masses: gamma = 1 whatever the (common) a2.
    assert mod.sonine_gamma(3, 4.0, 0.8, 0.0, 0.0) == pytest.approx(_maxwell(3, 4.0, 0.8),
                                                                     rel=1e-12)
    assert mod.sonine_gamma(2, 1.0, 0.7, 0.05, 0.05) == pytest.approx(1.0, abs=1e-12)
    # One-species first-Sonine cooling rate zeta (1 + 3 a2/16) (van Noije & Ernst 1998).
    mix = BinaryMixture(3, 1.0, 1.0, 1.0, 1.0, 0.5, 0.8, 0.8, 0.8)
    z0 = mod.sonine_cooling_rates(mix, (1, 1), (0, 0))[0]
    z1 = mod.sonine_cooling_rates(mix, (1, 1), (0.1, 0.1))[0]
    assert float(z1 / z0) == pytest.approx(1 + 3 * 0.1 / 16, rel=1e-12)


def test_committed_binary_hcs_matches_theory() -> None:
    rows = _rows()
    main = [r for r in rows if r["n"] in (2000, 500)]
    assert {(r["d"], r["mass_ratio"], r["alpha"]) for r in main} == {
        (d, q, a) for d in (3, 2) for q in (2.0, 4.0) for a in (0.9, 0.8)}
    for r in rows:
        d, q, alpha, x1 = r["d"], r["mass_ratio"], r["alpha"], r["x1"]
        assert r["phi"] <= 0.01 and x1 == 0.5 and r["m2"] == 1.0 and r["s1"] == r["s2"]
        theory = _maxwell(d, q, alpha, x1)  # recomputed, not read from the file
        assert r["gamma_theory"] == pytest.approx(theory, rel=1e-12)
        sig = r["gamma_err"]
        assert 0 < sig < 3e-3 * r["gamma"]  # the data resolve the cumulant shift
        # Block errors (10 blocks per run, pooled) agree with the independent-run errors
        # within the scatter of an error estimated from 16-64 runs (factor 2).
        assert 0.5 < r["gamma_err_blocks"] / sig < 2.0, r
        fin = _finite_n_bound(r["n"], x1, r["m1"], r["m2"]) * theory
        shift = r["gamma_sonine"] - theory
        # Maxwellian theory: 3 sigma + 1.5 |cumulant shift| + finite N (module docstring).
        tol = 3 * sig + 1.5 * abs(shift) + fin
        assert r["gamma"] == pytest.approx(theory, abs=tol), r
        # With the measured cumulants (first Sonine): 3 sigma of both + finite N + 25% of the
        # shift for the dropped a2_i a2_j / higher-Sonine terms.
        tol_son = 3 * math.hypot(sig, r["gamma_sonine_err"]) + fin + 0.25 * abs(shift)
        assert r["gamma"] == pytest.approx(r["gamma_sonine"], abs=tol_son), r
        # The heavier species is hotter, and more so at lower alpha (both theory and MD).
        assert r["gamma"] > 1.0
        # Stationarity after the transient: the two halves of the sampling window agree
        # (each half has about sqrt(2) sigma; 3 sigma of the difference).
        assert abs(r["gamma_first_half"] - r["gamma_second_half"]) < 3 * 2 * sig, r
        # Homogeneity: coarse-momentum energy within a few times its noise level (a shear
        # mode gives >> 10, as in tests/test_sim_data.py) and coarse-cell count
        # variance/mean near its hard-sphere-gas value (~0.93-1; clustering gives >> 1).
        assert r["flow_max"] < 10 and r["density_ratio_mean"] < 1.1, r
    for d in (3, 2):
        for q in (2.0, 4.0):
            g = {r["alpha"]: r["gamma"] for r in main if r["d"] == d and r["mass_ratio"] == q}
            assert g[0.8] > g[0.9]
    # Finite N: N = 4000 agrees with N = 2000 within 3 combined sigma + the finite-N bound.
    big = [r for r in rows if r["n"] == 4000]
    assert big
    for r in big:
        ref = next(s for s in main if (s["d"], s["mass_ratio"], s["alpha"])
                   == (r["d"], r["mass_ratio"], r["alpha"]))
        tol = 3 * math.hypot(r["gamma_err"], ref["gamma_err"]) + _finite_n_bound(
            2000, 0.5, r["m1"], r["m2"]) * ref["gamma"]
        assert r["gamma"] == pytest.approx(ref["gamma"], abs=tol)


def test_short_md_run_matches_theory() -> None:
    """Fresh MD (seeds not used for the committed data): d = 2, N = 500, m1/m2 = 4, alpha = 0.8."""
    mod = _script()
    t0 = time.perf_counter()
    p = dict(mod.PARAMS)
    d, q, alpha = 2, 4.0, 0.8
    row = mod.run_case(d, q, alpha, p, seed0=90_000, n=500, n_runs=36)
    wall = time.perf_counter() - t0
    theory = _maxwell(d, q, alpha)
    assert row["gamma_theory"] == pytest.approx(theory, rel=1e-12)
    sig = row["gamma_err"]
    # Error from 36 independent runs (its own estimate); 3.5 instead of 3 sigma allows for
    # the ~12% uncertainty of an error estimated from 36 runs.  The committed data give
    # 0.0021 x sqrt(64/36) = 0.0027 for this case.
    assert 0 < sig < 0.005
    assert 0.5 < row["gamma_err_blocks"] / sig < 2.0
    fin = _finite_n_bound(500, 0.5, q, 1.0) * theory
    shift = row["gamma_sonine"] - theory
    assert row["gamma"] == pytest.approx(theory, abs=3.5 * sig + 1.5 * abs(shift) + fin)
    assert row["gamma"] == pytest.approx(row["gamma_sonine"], abs=3.5 * math.hypot(
        sig, row["gamma_sonine_err"]) + fin + 0.25 * abs(shift))
    # Same physics as the committed case (other seeds): the cumulants agree within 4 sigma.
    ref = next(r for r in _rows() if (r["d"], r["mass_ratio"], r["alpha"], r["n"])
               == (d, q, alpha, 500))
    for k in ("a2_1", "a2_2"):
        assert row[k] == pytest.approx(ref[k], abs=4 * math.hypot(row[k + "_err"],
                                                                  ref[k + "_err"]))
    assert row["flow_max"] < 10 and row["density_ratio_mean"] < 1.1
    assert np.isfinite(row["a2_1"]) and np.isfinite(row["a2_2"])
    assert wall < 60  # budget: < 30 s on the reference machine


def test_cumulant_theory_against_md_3d():
    # The linear-cumulant HCS (chapman.mixture.cumulants) predicts gamma with the species'
    # c_i from the moment equations instead of the MD's. Tolerance: 3 sigma of the MD plus
    # 0.3 % for the terms both truncations drop (c_i c_j, a3): the residual the helper found
    # when the MD-measured cumulants were inserted (module docstring) is at most 0.26 % in 3D.
    from chapman.mixture.cumulants import cumulant_hcs

    for row in _rows():
        if row["d"] != 3:
            continue
        mix = BinaryMixture(3, row["m1"], row["m2"], 1.0, 1.0, row["x1"],
                            row["alpha"], row["alpha"], row["alpha"])
        theory = cumulant_hcs(mix).gamma
        md, err = row["gamma"], row["gamma_err"]
        assert abs(theory - md) < 3 * err + 3e-3 * md, (row, theory)
        # and it is closer to the MD than the Maxwellian-order theory
        assert abs(theory - md) < abs(temperature_ratio(mix).gamma - md)
