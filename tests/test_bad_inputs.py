"""The bad-input battery: every command, fed inputs a new user gets wrong, answers with one
line ``error: ...`` naming the parameter, a non-zero exit status, within seconds, and never a
traceback (issue 17, must show).

The cases run in-process through ``chapman.cli.main`` (the real error handler, not click's
standalone mode) for speed; a few run as subprocesses to prove the real exit status.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from chapman.cli import main

ROOT = Path(__file__).resolve().parents[1]

#: Wall-clock budget of one bad input (issue 17: "within 5 s"); measured in-process, after
#: the command's modules are imported once (the first case of a command pays the import).
BUDGET_S = 5.0

M = ["coeffs", "mono", "--d", "3"]
MIX = ["coeffs", "mixture", "--d", "3", "--m1", "1", "--m2", "2", "--s1", "1", "--s2", "1",
       "--x1", "0.5", "--a11", "0.9", "--a22", "0.9", "--a12", "0.9"]
HCSMIX = ["coeffs", "mixture-hcs", *MIX[2:]]
TR = ["coeffs", "tracer", "--d", "3", "--m1", "1", "--m2", "2", "--s1", "1", "--s2", "1",
      "--a12", "0.9", "--a22", "0.9"]
HCS = ["md", "hcs", "--d", "2", "--n-particles", "100", "--coll-per-particle", "10"]

#: (case id, argv, the words the error line must contain: the parameter it names).
#: Overlapping starts: the scenes placing particles on a lattice in a bounded box
#: (compartments, two walls, vibrated bed, binary column) refuse too many particles; the open
#: column stacks its layers upwards without bound, so no input makes them overlap.
#: ``{tmp}`` is a folder holding ``exists.h5`` (an existing output) and ``corrupt.h5``
#: (garbage bytes: a corrupt checkpoint / MD file); ``{tmp}/missing/`` does not exist.
CASES = [
    # coeffs mono
    ("mono-d4", ["coeffs", "mono", "--d", "4", "--alpha", "0.9"], "--d"),
    ("mono-alpha0", [*M, "--alpha", "0"], "alpha"),
    ("mono-alpha-neg", [*M, "--alpha", "-0.5"], "alpha"),
    ("mono-alpha-big", [*M, "--alpha", "1.5"], "alpha"),
    ("mono-alpha-nan", [*M, "--alpha", "nan"], "alpha"),
    ("mono-order0", [*M, "--alpha", "0.9", "--order", "0"], "order"),
    ("mono-order-huge", [*M, "--alpha", "0.9", "--order", "1000"], "order"),
    ("mono-cumulants-huge", [*M, "--alpha", "0.9", "--hcs-cumulants", "1000"], "cumulants"),
    ("mono-rtol0", [*M, "--alpha", "0.9", "--rtol", "0"], "rtol"),
    ("mono-rtol-neg", [*M, "--alpha", "0.9", "--rtol", "-1"], "rtol"),
    ("mono-phi-big", [*M, "--alpha", "0.9", "--packing", "0.9"], "phi"),
    ("mono-phi-neg", [*M, "--alpha", "0.9", "--packing", "-0.1"], "phi"),
    ("mono-plot-missing", [*M, "--alpha", "0.9", "--plot", "{tmp}/missing/a.png"], "--plot"),
    ("mono-plot-exists", [*M, "--alpha", "0.9", "--plot", "{tmp}/exists.h5"], "--force"),
    # coeffs mixture / mixture-hcs / tracer
    ("mix-m1-zero", [*MIX, "--m1", "0"], "m1"),
    ("mix-m2-neg", [*MIX, "--m2", "-1"], "m2"),
    ("mix-s1-zero", [*MIX, "--s1", "0"], "s1"),
    ("mix-x1-big", [*MIX, "--x1", "1.5"], "x1"),
    ("mix-a12-big", [*MIX, "--a12", "1.2"], "a12"),
    ("mix-order0", [*MIX, "--order", "0"], "order"),
    ("mix-order-huge", [*MIX, "--order", "1000"], "order"),
    ("mix-rtol-neg", [*MIX, "--rtol", "-1"], "rtol"),
    ("mix-density-neg", [*MIX, "--density", "-1"], "density"),
    ("mix-T-zero", [*MIX, "--T", "0"], "T"),
    ("mix-phi-big", [*MIX, "--packing", "0.8"], "phi"),
    ("mix-mass-ratio-huge", [*MIX, "--m2", "1e12"], "temperature ratio"),
    ("mixhcs-m1-zero", [*HCSMIX, "--m1", "0"], "m1"),
    ("mixhcs-cumulant0", [*HCSMIX, "--cumulants", "--highest-cumulant", "0"], "cumulant"),
    ("mixhcs-cumulant-huge", [*HCSMIX, "--cumulants", "--highest-cumulant", "1000"],
     "cumulant"),
    ("tracer-m1-zero", [*TR, "--m1", "0"], "m1"),
    ("tracer-order-huge", [*TR, "--order", "1000"], "order"),
    # derive, generate, check
    ("derive-d4", ["derive", "mono", "--quantity", "eta", "--d", "4"], "--d"),
    ("derive-order0", ["derive", "mono", "--quantity", "eta", "--d", "3", "--order", "0"],
     "order"),
    ("derive-order-huge", ["derive", "mono", "--quantity", "eta", "--d", "3", "--order",
                           "1000"], "order"),
    ("derive-quantity", ["derive", "mono", "--quantity", "bogus", "--d", "3"], "quantity"),
    ("generate-d4", ["generate", "--d", "4", "--order", "1", "--out", "{tmp}"], "--d"),
    ("generate-order0", ["generate", "--d", "3", "--order", "0", "--out", "{tmp}"],
     "--order"),
    ("generate-order-huge", ["generate", "--d", "3", "--order", "1000", "--out", "{tmp}"],
     "--order"),
    ("generate-family", ["generate", "--family", "bogus", "--d", "3", "--order", "1", "--out",
                         "{tmp}"], "--family"),
    ("generate-option-of-other-family", ["generate", "--family", "mixture", "--d", "3",
                                         "--order", "1", "--chi", "henderson", "--out",
                                         "{tmp}"], "--chi"),
    ("generate-truncation", ["generate", "--d", "3", "--order", "1", "--hcs-truncation",
                             "cubic", "--out", "{tmp}"], "--hcs-truncation"),
    ("generate-provider", ["generate", "--d", "3", "--order", "1", "--provider", "nomod:f",
                           "--out", "{tmp}"], "--provider"),
    ("generate-out-missing", ["generate", "--d", "3", "--order", "1", "--out",
                              "{tmp}/missing/deeper"], "--out"),
    ("generate-config-corrupt", ["generate", "--config", "{tmp}/corrupt.h5"], "config"),
    ("check-d4", ["check", "--d", "4", "--order", "1", "--out", "{tmp}"], "--d"),
    ("check-order-huge", ["check", "--d", "3", "--order", "1000", "--out", "{tmp}"],
     "--order"),
    ("check-family", ["check", "--family", "poly", "--d", "3", "--order", "1"], "--family"),
    # md hcs
    ("hcs-d4", ["md", "hcs", "--d", "4"], "d"),
    ("hcs-alpha0", [*HCS, "--alpha", "0"], "alpha"),
    ("hcs-alpha-big", [*HCS, "--alpha", "1.5"], "alpha"),
    ("hcs-n0", [*HCS, "--n-particles", "0"], "n-particles"),
    ("hcs-n2", [*HCS, "--n-particles", "2"], "n-particles"),
    ("hcs-alpha-0.05", ["md", "hcs", "--d", "2", "--n-particles", "200", "--alpha", "0.05"],
     "alpha"),
    ("hcs-phi-big-3d", [*HCS, "--d", "3", "--phi", "0.8"], "phi"),
    ("hcs-phi-big-2d", [*HCS, "--phi", "0.95"], "phi"),
    ("hcs-phi-neg", [*HCS, "--phi", "-0.1"], "phi"),
    ("hcs-seed-neg", [*HCS, "--seed", "-1"], "--seed"),
    ("hcs-collisions0", [*HCS, "--coll-per-particle", "0"], "coll"),
    ("hcs-transient-neg", [*HCS, "--transient", "-1"], "transient"),
    ("hcs-tc-neg", [*HCS, "--tc", "-1"], "tc"),
    ("hcs-out-missing", [*HCS, "--out", "{tmp}/missing/r.h5"], "--out"),
    ("hcs-out-exists", [*HCS, "--out", "{tmp}/exists.h5"], "--force"),
    ("hcs-checkpoint-corrupt", [*HCS, "--checkpoint", "{tmp}/corrupt.h5"], "checkpoint"),
    ("hcs-checkpoint-missing", [*HCS, "--checkpoint", "{tmp}/missing/c.h5"], "checkpoint"),
    # a run too short for the block analysis (10 collisions per particle, 5 of them the
    # transient: 10 samples, 21 needed) names the option to raise
    ("hcs-too-short", HCS, "--coll-per-particle"),
    # md transport
    ("transport-alpha0", ["md", "transport", "--alpha", "0"], "alpha"),
    ("transport-n0", ["md", "transport", "--alpha", "0.9", "--n-particles", "0"],
     "n-particles"),
    ("transport-runs0", ["md", "transport", "--alpha", "0.9", "--runs", "0"], "runs"),
    ("transport-srun0", ["md", "transport", "--alpha", "0.9", "--s-run", "0"], "s-run"),
    ("transport-seed-neg", ["md", "transport", "--alpha", "0.9", "--seed", "-1"], "--seed"),
    # md column
    ("column-alpha0", ["md", "column", "--alpha", "0"], "alpha"),
    ("column-dz0", ["md", "column", "--dz", "0"], "dz"),
    ("column-dz-neg", ["md", "column", "--dz", "-1"], "dz"),
    ("column-nx0", ["md", "column", "--n-x", "0"], "n-x"),
    ("column-width0", ["md", "column", "--width", "0"], "width"),
    ("column-vb0", ["md", "column", "--v-b", "0"], "v-b"),
    ("column-g-neg", ["md", "column", "--g", "-1"], "g"),
    ("column-trun0", ["md", "column", "--t-run", "0"], "t-run"),
    ("column-tequil-neg", ["md", "column", "--t-equil", "-1"], "t-equil"),
    ("column-seed-neg", ["md", "column", "--seed", "-1"], "--seed"),
    ("column-ck-every0", ["md", "column", "--checkpoint", "{tmp}/c.h5",
                          "--checkpoint-every-s", "0"], "checkpoint-every-s"),
    ("column-ck-corrupt", ["md", "column", "--t-equil", "1", "--t-run", "1",
                           "--checkpoint", "{tmp}/corrupt.h5"], "checkpoint"),
    ("column-plot-missing", ["md", "column", "--plot", "{tmp}/missing/c.png"], "--plot"),
    # md compartments
    ("comp-alpha-big", ["md", "compartments", "--alpha", "1.5"], "alpha"),
    ("comp-n0", ["md", "compartments", "--n-particles", "0"], "n-particles"),
    ("comp-half-width0", ["md", "compartments", "--half-width", "0"], "half-width"),
    ("comp-height-neg", ["md", "compartments", "--height", "-1"], "height"),
    ("comp-vb0", ["md", "compartments", "--v-b", "0"], "v-b"),
    ("comp-seed-neg", ["md", "compartments", "--seed", "-1"], "--seed"),
    ("comp-overlap", ["md", "compartments", "--n-particles", "100000", "--half-width", "5",
                      "--height", "5", "--gap", "2"], "particles"),
    ("comp-too-short", ["md", "compartments", "--n-particles", "100", "--t-equil", "0",
                        "--t-run", "0.01"], "t-run"),
    ("comp-out-exists", ["md", "compartments", "--out", "{tmp}/exists.h5"], "--force"),
    # md binary-column
    ("bincol-m1-zero", ["md", "binary-column", "--m1", "0"], "m1"),
    ("bincol-s2-neg", ["md", "binary-column", "--s2", "-1"], "s2"),
    ("bincol-a12-big", ["md", "binary-column", "--a12", "1.5"], "a12"),
    ("bincol-n1-neg", ["md", "binary-column", "--n1", "-1"], "n1"),
    ("bincol-d4", ["md", "binary-column", "--d", "4"], "d"),
    ("bincol-width0", ["md", "binary-column", "--width", "0"], "width"),
    ("bincol-amplitude-neg", ["md", "binary-column", "--amplitude", "-1"], "amplitude"),
    ("bincol-seed-neg", ["md", "binary-column", "--seed", "-1"], "--seed"),
    ("bincol-overlap", ["md", "binary-column", "--n1", "100000", "--n2", "100000",
                        "--width", "3"], "width"),
    # md two-walls
    ("walls-alpha0", ["md", "two-walls", "--alpha", "0"], "alpha"),
    ("walls-n0", ["md", "two-walls", "--n-particles", "0"], "n-particles"),
    ("walls-gap0", ["md", "two-walls", "--gap", "0"], "gap"),
    ("walls-width-neg", ["md", "two-walls", "--width", "-1"], "width"),
    ("walls-vb-neg", ["md", "two-walls", "--v-b", "-1"], "v-b"),
    ("walls-seed-neg", ["md", "two-walls", "--seed", "-1"], "--seed"),
    ("walls-overlap", ["md", "two-walls", "--n-particles", "100000", "--gap", "10",
                       "--width", "10"], "particles"),
    ("walls-ck-corrupt", ["md", "two-walls", "--t-equil", "1", "--t-run", "1",
                          "--checkpoint", "{tmp}/corrupt.h5"], "checkpoint"),
    # md vibrated-bed
    ("vbmd-alpha-big", ["md", "vibrated-bed", "--alpha", "2"], "alpha"),
    ("vbmd-n0", ["md", "vibrated-bed", "--n-particles", "0"], "n-particles"),
    ("vbmd-side0", ["md", "vibrated-bed", "--side", "0"], "side"),
    ("vbmd-frequency0", ["md", "vibrated-bed", "--frequency", "0"], "frequency"),
    ("vbmd-tc-neg", ["md", "vibrated-bed", "--tc", "-1"], "tc"),
    ("vbmd-seed-neg", ["md", "vibrated-bed", "--seed", "-1"], "--seed"),
    ("vbmd-overlap", ["md", "vibrated-bed", "--n-particles", "100000", "--side", "3"],
     "particles"),
    # scene open-column / maxwell-demon
    ("column-scene-d4", ["scene", "open-column", "--d", "4"], "d"),
    ("column-scene-alpha0", ["scene", "open-column", "--alpha", "0"], "alpha"),
    ("column-scene-order0", ["scene", "open-column", "--order", "0"], "order"),
    ("column-scene-order-huge", ["scene", "open-column", "--order", "1000"], "order"),
    ("column-scene-nx0", ["scene", "open-column", "--nx", "0"], "nx"),
    ("column-scene-rtol0", ["scene", "open-column", "--rtol", "0"], "rtol"),
    ("column-scene-points0", ["scene", "open-column", "--points", "0"], "points"),
    ("column-scene-m0", ["scene", "open-column", "--m", "0"], "m"),
    ("column-scene-sigma-neg", ["scene", "open-column", "--sigma", "-1"], "sigma"),
    ("column-scene-csv-missing", ["scene", "open-column", "--csv", "{tmp}/missing/c.csv"],
     "--csv"),
    ("demon-alpha0", ["scene", "maxwell-demon", "--alpha", "0"], "alpha"),
    ("demon-d4", ["scene", "maxwell-demon", "--d", "4"], "d"),
    ("demon-s0", ["scene", "maxwell-demon", "--s", "0"], "s"),
    ("demon-l-neg", ["scene", "maxwell-demon", "--l", "-1"], "l"),
    ("demon-points0", ["scene", "maxwell-demon", "--points", "0"], "points"),
    ("demon-vb0", ["scene", "maxwell-demon", "--v-b", "0"], "v-b"),
    ("demon-n-neg", ["scene", "maxwell-demon", "--n", "-1"], "n"),
    # scene segregation
    ("seg-mass-ratio0", ["scene", "segregation", "--mass-ratio", "0"], "mass-ratio"),
    ("seg-size-ratio-neg", ["scene", "segregation", "--size-ratio", "-1"], "size-ratio"),
    ("seg-eps-neg", ["scene", "segregation", "--eps", "-0.1"], "eps"),
    ("seg-eps-big", ["scene", "segregation", "--eps", "1.5"], "eps"),
    ("seg-x-big", ["scene", "segregation", "--x", "1.5"], "x"),
    ("seg-layers0", ["scene", "segregation", "--layers", "0"], "layers"),
    ("seg-order0", ["scene", "segregation", "--order", "0"], "order"),
    ("seg-order-huge", ["scene", "segregation", "--order", "1000"], "order"),
    ("seg-rtol0", ["scene", "segregation", "--rtol", "0"], "rtol"),
    ("seg-nodes0", ["scene", "segregation", "--nodes", "0"], "nodes"),
    ("seg-d4", ["scene", "segregation", "--d", "4"], "d"),
    # scene vibrated-bed
    ("bed-grains0", ["scene", "vibrated-bed", "--n-grains", "0"], "n-grains"),
    ("bed-dmm0", ["scene", "vibrated-bed", "--d-mm", "0"], "d-mm"),
    ("bed-alpha-big", ["scene", "vibrated-bed", "--alpha", "1.5"], "alpha"),
    ("bed-cells0", ["scene", "vibrated-bed", "--cells", "0"], "cells"),
    ("bed-tol0", ["scene", "vibrated-bed", "--tol", "0"], "tol"),
    ("bed-max-cycles0", ["scene", "vibrated-bed", "--max-cycles", "0"], "max-cycles"),
    ("bed-frequency0", ["scene", "vibrated-bed", "--frequency-hz", "0"], "frequency"),
    ("bed-ck-corrupt", ["scene", "vibrated-bed", "--checkpoint", "{tmp}/corrupt.h5"],
     "checkpoint"),
    ("bed-failure-missing", ["scene", "vibrated-bed", "--failure-path",
                             "{tmp}/missing/f.npz"], "failure-path"),
    # scene wall-excited
    ("walls-scene-alpha", ["scene", "wall-excited", "--alpha", "0.7"], "alpha"),
    ("walls-scene-md-missing", ["scene", "wall-excited", "--md", "{tmp}/missing/r.h5"],
     "md"),
    ("walls-scene-md-corrupt", ["scene", "wall-excited", "--md", "{tmp}/corrupt.h5"], "md"),
    ("walls-scene-blocks0", ["scene", "wall-excited", "--blocks", "0"], "blocks"),
    ("walls-scene-skin-neg", ["scene", "wall-excited", "--wall-skin", "-1"], "wall-skin"),
    # sweep
    ("sweep-no-out", ["sweep", "md", "hcs", "--alpha", "0.9,0.8"], "--out"),
    ("sweep-seeds0", ["sweep", "--seeds", "0", "--out", "{tmp}/s.h5", "md", "hcs"], "seeds"),
    ("sweep-workers0", ["sweep", "--workers", "0", "--out", "{tmp}/s.h5", "md", "hcs"],
     "workers"),
    ("sweep-out-missing", ["sweep", "--out", "{tmp}/missing/s.h5", "md", "hcs"], "--out"),
    ("sweep-out-exists", ["sweep", "--out", "{tmp}/exists.h5", "md", "hcs"], "--force"),
    ("sweep-no-command", ["sweep", "--out", "{tmp}/s.h5"], "command"),
    ("sweep-unknown-command", ["sweep", "--out", "{tmp}/s.h5", "bogus"], "bogus"),
    ("sweep-bad-value", ["sweep", "--out", "{tmp}/s.h5", "md", "hcs", "--n-particles",
                         "100,0"], "n-particles"),
    ("sweep-empty-list", ["sweep", "--out", "{tmp}/s.h5", "md", "hcs", "--alpha", ","],
     "alpha"),
]


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("bad_inputs")
    (tmp / "exists.h5").write_bytes(b"an existing output: must not be overwritten\n")
    (tmp / "corrupt.h5").write_bytes(b"\x00\x01 not an HDF5 file, not TOML = [\n" * 8)
    return tmp


def _run_in_process(argv: list[str], capsys) -> tuple[int, list[str], float]:
    start = time.perf_counter()
    try:
        main(argv)
        code = 0
    except SystemExit as done:
        code = done.code if isinstance(done.code, int) else 1
    seconds = time.perf_counter() - start
    err = capsys.readouterr().err
    return code, [x for x in err.splitlines() if not x.startswith("warning:")], seconds


@pytest.mark.parametrize("case, argv, needle", CASES, ids=[c[0] for c in CASES])
def test_bad_input_is_one_clear_line(case, argv, needle, folder, capsys):
    argv = [a.replace("{tmp}", str(folder)) for a in argv]
    before = sorted(p.name for p in folder.iterdir())
    code, lines, seconds = _run_in_process(argv, capsys)
    assert code != 0, f"{case}: accepted (exit 0)"
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    assert needle.lower() in lines[0].lower().replace("_", "-"), lines[0]
    assert "Traceback" not in lines[0]
    assert seconds < BUDGET_S, f"{case}: {seconds:.1f} s"
    assert (folder / "exists.h5").read_bytes().startswith(b"an existing output")
    assert sorted(p.name for p in folder.iterdir()) == before  # nothing created


def test_an_unwritable_folder_is_one_line(folder, capsys, monkeypatch):
    """Tests run as root here, for whom every folder is writable: the check is exercised by
    making ``os.access`` report the folder read-only."""
    real = os.access
    monkeypatch.setattr(os, "access", lambda p, m: False if Path(p) == folder else real(p, m))
    code, lines, _ = _run_in_process([*HCS, "--out", str(folder / "r.h5")], capsys)
    assert code == 2 and len(lines) == 1 and "not writable" in lines[0] and "--out" in lines[0]


def test_2d_md_at_phi_06_is_accepted(capsys):
    """Hard disks jam near phi = 0.82 (random close packing ~0.82-0.84, e.g. Berryman, PRA 27,
    1053, 1983): phi = 0.6 is a dense liquid, a valid state."""
    code, lines, _ = _run_in_process(["md", "hcs", "--d", "2", "--n-particles", "200",
                                      "--phi", "0.6", "--json"], capsys)
    assert code == 0, lines


@pytest.mark.parametrize("argv, code, needle", [
    (["coeffs", "mono", "--d", "3", "--alpha", "1.5"], 2, "alpha"),
    (["md", "hcs", "--seed", "-1"], 2, "--seed"),
    (["md", "column", "--dz", "0"], 2, "dz"),
    (["check", "--d", "3", "--order", "9"], 2, "--order"),
    (["coeffs", "mixture", "--d", "3", "--m1", "1", "--m2", "1e12", "--s1", "1", "--s2", "1",
      "--x1", "0.5", "--a11", "0.9", "--a22", "0.9", "--a12", "0.9"], 3, "temperature ratio"),
])
def test_real_exit_status(argv, code, needle):
    done = subprocess.run([sys.executable, "-m", "chapman", *argv], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)
    lines = [x for x in done.stderr.splitlines() if not x.startswith("warning:")]
    assert done.returncode == code, done.stderr
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in done.stderr
