"""The compiled (CasADi JIT, zero-copy buffers) evaluator against the NumPy path."""

import numpy as np
import pytest

import hsarm_core as hc
from hsarm_core.compiled import CompiledDynamics, _blocks, compiled_dynamics
from hsarm_core.errors import SolverError

N = 20_000  # > 2 blocks of 8192 rows, and a remainder of 3616 = 2048 + 1024 + 512 + 32


@pytest.fixture(scope="module")
def cd(thesis_arm):
    return compiled_dynamics(thesis_arm)


@pytest.fixture(scope="module")
def batch(thesis_arm):
    rng = np.random.default_rng(7)
    q = rng.uniform(thesis_arm.lower, thesis_arm.upper, (N, 6))
    return q, rng.normal(size=(N, 6)), rng.normal(size=(N, 6))


def test_backend_is_reported(cd):
    assert cd.backend in ("jit", "vm")
    assert cd.backend_reason
    if cd.backend == "jit":
        assert "gcc" in cd.backend_reason


def test_batched_agrees_with_numpy_to_1e_12(cd, thesis_arm, batch):
    q, qd, qdd = batch
    arm = thesis_arm
    np.testing.assert_allclose(cd.mass_matrix(q), hc.mass_matrix(arm, q), rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        cd.inverse_dynamics(q, qd, qdd), hc.inverse_dynamics(arm, q, qd, qdd), rtol=0, atol=1e-12
    )
    np.testing.assert_allclose(
        cd.bias_forces(q, qd), hc.bias_forces(arm, q, qd), rtol=0, atol=1e-12
    )
    np.testing.assert_allclose(
        cd.gravity_torques(q), hc.gravity_torques(arm, q), rtol=0, atol=1e-12
    )
    np.testing.assert_allclose(
        cd.forward_kinematics(q), hc.forward_kinematics(arm, q), rtol=0, atol=1e-12
    )
    M, b = cd.mass_and_bias(q, qd)
    np.testing.assert_array_equal(M, cd.mass_matrix(q))
    np.testing.assert_array_equal(b, cd.bias_forces(q, qd))


def test_forward_dynamics(cd, thesis_arm, batch):
    """qdd agrees to the conditioning of M, and inverts inverse dynamics."""
    q, qd, qdd = batch
    tau = hc.inverse_dynamics(thesis_arm, q, qd, qdd)
    got = cd.forward_dynamics(q, qd, tau)
    ref = hc.forward_dynamics(thesis_arm, q, qd, tau)
    cond = np.linalg.cond(hc.mass_matrix(thesis_arm, q))
    scale = np.abs(ref).max(axis=1) * cond * 1e-14
    assert np.all(np.abs(got - ref).max(axis=1) <= scale + 1e-13)
    np.testing.assert_allclose(got, qdd, rtol=0, atol=1e-8)


def test_single_configuration(cd, thesis_arm, batch):
    q, qd, qdd = (x[3] for x in batch)
    M = cd.mass_matrix(q)
    assert M.shape == (6, 6)
    np.testing.assert_allclose(M, hc.mass_matrix(thesis_arm, q), rtol=0, atol=1e-12)
    tau = cd.inverse_dynamics(q, qd, qdd)
    assert tau.shape == (6,)
    np.testing.assert_allclose(tau, hc.inverse_dynamics(thesis_arm, q, qd, qdd), atol=1e-12)
    T = cd.forward_kinematics(list(q))  # any array-like
    np.testing.assert_allclose(T, hc.forward_kinematics(thesis_arm, q), rtol=0, atol=1e-12)
    # results are copies, not views of the internal buffer
    M2 = cd.mass_matrix(batch[0][4])
    assert not np.shares_memory(M, M2)
    np.testing.assert_allclose(M, hc.mass_matrix(thesis_arm, q), rtol=0, atol=1e-12)
    # a batch of one keeps its batch axis; an empty batch is empty
    assert cd.mass_matrix(q[None]).shape == (1, 6, 6)
    assert cd.inverse_dynamics(np.empty((0, 6)), np.empty((0, 6)), np.empty((0, 6))).shape == (0, 6)


def test_layouts_and_validation(cd, batch):
    q = batch[0][:100]
    np.testing.assert_array_equal(cd.mass_matrix(np.asfortranarray(q)), cd.mass_matrix(q))
    np.testing.assert_array_equal(
        cd.forward_kinematics(q[::2]), cd.forward_kinematics(np.ascontiguousarray(q[::2]))
    )
    with pytest.raises(hc.ModelError, match=r"q: expected shape \(6,\) or \(N, 6\), got \(5,\)"):
        cd.mass_matrix(np.zeros(5))
    with pytest.raises(hc.ModelError, match=r"qd: expected shape \(100, 6\) like q, got \(99, 6\)"):
        cd.inverse_dynamics(q, q[:99], q)
    with pytest.raises(hc.ModelError, match=r"qdd: expected shape \(6,\) like q, got \(1, 6\)"):
        cd.inverse_dynamics(q[0], q[0], q[:1])
    with pytest.raises(hc.ModelError, match="block_size: must be a positive integer"):
        CompiledDynamics(hc.load_arm("thesis"), block_size=0)


def test_blocks_cover_the_batch_with_few_sizes():
    for n_rows in (0, 1, 5, 63, 64, 65, 1000, 20_000):
        blocks = _blocks(n_rows, 64)
        assert sum(size for _, size in blocks) == n_rows
        assert [start for start, _ in blocks] == list(np.cumsum([0] + [s for _, s in blocks])[:-1])
        assert all(size == 64 or (size & (size - 1)) == 0 for _, size in blocks)


def test_small_blocks_and_the_virtual_machine(thesis_arm, batch):
    q, qd, qdd = (x[:1000] for x in batch)
    small = CompiledDynamics(thesis_arm, block_size=64)
    np.testing.assert_allclose(
        small.mass_matrix(q), hc.mass_matrix(thesis_arm, q), rtol=0, atol=1e-12
    )
    vm = CompiledDynamics(thesis_arm, jit=False)
    assert vm.backend == "vm" and "jit=False" in vm.backend_reason
    np.testing.assert_allclose(
        vm.inverse_dynamics(q, qd, qdd), hc.inverse_dynamics(thesis_arm, q, qd, qdd), atol=1e-12
    )


def test_no_compiler_falls_back_loudly_or_raises(thesis_arm):
    with pytest.warns(RuntimeWarning, match="CasADi virtual machine"):
        cd = CompiledDynamics(thesis_arm, compiler="/nonexistent/cc")
    assert cd.backend == "vm" and "/nonexistent/cc" in cd.backend_reason
    q = np.zeros(6)
    np.testing.assert_allclose(cd.gravity_torques(q), hc.gravity_torques(thesis_arm, q), atol=1e-12)
    with pytest.raises(SolverError, match=r"jit=True but CasADi JIT with '/nonexistent/cc' failed"):
        CompiledDynamics(thesis_arm, jit=True, compiler="/nonexistent/cc")


def test_cache_is_keyed_by_content(cd, thesis_arm, batch):
    assert compiled_dynamics(hc.load_arm("thesis")) is cd  # equal arms share the functions
    heavier = thesis_arm.with_payload(1.0)
    other = compiled_dynamics(heavier)
    assert other is not cd
    q = batch[0][:50]
    np.testing.assert_allclose(other.mass_matrix(q), hc.mass_matrix(heavier, q), atol=1e-12)
    assert np.abs(other.mass_matrix(q) - cd.mass_matrix(q)).max() > 1e-3
    assert compiled_dynamics(thesis_arm, jit=False) is not cd  # options are part of the key


def test_numpy_blocks_match_unblocked_evaluation(thesis_arm, batch):
    """The NumPy path evaluates long batches in blocks of rows: same numbers, bit for bit."""
    q, qd, qdd = batch
    whole = hc.mass_matrix(thesis_arm, q)
    parts = np.concatenate([hc.mass_matrix(thesis_arm, q[s : s + 1000]) for s in range(0, N, 1000)])
    np.testing.assert_array_equal(whole, parts)
    tau = hc.inverse_dynamics(thesis_arm, q, qd, qdd)
    tau_parts = np.concatenate(
        [
            hc.inverse_dynamics(thesis_arm, *(x[s : s + 1000] for x in batch))
            for s in range(0, N, 1000)
        ]
    )
    np.testing.assert_array_equal(tau, tau_parts)
    T = hc.forward_kinematics(thesis_arm, q)
    np.testing.assert_array_equal(T[-1000:], hc.forward_kinematics(thesis_arm, q[-1000:]))
    J = hc.jacobian(thesis_arm, q)
    np.testing.assert_array_equal(J[:1000], hc.jacobian(thesis_arm, q[:1000]))


def test_path_terms_are_the_affine_torque_of_a_path(cd, thesis_arm, batch):
    """``tau = a u + b x + g`` along a path: the fused terms against three NumPy
    inverse-dynamics evaluations, and their sum against the torque at one (u, x)."""
    q, dq, ddq = (b[:500] for b in batch)
    arm, zero = thesis_arm, np.zeros_like(q)
    a, b, g = cd.path_terms(q, dq, ddq)
    g_ref = hc.inverse_dynamics(arm, q, zero, zero)
    np.testing.assert_allclose(g, g_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(a, hc.inverse_dynamics(arm, q, zero, dq) - g_ref, atol=1e-11)
    np.testing.assert_allclose(b, hc.inverse_dynamics(arm, q, dq, ddq) - g_ref, atol=1e-11)
    u, x = 3.0, 2.5  # s_ddot, s_dot^2: q_dot = q' sqrt(x), q_ddot = q' u + q'' x
    tau = hc.inverse_dynamics(arm, q, dq * np.sqrt(x), dq * u + ddq * x)
    np.testing.assert_allclose(a * u + b * x + g, tau, rtol=0, atol=1e-10)
