"""Compiled, batched evaluation of an arm's dynamics: the same expressions through CasADi.

:func:`hsarm_core.dynamics.mass_matrix` and friends evaluate a batch with NumPy one
scalar expression at a time. This module builds the **same** expressions once on a
CasADi ``SX`` symbol (``mass_matrix(arm, ca.SX.sym("q", n))``), compiles them to C
with CasADi's just-in-time compiler (``gcc -O2`` by default, set up in
:mod:`hsarm_core.casadi_tools` for this module and the simulation plant alike) and evaluates them over
a batch with ``Function.map``, reading and writing NumPy memory directly through
``Function.buffer()`` (no ``DM`` conversions: for 100,000 mass matrices the copy out
of a ``DM`` alone costs several times the evaluation).

Layout: CasADi is column-major, so a C-order ``(N, n)`` array *is* the ``(n, N)``
input of the mapped function, and a C-order ``(N, r, c)`` output holds the transposes
of the ``(r, c)`` results; the functions are therefore built on the transposed
expressions and the caller sees ordinary C-order ``(N, r, c)`` arrays.

Without a working compiler the CasADi virtual machine evaluates the same functions
(several times slower); :attr:`CompiledDynamics.backend` says which one ran and
:attr:`CompiledDynamics.backend_reason` why. A single configuration goes through a
persistent buffer on the unmapped function, so one call costs microseconds (what a
closed-loop simulation needs at every integration step).
"""

from __future__ import annotations

import collections
import hashlib
import threading
import time
import warnings
from collections.abc import Callable, Sequence
from typing import Any, Literal

import casadi as ca
import numpy as np

from .arm import Arm
from .casadi_tools import DEFAULT_COMPILER, DEFAULT_FLAGS, jit_function, probe_jit, spd_solve
from .errors import ModelError, SolverError

__all__ = ["FUNCTIONS", "CompiledDynamics", "compiled_dynamics"]

Backend = Literal["jit", "vm"]

# name -> (input names, output shapes as functions of n)
FUNCTIONS: dict[str, tuple[tuple[str, ...], tuple[Callable[[int], tuple[int, ...]], ...]]] = {
    "mass_matrix": (("q",), (lambda n: (n, n),)),
    "inverse_dynamics": (("q", "qd", "qdd"), (lambda n: (n,),)),
    "bias_forces": (("q", "qd"), (lambda n: (n,),)),
    "gravity_torques": (("q",), (lambda n: (n,),)),
    "forward_dynamics": (("q", "qd", "tau"), (lambda n: (n,),)),
    "mass_and_bias": (("q", "qd"), (lambda n: (n, n), lambda n: (n,))),
    "forward_kinematics": (("q",), (lambda n: (4, 4),)),
    "path_terms": (("q", "qd", "qdd"), (lambda n: (n,), lambda n: (n,), lambda n: (n,))),
}


def _expressions(arm: Arm, name: str) -> tuple[list[ca.SX], list[ca.SX]]:
    """Symbolic inputs and (transposed, for column-major storage) outputs of one function."""
    from .dynamics import (
        bias_forces,
        gravity_torques,
        inverse_dynamics,
        mass_matrix,
    )
    from .kinematics import forward_kinematics

    n = arm.n_joints
    syms = {s: ca.SX.sym(s, n) for s in ("q", "qd", "qdd", "tau")}
    q, qd = syms["q"], syms["qd"]
    if name == "mass_matrix":
        outs = [mass_matrix(arm, q).T]
    elif name == "inverse_dynamics":
        outs = [inverse_dynamics(arm, q, qd, syms["qdd"])]
    elif name == "bias_forces":
        outs = [bias_forces(arm, q, qd)]
    elif name == "gravity_torques":
        outs = [gravity_torques(arm, q)]
    elif name == "forward_dynamics":
        M = mass_matrix(arm, q)
        outs = [spd_solve(M, syms["tau"] - bias_forces(arm, q, qd))]
    elif name == "mass_and_bias":
        outs = [mass_matrix(arm, q).T, bias_forces(arm, q, qd)]
    elif name == "forward_kinematics":
        outs = [forward_kinematics(arm, q).T]
    elif name == "path_terms":  # tau = a u + b x + g along a path (time_optimal)
        zero = ca.SX.zeros(n)
        outs = [
            inverse_dynamics(arm, q, zero, qd, gravity=False),
            inverse_dynamics(arm, q, qd, syms["qdd"], gravity=False),
            gravity_torques(arm, q),
        ]
        outs = list(ca.cse(outs))
    else:  # pragma: no cover - guarded by FUNCTIONS
        raise ModelError(f"function: unknown {name!r} (known: {', '.join(FUNCTIONS)})")
    return [syms[s] for s in FUNCTIONS[name][0]], outs


class _Evaluator:
    """One compiled function: a persistent single-configuration buffer and mapped blocks."""

    def __init__(self, fun: ca.Function, n: int, out_shapes: tuple[tuple[int, ...], ...]):
        self.fun = fun
        self.n = n
        self.n_in = fun.n_in()
        self.out_shapes = out_shapes
        self._maps: dict[int, tuple[Any, Callable[[], Any]]] = {}
        self.args = [np.zeros(n) for _ in range(self.n_in)]
        self.res = [np.zeros(s) for s in out_shapes]
        self.buf, self.trigger = fun.buffer()
        for i, a in enumerate(self.args):
            self.buf.set_arg(i, memoryview(a))
        for i, r in enumerate(self.res):
            self.buf.set_res(i, memoryview(r))

    def mapped(self, size: int) -> tuple[Any, Callable[[], Any]]:
        """Buffer and trigger of ``fun.map(size)`` (its own buffer even for size 1)."""
        if size not in self._maps:
            self._maps[size] = self.fun.map(size, "serial").buffer()
        return self._maps[size]


def _blocks(N: int, block: int) -> list[tuple[int, int]]:
    """``(start, size)`` covering range(N): full blocks, then the rest in powers of two.

    The powers of two bound the number of distinct mapped functions to log2(block) + 1
    whatever N the caller uses.
    """
    out, start = [], 0
    while N - start >= block:
        out.append((start, block))
        start += block
    size = block // 2
    while start < N:
        while size > N - start:
            size //= 2
        out.append((start, size))
        start += size
    return out


class CompiledDynamics:
    """Batched, compiled evaluation of one arm's kinematics and dynamics.

    Every method takes DH joint arrays of shape ``(n,)`` (one configuration) or
    ``(N, n)`` (a batch) and returns NumPy arrays of the matching shape; values agree
    with :mod:`hsarm_core.dynamics` and :mod:`hsarm_core.kinematics` to rounding error
    (the same expressions; drive inertia included, DH coordinates). Functions are
    compiled on first use. A lock serialises evaluations, so one object may be
    shared between threads (they then take turns).

    Parameters
    ----------
    arm : Arm
    jit : bool or None
        ``None`` (default): compile if a compiler works, else warn and use the CasADi
        virtual machine. ``True``: compile or raise :class:`SolverError`. ``False``:
        the virtual machine.
    compiler : str
        The C compiler command CasADi's ``shell`` JIT calls.
    flags : sequence of str
        Compiler flags.
    block_size : int
        Batch rows per mapped evaluation (cache-sized blocks).

    Attributes
    ----------
    backend : {'jit', 'vm'}
        What evaluates the functions.
    backend_reason : str
        Which compiler and flags, or why the JIT was not used.
    compile_seconds : dict of str to float
        Build (and compile) time of each function built so far [s].

    Examples
    --------
    >>> import numpy as np, hsarm_core as hc
    >>> from hsarm_core.compiled import compiled_dynamics
    >>> arm = hc.load_arm("thesis")
    >>> cd = compiled_dynamics(arm)
    >>> q = np.random.default_rng(0).uniform(arm.lower, arm.upper, (1000, 6))
    >>> bool(np.allclose(cd.mass_matrix(q), hc.mass_matrix(arm, q), rtol=0, atol=1e-12))
    True
    """

    def __init__(
        self,
        arm: Arm,
        *,
        jit: bool | None = None,
        compiler: str = DEFAULT_COMPILER,
        flags: Sequence[str] = DEFAULT_FLAGS,
        block_size: int = 8192,
    ):
        if not isinstance(block_size, int) or block_size < 1:
            raise ModelError(f"block_size: must be a positive integer, got {block_size!r}")
        self.arm = arm
        self.n = arm.n_joints
        self.block_size = block_size
        self._flags = tuple(flags)
        self._compiler = compiler
        self._lock = threading.Lock()
        self._evaluators: dict[str, _Evaluator] = {}
        self.compile_seconds: dict[str, float] = {}
        if jit is False:
            self.backend: Backend = "vm"
            self.backend_reason = "CasADi virtual machine (jit=False)"
            return
        ok, reason = probe_jit(compiler, self._flags)
        if ok:
            self.backend, self.backend_reason = "jit", reason
        elif jit:
            raise SolverError(f"jit=True but {reason}")
        else:
            self.backend, self.backend_reason = "vm", f"CasADi virtual machine ({reason})"
            warnings.warn(
                f"hsarm compiled dynamics: {reason}; evaluating with the CasADi virtual "
                "machine instead (several times slower)",
                RuntimeWarning,
                stacklevel=2,
            )

    # -- building ------------------------------------------------------------------
    def function(self, name: str) -> ca.Function:
        """The (compiled) single-configuration ``casadi.Function`` behind a method.

        Its outputs are the transposes of the results (column-major storage).
        """
        return self._evaluator(name).fun

    def _evaluator(self, name: str) -> _Evaluator:
        ev = self._evaluators.get(name)
        if ev is not None:
            return ev
        if name not in FUNCTIONS:
            raise ModelError(f"function: unknown {name!r} (known: {', '.join(FUNCTIONS)})")
        t0 = time.perf_counter()
        ins, outs = _expressions(self.arm, name)
        try:
            if self.backend == "jit":
                fun = jit_function(
                    name,
                    ins,
                    outs,
                    compiler=self._compiler,
                    flags=self._flags,
                    options={"jit_name": f"hsarm_{name}"},
                )
            else:
                fun = ca.Function(name, ins, outs)
        except RuntimeError as exc:
            raise SolverError(f"{name}: CasADi could not build the function: {exc}") from exc
        shapes = tuple(shape(self.n) for shape in FUNCTIONS[name][1])
        ev = _Evaluator(fun, self.n, shapes)
        self.compile_seconds[name] = time.perf_counter() - t0
        self._evaluators[name] = ev
        return ev

    # -- evaluation ----------------------------------------------------------------
    def _inputs(self, name: str, values: Sequence[Any]) -> tuple[list[np.ndarray], int | None]:
        n = self.n
        arrays, N = [], None
        batched = None
        for label, v in zip(FUNCTIONS[name][0], values, strict=True):
            a = np.asarray(v, dtype=float)
            if a.ndim == 1 and a.shape[0] == n:
                rows = None
            elif a.ndim == 2 and a.shape[1] == n:
                rows = a.shape[0]
            else:
                raise ModelError(f"{label}: expected shape ({n},) or (N, {n}), got {a.shape}")
            if batched is None:
                batched, N = rows is not None, rows
            elif rows != N:
                raise ModelError(
                    f"{label}: expected shape {(n,) if N is None else (N, n)} like "
                    f"{FUNCTIONS[name][0][0]}, got {a.shape}"
                )
            arrays.append(a)
        return arrays, N

    def _call(self, name: str, *values: Any) -> tuple[np.ndarray, ...]:
        ev = self._evaluator(name)
        arrays, N = self._inputs(name, values)
        with self._lock:
            if N is None:
                for dst, src in zip(ev.args, arrays, strict=True):
                    dst[...] = src
                ev.trigger()
                return tuple(r.copy() for r in ev.res)
            arrays = [np.ascontiguousarray(a) for a in arrays]
            outs = tuple(np.empty((N, *s)) for s in ev.out_shapes)
            for start, size in _blocks(N, self.block_size):
                buf, trigger = ev.mapped(size)
                stop = start + size
                for i, a in enumerate(arrays):
                    buf.set_arg(i, memoryview(a[start:stop]))
                for i, o in enumerate(outs):
                    buf.set_res(i, memoryview(o[start:stop]))
                trigger()
            return outs

    def mass_matrix(self, q: Any) -> np.ndarray:
        """M(q) of (2.2.2), docs/source.md §2.1, drive inertia included (DH coordinates).

        Parameters
        ----------
        q : ndarray, shape (n,) or (N, n) [rad]

        Returns
        -------
        M : ndarray, shape (n, n) or (N, n, n) [kg m^2]
        """
        return self._call("mass_matrix", q)[0]

    def inverse_dynamics(self, q: Any, qd: Any, qdd: Any) -> np.ndarray:
        """``tau = M qdd + C qd + tau_g`` of (2.2.2), docs/source.md §2.1.

        Parameters
        ----------
        q, qd, qdd : ndarray, shape (n,) or (N, n) [rad, rad/s, rad/s^2]

        Returns
        -------
        tau : ndarray, shape (n,) or (N, n) [N m]
        """
        return self._call("inverse_dynamics", q, qd, qdd)[0]

    def path_terms(self, q: Any, dq: Any, ddq: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The affine torque terms of a path ``q(s)``: ``tau = a s_ddot + b s_dot^2 + g``
        with ``a = M q'``, ``b = M q'' + C(q, q') q'``, ``g = tau_g`` ((2.2.2),
        docs/source.md §2.1), in one compiled pass sharing the kinematics.

        Parameters
        ----------
        q, dq, ddq : ndarray, shape (n,) or (N, n)
            The path and its first two ``s``-derivatives [rad].

        Returns
        -------
        a, b, g : ndarray, shape (n,) or (N, n) [N m]
        """
        a, b, g = self._call("path_terms", q, dq, ddq)
        return a, b, g

    def bias_forces(self, q: Any, qd: Any) -> np.ndarray:
        """``C(q, qd) qd + tau_g(q)`` [N m], shape (n,) or (N, n)."""
        return self._call("bias_forces", q, qd)[0]

    def gravity_torques(self, q: Any) -> np.ndarray:
        """``tau_g(q)`` [N m], shape (n,) or (N, n)."""
        return self._call("gravity_torques", q)[0]

    def forward_dynamics(self, q: Any, qd: Any, tau: Any) -> np.ndarray:
        """``qdd = M^-1 (tau - C qd - tau_g)`` [rad/s^2], shape (n,) or (N, n).

        ``tau`` are DH joint torques [N m]; the solve is part of the compiled expression.
        """
        return self._call("forward_dynamics", q, qd, tau)[0]

    def mass_and_bias(self, q: Any, qd: Any) -> tuple[np.ndarray, np.ndarray]:
        """``(M, C qd + tau_g)`` in one evaluation (what an integrator step needs)."""
        M, b = self._call("mass_and_bias", q, qd)
        return M, b

    def forward_kinematics(self, q: Any) -> np.ndarray:
        """Tool pose of (4.2.1), docs/source.md §5.3 [m], shape (4, 4) or (N, 4, 4)."""
        return self._call("forward_kinematics", q)[0]


def _arm_key(arm: Arm) -> str:
    """A digest of everything the compiled expressions depend on (not names or notes)."""
    h = hashlib.sha256()

    def put(*xs: Any) -> None:
        for x in xs:
            h.update(np.asarray(x, dtype=float).tobytes() if not isinstance(x, str) else x.encode())
            h.update(b"|")

    for nd in arm.nodes:
        put(nd.name, float(nd.parent), nd.R_fix, nd.p_fix, nd.coefficients, nd.offset)
    for b in arm.bodies:
        put(b.frame, b.mass, b.com, b.inertia)
    put(arm.tool, arm.gravity, arm.actuator_matrix, arm.actuator_offset)
    put([j.reflected_inertia for j in arm.joints])
    return h.hexdigest()


_CACHE: collections.OrderedDict[tuple[Any, ...], CompiledDynamics] = collections.OrderedDict()
_CACHE_LOCK = threading.Lock()
_CACHE_SIZE = 8


def compiled_dynamics(
    arm: Arm,
    *,
    jit: bool | None = None,
    compiler: str = DEFAULT_COMPILER,
    flags: Sequence[str] = DEFAULT_FLAGS,
    block_size: int = 8192,
) -> CompiledDynamics:
    """The :class:`CompiledDynamics` of an arm, cached per process.

    The cache is keyed by a digest of the arm's kinematic and inertial numbers (not
    its object identity or names), so two loads of the same preset share the
    compiled functions, and any changed mass, length or drive inertia compiles anew.
    The eight most recently used arms are kept.
    """
    if isinstance(flags, str) or not all(isinstance(f, str) for f in flags):
        raise ModelError(f"flags: expected a sequence of strings, got {flags!r}")
    key = (_arm_key(arm), jit, compiler, tuple(flags), block_size)
    with _CACHE_LOCK:
        cd = _CACHE.get(key)
        if cd is not None:
            _CACHE.move_to_end(key)
            return cd
    cd = CompiledDynamics(arm, jit=jit, compiler=compiler, flags=flags, block_size=block_size)
    with _CACHE_LOCK:
        _CACHE[key] = cd
        while len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    return cd
