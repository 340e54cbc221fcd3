"""``chapman generate`` and ``chapman check``: write the numba modules, prove them fresh.

Bad input (unknown family or weight, order 0 or above the cap, malformed TOML, unknown TOML
key, output folder not writable) gives one ``error: ...`` line on stderr naming the option,
exit status 2 (as every command: ``chapman.cli.common``), never a traceback: the Python API
raises ValueError with the same message. ``check`` on out-of-date files exits 3.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

from chapman.cli.common import ComputationFailed, Failure, HandledCommand, echo_json
from chapman.cli.engine import DERIVE_MAX_ORDER
from chapman.names import MONO_COEFFICIENTS

if TYPE_CHECKING:
    from chapman.codegen.generate import GenerationReport, Provider
    from chapman.spec import MixtureSpec, MonoSpec

__all__ = ["check_command", "generate_command"]

#: Coefficients shown in the summary table (if the modules have them), with short labels.
TABLE_COLUMNS = tuple((long, short if short == "a2" else f"{short}*")
                      for short, long in MONO_COEFFICIENTS.items())

GENERATE_HELP = """Generate numba modules of the transport coefficients.

\b
Without arguments: the default set (monodisperse, d = 2 and 3, weights maxwell and
hcs, Sonine orders N = 1..4; binary mixtures, d = 2 and 3, weight maxwell, N = 1..3;
Enskog (moderately dense gas, functions of alpha and phi), d = 2 and 3, weight
maxwell, N = 1..4, chi of the dimension's equation of state) written into the
package folder coeffs_generated/.
Other sets: --config FILE.toml, or the spec options --family/--dim/--order/...
(each may be repeated; all combinations are generated), with --out DIR.

\b
TOML schema (every value may also be a list; lists expand as a product):
  [[mono]]                    # one table per group of monodisperse specs
  d = [2, 3]                  # required: 2 or 3
  order = [1, 2, 3]           # required: Sonine order N >= 1
  weight = "maxwell"          # optional: "maxwell" (default) or "hcs"
  hcs_cumulants = 1           # optional: default 1
  hcs_truncation = "linear"   # optional: "linear" (default) or "quadratic"
  a2_terms = "linear"         # optional: "linear" (default) or "full"
  [[mixture]]                 # binary mixtures (parameters at run time)
  d = [2, 3]                  # required: 2 or 3
  order = [1, 2, 3]           # required: Sonine order N >= 1
  weight = "maxwell"          # optional: only "maxwell" so far
  [[enskog]]                  # Enskog coefficients of (alpha, phi)
  d = [2, 3]                  # required: 2 or 3
  order = [1, 2, 3, 4]        # required: Sonine order N >= 1
  weight = "maxwell"          # optional: "maxwell" (default) or "hcs"
  chi = "default"             # optional: "default", "carnahan-starling", "henderson"
  a2_terms = "linear"         # optional: "linear" (default) or "full"
Unknown keys are errors.

\b
--json prints exactly one JSON object on stdout with the keys:
  out_dir          absolute path of the output folder
  seconds          wall time of the whole generation
  files_written    file names (re)written, sorted
  files_unchanged  file names whose bytes were already up to date
  alpha            the restitution coefficient of the probe values
  versions         {"chapman": ..., "sympy": ...} written into the headers
  modules          one object per module: module, file, key, spec (as_dict),
                   written, seconds_expressions (engine), seconds_render,
                   factors {plain, roots, double_double} (evaluation modes),
                   error_bound (a-priori relative error bound, worst coefficient;
                   mixture modules: the tolerance of their check against the engine),
                   values {name: value at alpha; mixture modules: reduced values at
                   mass_ratio 2, size_ratio 1.25, x1 0.4, a11 0.8, a22 0.7, a12 0.9;
                   enskog modules: at alpha and phi = 0.2}
  tail_written     tail-basis interpolants (tail_d2.py, tail_d3.py) rewritten from the
                   committed tables chapman/tables/ (default set only)
"""


def _resolve_provider(reference: str | None) -> Provider:
    from chapman.codegen.generate import default_provider, load_provider

    if not reference:
        return default_provider()
    try:
        return load_provider(reference)
    except ValueError as err:  # the message names the module or function, not the option
        raise ValueError(f"--provider: {err}") from None


def _select_specs(
    config: str | None, options: dict[str, Any]
) -> list[MonoSpec | MixtureSpec] | None:
    """None for the default set, else the specs of --config or of the spec options."""
    from chapman.codegen.config import FAMILIES, load_config, specs_from_options

    given = {key: value for key, value in options.items() if value}
    family = given.pop("family", None)
    if family is not None and family not in FAMILIES:
        raise ValueError(f"--family: must be one of {', '.join(FAMILIES)}, got {family!r}")
    if config is not None:
        if given or family:
            raise ValueError("use either --config or the spec options (--dim, --order, ...)")
        try:
            return load_config(config)
        except ValueError as err:  # name the option: the message names only the file
            raise ValueError(f"--config: {err}") from None
    if not given and not family:
        return None
    if "d" not in given or "order" not in given:
        raise ValueError("--dim and --order are required when choosing specs by options")
    if any(d not in (2, 3) for d in given["d"]):
        raise ValueError(f"--d: must be 2 (hard disks) or 3 (hard spheres), got "
                         f"{[d for d in given['d'] if d not in (2, 3)][0]}")
    bad = [n for n in given["order"] if not 1 <= n <= DERIVE_MAX_ORDER]
    if bad:
        # each module is an exact derivation: the cap of `derive` (its cost grows fast)
        raise ValueError(f"--order: must be in 1..{DERIVE_MAX_ORDER} (the exact derivation "
                         f"behind each module grows fast), got {bad[0]}")
    _check_family_options(family or "mono", given)
    return specs_from_options(family or "mono", **given)


def _check_family_options(family: str, given: dict[str, Any]) -> None:
    """An option the family has no key for is named as the option (the library names the
    key)."""
    from chapman.codegen.config import ENSKOG_KEYS, MIXTURE_KEYS, MONO_KEYS

    keys = {"mono": MONO_KEYS, "mixture": MIXTURE_KEYS, "enskog": ENSKOG_KEYS}[family]
    for key in given:
        if key not in keys:
            allowed = ", ".join(f"--{k.replace('_', '-')}" for k in keys
                                if k != "a2_terms")  # a2_terms: TOML only
            raise ValueError(f"--{key.replace('_', '-')}: not an option of family "
                             f"{family!r} (its options: {allowed})")


def _prepare(config: str | None, options: dict[str, Any], out: str | None,
             provider: str | None) -> tuple[list[MonoSpec | MixtureSpec] | None, Provider]:
    """The checked inputs of generate and check: the specs (None: the default set) and the
    provider; a ValueError names the option."""
    _check_out(out)
    return _select_specs(config, options), _resolve_provider(provider)


def _check_out(out: str | None) -> None:
    """--out DIR may be a new folder, but not a chain of them (no folders made from a typo)."""
    if out is not None and Path(out).exists() and not Path(out).is_dir():
        raise ValueError(f"--out: {out!r} exists and is not a folder")
    if out is not None and not Path(out).exists() and not Path(out).resolve().parent.is_dir():
        raise ValueError(f"--out: folder {str(Path(out).resolve().parent)!r} (holding "
                         f"{out!r}) does not exist")


def _spec_options(function: Any) -> Any:
    options = [
        click.option("--config", "config", type=click.Path(), default=None,
                     help="TOML file listing the specs (schema above / docs/codegen.md)."),
        click.option("--family", default=None,
                     help="Family of the specs: mono, mixture or enskog."),
        click.option("--d", "--dim", "d", type=int, multiple=True,
                     help="Dimension d (2 or 3)."),
        click.option("--order", type=int, multiple=True,
                     help=f"Sonine order N, 1..{DERIVE_MAX_ORDER}."),
        click.option("--weight", multiple=True, help="Sonine weight: maxwell or hcs."),
        click.option("--hcs-cumulants", type=int, multiple=True,
                     help="Number of HCS cumulants kept (default 1)."),
        click.option("--hcs-truncation", multiple=True,
                     help="HCS truncation: linear (default) or quadratic."),
        click.option("--chi", multiple=True,
                     help="Enskog family: equation of state of chi (default, "
                          "carnahan-starling, henderson)."),
        click.option("--out", "out", type=click.Path(), default=None,
                     help="Output folder (default: the package folder coeffs_generated/)."),
        click.option("--provider", default=None, metavar="MODULE:FUNCTION",
                     help="Expression provider (default chapman.api:mono_expressions)."),
        click.option("--progress/--no-progress", default=None,
                     help="tqdm progress bar on stderr (default: when stderr is a terminal)."),
    ]
    for option in reversed(options):
        function = option(function)
    return function


def _format_table(report: GenerationReport) -> str:
    names = {name for module in report.modules for name in module.values}
    columns = [(name, label) for name, label in TABLE_COLUMNS if name in names]
    width = max([len("module")] + [len(m.module) for m in report.modules])
    head = f"{'module':<{width}}  {'status':<9}" + "".join(
        f"{label + f'({report.alpha:g})':>16}" for _, label in columns
    )
    lines = [head, "-" * len(head)]
    for module in report.modules:
        row = f"{module.module:<{width}}  {'written' if module.written else 'unchanged':<9}"
        for name, _ in columns:
            value = module.values.get(name)
            row += f"{value:>16.10g}" if value is not None else f"{'-':>16}"
        lines.append(row)
    if any(module.spec.get("kind") == "enskog" for module in report.modules):
        lines.append("enskog_* rows: at the same alpha and packing fraction phi = 0.2")
    written = len(report.files_written)
    lines.append(
        f"{len(report.modules)} modules in {report.out_dir} ({report.seconds:.1f} s): "
        f"{written} file(s) written, {len(report.files_unchanged)} unchanged"
    )
    return "\n".join(lines)


@click.command("generate", cls=HandledCommand, help=GENERATE_HELP)
@_spec_options
@click.option("--alpha", "probe_alpha", type=float, default=0.8, show_default=True,
              help="Restitution coefficient of the values shown.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object (keys above).")
def generate_command(
    config: str | None,
    family: str | None,
    d: tuple[int, ...],
    order: tuple[int, ...],
    weight: tuple[str, ...],
    hcs_cumulants: tuple[int, ...],
    hcs_truncation: tuple[str, ...],
    chi: tuple[str, ...],
    out: str | None,
    provider: str | None,
    progress: bool | None,
    probe_alpha: float,
    as_json: bool,
) -> None:
    """Generate numba modules (see GENERATE_HELP)."""
    from chapman.codegen.generate import generate

    options = {"family": family, "d": d, "order": order, "weight": weight,
               "hcs_cumulants": hcs_cumulants, "hcs_truncation": hcs_truncation, "chi": chi}
    specs, chosen = _prepare(config, options, out, provider)
    try:
        report = generate(specs, Path(out) if out else None, chosen,
                          progress=sys.stderr.isatty() if progress is None else progress,
                          probe_alpha=probe_alpha)
        tail = _tail_modules(specs, out, write=True)
    except OSError as exc:  # a ValueError goes to the one handler (exit 2, option named)
        raise Failure(f"--out: cannot write generated files: {exc}") from None
    if as_json:
        echo_json({**report.as_dict(), "tail_written": tail})
    else:
        click.echo(_format_table(report))
        if tail:
            click.echo("tail interpolants rewritten: " + ", ".join(tail))


def _tail_modules(specs, out: str | None, write: bool) -> list[str]:
    """The tail-basis interpolants (``chapman.codegen.tail``) belong to the default set:
    written or checked whenever no spec selection is given. Returns the names written
    (write) or the problems found (check)."""
    if specs is not None:
        return []
    from chapman.codegen import tail

    if write:
        return tail.write_tail_modules(out)
    return tail.check_tail_modules(out)


@click.command("check", cls=HandledCommand)
@_spec_options
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object: ok (bool), out_dir, stale, missing, extra (file "
                   "names), tail_problems (lines), seconds.")
def check_command(
    config: str | None,
    family: str | None,
    d: tuple[int, ...],
    order: tuple[int, ...],
    weight: tuple[str, ...],
    hcs_cumulants: tuple[int, ...],
    hcs_truncation: tuple[str, ...],
    chi: tuple[str, ...],
    out: str | None,
    provider: str | None,
    progress: bool | None,
    as_json: bool,
) -> None:
    """Check that generated files are up to date.

    Regenerates into a temporary folder and compares bytes with the committed
    coeffs_generated/ (or --out DIR, with the same spec options as `generate`).  Exits
    with status 3 naming each stale, missing or extra file (bad input: status 2).
    """
    import time

    from chapman.codegen.generate import check

    start = time.perf_counter()
    options = {"family": family, "d": d, "order": order, "weight": weight,
               "hcs_cumulants": hcs_cumulants, "hcs_truncation": hcs_truncation, "chi": chi}
    specs, chosen = _prepare(config, options, out, provider)
    report = check(specs, Path(out) if out else None, chosen,
                   progress=sys.stderr.isatty() if progress is None else progress)
    tail = _tail_modules(specs, out, write=False)
    if as_json:
        echo_json({"ok": report.ok and not tail, "out_dir": str(report.out_dir),
                   "stale": report.stale, "missing": report.missing, "extra": report.extra,
                   "tail_problems": tail, "seconds": round(time.perf_counter() - start, 3)})
    if report.ok and not tail:
        if not as_json:
            click.echo(f"up to date: {report.out_dir}")
        return
    for problem in [*report.problems(), *tail]:
        click.echo(problem, err=True)
    default = specs is None and out is None
    hint = "chapman generate" if default else "chapman generate with the same options"
    raise ComputationFailed(
        f"{len(report.problems()) + len(tail)} generated file(s) out of date in "
        f"{report.out_dir}; "
        f"run `{hint}` and commit the result"
    )
