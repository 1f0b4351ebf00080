"""Command-line interface: ``aisle params check [PATH]``.

Exit codes: 0 success, 2 bad input (one line on stderr naming the key, no traceback).
"""

from __future__ import annotations

import argparse
import sys

from .config import ParamError, Scenario

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        self.exit(2, f"aisle: {message}\n")


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="aisle", description="AISLE workbench tools")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    params = sub.add_parser("params", help="parameter files")
    psub = params.add_subparsers(dest="action", required=True, parser_class=_Parser)
    check = psub.add_parser("check", help="validate a params file")
    check.add_argument("path", nargs="?", default="params.yaml", help="params file (default: params.yaml)")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _build_parser().parse_args(argv)
    if args.command == "params" and args.action == "check":
        try:
            scenario = Scenario.from_yaml(args.path)
        except ParamError as err:
            print(f"{args.path}: {err}", file=sys.stderr)
            return 2
        print(f"{args.path}: ok: {scenario.summary()}")
        return 0
    return 2  # pragma: no cover - argparse rejects other commands


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
