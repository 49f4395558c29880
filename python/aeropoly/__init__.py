"""aeropoly: exact characteristic polynomials and certified answers for static
aeroelastic models, from Python.

A model is the aeroelastic stiffness matrix K(q̄) = K_S − q̄·K_A written as TOML
text. ``Model.analyze()`` expands Δ(q̄) = det K(q̄) exactly, isolates every real
root with a rational bracket that proves it, classifies it with the stability
index and finds divergence, reversal and crossovers.

>>> import aeropoly
>>> a = aeropoly.example("two_segment").analyze()
>>> a.characteristic
[Fraction(6, 1), Fraction(-7, 1), Fraction(1, 1)]
>>> a.divergence.value
1.0

Everything is computed by the Rust library (the extension ``aeropoly._native``);
this module only converts its JSON report into Python objects: exact numbers
become ``fractions.Fraction``, and every real root (of Δ, of an output, of a
crossover, a critical value's merged roots) becomes a ``Root`` with its
certified bracket.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from numbers import Rational
from typing import Any, Dict, Iterable, List, Mapping, Optional, Tuple, Union

from . import _native
from ._native import ModelError

__all__ = [
    "Analysis",
    "ComplexRoot",
    "Critical",
    "CriticalValue",
    "Cancelled",
    "Crossover",
    "Interval",
    "Model",
    "ModelError",
    "Output",
    "Plot",
    "Root",
    "Sweep",
    "example",
    "examples",
    "load",
    "loads",
]

__version__: str = _native.__version__

#: What ``set=`` values and sweep ends may be: exact numbers, or text such as ``"-1/2"`` or ``"0.25"``.
Exact = Union[int, Fraction, str, Decimal]


def _fraction(text: str) -> Fraction:
    return Fraction(text)


def _exact_text(what: str, value: Any, exact: bool = True) -> str:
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


def _bindings(set: Optional[Mapping[str, Any]], exact: bool) -> List[Tuple[str, str]]:
    if set is None:
        return []
    return [(str(name), _exact_text(f"set[{name!r}]", v, exact)) for name, v in set.items()]


def _fraction_or_none(text: Optional[str]) -> Optional[Fraction]:
    return None if text is None else _fraction(text)


@dataclass(frozen=True)
class Root:
    """A certified real root of a polynomial.

    Every real root of the report has this shape: the roots of Δ, an output's
    roots and reversal, a crossover's roots, the merged roots at a critical
    value. ``bracket = (lo, hi)`` are rationals with lo < root < hi, proved by
    opposite non-zero exact signs of the square-free part of the root's
    polynomial at lo and hi (or lo = hi = root when the root is rational, then
    also ``exact``); ``value`` is the float rounded from the bracket;
    ``multiplicity`` is as a root of its polynomial.

    For roots of Δ only: ``kind`` is ``"entry"``, ``"exit"``, ``"transition"`` or
    ``"touch"``, from the stability index just below and above; ``mode`` is the
    null vector of K at the root (floats; ``mode_exact`` when rational), with
    ``mode_residual`` an exact upper bound on the relative residual
    ‖K(r̃) v‖∞ / (‖K(r̃)‖∞ ‖v‖∞) of a floating mode, and ``strain_energy`` is
    ½ vᵀ K_S v. For a merged root at a critical value, ``polynomial`` is the
    rational polynomial (ascending) whose root the bracket isolates.
    """

    value: float
    bracket: Tuple[Fraction, Fraction]
    multiplicity: int = 1
    exact: Optional[Fraction] = None
    kind: Optional[str] = None
    index_below: Optional[int] = None
    index_above: Optional[int] = None
    mode: Optional[List[float]] = None
    mode_exact: Optional[List[Fraction]] = None
    strain_energy: Optional[float] = None
    strain_energy_exact: Optional[Fraction] = None
    mode_residual: Optional[float] = None
    polynomial: Optional[List[Union[Fraction, str]]] = None

    @classmethod
    def _from_json(cls, d: Mapping[str, Any]) -> "Root":
        lo, hi = d["bracket"]
        return cls(
            value=d["value"],
            bracket=(_fraction(lo), _fraction(hi)),
            multiplicity=d["multiplicity"],
            exact=_fraction_or_none(d.get("exact")),
            kind=d.get("class"),
            index_below=d.get("index_below"),
            index_above=d.get("index_above"),
            mode=d.get("mode"),
            mode_exact=None if d.get("mode_exact") is None else [_fraction(x) for x in d["mode_exact"]],
            strain_energy=d.get("strain_energy"),
            strain_energy_exact=None
            if d.get("strain_energy_exact") is None
            else _fraction(d["strain_energy_exact"]),
            mode_residual=d.get("mode_residual"),
            polynomial=None if d.get("polynomial") is None else _coefficients(d["polynomial"]),
        )


def _roots(ds: Optional[Iterable[Mapping[str, Any]]]) -> Optional[List[Root]]:
    return None if ds is None else [Root._from_json(d) for d in ds]


@dataclass(frozen=True)
class ComplexRoot:
    """A complex root (``re`` ± ``im``·i as floats), checked against the exact count of real roots."""

    re: float
    im: float
    multiplicity: int
    residual: float

    @property
    def value(self) -> complex:
        """The root as a Python ``complex``."""
        return complex(self.re, self.im)


@dataclass(frozen=True)
class Cancelled:
    """A real root of the factor g that a numerator shares with Δ: no zero of
    the output there. ``pole`` when Δ vanishes there more often (the output is
    infinite); otherwise the point is removable and ``limit`` is the output's
    exact limit (a ``Fraction``, None at an irrational root, where
    ``limit_value`` is its float), ``effectiveness`` the limit of y/y_rigid."""

    root: Root
    pole: bool
    limit: Optional[Fraction]
    limit_value: Optional[float]
    effectiveness: Optional[Fraction]


@dataclass(frozen=True)
class Output:
    """An output (lift, rolling moment, …): its numerator N(q̄) = Δ·output, exact
    coefficients ascending (expression strings where free symbols are left), its
    rigid value, the real roots of N, the factor ``common_factor`` = gcd(N, Δ)
    (text, "1" when coprime) with its real roots ``cancelled`` (removable points
    or poles, never a reversal) and the reversal (the lowest positive zero of
    N/Δ), each a certified ``Root`` (None while free symbols are left; the
    reversal is also None when N/Δ has no positive zero)."""

    name: str
    input: str
    numerator: List[Union[Fraction, str]]
    rigid: List[Union[Fraction, str]]
    text: str
    real_roots: Optional[List[Root]]
    common_factor: str
    cancelled: List[Cancelled]
    reversal: Optional[Root]


@dataclass(frozen=True)
class Crossover:
    """Where two outputs are equal: the polynomial N₁ − N₂ (ascending), its
    real roots, the factor it shares with Δ (``common_factor``, ``cancelled``)
    and the crossover pressures ``crossings`` (zeros of (N₁ − N₂)/Δ), each a
    certified ``Root`` (None while free symbols are left)."""

    outputs: List[str]
    coefficients: List[Union[Fraction, str]]
    text: str
    real_roots: Optional[List[Root]]
    common_factor: str
    cancelled: List[Cancelled]
    crossings: Optional[List[Root]]


def _cancelled(cs) -> List[Cancelled]:
    return [
        Cancelled(
            root=Root._from_json(c["root"]),
            pole=c["pole"],
            limit=None if c["limit"] is None else Fraction(c["limit"]),
            limit_value=c["limit_value"],
            effectiveness=None if c.get("effectiveness") is None else Fraction(c["effectiveness"]),
        )
        for c in cs
    ]


@dataclass(frozen=True)
class Interval:
    """One interval between consecutive real roots of Δ: ``lo``/``hi`` (floats,
    None for −∞/+∞), the exact ``sample`` point where the stability ``index``
    was counted, and ``undecidable`` when K there has a complex pair of
    eigenvalues with negative real part, which statics cannot decide."""

    lo: Optional[float]
    hi: Optional[float]
    sample: Fraction
    index: int
    undecidable: bool


@dataclass(frozen=True)
class CriticalValue:
    """A certified real root p of a critical polynomial (the root's ``value``,
    ``bracket``, ``exact``, ``multiplicity`` as in ``Root``).

    ``merged`` (for ``kind == "merge"``) lists the real multiple roots of Δ at
    this p as ``Root`` objects, each with its ``polynomial`` and its
    multiplicity as a root of Δ; it is ``[]`` when they are not real and None
    when they are not certified, then ``merged_note`` says why. ``angle_deg`` is
    atan(p) in degrees when the parameter is a tangent (``--angle-of``)."""

    value: float
    bracket: Tuple[Fraction, Fraction]
    multiplicity: int
    exact: Optional[Fraction]
    merged: Optional[List[Root]]
    merged_note: Optional[str]
    angle_deg: Optional[float]

    @property
    def root(self) -> Root:
        """The value itself as a ``Root`` of the critical polynomial."""
        return Root(self.value, self.bracket, self.multiplicity, self.exact)


@dataclass(frozen=True)
class Critical:
    """Critical values of one free parameter: ``kind`` is ``"merge"`` (two roots
    of Δ merge: the discriminant vanishes), ``"leading"`` (the leading
    coefficient vanishes: a root escapes to infinity) or ``"constant"`` (the
    constant term vanishes: a root passes through q̄ = 0); ``polynomial`` (in
    the parameter, ascending), ``text``,
    ``factored`` and its certified real ``roots``."""

    parameter: str
    kind: str
    polynomial: List[Union[Fraction, str]]
    text: str
    factored: Optional[str]
    roots: List[CriticalValue]


def _coefficients(strings: Iterable[str]) -> List[Union[Fraction, str]]:
    """Rationals as Fractions; coefficients that hold free symbols (or ``pi``) stay expression strings."""
    out: List[Union[Fraction, str]] = []
    for s in strings:
        try:
            out.append(Fraction(s))
        except ValueError:
            out.append(s)
    return out


class Plot:
    """An SVG chart: shown inline in a notebook (``_repr_svg_``), written by ``save``."""

    def __init__(self, svg: str) -> None:
        self.svg = svg

    def _repr_svg_(self) -> str:
        return self.svg

    def save(self, path: Union[str, os.PathLike]) -> None:
        """Writes the SVG to ``path``."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.svg)

    def __str__(self) -> str:
        return self.svg

    def __repr__(self) -> str:
        return f"<aeropoly.Plot: {len(self.svg)} bytes of SVG>"


class Sweep(dict):
    """Columns of a sweep, one list per column (``dict``): the parameter's
    values, ``divergence``, ``real_roots`` and ``classes`` (a list per value),
    ``complex_pairs``, ``reversal_NAME`` per output, and ``path`` (``"fast"``:
    an f64 candidate that was clear-cut; ``"exact"``: certified)."""

    def dataframe(self) -> Any:
        """The columns as a ``pandas.DataFrame`` (needs pandas)."""
        import pandas  # noqa: PLC0415 - optional dependency

        return pandas.DataFrame(dict(self))


class Model:
    """A loaded model. Build one with ``load``, ``loads``, ``example`` or ``examples``."""

    def __init__(self, native: "_native.NativeModel", summary: Optional[str] = None) -> None:
        self._native = native
        self._info: Dict[str, Any] = json.loads(native.info())
        #: One line on a built-in example, else None.
        self.summary = summary

    @property
    def title(self) -> str:
        """The model's title."""
        return self._info["title"]

    @property
    def description(self) -> Optional[str]:
        """The longer description, if given."""
        return self._info["description"]

    @property
    def variable(self) -> str:
        """The name of the model variable (``"qbar"`` unless the file says otherwise)."""
        return self._info["variable"]

    @property
    def dofs(self) -> List[str]:
        """The degrees of freedom, in matrix order."""
        return list(self._info["dofs"])

    @property
    def size(self) -> int:
        """The number of dofs."""
        return len(self._info["dofs"])

    @property
    def free(self) -> List[str]:
        """The symbols left free (bind them with ``analyze(set=...)``)."""
        return list(self._info["free"])

    @property
    def parameters(self) -> Dict[str, Fraction]:
        """The bound ``[parameters]``, exact."""
        return {k: _fraction(v) for k, v in self._info["parameters"].items()}

    @property
    def inputs(self) -> List[str]:
        """The load cases."""
        return list(self._info["inputs"])

    @property
    def outputs(self) -> List[str]:
        """The outputs."""
        return list(self._info["outputs"])

    @property
    def source(self) -> str:
        """The model's TOML text."""
        return self._native.source

    def _with(self, set: Optional[Mapping[str, Any]], exact: bool) -> "_native.NativeModel":
        bindings = _bindings(set, exact)
        if not bindings:
            return self._native
        if self._native.derived:
            raise ValueError(
                "set= re-reads the model text, which a transformed model no longer has: "
                "bind the values first, model.bind(set).transform(T)"
            )
        return _native.load_text(self._native.source, self._native.origin, bindings)

    def bind(self, set: Mapping[str, Any], *, exact: bool = True) -> "Model":
        """The model with parameters or free symbols bound to exact values, as
        ``analyze(set=...)`` binds them (the same rules for floats)."""
        return Model(self._with(set, exact), self.summary)

    def analyze(
        self,
        set: Optional[Mapping[str, Any]] = None,
        normalize: str = "largest",
        timeout: Optional[float] = None,
        *,
        exact: bool = True,
    ) -> "Analysis":
        """Analyses the model.

        ``set`` binds parameters or free symbols to exact values (``int``,
        ``Fraction``, ``Decimal`` or strings such as ``"-1/2"``); a float is
        refused unless ``exact=False``, which reads it as its shortest decimal.
        ``normalize`` scales mode shapes: ``"largest"`` (largest component +1)
        or ``"last"``. ``timeout`` (seconds) raises ``TimeoutError``; Ctrl-C
        raises ``KeyboardInterrupt``. The GIL is released while it runs.
        """
        native = self._with(set, exact)
        return Analysis(native.analyze(normalize, timeout), Model(native, self.summary))

    def sweep(
        self,
        param: str,
        lo: Any,
        hi: Any,
        steps: int = 101,
        *,
        set: Optional[Mapping[str, Any]] = None,
        exact_path: bool = False,
        exact: bool = True,
        timeout: Optional[float] = None,
    ) -> Sweep:
        """Sweeps the free symbol ``param`` over ``steps`` evenly spaced values from
        ``lo`` to ``hi`` (ends included, exact numbers as for ``set``), as
        ``aeropoly sweep`` does: an f64 fast path, with unclear points (and every
        point with ``exact_path=True``) done exactly. Returns the columns."""
        native = self._with(set, exact)
        columns = native.sweep(
            param,
            _exact_text("lo", lo, exact),
            _exact_text("hi", hi, exact),
            int(steps),
            exact_path,
            timeout,
        )
        return Sweep(json.loads(columns))

    def transform(self, t: Iterable[Iterable[Any]]) -> "Model":
        """The model in coordinates u with θ = T·u: Tᵀ K T, Tᵀ f, Tᵀ w
        (``aeropoly::testing::transform``). ``t`` is an invertible n×n matrix of
        exact numbers. Printed reference results are dropped."""
        rows = [[_exact_text("T entry", x) for x in row] for row in t]
        return Model(self._native.transform(rows))

    def __repr__(self) -> str:
        free = f", free {self.free}" if self.free else ""
        return f"<aeropoly.Model {self.title!r}: {self.size} dofs{free}>"


class Analysis:
    """The result of ``Model.analyze()``: the exact polynomials, the certified
    roots and their classes, divergence, outputs, crossovers and critical values."""

    def __init__(self, native: "_native.NativeAnalysis", model: Model) -> None:
        self._native = native
        self._json: Dict[str, Any] = json.loads(native.json())
        #: The model analysed (with ``set`` applied).
        self.model = model

    def to_json(self) -> Dict[str, Any]:
        """The report of ``aeropoly analyze --format json`` as a dict (a fresh copy)."""
        return json.loads(self._native.json())

    @property
    def characteristic(self) -> List[Union[Fraction, str]]:
        """Δ's coefficients, ascending in powers of q̄, as Fractions (expression
        strings where free symbols, or π kept as ``pi``, are left)."""
        return _coefficients(self._json["characteristic"]["coefficients"])

    @property
    def characteristic_text(self) -> str:
        """Δ as text, e.g. ``"qbar^2 - 7*qbar + 6"``."""
        return self._json["characteristic"]["text"]

    def characteristic_sympy(self) -> Any:
        """Δ as a ``sympy.Poly`` in the model variable (needs sympy); free symbols become sympy symbols."""
        import sympy  # noqa: PLC0415 - optional dependency
        from sympy.parsing.sympy_parser import (  # noqa: PLC0415
            convert_xor,
            parse_expr,
            standard_transformations,
        )

        var = sympy.Symbol(self._json["variable"])
        coeffs = []
        for c in self.characteristic:
            if isinstance(c, Fraction):
                coeffs.append(sympy.Rational(c.numerator, c.denominator))
            else:
                coeffs.append(parse_expr(c, transformations=standard_transformations + (convert_xor,)))
        return sympy.Poly(list(reversed(coeffs)) or [0], var)

    @property
    def real_roots(self) -> List[Root]:
        """The real roots of Δ, ascending, certified, with their classes
        (empty while free symbols are left)."""
        return [Root._from_json(r) for r in self._json["real_roots"] or []]

    @property
    def complex_roots(self) -> List[ComplexRoot]:
        """The complex roots of Δ (floats)."""
        return [ComplexRoot(**z) for z in self._json["complex_roots"] or []]

    @property
    def divergence(self) -> Optional[Root]:
        """The divergence root (the lowest stability entry at q̄ ≥ 0) with its
        mode and strain energy, or None (``divergence_note`` says why)."""
        d = self._json["divergence"]
        if d is None:
            return None
        # The report's divergence is one of the real roots: the one with its bracket.
        bracket = (_fraction(d["bracket"][0]), _fraction(d["bracket"][1]))
        return next((r for r in self.real_roots if r.bracket == bracket), None)

    @property
    def divergence_note(self) -> Optional[str]:
        """Why there is no divergence, when there is none."""
        return self._json["divergence_note"]

    @property
    def stability(self) -> Optional[Dict[str, Any]]:
        """The stability index on each interval between roots, and how it was found."""
        return self._json["stability"]

    @property
    def intervals(self) -> Optional[List[Interval]]:
        """The stability index on each interval between real roots of Δ, with
        ``undecidable`` where statics cannot decide (None while symbols are free)."""
        st = self._json["stability"]
        if st is None:
            return None
        return [
            Interval(
                lo=iv["from"],
                hi=iv["to"],
                sample=_fraction(iv["sample"]),
                index=iv["index"],
                undecidable=iv["undecidable"],
            )
            for iv in st["intervals"]
        ]

    @property
    def outputs(self) -> Dict[str, Output]:
        """The outputs by name."""
        return {
            name: Output(
                name=name,
                input=o["input"],
                numerator=_coefficients(o["numerator"]),
                rigid=_coefficients(o["rigid"]),
                text=o["text"],
                real_roots=_roots(o["real_roots"]),
                common_factor=o["common_factor"],
                cancelled=_cancelled(o["cancelled"]),
                reversal=None if o["reversal"] is None else Root._from_json(o["reversal"]),
            )
            for name, o in self._json["outputs"].items()
        }

    @property
    def crossovers(self) -> List[Crossover]:
        """Pairs of outputs and where they are equal."""
        return [
            Crossover(
                outputs=list(c["outputs"]),
                coefficients=_coefficients(c["coefficients"]),
                text=c["text"],
                real_roots=_roots(c["real_roots"]),
                common_factor=c["common_factor"],
                cancelled=_cancelled(c["cancelled"]),
                crossings=_roots(c["crossings"]),
            )
            for c in self._json["crossovers"]
        ]

    @property
    def critical(self) -> Optional[List[Critical]]:
        """Critical values of the free parameters (one entry per parameter and
        kind), each value a certified ``CriticalValue`` with the merged roots of Δ
        there; None when there are none to compute."""
        cs = self._json["critical"]
        if cs is None:
            return None
        return [
            Critical(
                parameter=c["parameter"],
                kind=c["kind"],
                polynomial=_coefficients(c["polynomial"]),
                text=c["text"],
                factored=c["factored"],
                roots=[
                    CriticalValue(
                        value=r["value"],
                        bracket=(_fraction(r["bracket"][0]), _fraction(r["bracket"][1])),
                        multiplicity=r["multiplicity"],
                        exact=_fraction_or_none(r["exact"]),
                        merged=_roots(r["merged"]),
                        merged_note=r["merged_note"],
                        angle_deg=r["angle_deg"],
                    )
                    for r in c["roots"]
                ],
            )
            for c in cs
        ]

    @property
    def closed_form(self) -> Any:
        """Closed-form roots in the free symbols (as in the JSON report), or None."""
        return self._json["closed_form"]

    @property
    def checks(self) -> List[Dict[str, Any]]:
        """Comparisons with the model's ``[expected]`` printed results."""
        return list(self._json["checks"])

    @property
    def physics(self) -> Optional[Dict[str, Any]]:
        """Physical results (as in the JSON report: ``roots``, ``units``,
        ``omega2_at_zero`` as root objects …), or None."""
        return self._json.get("physics")

    @property
    def timings_ms(self) -> Dict[str, float]:
        """Milliseconds spent: ``parse``, ``determinant``, ``roots`` (with its stages
        ``isolation``, ``classification``, ``modes``) and ``total``."""
        return dict(self._json["timings_ms"])

    @property
    def warnings(self) -> List[str]:
        """Warnings on degenerate models."""
        return list(self._json["warnings"])

    def report(self) -> str:
        """The plain-text report of ``aeropoly analyze``."""
        return self._native.text()

    def markdown(self) -> str:
        """The derivation as Markdown with LaTeX maths."""
        return self._native.markdown()

    def latex(self, fragment: bool = False) -> str:
        """The derivation as a LaTeX document (``fragment=True``: the body only)."""
        return self._native.latex(fragment)

    def _repr_markdown_(self) -> str:
        return self._native.markdown()

    def _repr_latex_(self) -> str:
        return self._native.latex(True)

    def plot(
        self,
        what: str = "det",
        range: Tuple[float, float] = (0.0, 8.0),
        *,
        param: Optional[str] = None,
        param_range: Tuple[float, float] = (-5.0, 5.0),
        steps: int = 200,
    ) -> Plot:
        """A chart as ``aeropoly plot`` draws it: ``"det"`` (Δ with the stability
        index shaded), ``"effectiveness"`` (each output over its rigid value) or
        ``"locus"`` (the real roots against the free symbol ``param``), with q̄ in
        ``range``."""
        return Plot(
            self._native.plot(what, (float(range[0]), float(range[1])), param, param_range, int(steps))
        )

    def __repr__(self) -> str:
        d = self.divergence
        div = f"divergence {d.value}" if d else "no divergence"
        return f"<aeropoly.Analysis of {self.model.title!r}: Δ = {self.characteristic_text}, {div}>"


def loads(text: str, *, max_dofs: Optional[int] = None, origin: str = "<string>") -> Model:
    """Reads a model from TOML text; raises ``ModelError`` with the place and the entry."""
    return Model(_native.load_text(text, origin, [], max_dofs))


def load(path: Union[str, os.PathLike], *, max_dofs: Optional[int] = None) -> Model:
    """Reads a model file; raises ``ModelError`` (``OSError`` if it cannot be read)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return Model(_native.load_text(text, os.fspath(path), [], max_dofs))


def example(name: str) -> Model:
    """The built-in example ``name`` (``aeropoly examples`` lists them)."""
    source = _native.example_source(name)
    if source is None:
        names = ", ".join(n for n, _ in _native.example_list())
        raise ValueError(f"there is no built-in example {name!r}; the examples are: {names}")
    summary = dict(_native.example_list())[name]
    return Model(_native.load_text(source, f"example `{name}`", []), summary)


def examples() -> Dict[str, Model]:
    """Every built-in example by name, in the library's order (``.summary`` says what each is)."""
    return {name: example(name) for name, _ in _native.example_list()}
