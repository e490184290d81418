"""Timing of LinearModel against scipy.signal on a random stable 14-state model.

Run: ``.venv/bin/python benchmarks/linear_speed.py``. Prints times and ratios; not a test.

* ``frequency_response`` at 400 frequencies against ``scipy.signal.freqresp`` (one
  input-output pair; SciPy goes through the transfer-function polynomials);
* ``time_response`` for 5 s at 1 kHz (2 inputs) against ``scipy.signal.lsim`` (same
  first-order-hold discretisation; SciPy steps through a Python loop);
* ``mean_square_response`` against a bare ``scipy.linalg.solve_continuous_lyapunov`` call
  (which does not check reachability, stability or feed-through).

BLAS runs single-threaded here unless OPENBLAS_NUM_THREADS is set. "fresh" times build a new
LinearModel for every call, so they include the balancing and Schur form the model caches;
"warm" times reuse one model. On a busy machine the absolute times swing; the ratios less so.
"""

from __future__ import annotations

import os

# Small matrices: BLAS threads only add synchronisation (badly so on a busy 2-core machine).
# Set before NumPy loads; applies to both sides of every ratio.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import timeit  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402
import scipy.linalg as sla  # noqa: E402
import scipy.signal as ssig  # noqa: E402

from bondgraph_teach.analysis import LinearModel  # noqa: E402

# freqresp's polynomial route warns about its own numerator conditioning
warnings.filterwarnings("ignore", category=ssig.BadCoefficients)


def best(function, repeat: int = 7, number: int = 5) -> float:
    return min(timeit.repeat(function, repeat=repeat, number=number)) / number


def random_stable_model(n_pairs: int = 7, seed: int = 0):
    """A, B, C, D with 7 damped oscillators (0.5..20 Hz, zeta 0.05..0.5) in a random basis."""
    rng = np.random.default_rng(seed)
    blocks = []
    for omega, zeta in zip(2 * np.pi * np.geomspace(0.5, 20, n_pairs),
                           rng.uniform(0.05, 0.5, n_pairs), strict=True):
        wd = omega * np.sqrt(1 - zeta**2)
        blocks.append([[-zeta * omega, wd], [-wd, -zeta * omega]])
    T = rng.normal(size=(2 * n_pairs, 2 * n_pairs)) + 3 * np.eye(2 * n_pairs)
    A = T @ sla.block_diag(*blocks) @ np.linalg.inv(T)
    B = rng.normal(size=(2 * n_pairs, 2))
    C = rng.normal(size=(3, 2 * n_pairs))
    return A, B, C, np.zeros((3, 2))


def report(label: str, ours: float, warm: float, theirs: float, peer: str) -> None:
    print(f"{label:<34s} fresh {ours * 1e3:7.3f} ms  warm {warm * 1e3:7.3f} ms  "
          f"{peer} {theirs * 1e3:8.3f} ms  ratio (ours/peer) {ours / theirs:6.3f}")


def main() -> None:
    A, B, C, D = random_stable_model()
    model = LinearModel(A, B, C, D)
    freqs = np.logspace(-1, 2, 400)
    siso = ssig.StateSpace(A, B[:, :1], C[:1], D[:1, :1])

    H = model.frequency_response(freqs)
    _, H_scipy = ssig.freqresp(siso, 2 * np.pi * freqs)
    fresh = best(lambda: LinearModel(A, B, C, D).frequency_response(freqs))
    warm = best(lambda: model.frequency_response(freqs))
    peer = best(lambda: ssig.freqresp(siso, 2 * np.pi * freqs))
    report("frequency_response, 400 freqs", fresh, warm, peer, "freqresp")
    print(f"  largest relative difference to freqresp: {np.max(abs(H - H_scipy) / abs(H)):.1e}")

    t = np.arange(5001) * 1e-3
    U = np.column_stack([np.sin(2 * np.pi * 1.3 * t), np.sign(np.sin(2 * np.pi * 0.4 * t))])
    mimo = ssig.StateSpace(A, B, C, D)
    y = model.time_response(t, U).y
    _, y_scipy, _ = ssig.lsim(mimo, U, t)
    fresh = best(lambda: LinearModel(A, B, C, D).time_response(t, U), number=2)
    warm = best(lambda: model.time_response(t, U), number=2)
    peer = best(lambda: ssig.lsim(mimo, U, t), repeat=3, number=1)
    report("time_response, 5 s at 1 kHz", fresh, warm, peer, "lsim")
    print(f"  largest difference to lsim / peak: {np.abs(y - y_scipy).max() / np.abs(y).max():.1e}")

    W = np.diag([1.0, 0.5])

    def bare_lyapunov():
        P = sla.solve_continuous_lyapunov(A, -B @ W @ B.T)
        return np.diag(C @ P @ C.T)

    fresh = best(lambda: LinearModel(A, B, C, D).mean_square_response(W))
    warm = best(lambda: model.mean_square_response(W))
    peer = best(bare_lyapunov)
    report("mean_square_response", fresh, warm, peer, "lyapunov")
    ours = np.array(list(model.mean_square_response(W).values.values()))
    print(f"  largest relative difference to the bare solve: "
          f"{np.max(abs(ours - bare_lyapunov()) / bare_lyapunov()):.1e}")


if __name__ == "__main__":
    main()
