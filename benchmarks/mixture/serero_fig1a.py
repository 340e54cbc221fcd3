"""Thermal segregation coefficient alpha_AB(c) (Serero et al. 2006, Fig. 1a-like), d = 3,
equal masses and sizes: python benchmarks/mixture/serero_fig1a.py -> results/serero_alpha_AB.png

The paper's inset (the eps sets of its curves) is not legible in the seed text; the sets
below include the one of its MD (eps_AA = 0.1, eps_AB = 0.3, eps_BB = 0.5), its mirror, the
"unphysical limit" eps_AA = eps_BB = 0, and equal inelasticities (alpha_AB = 0).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from chapman.mixture.hcs import BinaryMixture  # noqa: E402
from chapman.mixture.serero import flux_ratios, restitution_from_eps  # noqa: E402

SETS = ((0.5, 0.3, 0.1), (0.1, 0.3, 0.5), (0.0, 0.3, 0.0), (0.2, 0.2, 0.2))  # AA, AB, BB
OUT = Path(__file__).parent / "results"


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    cs = np.linspace(0.05, 0.95, 19)
    fig, ax = plt.subplots(figsize=(6, 4))
    for eps_aa, eps_ab, eps_bb in SETS:
        e = restitution_from_eps
        values = [
            flux_ratios(BinaryMixture(3, 1.0, 1.0, 1.0, 1.0, c, e(eps_aa), e(eps_bb), e(eps_ab)),
                        order=2)["alpha_AB"]
            for c in cs
        ]
        ax.plot(cs, values, label=f"eps AA, AB, BB = {eps_aa}, {eps_ab}, {eps_bb}")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("c = n_A / n")
    ax.set_ylabel("alpha_AB = d ln c / d ln T")
    ax.set_title("Thermal segregation, equal masses and sizes (d = 3, order 2)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(OUT / "serero_alpha_AB.png", dpi=120)


if __name__ == "__main__":
    main()
