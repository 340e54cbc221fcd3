"""Generation, registry, atomicity, determinism and CLI errors, on the hand-typed provider.

These tests do not need the engine: the provider is ``tests.providers``'s
first-Sonine closed forms (they test the generator, not the physics).
"""

from __future__ import annotations

import ast
import importlib
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from chapman.cli.codegen import check_command, generate_command
from chapman.codegen import (
    check,
    default_enskog_specs,
    default_mixture_specs,
    default_specs,
    generate,
    load_config,
)
from chapman.codegen.emitter import default_spec_labels
from chapman.spec import MonoSpec
from tests.providers import first_sonine_expressions

REPO = Path(__file__).resolve().parents[1]
PROVIDER = "tests.providers:first_sonine_expressions"


def _env(**extra: str) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")])
    env.update(extra)
    return env


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The default set generated from the reference provider, as package ``refcoeffs``."""
    root = tmp_path_factory.mktemp("pkgroot")
    out = root / "refcoeffs"
    report = generate(None, out, first_sonine_expressions)
    assert sorted(report.files_written) == sorted(
        [f"{name}.py" for name in default_spec_labels()]
        + [f"{spec.label()}.py" for spec in default_mixture_specs()]
        + [f"{spec.label()}.py" for spec in default_enskog_specs()]
        + ["__init__.py", "_arith.py", "_mixture.py", "_registry.py"]
    )
    return out


def test_default_set_files_and_headers(generated: Path) -> None:
    names = sorted(p.name for p in generated.glob("*.py"))
    # mono: d 2,3 x weight maxwell,hcs x N 1..4; mixture: d 2,3 x N 1..3; enskog: d 2,3 x
    # N 1..4; registry, init, and the two runtimes _arith, _mixture
    assert len(names) == 16 + 6 + 8 + 4
    text = (generated / "mono_d3_o2_maxwell.py").read_text()
    header = ast.get_docstring(ast.parse(text))
    spec = MonoSpec(3, 2, "maxwell")
    assert "Generator: chapman " in header and "SymPy: " in header
    assert f"Key: {spec.key()}" in header
    assert "chapman generate --family mono --dim 3 --order 2 --weight maxwell --out DIR" in header
    assert "Default set: `chapman generate` (no arguments)" in header
    for key, value in spec.as_dict().items():
        assert f'"{key}": {json.dumps(value)}' in header
    tree = ast.parse(text)
    imports = {alias.name for node in ast.walk(tree) if isinstance(node, ast.Import)
               for alias in node.names}
    assert imports == {"numba", "numpy"}  # no SymPy (nor chapman) at run time
    from_imports = {(node.level, node.module) for node in ast.walk(tree)
                    if isinstance(node, ast.ImportFrom)}
    assert from_imports <= {(1, "_arith")}  # only the generated runtime beside the module
    functions = {node.name for node in tree.body if isinstance(node, ast.FunctionDef)}
    assert set(first_sonine_expressions(spec)) <= functions
    assert "all_coefficients" in functions


def test_generated_code_is_ruff_clean(generated: Path) -> None:
    result = subprocess.run(
        ["ruff", "check", "--no-cache", "--config", str(REPO / "pyproject.toml"), str(generated)],
        capture_output=True, text=True, check=False,
    )
    assert result.returncode == 0, result.stdout


def test_registry_api(generated: Path) -> None:
    sys.path.insert(0, str(generated.parent))
    try:
        package = importlib.import_module("refcoeffs")
        kinds = [spec["kind"] for spec in package.available()]
        assert kinds.count("mono") == 16 and kinds.count("mixture") == 6
        assert list(package.REGISTRY) == sorted(package.REGISTRY)
        coeffs = package.mono(d=3, order=1, weight="maxwell")
        alpha = np.array([0.3, 0.8, 1.0])
        values = coeffs.all(alpha)
        assert set(values) == set(coeffs.names)
        # float and array calls run the same kernel: bitwise equal
        for name in coeffs.names:
            array = getattr(coeffs, name)(alpha)
            assert [getattr(coeffs, name)(float(a)) for a in alpha] == list(array)
            assert np.array_equal(values[name], array)
        assert coeffs.cooling_rate(1.0) == 0.0  # exact zero of (1 - alpha^2) at alpha = 1
        assert coeffs.all([0.5])["shear_viscosity"].shape == (1,)
        with pytest.raises(package.NotGeneratedError, match="chapman generate --family mono "
                           "--dim 3 --order 9 --weight maxwell") as info:
            package.mono(d=3, order=9)
        assert isinstance(info.value, LookupError)
        with pytest.raises(LookupError, match="available: .*mix_d2_o1_maxwell, .*mono_d2_o1_hcs"):
            package.mono(d=2, order=1, weight="nope")
    finally:
        sys.path.remove(str(generated.parent))


def test_regeneration_leaves_identical_files_untouched(generated: Path) -> None:
    before = {p.name: p.stat().st_mtime_ns for p in generated.glob("*.py")}
    report = generate(None, generated, first_sonine_expressions)
    assert report.files_written == []
    assert {p.name: p.stat().st_mtime_ns for p in generated.glob("*.py")} == before


def test_check_reports_stale_missing_and_extra(tmp_path: Path) -> None:
    specs = [MonoSpec(2, 1), MonoSpec(3, 1)]
    generate(specs, tmp_path, first_sonine_expressions)
    assert check(specs, tmp_path, first_sonine_expressions).ok
    (tmp_path / "mono_d2_o1_maxwell.py").write_text("# edited\n")
    (tmp_path / "mono_d3_o1_maxwell.py").unlink()
    (tmp_path / "mono_d3_o7_hcs.py").write_text("# stray\n")
    report = check(specs, tmp_path, first_sonine_expressions)
    assert report.stale == ["mono_d2_o1_maxwell.py"]
    assert report.missing == ["mono_d3_o1_maxwell.py"]
    assert report.extra == ["mono_d3_o7_hcs.py"]
    result = CliRunner().invoke(check_command, [
        "--dim", "2", "--dim", "3", "--order", "1", "--out", str(tmp_path),
        "--provider", PROVIDER, "--no-progress",
    ])
    assert result.exit_code == 3  # a computation on valid input that fails (chapman.cli.common)
    for line in ("stale: mono_d2_o1_maxwell.py", "missing: mono_d3_o1_maxwell.py",
                 "extra: mono_d3_o7_hcs.py"):
        assert line in result.output


def test_interrupted_generation_leaves_no_partial_file(tmp_path: Path) -> None:
    specs = default_specs()[:5]
    third = specs[2]
    old = "# previous version of the third module\n"
    (tmp_path / f"{third.label()}.py").write_text(old)
    calls = []

    def failing(spec: MonoSpec) -> dict:
        calls.append(spec)
        if len(calls) == 3:
            raise RuntimeError("engine died")
        return first_sonine_expressions(spec)

    with pytest.raises(RuntimeError, match="engine died"):
        generate(specs, tmp_path, failing)
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temp files
    assert (tmp_path / f"{third.label()}.py").read_text() == old  # untouched
    for spec in specs[:2]:  # complete, valid modules
        ast.parse((tmp_path / f"{spec.label()}.py").read_text())
    for spec in specs[3:]:
        assert not (tmp_path / f"{spec.label()}.py").exists()
    registry = (tmp_path / "_registry.py").read_text()
    assert specs[0].label() in registry and specs[1].label() in registry
    assert third.label() not in registry  # the old file has no SPEC: not listed


def test_failed_write_keeps_old_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    spec = MonoSpec(2, 1)
    generate([spec], tmp_path, first_sonine_expressions)
    target = tmp_path / f"{spec.label()}.py"
    before = target.read_bytes()
    import chapman.atomic

    def broken_replace(src: str, dst: str) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(chapman.atomic.os, "replace", broken_replace)
    with pytest.raises(OSError):
        generate([spec], tmp_path, lambda s: {"cooling_rate": first_sonine_expressions(s)[
            "cooling_rate"]})
    assert target.read_bytes() == before
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


@pytest.mark.parametrize(
    ("provider", "options", "count"),
    [
        # the reference provider on 4 specs, and the real engine on 2 (when it exists)
        (PROVIDER, ["--dim", "2", "--dim", "3", "--order", "1", "--weight", "maxwell",
                    "--weight", "hcs"], 4),
        ("chapman.api:mono_expressions", ["--dim", "3", "--order", "1", "--order", "2",
                                          "--weight", "hcs"], 2),
        # binary mixtures (tables from chapman.mixture via chapman.codegen.mixture_tables)
        (PROVIDER, ["--family", "mixture", "--dim", "2", "--order", "1", "--order", "2"], 2),
    ],
)
def test_generation_is_byte_identical_across_hash_seeds(
    tmp_path: Path, provider: str, options: list[str], count: int
) -> None:
    """Two subprocesses, two PYTHONHASHSEED values: same bytes; --json is one object."""
    if provider.startswith("chapman.api"):
        pytest.importorskip("chapman.api")
    outputs = []
    for seed in ("1", "987654"):
        out = tmp_path / f"seed{seed}"
        result = subprocess.run(
            [sys.executable, "-m", "chapman.codegen", "generate", *options,
             "--out", str(out), "--provider", provider, "--json", "--no-progress"],
            capture_output=True, text=True, env=_env(PYTHONHASHSEED=seed), check=False,
        )
        assert result.returncode == 0, result.stderr
        report = json.loads(result.stdout)  # exactly one JSON document
        assert set(report) == {"out_dir", "seconds", "files_written", "files_unchanged",
                               "alpha", "versions", "modules", "tail_written"}
        assert report["tail_written"] == []  # a spec selection leaves the tail modules out
        assert len(report["modules"]) == count
        outputs.append({p.name: p.read_bytes() for p in out.glob("*.py")})
    assert outputs[0] == outputs[1]
    assert len(outputs[0]) == count + 4  # modules, __init__, _registry, _arith, _mixture


def test_config_file_generation(tmp_path: Path) -> None:
    config = tmp_path / "extra.toml"
    config.write_text('[[mono]]\nd = 3\norder = [1, 2]\nweight = ["maxwell", "hcs"]\n')
    specs = load_config(config)
    assert [s.label() for s in specs] == ["mono_d3_o1_maxwell", "mono_d3_o1_hcs",
                                          "mono_d3_o2_maxwell", "mono_d3_o2_hcs"]
    out = tmp_path / "out"
    result = CliRunner().invoke(generate_command, [
        "--config", str(config), "--out", str(out), "--provider", PROVIDER, "--no-progress",
    ])
    assert result.exit_code == 0, result.output
    assert "mono_d3_o2_hcs" in result.output and "zeta*(0.8)" in result.output
    assert len(list(out.glob("mono_*.py"))) == 4


BAD_TOML = {
    "malformed": ("[[mono]\nd = 3\n", "malformed TOML"),
    "unknown key": ("[[mono]]\nd = 3\norder = 1\ncolour = 'red'\n", "unknown key 'colour'"),
    "unknown family": ("[[poly]]\nd = 3\norder = 1\n", "unknown key 'poly'"),
    "order 0": ("[[mono]]\nd = 3\norder = 0\n", "order must be an integer >= 1"),
}


@pytest.mark.parametrize("case", sorted(BAD_TOML))
def test_bad_config_is_one_error_line(tmp_path: Path, case: str) -> None:
    text, message = BAD_TOML[case]
    config = tmp_path / "bad.toml"
    config.write_text(text)
    result = CliRunner().invoke(generate_command, ["--config", str(config), "--out",
                                                   str(tmp_path / "o"), "--provider", PROVIDER])
    assert result.exit_code == 2  # bad input, as in every command (chapman.cli.common)
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: --config: ") and message in lines[0]
    assert "Traceback" not in result.output
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        load_config(config)  # the Python API raises ValueError with the same message


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--family", "poly", "--dim", "3", "--order", "1"],
         "--family: must be one of mono, mixture, enskog, got 'poly'"),
        (["--dim", "3", "--order", "1", "--weight", "heavy"], "weight must be one of"),
        (["--dim", "3", "--order", "0"], "--order: must be in 1..8"),
        (["--dim", "3", "--order", "9"], "--order: must be in 1..8"),
        (["--dim", "4", "--order", "1"], "--d: must be 2"),
        (["--order", "1"], "--dim and --order are required"),
        (["--dim", "3", "--order", "1", "--hcs-truncation", "cubic"],
         "--hcs-truncation: hcs_truncation must be one of"),
        (["--family", "mixture", "--dim", "3", "--order", "1", "--chi", "henderson"],
         "--chi: not an option of family 'mixture'"),
        (["--dim", "3", "--order", "1", "--provider", "no_such_module:f"],
         "--provider: cannot import"),
    ],
)
@pytest.mark.parametrize("command", [generate_command, check_command])
def test_bad_options_are_one_error_line(tmp_path: Path, args: list[str], message: str,
                                        command) -> None:
    # the provider given last wins over the default one
    result = CliRunner().invoke(command, ["--provider", PROVIDER, *args, "--out",
                                          str(tmp_path)])
    assert result.exit_code == 2  # bad input, as in every command (chapman.cli.common)
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], lines


def test_unwritable_output_is_one_error_line(tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    for out in (blocker, blocker / "sub"):
        result = CliRunner().invoke(generate_command, ["--dim", "3", "--order", "1", "--out",
                                                       str(out), "--provider", PROVIDER])
        assert result.exit_code == 2
        lines = result.output.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: --out: "), lines
        assert str(blocker) in lines[0], lines
        with pytest.raises(ValueError, match="output"):
            generate([MonoSpec(3, 1)], out, first_sonine_expressions)


def test_bad_provider_expression_is_rejected(tmp_path: Path) -> None:
    import sympy

    def floats(spec: MonoSpec) -> dict:
        return {"cooling_rate": sympy.Float(0.5) * sympy.Symbol("alpha")}

    with pytest.raises(ValueError, match="floating-point"):
        generate([MonoSpec(3, 1)], tmp_path, floats)
    assert not list(tmp_path.glob("mono_*.py"))


def test_extra_and_constant_coefficients(tmp_path: Path) -> None:
    """Keys are generic (e.g. hcs_a3), and a constant or zero coefficient is fine too."""
    import sympy

    from chapman.codegen.generate import run_pure_python
    from tests.providers import ALPHA

    def provider(spec: MonoSpec) -> dict:
        return {
            "hcs_a2": sympy.Integer(0),
            "hcs_a3": (1 - ALPHA) ** 2 / (7 + ALPHA),
            "cooling_rate": sympy.Rational(3, 4),
        }

    spec = MonoSpec(3, 2, "hcs", hcs_cumulants=2)
    report = generate([spec], tmp_path, provider)
    assert report.modules[0].module == "mono_d3_o2_hcs_k2"
    text = (tmp_path / "mono_d3_o2_hcs_k2.py").read_text()
    result = subprocess.run(
        ["ruff", "check", "--no-cache", "--config", str(REPO / "pyproject.toml"), str(tmp_path)],
        capture_output=True, text=True, check=False,
    )
    assert result.returncode == 0, result.stdout
    namespace = run_pure_python(text, "k2")
    assert namespace["COEFFICIENTS"] == ("cooling_rate", "hcs_a2", "hcs_a3")
    assert namespace["hcs_a2"](0.5) == 0.0 and namespace["cooling_rate"](0.1) == 0.75
    assert namespace["hcs_a3"](1.0) == 0.0
    assert namespace["hcs_a3"](0.5) == pytest.approx(0.25 / 7.5, rel=1e-15)  # a few ulps
    assert namespace["all_coefficients"](0.5) == (0.75, 0.0, namespace["hcs_a3"](0.5))


def test_long_regenerate_command_is_wrapped() -> None:
    from chapman.codegen.emitter import _command_lines, regenerate_command

    spec = MonoSpec(3, 12, "maxwell", hcs_cumulants=12, hcs_truncation="quadratic")
    lines = _command_lines(regenerate_command(spec))
    assert len(lines) == 2 and lines[0].endswith(" \\")
    assert all(len(line) <= 99 for line in lines)
    # joined as the shell (and Python's string continuation) would join them:
    assert " ".join(part.strip(" \\") for part in lines) == regenerate_command(spec)
