"""The learning controller between blocks of the compiled kernel: the one place the learner
(:mod:`fogwind.tension.learning`) meets the loops (:mod:`fogwind.tension.kernel`).

Used by the scenario runner (:func:`fogwind.tension.simulate.run_scenario`) and by the
machine twin's tension link (:class:`fogwind.machine.tension_link.KernelTension`), which
also resets the memory where the twin changes what repeats (a layer, a swap, a state).
"""

from __future__ import annotations

import numpy as np

from fogwind.tension import kernel as K
from fogwind.tension.learning import RepetitiveLearner


def step_with_learning(learner: RepetitiveLearner, x: np.ndarray, p: np.ndarray, c: np.ndarray, flags: np.ndarray,
                       f_p: np.ndarray, ff: np.ndarray, noise: np.ndarray, out: np.ndarray, theta: np.ndarray,
                       omega: np.ndarray, dt: float) -> tuple[int, int, np.ndarray]:
    """Advance the kernel by ``len(f_p)`` control periods of ``dt`` [s] with ``learner``
    correcting loop 2's set point (``flags``' set tension [N] plus the memory's bin) one
    ``update_period_s`` block at a time; each block's mean measured tension error [N]
    (``T_set - load cell``, the rows the kernel records) teaches the memory.

    ``x, p, c, flags, f_p, ff, noise, out`` as :func:`fogwind.tension.kernel.step_closed_loop`
    (``x`` and ``out`` mutated, ``flags`` not); ``theta`` [rad] and ``omega`` [rad/s]: the
    shaft's angle and speed at each period. Returns (rows written, the period the kernel
    diverged at or -1, the correction [N] applied at each written row).
    """
    n = f_p.shape[0]
    flags = flags.copy()
    t_set = float(flags[K.F_TSET])
    upd = max(1, int(round(learner.cfg.update_period_s / dt)))
    applied = np.zeros(out.shape[0])
    rows = 0
    for k0 in range(0, n, upd):
        k1 = min(n, k0 + upd)
        corr = learner.correction(float(theta[k0]), float(omega[k0]))
        flags[K.F_TSET] = t_set + corr
        r, div = K.step_closed_loop(x, p, c, flags, f_p[k0:k1], ff[k0:k1], noise[k0:k1], out[rows:])
        applied[rows:rows + r] = corr
        if r:
            learner.observe(float(theta[k0]), float(omega[k0]), t_set - float(out[rows:rows + r, K.O_TMEAS].mean()))
        rows += r
        if div >= 0:
            return rows, k0 + div, applied[:rows]
    return rows, -1, applied[:rows]
