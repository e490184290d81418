/* The Riccati kernel of the page-computed figures: the LQR design that
 * bondgraph_teach.vehicles.control.lqr makes in Python (python-control's lqr), made in the
 * browser at every slider move, and the loop closed with it.
 *
 * The problem is lqr_problem's: outputs z = Cz x + Dz u weighted by W, force weight r, so
 *   Q = Cz' W Cz,  N = Cz' W Dz,  R = Dz' W Dz + r I,
 * and the continuous algebraic Riccati equation (CARE) with cross term
 *   A'P + P A - (P B + N) R^-1 (B'P + N') + Q = 0,   K = R^-1 (B'P + N'),  u = -K x.
 * Method:
 *   1. a stabilising first P from the stable invariant subspace of the Hamiltonian
 *        H = [[A - B R^-1 N', -B R^-1 B'], [-(Q - N R^-1 N'), -(A - B R^-1 N')']]
 *      (ml-matrix's EigenvalueDecomposition: a complex pair gives its real and imaginary
 *      parts as two real columns, which span the same subspace), P = X2 X1^-1; all in
 *      coordinates balanced on A (LinearKernel.balance), since vehicle models mix masses
 *      of 1e2 kg with tyre stiffnesses of 1e5 N/m;
 *   2. Newton-Kleinman refinement: each step solves one Lyapunov equation
 *        (A - B K)' P + P (A - B K) + Q - N K - K'N' + K'R K = 0
 *      (LinearKernel.lyapunovSymmetric) and sets K = R^-1 (B'P + N'); it stops when K no
 *      longer changes (relative change below 1e-14, or it stops falling), which is the
 *      residual at machine level (the tests check both).
 * If the Hamiltonian gives no n-dimensional stable subspace (numerically), Newton starts
 * from K = 0 when A is stable (a passive car is), else the design fails with an Error.
 * States that no input moves and that put eigenvalue 0 on the axis (lqr_gain's
 * "conserved directions", the full car's anti-roll bars) are not handled here: the page
 * uses it on the quarter car, which has none.
 * Measured (Node 20, warm, 4-state active quarter car, mean of 2000 designs after 200 to
 * warm up; tests/js/run_riccati.js time): 0.08-0.11 ms per design (problem, Hamiltonian
 * start, Newton, closed loop), against about 2 ms for the whole page update in Chromium.
 * Over a 5 x 5 x 5 grid of the LQR page's sliders (weights and damper) K equals
 * python-control's to 1e-13, the residual is below 3e-15, the start is always the
 * Hamiltonian's and Newton takes 1 or 2 steps.
 * Tested against lqr_gain (python-control) to 1e-9 in tests/test_page_kernel.py (Node).
 */
(function (root, factory) {
  if (typeof module === "object" && module.exports) {
    module.exports = factory(require("./vendor/ml-matrix-6.15.1.umd.js"),
                             require("./linear_kernel.js"));
  } else {
    root.RiccatiKernel = factory(root.mlMatrix, root.LinearKernel);
  }
})(typeof globalThis !== "undefined" ? globalThis : this, function (ml, LK) {
  "use strict";
  const Matrix = ml.Matrix;

  const sym = (M) => M.clone().add(M.transpose()).mul(0.5);
  const fro = (M) => M.norm("frobenius");

  /* R^-1 (B'P + N'). */
  function gainOf(P, B, N, R) {
    return ml.solve(R, B.transpose().mmul(P).add(N.transpose()));
  }

  /* A'P + P A - (P B + N) R^-1 (B'P + N') + Q, and its size relative to its terms. */
  function residual(A, B, Q, R, N, P) {
    const AtP = A.transpose().mmul(P);
    const L = P.mmul(B).add(N);
    const quad = L.mmul(ml.solve(R, L.transpose()));
    const res = AtP.clone().add(AtP.transpose()).sub(quad).add(Q);
    const scale = 2 * fro(AtP) + fro(quad) + fro(Q);
    return { matrix: res, relative: scale > 0 ? fro(res) / scale : 0 };
  }

  function hamiltonianStart(A, B, Q, R, N) {
    const n = A.rows;
    const RiNt = ml.solve(R, N.transpose()), RiBt = ml.solve(R, B.transpose());
    const At = A.clone().sub(B.mmul(RiNt));
    const H = new Matrix(2 * n, 2 * n);
    H.setSubMatrix(At, 0, 0);
    H.setSubMatrix(B.mmul(RiBt).mul(-1), 0, n);
    H.setSubMatrix(Q.clone().sub(N.mmul(RiNt)).mul(-1), n, 0);
    H.setSubMatrix(At.transpose().mul(-1), n, n);
    const evd = new ml.EigenvalueDecomposition(H, { assumeSymmetric: false });
    const V = evd.eigenvectorMatrix, re = evd.realEigenvalues;
    const cols = [];
    for (let k = 0; k < 2 * n; k++) if (re[k] < 0) cols.push(k);
    if (cols.length !== n) return null;
    const X1 = new Matrix(n, n), X2 = new Matrix(n, n);
    cols.forEach((c, j) => {
      for (let i = 0; i < n; i++) { X1.set(i, j, V.get(i, c)); X2.set(i, j, V.get(n + i, c)); }
    });
    // P X1 = X2  <=>  X1' P' = X2'
    const P = ml.solve(X1.transpose(), X2.transpose()).transpose();
    return sym(P);
  }

  function hurwitz(M) {
    return new ml.EigenvalueDecomposition(M, { assumeSymmetric: false })
      .realEigenvalues.every((x) => x < 0);
  }

  /* The CARE on ml-matrix matrices: {P, K, residual, newtonSteps, start}. */
  function care(A, B, Q, R, N) {
    const n = A.rows, m = B.columns;
    N = N || new Matrix(n, m);
    // balanced coordinates x = D xb: Ab = D^-1 A D, Bb = D^-1 B, Qb = D Q D, Nb = D N;
    // Pb = D P D, Kb = K D
    const { d } = LK.balance(A);
    const Ab = A.clone(), Bb = B.clone(), Qb = Q.clone(), Nb = N.clone();
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        Ab.set(i, j, (A.get(i, j) * d[j]) / d[i]);
        Qb.set(i, j, d[i] * Q.get(i, j) * d[j]);
      }
      for (let j = 0; j < m; j++) {
        Bb.set(i, j, B.get(i, j) / d[i]);
        Nb.set(i, j, d[i] * N.get(i, j));
      }
    }
    let P = hamiltonianStart(Ab, Bb, Qb, R, Nb), start = "hamiltonian";
    let K;
    if (P && hurwitz(Ab.clone().sub(Bb.mmul(gainOf(P, Bb, Nb, R))))) {
      K = gainOf(P, Bb, Nb, R);
    } else if (hurwitz(Ab)) {
      K = new Matrix(m, n); start = "zero gain";
    } else {
      throw new Error("Riccati: no stabilising start (the Hamiltonian has eigenvalues on the " +
                      "imaginary axis and A is not stable)");
    }
    let steps = 0, last = Infinity;
    for (; steps < 30; steps++) {
      const Ak = Ab.clone().sub(Bb.mmul(K));
      const NK = Nb.mmul(K);
      const S = Qb.clone().sub(NK).sub(NK.transpose()).add(K.transpose().mmul(R).mmul(K));
      const Pn = sym(LK.lyapunovSymmetric(Ak.transpose(), S));
      const Kn = gainOf(Pn, Bb, Nb, R);
      const change = fro(Kn.clone().sub(K)) / Math.max(fro(Kn), 1e-300);
      P = Pn; K = Kn;
      if (change < 1e-14 || (steps > 0 && change >= last)) { steps++; break; }
      last = change;
    }
    const Pu = new Matrix(n, n), Ku = new Matrix(m, n);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) Pu.set(i, j, P.get(i, j) / (d[i] * d[j]));
    }
    for (let i = 0; i < m; i++) for (let j = 0; j < n; j++) Ku.set(i, j, K.get(i, j) / d[j]);
    return { P: Pu, K: Ku, residual: residual(A, B, Q, R, N, Pu).relative,
             newtonSteps: steps, start };
  }

  /* The LQR problem of lqr_problem on a model {n, m, q, A, B, C, D} (row-major arrays):
   * `actuators` are input columns, `weights` [[output row, weight]...], `force` r. */
  function lqrProblem(model, actuators, weights, force) {
    const { n, m } = model;
    const A = LK.toMatrix(model.A, n, n);
    const B = new Matrix(n, actuators.length);
    actuators.forEach((c, j) => { for (let i = 0; i < n; i++) B.set(i, j, model.B[i * m + c]); });
    const Cz = new Matrix(weights.length, n), Dz = new Matrix(weights.length, actuators.length);
    weights.forEach(([row, w], k) => {
      const s = Math.sqrt(w);
      for (let j = 0; j < n; j++) Cz.set(k, j, s * model.C[row * n + j]);
      actuators.forEach((c, j) => Dz.set(k, j, s * model.D[row * m + c]));
    });
    const Q = Cz.transpose().mmul(Cz), N = Cz.transpose().mmul(Dz);
    const R = Dz.transpose().mmul(Dz).add(Matrix.eye(actuators.length).mul(force));
    return { A, B, Q: sym(Q), R: sym(R), N };
  }

  /* u_a = -K x substituted into the model: the other inputs stay (close_loop in Python). */
  function closeLoop(model, actuators, K) {
    const { n, m, q } = model;
    const rest = [];
    for (let j = 0; j < m; j++) if (!actuators.includes(j)) rest.push(j);
    // A - B_a K and C - D_a K; the other input columns of B and D stay as they are
    const close = (M, N, rows) => {
      const closed = M.slice(), kept = new Array(rows * rest.length);
      for (let i = 0; i < rows; i++) {
        for (let j = 0; j < n; j++) {
          let s = 0;
          actuators.forEach((c, a) => { s += N[i * m + c] * K.get(a, j); });
          closed[i * n + j] -= s;
        }
        rest.forEach((c, j) => { kept[i * rest.length + j] = N[i * m + c]; });
      }
      return [closed, kept];
    };
    const [A, B] = close(model.A, model.B, n), [C, D] = close(model.C, model.D, q);
    return { n, m: rest.length, q, A, B, C, D };
  }

  /* The page's designed model: `design` = {actuators, weights: [[row, number or parameter
   * name]...], force: number or name, switch: name} (see control_page_figures.py). With
   * p[switch] = 0 the gain is zero (the passive car, the dashed reference). The result is
   * the closed loop, with `gain` (actuators x states, row-major) and `riccati` attached. */
  function designedModel(plant, design, p) {
    const value = (w) => (typeof w === "string" ? p[w] : w);
    const na = design.actuators.length;
    let K = new Matrix(na, plant.n), info = null;
    if (!design.switch || p[design.switch]) {
      const pb = lqrProblem(plant, design.actuators,
                            design.weights.map(([row, w]) => [row, value(w)]),
                            value(design.force));
      info = care(pb.A, pb.B, pb.Q, pb.R, pb.N);
      K = info.K;
    }
    const closed = closeLoop(plant, design.actuators, K);
    closed.gain = K.to1DArray();
    closed.riccati = info && { residual: info.residual, newtonSteps: info.newtonSteps,
                               start: info.start };
    return closed;
  }

  return { care, lqrProblem, closeLoop, designedModel, residual };
});
