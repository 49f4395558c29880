"""Hypothesis properties through Python: coordinate invariance with the
strategies of ``aeropoly.testing``, and exact numbers round-tripping."""

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

import aeropoly
from aeropoly.testing import assert_same_roots, invertible, models, row_operations, unimodular

SETTINGS = settings(max_examples=25, deadline=None)


def det(m):
    """Laplace expansion: fine for the 1–3 dof matrices drawn here."""
    if len(m) == 1:
        return m[0][0]
    return sum((-1) ** j * m[0][j] * det([row[:j] + row[j + 1 :] for row in m[1:]]) for j in range(len(m)))


@SETTINGS
@given(st.integers(1, 4).flatmap(unimodular))
def test_unimodular_has_det_plus_or_minus_one(t):
    assert det(t) in (1, -1)


@SETTINGS
@given(st.integers(1, 3).flatmap(lambda n: st.tuples(st.just(n), row_operations(n))))
def test_row_operations_index_rows(n_ops):
    n, ops = n_ops
    assert len(ops) <= 3 * n
    assert all(0 <= i < n and 0 <= j < n and -2 <= c <= 2 for i, j, c, _ in ops)


@SETTINGS
@given(models(dofs=(1, 3), symmetric=True), invertible(3))
def test_congruence_keeps_roots_and_classes_of_symmetric_models(m, t):
    n = m.size
    block = [row[:n] for row in t[:n]]
    if det(block) == 0:
        block = [[int(i == j) for j in range(n)] for i in range(n)]
    moved = m.transform(block)
    assert_same_roots(m, moved)
    # Δ' = det(T)² Δ, coefficient by coefficient.
    d2 = det(block) ** 2
    assert moved.analyze().characteristic == [d2 * c for c in m.analyze().characteristic]


@SETTINGS
@given(models(dofs=2), unimodular(2))
def test_unimodular_change_keeps_roots_of_any_model(m, t):
    assert_same_roots(m, m.transform(t))


@SETTINGS
@given(
    st.fractions(max_denominator=10**12).filter(lambda q: abs(q) < 10**9),
    st.sampled_from(["fraction", "string", "int-or-fraction"]),
)
def test_fractions_round_trip(q, form):
    value = {"fraction": q, "string": str(q), "int-or-fraction": q.numerator if q.denominator == 1 else q}[form]
    a = aeropoly.loads('dofs = ["a"]\nfree = ["c"]\nstiffness = [["c - qbar"]]\n').analyze(set={"c": value})
    assert a.characteristic == [q, Fraction(-1)]
    (root,) = a.real_roots
    assert root.exact == q and root.bracket == (q, q)
