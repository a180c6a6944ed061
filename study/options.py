"""The command line's value checks: argparse `type=` functions and a parser whose errors are one
line. Every number is checked here, before anything is launched or written, so a bad value ends
the command with `error: argument --OPTION: 'VALUE' ...the rule` and exit code 2 (argparse's)."""

from __future__ import annotations

import argparse
import math
import re


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error (no usage block): `error: MESSAGE (--help lists the options)`."""

    def error(self, message: str):
        self.exit(2, f"error: {message} (--help lists the options)\n")


def integer(minimum: int):
    """An integer >= minimum."""

    def parse(text: str) -> int:
        try:
            value = int(text.strip(), 10)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not an integer >= {minimum}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"'{text}': must be an integer >= {minimum}")
        return value

    parse.__name__ = f"integer >= {minimum}"
    return parse


def positive_number(unit: str):
    """A finite number > 0 (NaN and infinities refused)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"'{text}' is not a number (a finite number > 0, in {unit})") from None
        if not (math.isfinite(value) and value > 0):
            raise argparse.ArgumentTypeError(f"'{text}': must be a finite number > 0 (in {unit})")
        return value

    parse.__name__ = "finite number > 0"
    return parse


def run_indices(text: str) -> tuple[int, ...]:
    """Comma-separated run indices (integers >= 0); their upper bound, --runs, is checked later."""
    out = []
    for p in (p.strip() for p in text.split(",")):
        if not p:
            continue
        if not re.fullmatch(r"[0-9]+", p):
            where = f"'{text}': " if text.strip() != p else ""
            raise argparse.ArgumentTypeError(
                f"{where}'{p}' is not a run index (comma-separated integers >= 0)")
        out.append(int(p))
    return tuple(dict.fromkeys(out))


_ADDRESS = re.compile(r"(?:(?P<scheme>[a-z][a-z0-9+.-]*)://)?"
                      r"(?P<host>\[[0-9a-fA-F:.]+\]|[^:/\s]+):(?P<port>[0-9]+)/?")


def scheduler_address(text: str) -> str:
    """[tcp|tls://]HOST:PORT, PORT in 1 .. 65535."""
    m = _ADDRESS.fullmatch(text.strip())
    if not m:
        raise argparse.ArgumentTypeError(f"'{text}' is not a scheduler address (tcp://HOST:PORT)")
    if m["scheme"] not in (None, "tcp", "tls"):
        raise argparse.ArgumentTypeError(f"'{text}': the scheme must be tcp:// or tls://")
    if not 1 <= int(m["port"]) <= 65535:
        raise argparse.ArgumentTypeError(f"'{text}': the port must be in 1 .. 65535")
    return text.strip()
