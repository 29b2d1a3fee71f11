"""The reachability kernel against independent linear programs and its own pairwise form."""

import numpy as np
import pytest
from scipy.optimize import linprog

from hsarm_core.motion.reachability import Unreachable, _pairs, _walk, solve_reachability


def _random_rows(rng, N, m):
    alpha = rng.normal(size=(N, m))
    alpha[rng.random((N, m)) < 0.2] = 0.0  # some rows bound x alone
    beta = rng.normal(size=(N, m))
    gamma = rng.uniform(0.2, 3.0, (N, m))
    alpha[:, 0], beta[:, 0], gamma[:, 0] = 0.0, 1.0, rng.uniform(1.0, 10.0, N)  # a speed cap
    return alpha, beta, gamma


def _lp_sets(alpha, beta, gamma, delta, x_end):
    """K_i = {x_i >= 0 : exists u_i with the rows and x_i + 2 d_i u_i in K_{i+1}}, by LP."""
    N = delta.size
    K = np.empty((N + 1, 2))
    K[N] = x_end
    for i in range(N - 1, -1, -1):
        # variables (u, x): rows a u + b x <= g; lo <= x + 2 d u <= hi; x >= 0
        d2 = 2.0 * delta[i]
        A = np.vstack([np.c_[alpha[i], beta[i]], [d2, 1.0], [-d2, -1.0]])
        b = np.r_[gamma[i], K[i + 1, 1], -K[i + 1, 0]]
        bounds = [(None, None), (0.0, None)]
        ends = []
        for sign in (1.0, -1.0):
            res = linprog([0.0, sign], A_ub=A, b_ub=b, bounds=bounds, method="highs")
            if res.status == 2:
                return K, i
            ends.append(res.x[1])
        K[i] = ends
    return K, None


@pytest.mark.parametrize("seed", range(40))
def test_controllable_sets_and_profile_against_linear_programs(seed):
    rng = np.random.default_rng(seed)
    N, m = int(rng.integers(3, 12)), int(rng.integers(3, 25))
    alpha, beta, gamma = _random_rows(rng, N, m)
    delta = rng.uniform(0.5, 1.5, N) / N
    K_lp, empty = _lp_sets(alpha, beta, gamma, delta, 0.0)
    if empty is not None:
        with pytest.raises(Unreachable) as exc:
            solve_reachability(alpha, beta, gamma, delta, 0.0, 0.0, np.inf)
        assert exc.value.index == empty
        return
    sol = solve_reachability(alpha, beta, gamma, delta, 0.0, 0.0, np.inf)
    np.testing.assert_allclose(sol.controllable, K_lp, rtol=1e-7, atol=1e-9)
    # the greedy pass: each u_i the largest admissible that stays in K_{i+1}
    for i in range(N):
        A = np.c_[alpha[i], beta[i]]
        assert np.all(A @ [sol.u[i], sol.x[i]] <= gamma[i] + 1e-9 * (1 + np.abs(gamma[i])))
        d2 = 2.0 * delta[i]
        res = linprog(
            [-1.0],
            A_ub=np.r_[alpha[i], d2, -d2][:, None],
            b_ub=np.r_[
                gamma[i] - beta[i] * sol.x[i], K_lp[i + 1, 1] - sol.x[i], sol.x[i] - K_lp[i + 1, 0]
            ],
            bounds=[(None, None)],
            method="highs",
        )
        assert sol.u[i] == pytest.approx(res.x[0], rel=1e-7, abs=1e-9)


def test_the_walk_gives_the_pairwise_interval():
    rng = np.random.default_rng(3)
    checked = 0
    for _ in range(2000):
        m = int(rng.integers(2, 30))
        P, Q = rng.normal(size=m), rng.normal(size=m)
        kind = rng.choice(np.array([-1, 0, 1], np.int8), m)
        lo_x, hi_x = 0.0, float(rng.uniform(0.5, 5.0))
        lo_ref, hi_ref = _pairs(P, Q, kind, lo_x, hi_x)
        hi = _walk(P, Q, kind, hi_x, lo_x, -1.0)
        if not hi_ref >= lo_ref:
            assert not hi >= lo_x or not _walk(P, Q, kind, lo_x, hi, 1.0) <= hi
            continue
        lo = _walk(P, Q, kind, lo_x, hi, 1.0)
        assert (lo, hi) == pytest.approx((lo_ref, hi_ref), rel=1e-12, abs=1e-12)
        checked += 1
    assert checked > 300
