"""The theory monitor's faster bookkeeping computes the same numbers as the plain forms."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from uavgent.inner.graph import incidence_matrix, radius_graph
from uavgent.theory import bounds as th
from uavgent.theory.monitor import _edge_error

_pieces = st.lists(
    st.tuples(st.lists(st.floats(0.0, 0.3), min_size=0, max_size=9), st.booleans()),
    min_size=1,
    max_size=12,
)


@settings(max_examples=80, deadline=None)
@given(pieces=_pieces, lam=st.floats(0.05, 3.0), extra=st.floats(0.0, 5.0))
def test_fold_equals_then_piece_by_piece(pieces, lam, extra):
    lam_max = lam + extra
    one = th.DiscreteBound()
    for sizes, cont in pieces:
        one = one.then(np.asarray(sizes, dtype=float), lam, lam_max, 1.3, continues=cont)
    folded = th.DiscreteBound().fold(pieces, lam, lam_max, 1.3)
    assert folded == one  # bit for bit: decay, forcing, hold, elapsed, steps


def _naive_gain_s(modes, gain, pieces):
    """ModalForcing as it was: every row multiplied at every closed hold."""
    rows, hold = [], 0.0
    rho = lambda h: np.abs(1.0 - gain * h * modes)  # noqa: E731
    for sizes, cont in pieces:
        for i, h in enumerate(sizes):
            if i == 0 and cont and hold > 0:
                hold += h
                continue
            if hold > 0:
                r = rho(hold)
                rows = [row * r for row in rows]
                rows.append(np.full(modes.size, hold))
            hold = h
    r = rho(hold) if hold > 0 else np.ones(modes.size)
    total = sum(float(np.max(np.sqrt(modes) * row * r)) for row in rows)
    return total + hold * float(np.sqrt(modes).max())


@settings(max_examples=80, deadline=None)
@given(
    pieces=_pieces,
    modes=st.lists(st.floats(0.05, 30.0), min_size=1, max_size=8),
    gain=st.floats(0.2, 2.0),
)
def test_modal_forcing_equals_the_row_by_row_form(pieces, modes, gain):
    m = np.asarray(modes)
    mf = th.ModalForcing(m, gain)
    half = len(pieces) // 2
    mf.add_many(pieces[:half])
    mf.gain_s()  # a read in the middle folds part of the holds
    for sizes, cont in pieces[half:]:
        mf.add(np.asarray(sizes, dtype=float), continues=cont)
    assert mf.gain_s() == _naive_gain_s(m, gain, pieces)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), n=st.integers(1, 12), nb=st.integers(0, 3))
def test_edge_error_by_index_equals_the_incidence_product(seed, n, nb):
    rng = np.random.default_rng(seed)
    p = rng.uniform(-10, 10, (n, 3))
    q = rng.uniform(-10, 10, (nb, 3))
    g = radius_graph(p, q, 8.0, anchored=rng.random(n) < 0.5)
    if g.n_edges == 0:
        return
    pr = p + rng.normal(0, 1, p.shape)
    nodes = np.vstack([p, q, pr[g.anchored]])
    refs = np.vstack([pr, q, pr[g.anchored]])
    inc = incidence_matrix(g)
    want = th.edge_error(inc, nodes, refs, n)
    got = _edge_error(inc, g.all_edges(), nodes, refs, n)
    np.testing.assert_array_equal(got, want)


def test_scalar_argument_checks_keep_their_errors():
    for bad in (float("nan"), float("inf"), -1.0):
        try:
            th.euler_contraction(0.1, bad, 2.0)
        except ValueError as exc:
            assert "lam" in str(exc)
        else:  # pragma: no cover
            raise AssertionError(f"lam = {bad} accepted")
    assert float(th.euler_contraction(0.1, 1, 2, 1)) == float(
        th.euler_contraction(np.float64(0.1), 1.0, 2.0, 1.0)
    )
