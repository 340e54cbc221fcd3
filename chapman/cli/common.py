"""What every command shares: the error handler, the JSON writer, warnings, figures, options.

Exit status: 0 success; 2 bad input (a click usage error, or a ValueError from the library,
whose message names the parameter and its allowed range); 3 a computation that failed on
valid input (inelastic collapse in the MD, a blown-up bed, a generated file out of date);
1 an interrupted run. Every error is one line ``error: ...`` on stderr, never a traceback.
"""

from __future__ import annotations

import importlib
import json
import math
import os
import sys
import warnings
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import click

#: Library errors raised on valid input when a computation fails, and their exit status.
#: Looked up in ``sys.modules`` only: a module that was never imported raised nothing, and
#: the error handler must not import the numeric layers itself.
DOMAIN_ERRORS = {
    ("sim.state", "CollapseError"): 3,
    ("solvers.open_column", "BVPError"): 2,
    ("solvers.segregation.profile", "SegregationError"): 2,
    ("solvers.vibrated_bed.solve", "BedBlowUp"): 3,
}


class Failure(click.ClickException):
    """A library error turned into one ``error: ...`` line and an exit status."""

    def __init__(self, message: str, exit_code: int = 2) -> None:
        super().__init__(message)
        self.exit_code = exit_code

    def show(self, file: Any = None) -> None:
        click.echo(f"error: {self.format_message()}", err=True)


class ComputationFailed(Failure):
    """A command that ran on valid input but could not produce its result (exit 3)."""

    def __init__(self, message: str) -> None:
        super().__init__(message, 3)


def _handled(invoke: Callable[[click.Context], Any], ctx: click.Context) -> Any:
    try:
        return invoke(ctx)
    except click.ClickException:
        raise
    except ValueError as err:
        raise Failure(str(err), 2) from None
    except ArithmeticError as err:
        if type(err) is not ArithmeticError:  # ZeroDivisionError etc. are bugs: traceback
            raise
        raise Failure(f"computation failed: {err}", 3) from None
    except Exception as err:
        code = domain_exit_code(err)
        if code is None:
            raise
        raise Failure(str(err), code) from None


class OutputFile(click.Path):
    """A file a command writes (--out, --plot, --csv): its folder must exist and be writable
    (no folder is created silently), and an existing file is kept unless --force is given
    (``guarded=False``: a file written only on failure, e.g. a diagnostic dump, which may be
    replaced)."""

    name = "file"

    def __init__(self, guarded: bool = True) -> None:
        super().__init__(dir_okay=False)
        self.guarded = guarded

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None
                ) -> str:
        path = Path(super().convert(value, param, ctx))
        folder = path.parent
        if not folder.is_dir():
            self.fail(f"folder {str(folder)!r} does not exist", param, ctx)
        if not os.access(folder, os.W_OK):
            self.fail(f"folder {str(folder)!r} is not writable", param, ctx)
        return str(path)


class DataFile(OutputFile):
    """A file a command reads if it exists and may write (a checkpoint): its folder must exist
    and be writable, and an existing file must be of the stated format (``"hdf5"`` or
    ``"npz"``), so a corrupt file is one error line before any work starts."""

    def __init__(self, kind: str) -> None:
        super().__init__(guarded=False)
        self.kind = kind

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None
                ) -> str:
        path = super().convert(value, param, ctx)
        return _require_format(self, path, self.kind, param, ctx,
                               " (corrupt or of another kind); remove it or give another path")


class InputFile(click.Path):
    """A data file a command reads (e.g. MD output): if it exists, it must be of the stated
    format (a missing file is left to the command, which says how to make it)."""

    def __init__(self, kind: str) -> None:
        super().__init__(dir_okay=False)
        self.kind = kind

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None
                ) -> str:
        path = str(super().convert(value, param, ctx))
        return _require_format(self, path, self.kind, param, ctx)  # missing: the command
        # says how to make the file


def _require_format(ptype: click.ParamType, path: str, kind: str,
                    param: click.Parameter | None, ctx: click.Context | None,
                    remedy: str = "") -> str:
    """``path``, if it is not an existing file of another format than ``kind`` (else one
    error naming the option, with ``remedy`` appended)."""
    if Path(path).is_file() and not _is_format(path, kind):
        ptype.fail(f"{path!r} is not a valid {kind} file{remedy}", param, ctx)
    return path


def _is_format(path: str, kind: str) -> bool:
    """Whether the file at ``path`` starts like a file of ``kind`` (signature check only)."""
    import zipfile

    if kind == "npz":
        return zipfile.is_zipfile(path)
    if kind == "hdf5":
        with open(path, "rb") as f:  # the HDF5 signature (at offset 0 for files we write)
            return f.read(8) == b"\x89HDF\r\n\x1a\n"
    raise ValueError(f"unknown file kind {kind!r}")


def name_the_option(message: str, command: click.Command) -> str:
    """A library message that starts with a Python parameter name spelled unlike its option
    (``n_x must be > 0``) gets the option in front (``--n-x: n_x must be > 0``), so the user
    sees the flag to change."""
    if message.startswith("-"):
        return message
    word = message.split(" ", 1)[0].rstrip(":,")
    for param in command.params:
        if not isinstance(param, click.Option):
            continue
        if param.name == word or f"--{word}" in param.opts \
                or f"--{word.replace('_', '-')}" in param.opts:
            if param.opts[0] == f"--{word}" or (f"--{word}" in param.opts and len(word) > 1):
                return message  # already the option's name or an alias; a one-letter alias
                # (--n for --n-particles, --e for --alpha) is too terse: name the option
            return f"{param.opts[0]}: {message}"
    return message


class HandledCommand(click.Command):
    """A command whose library errors become one line and an exit status (module docstring),
    also when it is invoked on its own (e.g. by click's test runner). A command with output
    files (``OutputFile`` options) gets ``--force`` and refuses to overwrite without it."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        if any(isinstance(p.type, OutputFile) and p.type.guarded for p in self.params):
            self.params.append(click.Option(
                ["--force"], is_flag=True,
                help="Overwrite existing output files (--out, --plot, --csv)."))

    def invoke(self, ctx: click.Context) -> Any:
        force = ctx.params.pop("force", False)
        for param in self.params:
            value = ctx.params.get(param.name or "")
            if isinstance(param.type, OutputFile) and param.type.guarded and value \
                    and Path(value).exists() and not force:
                raise click.BadParameter(f"{value!r} exists; add --force to overwrite it",
                                         ctx=ctx, param=param)
        try:
            return _handled(super().invoke, ctx)
        except Failure as err:
            err.message = name_the_option(err.message, self)
            raise


class HandledGroup(click.Group):
    """A group whose subcommands (made with ``@group.command``) are ``HandledCommand``s."""

    command_class = HandledCommand

    def invoke(self, ctx: click.Context) -> Any:
        return _handled(super().invoke, ctx)


class LazyGroup(HandledGroup):
    """A group whose subcommands are imported only when one of them is used.

    ``lazy`` maps a command name to ("module:attribute", short help): ``--help`` lists the
    commands from the short help alone, so it imports nothing of the numeric layers.
    """

    def __init__(self, *args: Any, lazy: Mapping[str, tuple[str, str]] | None = None,
                 **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.lazy = dict(lazy or {})

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted({*super().list_commands(ctx), *self.lazy})

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name in self.commands or cmd_name not in self.lazy:
            return super().get_command(ctx, cmd_name)
        module, _, attribute = self.lazy[cmd_name][0].partition(":")
        command = getattr(importlib.import_module(module), attribute)
        self.add_command(command, cmd_name)
        return command

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        rows = []
        for name in self.list_commands(ctx):
            if name in self.lazy and name not in self.commands:
                rows.append((name, self.lazy[name][1]))
            else:
                command = self.commands[name]
                if not command.hidden:
                    rows.append((name, command.get_short_help_str(formatter.width)))
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)


def domain_exit_code(err: BaseException) -> int | None:
    for (module, name), code in DOMAIN_ERRORS.items():
        loaded = sys.modules.get(module)
        if loaded is not None and isinstance(err, getattr(loaded, name)):
            return code
    return None


def run(command: click.Command, argv: Sequence[str] | None, prog_name: str) -> None:
    """Run ``command`` with the one error handler (see the module docstring)."""
    warnings.showwarning = _one_line_warning
    try:
        command.main(args=list(argv) if argv is not None else None, prog_name=prog_name,
                     standalone_mode=False)
    except click.exceptions.Abort:
        _fail("aborted", 1)
    except click.exceptions.Exit as done:
        sys.exit(done.exit_code)
    except Failure as err:
        _fail(err.format_message(), err.exit_code)
    except click.ClickException as err:
        _fail(err.format_message(), 2)
    except ValueError as err:
        _fail(str(err), 2)


def _fail(message: str, code: int) -> None:
    click.echo(f"error: {message}", err=True)
    sys.exit(code)


def _one_line_warning(message: Warning | str, category: type[Warning], filename: str,
                      lineno: int, file: Any = None, line: str | None = None) -> None:
    click.echo(f"warning: {message}", err=True)


def clean(value: Any) -> Any:
    """JSON-ready: numpy scalars and arrays to Python, tuples to lists, NaN/inf to None."""
    if isinstance(value, Mapping):
        return {str(k): clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    if hasattr(value, "tolist"):  # numpy scalar or array
        return clean(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def to_json(payload: Mapping[str, Any]) -> str:
    """Exactly one JSON object (never NaN: JSON has none)."""
    return json.dumps(clean(payload), sort_keys=True, allow_nan=False)


def echo_json(payload: Mapping[str, Any]) -> None:
    click.echo(to_json(payload))


@contextmanager
def collected_warnings() -> Iterator[list[str]]:
    """Collect the library's warnings; each is printed as one line on stderr at the end."""
    notes: list[str] = []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield notes
    for w in caught:
        notes.append(str(w.message))
        click.echo(f"warning: {w.message}", err=True)


def save_figure(path: str, draw: Callable[[Any], None], size: tuple[float, float] = (9, 4),
                dpi: int = 120) -> None:
    """A matplotlib figure drawn by ``draw(fig)``, saved to ``path`` (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=size)
    try:
        draw(fig)
        fig.tight_layout()
        fig.savefig(path, dpi=dpi)
    finally:
        plt.close(fig)


OUTPUT = OutputFile()
#: A checkpoint (HDF5): resumed from if it exists, so it must be one.
CHECKPOINT = DataFile("hdf5")
#: Option types of the physical inputs: a length, a speed, a duration...
POSITIVE = click.FloatRange(min=0, min_open=True)
NON_NEGATIVE = click.FloatRange(min=0)


def stamp_h5(path: str, group: str = "results") -> None:
    """Add the provenance record (``chapman.provenance``: command line, time, versions, every
    parameter of the running command, defaults included) and the units of each dataset of
    ``group`` to an HDF5 file a command has just written."""
    import h5py

    from chapman.provenance import MD_UNITS, dataset_units, provenance, stamp

    ctx = click.get_current_context(silent=True)
    params = dict(ctx.params) if ctx is not None else {}
    with h5py.File(path, "r+") as f:
        stamp(f.attrs, provenance(params, ctx.command_path if ctx is not None else ""))
        f.attrs["unit_system"] = MD_UNITS
        for name, dataset in (f[group].items() if group in f else ()):
            dataset.attrs["units"] = dataset_units(name)


def require_measured(values: Mapping[str, Any], keys: Sequence[str], why: str) -> None:
    """Fail (exit 3, one line) when a quantity the command exists to measure came out NaN or
    missing: JSON would carry ``null`` without a reason. ``why`` names the parameter to change."""
    missing = [k for k in keys if not _finite(values.get(k))]
    if missing:
        raise ComputationFailed(f"{', '.join(missing)} could not be measured: {why}")


def _finite(value: Any) -> bool:
    try:
        return math.isfinite(float(value))
    except (TypeError, ValueError):
        return False

json_option = click.option("--json", "as_json", is_flag=True,
                           help="print exactly one JSON object (keys in this help)")
