"""Exact numbers across the boundary: Python numbers to the exact text the
library reads, and the library's exact text back to ``fractions.Fraction``."""

from __future__ import annotations

from decimal import Decimal
from fractions import Fraction
from numbers import Rational
from typing import Any, Iterable, List, Mapping, Optional, Tuple, Union

#: What ``set=`` values and sweep ends may be: exact numbers, or text such as ``"-1/2"`` or ``"0.25"``.
Exact = Union[int, Fraction, str, Decimal]


def fraction(text: str) -> Fraction:
    """An exact number of the report (``"-7/2"``) as a ``Fraction``."""
    return Fraction(text)


def fraction_or_none(text: Optional[str]) -> Optional[Fraction]:
    return None if text is None else fraction(text)


def exact_text(what: str, value: Any, exact: bool = True) -> str:
    """The exact text of a number for the library; floats only with ``exact=False``."""
    if isinstance(value, bool):
        raise TypeError(f"{what}: expected an exact number, got a bool")
    if isinstance(value, int):
        return str(value)
    if isinstance(value, Rational):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise ValueError(f"{what}: {value} is not finite")
        return str(value)
    if isinstance(value, str):
        return value
    if isinstance(value, float):
        if exact:
            raise TypeError(
                f"{what} = {value!r} is a float, and floats are not exact: give an int, a "
                f"fractions.Fraction or a string such as \"{value!r}\", or pass exact=False "
                "to read the float as its shortest decimal"
            )
        if value != value or value in (float("inf"), float("-inf")):
            raise ValueError(f"{what}: {value} is not finite")
        # The shortest decimal that reads back as this float: 0.1 -> 1/10.
        return repr(value)
    raise TypeError(f"{what}: expected an int, Fraction, Decimal or string, got {type(value).__name__}")


def bindings(set: Optional[Mapping[str, Any]], exact: bool) -> List[Tuple[str, str]]:
    """``set=`` as (name, exact text) pairs."""
    if set is None:
        return []
    return [(str(name), exact_text(f"set[{name!r}]", v, exact)) for name, v in set.items()]


def coefficients(strings: Iterable[str]) -> List[Union[Fraction, str]]:
    """Rationals as Fractions; coefficients that hold free symbols (or ``pi``) stay expression strings."""
    out: List[Union[Fraction, str]] = []
    for s in strings:
        try:
            out.append(Fraction(s))
        except ValueError:
            out.append(s)
    return out
