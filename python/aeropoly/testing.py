"""Hypothesis strategies and assertions for invariance tests of your own models,
mirroring the Rust ``aeropoly::testing`` (feature ``proptest``).

A change of coordinates θ = T·u (T constant and invertible) turns K θ = f into
(Tᵀ K T) u = Tᵀ f, so Δ' = det(T)²·Δ: the same roots, the same multiplicities
and, for a symmetric K, the same stability classes (Sylvester's law of
inertia). ``Model.transform(T)`` builds that model and ``assert_same_roots``
checks the consequence::

    from hypothesis import given
    from aeropoly.testing import models, invertible, assert_same_roots

    @given(models(dofs=3, symmetric=True), invertible(3))
    def test_coordinates_do_not_matter(m, t):
        assert_same_roots(m, m.transform(t))

The strategies only draw small integer matrices and write them as model text;
the comparison is the library's ``same_roots``. Needs ``hypothesis``.
"""

from __future__ import annotations

from typing import List, Tuple, Union

from hypothesis import strategies as st

from . import Model, loads

__all__ = [
    "assert_same_roots",
    "invertible",
    "matrices",
    "models",
    "row_operations",
    "same_roots",
    "spd_matrices",
    "unimodular",
]

Matrix = List[List[int]]
#: One elementary row operation ``(i, j, c, swap)``: swap rows i and j, or add c × row j to row i.
RowOperation = Tuple[int, int, int, bool]


def matrices(n: int, lo: int = -3, hi: int = 3) -> st.SearchStrategy[Matrix]:
    """n×n integer matrices with entries in ``lo..=hi``."""
    return st.lists(st.lists(st.integers(lo, hi), min_size=n, max_size=n), min_size=n, max_size=n)


def _symmetric(a: Matrix) -> Matrix:
    n = len(a)
    return [[a[min(i, j)][max(i, j)] for j in range(n)] for i in range(n)]


def spd_matrices(n: int) -> st.SearchStrategy[Matrix]:
    """Symmetric positive definite n×n integer matrices K_S = BᵀB + I, B's entries in −3..=3."""

    def gram(b: Matrix) -> Matrix:
        return [
            [sum(b[k][i] * b[k][j] for k in range(n)) + (1 if i == j else 0) for j in range(n)]
            for i in range(n)
        ]

    return matrices(n).map(gram)


def row_operations(n: int) -> st.SearchStrategy[List[RowOperation]]:
    """Lists of up to 3n elementary row operations on n rows: ``(i, j, c, swap)``
    swaps rows i and j, or adds c × row j to row i (c in −2..=2; i = j is a no-op)."""
    index = st.integers(0, max(n, 1) - 1)
    op = st.tuples(index, index, st.integers(-2, 2), st.booleans())
    return st.lists(op, max_size=3 * n)


def _apply(ops: List[RowOperation], n: int) -> Matrix:
    rows = [[1 if i == j else 0 for j in range(n)] for i in range(n)]
    for i, j, c, swap in ops:
        if i == j:
            continue
        if swap:
            rows[i], rows[j] = rows[j], rows[i]
        else:
            rows[i] = [x + c * y for x, y in zip(rows[i], rows[j])]
    return rows


def unimodular(n: int) -> st.SearchStrategy[Matrix]:
    """n×n integer matrices with det T = ±1: ``row_operations(n)`` applied to the identity."""
    return row_operations(n).map(lambda ops: _apply(ops, n))


def invertible(n: int) -> st.SearchStrategy[Matrix]:
    """n×n invertible integer matrices U·D: U unimodular, D diagonal with entries in {±1, ±2, ±3}."""
    diagonal = st.lists(st.sampled_from([-3, -2, -1, 1, 2, 3]), min_size=n, max_size=n)
    return st.tuples(unimodular(n), diagonal).map(
        lambda ud: [[x * d for x, d in zip(row, ud[1])] for row in ud[0]]
    )


def _toml_matrix(m: Matrix) -> str:
    return "[" + ", ".join("[" + ", ".join(str(x) for x in row) + "]" for row in m) + "]"


def _model_text(ks: Matrix, ka: Matrix, rhs: List[int]) -> str:
    n = len(ks)
    dofs = ", ".join(f'"theta{i + 1}"' for i in range(n))
    return (
        'title = "random model"\n'
        f"dofs = [{dofs}]\n"
        f"structural = {_toml_matrix(ks)}\n"
        f"aerodynamic = {_toml_matrix(ka)}\n"
        "[inputs.alpha]\n"
        f"rhs = [{', '.join(str(x) for x in rhs)}]\n"
    )


def models(dofs: Union[int, Tuple[int, int]] = (1, 3), symmetric: bool = False) -> st.SearchStrategy[Model]:
    """Random models K = K_S − q̄·K_A: K_S from ``spd_matrices``, K_A with entries
    in −3..=3 (symmetric when ``symmetric``, so the stability classes are
    invariant under ``Model.transform``), one load case ``alpha``. ``dofs`` is a
    number or an inclusive range ``(lo, hi)``."""
    lo, hi = (dofs, dofs) if isinstance(dofs, int) else dofs

    def of_size(n: int) -> st.SearchStrategy[Model]:
        aero = matrices(n).map(_symmetric) if symmetric else matrices(n)
        rhs = st.lists(st.integers(-3, 3), min_size=n, max_size=n)
        return st.tuples(spd_matrices(n), aero, rhs).map(lambda p: loads(_model_text(*p)))

    return st.integers(lo, hi).flatmap(of_size)


def same_roots(a: Model, b: Model) -> Union[str, None]:
    """None when ``a`` and ``b`` have proportional characteristic polynomials and the
    same certified real roots (and, when both K are symmetric, the same classes,
    indices and divergence); otherwise what differs (the library's ``same_roots``)."""
    return a._native.same_roots(b._native)


def assert_same_roots(a: Model, b: Model) -> None:
    """Raises ``AssertionError`` with what differs unless ``same_roots(a, b)`` holds."""
    why = same_roots(a, b)
    if why is not None:
        raise AssertionError(f"the models {a.title!r} and {b.title!r} differ: {why}")
