"""Convergence and speed of the Sonine engine: the committed tables and charts.

    python benchmarks/engine/convergence.py            # full run (a few minutes)
    python benchmarks/engine/convergence.py --quick    # smoke run

Writes benchmarks/engine/results/: convergence.md (tables: coefficient vs N, time to derive
and to evaluate per N, error against the highest N), convergence.json, sequences_d{2,3}.png,
speed_accuracy.png and convergence_map.png (where each family converges).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import time
import warnings
from pathlib import Path

os.environ.setdefault("CHAPMAN_CACHE", "off")  # time derivations, not cache reads

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from tqdm import tqdm  # noqa: E402

import chapman.mono as mono  # noqa: E402
from chapman.gaussian import parallel_moment, perpendicular_moment  # noqa: E402
from chapman.mono import derive_exact, evaluate  # noqa: E402
from chapman.spec import MonoSpec  # noqa: E402
from chapman.transport import PROBLEMS, SonineSystem  # noqa: E402

OUT = Path(__file__).parent / "results"
ALPHAS = (1.0, 0.9, 0.7, 0.5, 0.3, 0.1)
KEYS = ("eta", "kappa", "mu", "D")


def machine() -> str:
    try:
        cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        model = next(line.split(":", 1)[1].strip() for line in cpu.splitlines()
                     if line.startswith("Model name"))
    except (OSError, StopIteration):
        model = platform.processor()
    return f"{model}, {os.cpu_count()} cores, Python {platform.python_version()}"


def clear_caches() -> None:
    mono._SYSTEMS.clear()
    parallel_moment.cache_clear()
    perpendicular_moment.cache_clear()
    from chapman.collision import monomial_integral

    monomial_integral.cache_clear()


def time_matrices(d: int, order: int) -> float:
    """Exact collision, drift and mass matrices (all alpha) of the four problems at order N."""
    clear_caches()
    start = time.perf_counter()
    for problem in PROBLEMS:
        system = SonineSystem(d, order, "maxwell", problem)
        system.collision_matrix, system.drift_matrix, system.mass_matrix, system.source  # noqa: B018
    return time.perf_counter() - start


def time_symbolic(d: int, order: int) -> float:
    clear_caches()
    start = time.perf_counter()
    derive_exact(MonoSpec(d, order))
    return time.perf_counter() - start


def time_numeric(d: int, order: int, alpha: float) -> float:
    """One evaluation at one alpha with the matrices already derived (the steady-state cost)."""
    evaluate(MonoSpec(d, order), alpha, warn=False)
    start = time.perf_counter()
    evaluate(MonoSpec(d, order), alpha, warn=False)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    n_max = 6 if args.quick else 12
    OUT.mkdir(parents=True, exist_ok=True)
    warnings.simplefilter("ignore")
    data: dict = {"machine": machine(), "n_max": n_max, "sequences": {}, "timing": {}}

    jobs = [(d, w, a) for d in (2, 3) for w in ("maxwell", "hcs") for a in ALPHAS]
    for d, weight, alpha in tqdm(jobs, desc="sequences"):
        result = evaluate(MonoSpec(d, n_max, weight), alpha, warn=False, rtol=1e-3)
        data["sequences"][f"d{d}_{weight}_{alpha}"] = {
            "sequences": result.sequences, "converged": result.converged,
            "min_eigenvalue": result.min_eigenvalue, "zeta": result.values["zeta"],
            "a2": result.values["a2"],
        }

    for d in (2, 3):
        rows = []
        for n in tqdm(range(1, n_max + 1), desc=f"timing d={d}"):
            rows.append({
                "N": n,
                "matrices_s": time_matrices(d, n),
                "symbolic_s": time_symbolic(d, n) if n <= 4 else None,
                "numeric_s": time_numeric(d, n, 0.7),
            })
        data["timing"][f"d{d}"] = rows

    grid = [round(0.05 * k, 2) for k in range(1, 21)]
    conv_map = {}
    for d in (2, 3):
        for weight in ("maxwell", "hcs"):
            for alpha in tqdm(grid, desc=f"map d={d} {weight}"):
                r = evaluate(MonoSpec(d, n_max, weight), alpha, warn=False, rtol=1e-3)
                conv_map[f"d{d}_{weight}_{alpha}"] = {
                    key: _status(r.sequences[key], r.min_eigenvalue[key]) for key in KEYS
                }
    data["convergence_map"] = conv_map
    (OUT / "convergence.json").write_text(json.dumps(data, indent=1, sort_keys=True))
    write_tables(data)
    plot_sequences(data)
    plot_speed_accuracy(data)
    plot_map(data, grid)


def _status(seq: list[float], eig: float) -> str:
    """'converged' (last two steps change < 1e-3 relative, operator positive), else why not."""
    if eig <= 0:
        return "operator not positive"
    last = seq[-1]
    if last == 0:
        return "converged"
    change = max(abs(seq[-1] - seq[-2]), abs(seq[-2] - seq[-3])) / abs(last)
    return "converged" if change < 1e-3 else f"oscillating ({change:.1e})"


def write_tables(data: dict) -> None:
    n_max = data["n_max"]
    lines = ["# Sonine engine: convergence and speed", "",
             f"Machine: {data['machine']}. Generated by `benchmarks/engine/convergence.py`.", "",
             "Reduced BDKS units (eta*, kappa*, mu*, D*). 'error' = |value(N) - value(N_max)| / "
             "|value(N_max)|; meaningful only where the sequence converges.", ""]
    for d in (2, 3):
        for weight in ("maxwell", "hcs"):
            lines += [f"## d = {d}, weight = {weight}", ""]
            header = "| alpha | coeff | " + " | ".join(f"N={n}" for n in range(1, n_max + 1))
            lines += [header + " | converged |", "|" + "---|" * (n_max + 3)]
            for alpha in ALPHAS:
                entry = data["sequences"][f"d{d}_{weight}_{alpha}"]
                for key in KEYS:
                    seq = entry["sequences"][key]
                    cells = " | ".join(f"{v:.7g}" for v in seq)
                    lines.append(f"| {alpha} | {key} | {cells} | {entry['converged']} |")
            lines.append("")
    for d in (2, 3):
        lines += [f"## Speed vs accuracy, d = {d} (alpha = 0.7 for the numeric path)", "",
                  "| N | exact matrices, all alpha (s) | symbolic, all coefficients (s) | "
                  "numeric at one alpha (s) | kappa* error vs N_max | eta* error vs N_max |",
                  "|---|---|---|---|---|---|"]
        seq = data["sequences"][f"d{d}_maxwell_0.7"]["sequences"]
        for row in data["timing"][f"d{d}"]:
            n = row["N"]
            errs = [abs(seq[k][n - 1] - seq[k][-1]) / abs(seq[k][-1]) for k in ("kappa", "eta")]
            sym = f"{row['symbolic_s']:.3f}" if row["symbolic_s"] is not None else "-"
            lines.append(f"| {n} | {row['matrices_s']:.3f} | {sym} | {row['numeric_s']:.3f} | "
                         f"{errs[0]:.1e} | {errs[1]:.1e} |")
        lines.append("")
    lines += ["## Where each family converges (N up to N_max, change < 1e-3, positive operator)",
              "", "See convergence_map.png; entries below list the non-converged cases.", ""]
    for key, status in sorted(data["convergence_map"].items()):
        bad = {k: v for k, v in status.items() if v != "converged"}
        if bad:
            lines.append(f"- {key}: " + ", ".join(f"{k}: {v}" for k, v in bad.items()))
    (OUT / "convergence.md").write_text("\n".join(lines) + "\n")


def plot_sequences(data: dict) -> None:
    for d in (2, 3):
        fig, axes = plt.subplots(len(KEYS), 2, figsize=(10, 11), sharex=True)
        for col, weight in enumerate(("maxwell", "hcs")):
            for row, key in enumerate(KEYS):
                ax = axes[row][col]
                for alpha in ALPHAS:
                    seq = data["sequences"][f"d{d}_{weight}_{alpha}"]["sequences"][key]
                    ax.plot(range(1, len(seq) + 1), seq, marker=".", label=f"alpha={alpha}")
                ax.set_ylabel(key + "*")
                ax.set_title(f"d={d}, {weight}", fontsize=9)
                lo = min(data["sequences"][f"d{d}_{weight}_{a}"]["sequences"][key][0]
                         for a in ALPHAS)
                hi = max(data["sequences"][f"d{d}_{weight}_{a}"]["sequences"][key][0]
                         for a in ALPHAS)
                ax.set_ylim(lo - 0.5 * (hi - lo + 0.1), hi + 0.5 * (hi - lo + 0.1))
        axes[0][0].legend(fontsize=7)
        for ax in axes[-1]:
            ax.set_xlabel("Sonine order N")
        fig.tight_layout()
        fig.savefig(OUT / f"sequences_d{d}.png", dpi=110)
        plt.close(fig)


def plot_speed_accuracy(data: dict) -> None:
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for d in (2, 3):
        seq = data["sequences"][f"d{d}_maxwell_0.9"]["sequences"]["kappa"]
        rows = data["timing"][f"d{d}"]
        cost = [r["matrices_s"] + r["numeric_s"] for r in rows[:-1]]
        err = [max(abs(seq[r["N"] - 1] - seq[-1]) / abs(seq[-1]), 1e-16) for r in rows[:-1]]
        ax.loglog(cost, err, marker="o", label=f"d={d}, kappa*, alpha=0.9")
    ax.set_xlabel("time to derive + evaluate (s)")
    ax.set_ylabel("relative error vs highest N")
    ax.legend()
    ax.set_title("Sonine engine: speed vs accuracy")
    fig.tight_layout()
    fig.savefig(OUT / "speed_accuracy.png", dpi=110)
    plt.close(fig)


def plot_map(data: dict, grid: list[float]) -> None:
    fig, axes = plt.subplots(2, 2, figsize=(9, 5), sharex=True)
    for i, d in enumerate((2, 3)):
        for j, weight in enumerate(("maxwell", "hcs")):
            ax = axes[i][j]
            for row, key in enumerate(KEYS):
                for alpha in grid:
                    status = data["convergence_map"][f"d{d}_{weight}_{alpha}"][key]
                    color = {"converged": "tab:green", "operator not positive": "tab:red"}.get(
                        status, "tab:orange")
                    ax.scatter(alpha, row, color=color, s=40, marker="s")
            ax.set_yticks(range(len(KEYS)), [k + "*" for k in KEYS])
            ax.set_title(f"d={d}, {weight}: green converged, orange oscillating, red lost "
                         "positivity", fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("alpha")
    fig.tight_layout()
    fig.savefig(OUT / "convergence_map.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
