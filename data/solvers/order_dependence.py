"""How the scene predictions move with the Sonine order N (2D, both families).

For each alpha and N: nu, a, xi_m (eq. 36), F_inf (eq. 51) and the engine's convergence
flag.  The demon's xi_0 and A_0 do not depend on the coefficients (they are scaled out);
its xi_m per particle is sqrt(a) C, listed as sqrt_a_C.

Usage (repository root): PYTHONPATH=. python data/solvers/order_dependence.py
Writes data/solvers/order_dependence.json and prints a markdown table.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

from chapman.atomic import write_text_atomic
from solvers import open_column as oc

ALPHAS = (0.99, 0.95, 0.9, 0.8, 0.7, 0.6, 0.5)


def main() -> None:
    warnings.simplefilter("ignore", UserWarning)
    rows = []
    for weight in ("maxwell", "hcs"):
        for alpha in ALPHAS:
            for order in (1, 2, 3, 4):
                row = {"weight": weight, "alpha": alpha, "order": order}
                try:
                    th = oc.column_theory(2, alpha, order, weight)
                except ValueError as err:
                    row["error"] = str(err)
                    rows.append(row)
                    continue
                row.update(nu=th.nu, a=th.a, sqrt_a_C=th.sqrt_a * th.C,
                           xi_m=oc.xi_density_max(th), F_inf=oc.F_large_xi0_coefficient(th),
                           converged=th.transport.converged)
                rows.append(row)
    out = Path(__file__).parent / "order_dependence.json"
    write_text_atomic(out, json.dumps(rows, indent=1) + "\n")
    print("| weight | alpha | N | nu | a | xi_m | F_inf | converged |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        if "error" in r:
            print(f"| {r['weight']} | {r['alpha']} | {r['order']} | error: {r['error'][:40]} |")
            continue
        print(f"| {r['weight']} | {r['alpha']} | {r['order']} | {r['nu']:.4f} | {r['a']:.4f} | "
              f"{r['xi_m']:.4f} | {r['F_inf']:.4f} | {r['converged']} |")


if __name__ == "__main__":
    main()
