"""One figure stage's command: a notebook (a jupytext percent script, ``notebooks/<name>.py``)
executed by papermill in one process.

``python -m aisle.experiments.notebook NAME LOG -p KEY VALUE ...`` reads the script with jupytext,
injects the parameters after its cell tagged ``parameters`` and executes it on the ``python3``
kernel with ``notebooks/`` as working directory, writing the executed copy to ``LOG`` (a log, not
a stage output: papermill stamps each cell's times into it). It does what ``jupytext --to notebook``
followed by ``papermill`` does, without a second interpreter and a second import of nbformat (4 s
a stage: 7.8 s before, 3.8 s after, docs/benchmarks.md). A value that reads as an integer or a
float is passed as one, as papermill's own ``-p`` does.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from ..sources import ROOT

__all__ = ["execute", "main"]


def _value(text: str) -> int | float | str:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def execute(name: str, log: str | Path, parameters: dict[str, object]) -> None:
    """Execute ``notebooks/<name>.py`` with ``parameters`` in ``notebooks/`` (where the stages'
    relative paths start); the executed copy goes to ``log``.

    Parameters
    ----------
    name : str
        The notebook's stem in ``notebooks/``.
    log : str or Path
        Where the executed notebook is written (its folder is made).
    parameters : dict
        Values for the parameters cell.
    """
    source = ROOT / "notebooks" / f"{name}.py"
    if not source.is_file():
        raise FileNotFoundError(f"notebook {name!r}: no {source.relative_to(ROOT)}")
    # jsonschema checks IRI formats with rfc3987_syntax when it is installed (jupyterlab's stack
    # brings it), whose grammar takes about 1.1 s to build at import; nbformat's schemas declare no
    # format, so the check is never used here: leave it out
    sys.modules.setdefault("rfc3987_syntax", None)
    import jupytext
    import papermill

    Path(log).parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="aisle-kernel-") as sockets:
        papermill.execute_notebook(
            jupytext.read(source),
            str(log),
            parameters=parameters,
            kernel_name="python3",
            cwd=str(ROOT / "notebooks"),
            progress_bar=False,
            kernel_manager_class=_ipc_kernel_manager(Path(sockets) / "kernel"),
        )


def _ipc_kernel_manager(prefix: Path) -> type:
    """A kernel manager that talks to its kernel over Unix sockets named ``<prefix>-<port>``.

    The kernel runs on this machine for this one process, so nothing needs TCP; over TCP without
    CurveZMQ keys ipykernel warns, once per notebook, that its traffic is unencrypted.
    ``prefix`` is absolute: the kernel runs in ``notebooks/`` and the client elsewhere.
    """
    from jupyter_client.manager import AsyncKernelManager
    from traitlets import CaselessStrEnum, Unicode

    class IpcKernelManager(AsyncKernelManager):
        transport = CaselessStrEnum(["tcp", "ipc"], default_value="ipc")
        ip = Unicode(str(prefix))

    return IpcKernelManager


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m aisle.experiments.notebook", description=__doc__.splitlines()[0])
    parser.add_argument("name", help="the notebook's stem in notebooks/")
    parser.add_argument("log", help="where the executed notebook is written")
    parser.add_argument("-p", nargs=2, action="append", default=[], metavar=("KEY", "VALUE"), help="a parameter")
    args = parser.parse_args(argv)
    from ..numeric import ModeError, require

    try:
        require(f"the outputs of notebook {args.name}")  # the kernel inherits this process's mode
        execute(args.name, args.log, {k: _value(v) for k, v in args.p})
    except (FileNotFoundError, ModeError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
