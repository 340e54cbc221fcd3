"""Generated Enskog code (coeffs_generated/enskog_*.py): accurate, fresh, deterministic, and
the registry's ``enskog(...)`` API.

The freshness of the committed files is tested with the whole default set by
tests/test_codegen_committed.py (`chapman check`).
"""

from __future__ import annotations

import importlib
import os
import subprocess
import sys
import warnings
from pathlib import Path

import mpmath
import numpy as np
import pytest
from click.testing import CliRunner

import coeffs_generated
from chapman.cli.codegen import check_command, generate_command
from chapman.codegen import default_enskog_specs, package_out_dir
from chapman.codegen.config import parse_config, specs_from_options
from chapman.codegen.enskog_accuracy import enskog_errors, enskog_points
from chapman.codegen.enskog_emitter import forms_from_engine, forms_from_sympy
from chapman.codegen.enskog_emitter import render_enskog_module as render
from chapman.codegen.generate import enskog_chi_power, enskog_provider, run_pure_python
from chapman.enskog import chi as eos
from chapman.enskog.api import enskog_coefficients, enskog_expressions
from chapman.names import ENSKOG_COEFFICIENTS, MONO_COEFFICIENTS
from chapman.spec import EnskogSpec

REPO = Path(__file__).resolve().parents[1]
#: The accuracy requirement (issue 13): 1e-13 against a 30-digit evaluation of the exact
#: forms, relative where the terms do not cancel, of the size of the terms everywhere.
REQUIRED = 1.0e-13


@pytest.fixture(scope="module")
def polys() -> dict[str, dict]:
    """The engine's exact forms of the default Enskog set (derived once; ~3 s)."""
    return {spec.label(): enskog_provider(spec) for spec in default_enskog_specs()}


def _plain(name: str) -> dict:
    text = (package_out_dir() / f"{name}.py").read_text(encoding="utf-8")
    return run_pure_python(text, name)


def test_default_set_is_committed() -> None:
    labels = [spec.label() for spec in default_enskog_specs()]
    assert labels == [f"enskog_d{d}_o{n}_maxwell" for d in (2, 3) for n in (1, 2, 3, 4)]
    specs = [s for s in coeffs_generated.available() if s["kind"] == "enskog"]
    assert [(s["d"], s["order"], s["chi"]) for s in specs] == [
        (d, n, "henderson" if d == 2 else "carnahan-starling") for d in (2, 3) for n in (1, 2, 3, 4)
    ]


def test_accuracy_of_every_committed_module(polys: dict) -> None:
    """Seeded random (alpha, phi) plus the corners, all 8 modules, as plain Python (the same
    IEEE operations as the compiled code; the next test checks bitwise agreement)."""
    worst_relative, worst_scaled = (0.0, ""), (0.0, "")
    for spec in default_enskog_specs():
        name = spec.label()
        module = _plain(name)
        errors = enskog_errors(module["all_coefficients"], module["COEFFICIENTS"],
                               polys[name], spec.chi, enskog_points(spec.d, 60))
        for coefficient, e in errors.items():
            where = f"{name}.{coefficient}"
            assert e.relative <= REQUIRED, f"{where} at {e.relative_at}: {e.relative:.2e}"
            assert e.scaled <= REQUIRED, f"{where} at {e.scaled_at}: {e.scaled:.2e}"
            worst_relative = max(worst_relative, (e.relative, where))
            worst_scaled = max(worst_scaled, (e.scaled, where))
    print(f"worst relative {worst_relative}, worst of the term size {worst_scaled}")


def test_compiled_code_matches_plain_python_bitwise(polys: dict) -> None:
    """numba performs exactly the generated operations; every call shape agrees."""
    name = "enskog_d3_o4_maxwell"
    compiled = importlib.import_module(f"coeffs_generated.{name}")
    plain = _plain(name)
    points = enskog_points(3, 40)
    alphas = np.array([a for a, _ in points])
    phis = np.array([p for _, p in points])
    table = compiled.all_coefficients(alphas, phis)
    assert table.shape == (len(compiled.COEFFICIENTS), alphas.size)
    for k, coefficient in enumerate(compiled.COEFFICIENTS):
        values = getattr(compiled, coefficient)(alphas, phis)
        expected = [plain[coefficient](a, p) for a, p in points]
        assert values.tolist() == expected == table[k].tolist()
        # a float with an array, either way round, and plain floats
        assert getattr(compiled, coefficient)(alphas, 0.3).tolist() == [
            plain[coefficient](a, 0.3) for a in alphas]
        assert getattr(compiled, coefficient)(0.7, phis).tolist() == [
            plain[coefficient](0.7, p) for p in phis]
        assert getattr(compiled, coefficient)(0.7, 0.3) == plain[coefficient](0.7, 0.3)
    grid = compiled.all_coefficients(alphas[:48].reshape(4, 12), phis[:48].reshape(4, 12))
    assert grid.shape == (len(compiled.COEFFICIENTS), 4, 12)
    assert np.array_equal(grid.reshape(len(compiled.COEFFICIENTS), 48), table[:, :48])


def test_the_sympy_route_gives_the_same_module() -> None:
    """enskog_expressions (SymPy) and derive_exact (FLINT) give identical bytes."""
    spec = EnskogSpec(3, 2)
    engine = enskog_provider(spec)
    from_flint = forms_from_engine(engine, {k: enskog_chi_power(k) for k in engine})
    from_sympy = forms_from_sympy(enskog_expressions(3, 2))
    assert from_flint == from_sympy
    assert render(spec, from_flint, "v", "s", True).text == render(spec, from_sympy, "v", "s",
                                                                   True).text


def test_dilute_limit_equals_the_dilute_modules() -> None:
    """phi = 0: chi = 1, g = 0, and the Enskog modules give the dilute modules' values."""
    alphas = np.linspace(0.05, 1.0, 40)
    for d in (2, 3):
        for order in (1, 4):
            dense = coeffs_generated.enskog(d=d, order=order)
            dilute = coeffs_generated.mono(d=d, order=order, weight="maxwell")
            values = dense.all(alphas, 0.0)
            for short, long in MONO_COEFFICIENTS.items():
                assert long == ENSKOG_COEFFICIENTS[short]
                # both are within 1e-13 of the same exact value
                np.testing.assert_allclose(values[long], getattr(dilute, long)(alphas),
                                           rtol=3e-13, atol=1e-300)
            assert np.all(values["pressure"] == 1.0)


def test_agreement_with_the_engine_numeric_path() -> None:
    """Generated code vs chapman.enskog.api.enskog_coefficients (40-digit numeric solve)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # convergence diagnostics of the engine
        for d, order, alpha, phi in ((2, 1, 0.9, 0.1), (3, 4, 0.7, 0.3), (3, 2, 0.5, 0.45),
                                     (2, 3, 0.8, 0.6)):
            reference = enskog_coefficients(d, alpha, phi, order=order)
            values = coeffs_generated.enskog(d=d, order=order).all(alpha, phi)
            for short, long in ENSKOG_COEFFICIENTS.items():
                # the engine evaluates the same polynomials at 40 digits
                assert values[long] == pytest.approx(reference[short], rel=1e-12, abs=1e-14)


@pytest.mark.parametrize("d", [2, 3])
def test_equation_of_state_against_chapman_enskog_chi(d: int) -> None:
    dense = coeffs_generated.enskog(d=d, order=1)
    chi_function, g_function = eos.EQUATIONS_OF_STATE[eos.default_name(d)]
    assert dense.equation_of_state == eos.default_name(d)
    assert dense.phi_max == eos.RANDOM_CLOSE_PACKING[d]
    assert dense.freezing == eos.FREEZING[d]
    phis = np.linspace(0.0, 0.999 * dense.phi_max, 101)
    chis, gs = dense.pair_correlation(phis), dense.log_derivative(phis)
    with mpmath.workdps(30):
        for phi, chi, g in zip(phis, chis, gs, strict=True):
            x = mpmath.mpf(phi)
            # a handful of roundings: 1e-15 relative (g = 0 exactly at phi = 0)
            assert abs(chi - chi_function(x)) <= 1e-15 * chi_function(x)
            assert abs(g - g_function(x)) <= 1e-15 * abs(g_function(x))
    assert coeffs_generated.DEFAULT_CHI[d] == eos.default_name(d)


def test_registry_enskog_api() -> None:
    dense = coeffs_generated.enskog(d=3, order=2)
    assert isinstance(dense, coeffs_generated.EnskogCoefficients)
    assert dense is not None and set(dense.names) == set(ENSKOG_COEFFICIENTS.values())
    assert dense.spec == {"kind": "enskog", "d": 3, "order": 2, "weight": "maxwell",
                          "chi": "carnahan-starling", "a2_terms": "linear"}
    assert coeffs_generated.enskog(d=3, order=2, chi="carnahan-starling").key == dense.key
    # p* = 1 + 2 (1 + alpha) phi chi in 3D
    chi = dense.pair_correlation(0.2)
    assert dense.pressure(0.8, 0.2) == pytest.approx(1 + 2 * 1.8 * 0.2 * chi, rel=1e-15)
    # broadcasting in all(); the njit functions for floats and arrays
    grid = dense.all(np.array([0.6, 0.8, 1.0])[:, None], np.array([0.0, 0.1]))
    assert grid["shear_viscosity"].shape == (3, 2)
    assert grid["shear_viscosity"][1, 1] == dense.shear_viscosity(0.8, 0.1)
    # an explicit chi: the equation of state's value and g give the same numbers
    g = dense.log_derivative(0.3)
    given = dense.all(0.8, 0.3, chi=dense.pair_correlation(0.3), log_derivative=g)
    assert given == dense.all(0.8, 0.3)
    no_g = dense.all(0.8, 0.3, chi=2.0)
    assert np.isnan(no_g["heat_flux_density_coefficient"])
    assert no_g["shear_viscosity"] == dense.all(0.8, 0.3, chi=2.0, log_derivative=0.1)[
        "shear_viscosity"]
    given_arrays = dense.all(np.full(3, 0.8), 0.3, chi=np.array([1.5, 2.0, 2.5]),
                             log_derivative=0.4)
    assert given_arrays["pressure"].tolist() == [
        dense.all(0.8, 0.3, chi=c, log_derivative=0.4)["pressure"] for c in (1.5, 2.0, 2.5)]


def test_registry_enskog_errors() -> None:
    dense = coeffs_generated.enskog(d=2, order=1)
    with pytest.raises(ValueError, match=r"phi \(packing fraction\) must be in \[0, 0.82\)"):
        dense.shear_viscosity(0.8, 0.82)
    with pytest.raises(ValueError, match=r"phi \(packing fraction\)"):
        dense.shear_viscosity(np.array([0.8]), np.array([-0.1]))
    with pytest.raises(ValueError, match=r"alpha must be in \(0, 1\]"):
        dense.all(1.2, 0.1)
    with pytest.raises(ValueError, match="same shape"):
        dense.shear_viscosity(np.ones(3), np.ones(4) * 0.1)
    with pytest.raises(ValueError, match="chi"):
        dense.all(0.8, 0.1, chi=-1.0)
    with pytest.raises(ValueError, match="log_derivative"):
        dense.all(0.8, 0.1, log_derivative=0.3)
    with pytest.warns(coeffs_generated.DensityWarning, match="freezing"):
        dense.all(0.8, 0.75)
    with pytest.raises(coeffs_generated.NotGeneratedError) as info:
        coeffs_generated.enskog(d=3, order=9)
    assert ("chapman generate --family enskog --dim 3 --order 9 --weight maxwell "
            "--chi carnahan-starling --out ") in str(info.value)


def test_spec_config_and_cli(tmp_path: Path) -> None:
    assert EnskogSpec(2, 1, chi="carnahan-starling").label() == (
        "enskog_d2_o1_maxwell_carnahan_starling")
    with pytest.raises(ValueError, match="chi must be one of"):
        EnskogSpec(3, 1, chi="percus-yevick")
    assert specs_from_options("enskog", d=[2, 3], order=1) == [EnskogSpec(2, 1), EnskogSpec(3, 1)]
    assert parse_config({"enskog": [{"d": 3, "order": 2, "chi": "default"}]}) == [
        EnskogSpec(3, 2)]
    with pytest.raises(ValueError, match="unknown key 'hcs_cumulants'"):
        parse_config({"enskog": [{"d": 3, "order": 2, "hcs_cumulants": 1}]})
    out = tmp_path / "out"
    options = ["--family", "enskog", "--dim", "2", "--order", "1", "--out", str(out),
               "--no-progress"]
    result = CliRunner().invoke(generate_command, options)
    assert result.exit_code == 0, result.output
    assert "enskog_d2_o1_maxwell" in result.output
    assert (out / "enskog_d2_o1_maxwell.py").read_bytes() == (
        package_out_dir() / "enskog_d2_o1_maxwell.py").read_bytes()
    assert CliRunner().invoke(check_command, options).exit_code == 0
    bad = CliRunner().invoke(generate_command, [*options[:-3], "--chi", "nope", "--out",
                                                str(out)])
    assert bad.exit_code == 2 and "chi must be one of" in bad.output


def test_generation_is_byte_identical_across_hash_seeds(tmp_path: Path) -> None:
    outputs = []
    for seed in ("3", "424242"):
        out = tmp_path / f"seed{seed}"
        env = dict(os.environ, PYTHONHASHSEED=seed,
                   PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
        result = subprocess.run(
            [sys.executable, "-m", "chapman.codegen", "generate", "--family", "enskog",
             "--dim", "2", "--order", "2", "--out", str(out), "--no-progress"],
            capture_output=True, text=True, env=env, check=False)
        assert result.returncode == 0, result.stderr
        outputs.append({p.name: p.read_bytes() for p in out.glob("*.py")})
    assert outputs[0] == outputs[1]
    assert "enskog_d2_o2_maxwell.py" in outputs[0]


def test_totals_are_summed_from_their_parts_only_when_exact() -> None:
    """eta, kappa, mu are kinetic + collisional exactly; a wrong identity is not used."""
    from chapman.codegen.enskog_emitter import part_sums

    engine = enskog_provider(EnskogSpec(3, 1))
    forms = forms_from_engine(engine, {k: enskog_chi_power(k) for k in engine})
    totals = ("heat_flux_density_coefficient", "shear_viscosity", "thermal_conductivity")
    assert part_sums(forms) == {t: (f"{t}_kinetic", f"{t}_collisional") for t in totals}
    broken = dict(forms)
    broken["shear_viscosity"] = forms["shear_viscosity_kinetic"]
    assert "shear_viscosity" not in part_sums(broken)
    module = importlib.import_module("coeffs_generated.enskog_d3_o1_maxwell")
    assert set(module.SUMS) == set(totals)
