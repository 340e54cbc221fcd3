"""Binary-mixture engine: coefficients vs Sonine order and the time per evaluation.

    python benchmarks/mixture/convergence.py     # writes benchmarks/mixture/results/

Cases: equal sizes, x1 = 1/2, mass ratio m1/m2 = 1/4 (as in the project's issue 4 example),
common restitution alpha in {1, 0.9, 0.8, 0.5}, d = 2 and 3, orders N = 1..5.
"""

from __future__ import annotations

import json
import platform
import subprocess
import time
from pathlib import Path

from tqdm import tqdm

from chapman.mixture.hcs import BinaryMixture
from chapman.mixture.transport import KEYS, mixture_transport

OUT = Path(__file__).parent / "results"
ALPHAS = (1.0, 0.9, 0.8, 0.5)
ORDERS = range(1, 6)


def machine() -> str:
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((line.split(":", 1)[1].strip() for line in cpu.splitlines()
                  if line.startswith("Model name")), platform.processor())
    return f"{model}, Python {platform.python_version()}"


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    rows = []
    for d in (2, 3):
        for alpha in ALPHAS:
            mix = BinaryMixture(d, 1.0, 4.0, 1.0, 1.0, 0.5, alpha, alpha, alpha)
            for order in tqdm(ORDERS, desc=f"d={d} alpha={alpha}"):
                start = time.perf_counter()
                result = mixture_transport(mix, order)
                rows.append({"d": d, "alpha": alpha, "order": order,
                             "seconds": time.perf_counter() - start, **result.values,
                             "gamma": result.gamma})
    (OUT / "convergence.json").write_text(json.dumps(rows, indent=1))
    lines = ["# Binary mixture: coefficients vs Sonine order", "",
             f"Machine: {machine()}. m1/m2 = 1/4, sizes equal, x1 = 1/2, n = T = m2 = 1; "
             "physical units, Garzó–Dufty definitions (docs/mixture.md). Time: one call "
             "(HCS with derivatives + all seven coefficients) at that order.", "",
             "| d | alpha | N | " + " | ".join(KEYS) + " | gamma | time (s) |",
             "|" + "---|" * (len(KEYS) + 5)]
    for r in rows:
        cells = " | ".join(f"{r[k]:.7g}" for k in KEYS)
        lines.append(f"| {r['d']} | {r['alpha']} | {r['order']} | {cells} | "
                     f"{r['gamma']:.9f} | {r['seconds']:.2f} |")
    (OUT / "convergence.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
