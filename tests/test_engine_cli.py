"""The CLI prints exactly one JSON object with the documented keys."""

import json
import subprocess
import sys

import pytest


def _run(*args):
    run = subprocess.run(
        [sys.executable, "-m", "chapman.cli", *args], capture_output=True, text=True, timeout=300
    )
    assert run.returncode == 0, run.stderr
    return run.stdout


def test_coeffs_mono_json(tmp_path):
    plot = tmp_path / "seq.png"
    out = _run(
        "coeffs",
        "mono",
        "--d",
        "3",
        "--alpha",
        "0.8",
        "--order",
        "4",
        "--json",
        "--plot",
        str(plot),
    )
    payload = json.loads(out)  # exactly one object: json.loads rejects trailing data
    for key in ("zeta", "a2", "eta", "kappa", "mu", "D", "converged", "order"):
        assert key in payload
    assert payload["order"] == 4 and isinstance(payload["converged"], bool)
    assert plot.stat().st_size > 1000


def test_derive_mono_prints_the_expression():
    out = _run("derive", "mono", "--quantity", "eta", "--d", "2", "--order", "1")
    import sympy

    from chapman.symbols import ALPHA
    from tests.oracles import first_sonine

    expr = sympy.sympify(out.strip(), locals={"alpha": ALPHA})
    assert sympy.cancel(expr - first_sonine(ALPHA, 2)["eta"]) == 0


@pytest.mark.parametrize("flag", ["--latex", "--json"])
def test_derive_mono_formats(flag):
    out = _run("derive", "mono", "--quantity", "kappa", "--d", "3", flag)
    if flag == "--json":
        assert json.loads(out)["quantity"] == "kappa"
    else:
        assert "\\frac" in out
