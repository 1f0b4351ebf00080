"""Declarative typed fields: how every section of params.yaml is declared, read and checked.

A section is a frozen dataclass deriving from :class:`Section` whose fields carry their rule,
``param(kind)``, or a nested section type. :meth:`Section.parse` reads a mapping from the YAML tree:
it refuses unknown keys, wants every key whose kind is not :class:`Optional`, checks each value
against its kind (which also converts it, e.g. a list to a tuple) and then the section's own
cross-field rules (:meth:`Section.check`). Every refusal is a :class:`ParamError` whose message
starts with the dotted key, e.g. ``learning.iq.lr: must be > 0 (got -1)``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

__all__ = [
    "ParamError",
    "Kind",
    "Number",
    "Integer",
    "Flag",
    "Text",
    "Choice",
    "Pair",
    "Point",
    "Points",
    "Integers",
    "IntegerPairs",
    "Numbers",
    "Names",
    "AnyMapping",
    "Optional",
    "param",
    "Section",
]


class ParamError(ValueError):
    """A parameter broke a rule. ``key`` names it (dotted YAML key or Scenario field)."""

    def __init__(self, key: str, rule: str):
        self.key = key
        self.rule = rule
        super().__init__(f"{key}: {rule}")


def is_real(x: Any) -> bool:
    """A finite int or float, not a bool."""
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


class Kind:
    """A rule for one raw YAML value: ``kind(key, x)`` returns the value (converted) or raises
    :class:`ParamError` naming ``key``."""

    optional = False

    def __call__(self, key: str, x: Any) -> Any:  # pragma: no cover - every kind overrides it
        raise NotImplementedError


@dataclasses.dataclass(frozen=True)
class Number(Kind):
    """A finite number, as float; ``lo``/``hi`` bounds, ``strict`` makes them open."""

    lo: float | None = None
    hi: float | None = None
    strict: bool = False

    def __call__(self, key, x):
        if not is_real(x):
            raise ParamError(key, f"must be a finite number (got {x!r})")
        lo_ok = self.lo is None or (x > self.lo if self.strict else x >= self.lo)
        hi_ok = self.hi is None or (x < self.hi if self.strict else x <= self.hi)
        if not (lo_ok and hi_ok):
            raise ParamError(key, f"must be {self.rule()} (got {x!r})")
        return float(x)

    def rule(self) -> str:
        if self.hi is None:
            return f"{'>' if self.strict else '>='} {self.lo:g}"
        o, c = ("(", ")") if self.strict else ("[", "]")
        return f"in {o}{self.lo:g}, {self.hi:g}{c}"


#: The number kinds params.yaml uses most.
REAL, POSITIVE, NONNEG = Number(), Number(0.0, strict=True), Number(0.0)
PROBABILITY, UNIT = Number(0.0, 1.0, strict=True), Number(0.0, 1.0)


@dataclasses.dataclass(frozen=True)
class Integer(Kind):
    """An integer >= ``min``."""

    min: int = 1

    def __call__(self, key, x):
        if not is_int(x):
            raise ParamError(key, f"must be an integer (got {x!r})")
        if x < self.min:
            raise ParamError(key, f"must be >= {self.min} (got {x!r})")
        return int(x)


class Flag(Kind):
    def __call__(self, key, x):
        if not isinstance(x, bool):
            raise ParamError(key, f"must be true or false (got {x!r})")
        return x


class Text(Kind):
    def __call__(self, key, x):
        if not (isinstance(x, str) and x):
            raise ParamError(key, f"must be a non-empty string (got {x!r})")
        return x


@dataclasses.dataclass(frozen=True)
class Choice(Kind):
    """One of ``choices``; ``label`` names what is chosen in the message."""

    label: str
    choices: tuple

    def __call__(self, key, x):
        if not (isinstance(x, str) and x in self.choices):
            raise ParamError(key, f"unknown {self.label} {x!r}; choose one of {list(self.choices)}")
        return x


class Pair(Kind):
    """Two numbers > 0 (an area's extents), as a tuple."""

    def __call__(self, key, x):
        if not (isinstance(x, list) and len(x) == 2 and all(is_real(v) and v > 0 for v in x)):
            raise ParamError(key, f"must be a list of two numbers > 0 (got {x!r})")
        return tuple(float(v) for v in x)


class Point(Kind):
    """A point [x, y, z], as a tuple of floats."""

    def __call__(self, key, x):
        if not (isinstance(x, list) and len(x) == 3 and all(is_real(v) for v in x)):
            raise ParamError(key, f"must be a list [x, y, z] of three finite numbers (got {x!r})")
        return tuple(float(v) for v in x)


class Points(Kind):
    """A non-empty list of points [x, y, z], as a tuple of tuples."""

    def __call__(self, key, x):
        ok = (
            isinstance(x, list)
            and len(x) > 0
            and all(isinstance(p, list) and len(p) == 3 and all(is_real(v) for v in p) for p in x)
        )
        if not ok:
            raise ParamError(key, f"must be a non-empty list of [x, y, z] points (got {x!r})")
        return tuple(tuple(p) for p in x)


@dataclasses.dataclass(frozen=True)
class Integers(Kind):
    """A non-empty list of integers >= ``min``, as a tuple."""

    min: int = 1

    def __call__(self, key, x):
        if not (isinstance(x, list) and x and all(is_int(v) and v >= self.min for v in x)):
            raise ParamError(key, f"must be a non-empty list of integers >= {self.min} (got {x!r})")
        return tuple(int(v) for v in x)


class IntegerPairs(Kind):
    """A non-empty list of distinct pairs [a, b] of integers >= 1, as a tuple of tuples (the scale
    study's sizes [N, S])."""

    def __call__(self, key, x):
        ok = (
            isinstance(x, list)
            and len(x) > 0
            and all(isinstance(p, list) and len(p) == 2 and all(is_int(v) and v >= 1 for v in p) for p in x)
        )
        if not ok:
            raise ParamError(key, f"must be a non-empty list of [a, b] pairs of integers >= 1 (got {x!r})")
        pairs = tuple((int(p[0]), int(p[1])) for p in x)
        twice = sorted({p for p in pairs if pairs.count(p) > 1})
        if twice:
            raise ParamError(key, f"lists {[list(p) for p in twice]} more than once")
        return pairs


class Numbers(Kind):
    def __call__(self, key, x):
        if not (isinstance(x, list) and x and all(is_real(v) for v in x)):
            raise ParamError(key, f"must be a non-empty list of finite numbers (got {x!r})")
        return tuple(x)


class Names(Kind):
    def __call__(self, key, x):
        if not (isinstance(x, list) and x and all(isinstance(v, str) and v for v in x)):
            raise ParamError(key, f"must be a non-empty list of names (got {x!r})")
        return tuple(x)


class AnyMapping(Kind):
    def __call__(self, key, x):
        if not isinstance(x, dict):
            raise ParamError(key, f"must be a mapping (got {x!r})")
        return dict(x)


@dataclasses.dataclass(frozen=True)
class Optional(Kind):
    """``kind``, or null; the key may also be left out (then None)."""

    kind: Kind
    optional = True

    def __call__(self, key, x):
        return None if x is None else self.kind(key, x)


def param(kind: Kind | type, **field_kw) -> Any:
    """A section field checked by ``kind`` (a :class:`Kind`, or a nested :class:`Section` type)."""
    return dataclasses.field(metadata={"kind": kind}, **field_kw)


class Section:
    """Base of every params section: a frozen dataclass whose fields are :func:`param` fields."""

    @classmethod
    def parse(cls, body: Any, key: str):
        """Read and check the section at dotted ``key`` of the YAML tree (see the module docstring)."""
        if not isinstance(body, Mapping):
            raise ParamError(key, "must be a mapping" if body is not None else "missing section")
        fields = dataclasses.fields(cls)
        names = [f.name for f in fields]
        for k in body:
            if k not in names:
                raise ParamError(f"{key}.{k}", f"unknown key; known: {sorted(names)}")
        values = {}
        for f in fields:
            kind, dotted = f.metadata["kind"], f"{key}.{f.name}"
            if isinstance(kind, type) and issubclass(kind, Section):
                if f.name not in body:
                    raise ParamError(dotted, "missing section")
                values[f.name] = kind.parse(body[f.name], dotted)
            elif f.name not in body:
                if not kind.optional:
                    raise ParamError(dotted, "missing key")
                values[f.name] = None
            else:
                values[f.name] = kind(dotted, body[f.name])
        obj = cls(**values)
        obj.check(key)
        return obj

    def check(self, key: str) -> None:
        """Cross-field rules of the section (none by default); raise ParamError naming the key."""
