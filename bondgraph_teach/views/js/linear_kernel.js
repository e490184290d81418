/* The linear-model kernel of the page-computed figures: what LinearModel computes in
 * Python (bondgraph_teach.analysis), computed in the browser at every slider move.
 *
 * Matrices are row-major arrays (A n x n, B n x m, C q x n, D q x m), as produced by the
 * code that bondgraph_teach.views.page_code generates from the derived state equations.
 * Eigenvalues and linear solves come from ml-matrix (JAMA's EigenvalueDecomposition and
 * LU); the rest is written here because ml-matrix has none of it:
 *   - balancing before the eigenvalues (LAPACK gebal, scaling only, as scipy's
 *     matrix_balance(permute=False));
 *   - the frequency sweep by complex Gaussian elimination (measured in Node 20 on the full
 *     car: 3 ms for 200 frequencies, against 169 ms with mathjs lusolve);
 *   - the matrix exponential (Higham's scaling and squaring, Pade 13) for the exact
 *     first-order-hold time response;
 *   - the Lyapunov equation on the part of the model the noise reaches (Kronecker form on
 *     the symmetric unknowns), for mean squares under white noise.
 * Tested against LinearModel to 1e-9 in tests/test_page_kernel.py (run in Node).
 */
(function (root, factory) {
  if (typeof module === "object" && module.exports) {
    module.exports = factory(require("./vendor/ml-matrix-6.15.1.umd.js"));
  } else {
    root.LinearKernel = factory(root.mlMatrix);
  }
})(typeof globalThis !== "undefined" ? globalThis : this, function (ml) {
  "use strict";
  const Matrix = ml.Matrix;

  function toMatrix(flat, rows, cols) {
    const M = new Matrix(rows, cols);
    for (let i = 0; i < rows; i++) for (let j = 0; j < cols; j++) M.set(i, j, flat[i * cols + j]);
    return M;
  }

  function norm1(M) {
    let best = 0;
    for (let j = 0; j < M.columns; j++) {
      let s = 0;
      for (let i = 0; i < M.rows; i++) s += Math.abs(M.get(i, j));
      best = Math.max(best, s);
    }
    return best;
  }

  /* Diagonal similarity D^-1 A D with powers of 2 that makes rows and columns alike in
   * size (LAPACK dgebal, job 'S'). Returns {Ab, d}. */
  function balance(A) {
    const n = A.rows;
    const Ab = A.clone();
    const d = new Float64Array(n).fill(1);
    let converged = false;
    while (!converged) {
      converged = true;
      for (let i = 0; i < n; i++) {
        let c = 0, r = 0;
        for (let j = 0; j < n; j++) {
          if (j === i) continue;
          c += Math.abs(Ab.get(j, i));
          r += Math.abs(Ab.get(i, j));
        }
        if (c === 0 || r === 0) continue;
        let g = r / 2, f = 1;
        const s = c + r;
        while (c < g) { f *= 2; c *= 4; g /= 4; }
        g = r * 2;
        while (c >= g) { f /= 2; c /= 4; g *= 4; }
        if ((c + r) / f < 0.95 * s) {
          converged = false;
          d[i] *= f;
          for (let j = 0; j < n; j++) Ab.set(i, j, Ab.get(i, j) / f);
          for (let j = 0; j < n; j++) Ab.set(j, i, Ab.get(j, i) * f);
        }
      }
    }
    return { Ab, d };
  }

  /* Eigenvalues of A as {re, im} arrays, sorted by |lambda| then by imaginary part. */
  function eigenvalues(model) {
    const n = model.n;
    if (n === 0) return { re: [], im: [] };
    const { Ab } = balance(toMatrix(model.A, n, n));
    const evd = new ml.EigenvalueDecomposition(Ab, { assumeSymmetric: false });
    const pairs = evd.realEigenvalues.map((re, k) => [re, evd.imaginaryEigenvalues[k]]);
    pairs.sort((a, b) => Math.hypot(a[0], a[1]) - Math.hypot(b[0], b[1]) || a[1] - b[1]);
    return { re: pairs.map((p) => p[0]), im: pairs.map((p) => p[1]) };
  }

  /* Modes as LinearModel.modes() reports them: an oscillatory pair gives its undamped
   * natural frequency (Hz) and damping ratio; a real pole its time constant (s); a zero
   * pole neither. zeroTol and oscTol are relative to the balanced ||A||_1. */
  function modes(model, zeroTol = 1e-7, oscTol = 1e-7) {
    const lam = eigenvalues(model);
    const size = model.n ? norm1(balance(toMatrix(model.A, model.n, model.n)).Ab) : 0;
    const out = [];
    for (let k = 0; k < lam.re.length; k++) {
      const re = lam.re[k], im = lam.im[k], mag = Math.hypot(re, im);
      if (mag <= zeroTol * size) { out.push({ kind: "zero", re, im }); continue; }
      if (Math.abs(im) > oscTol * mag) {
        if (im < 0) continue; // one entry per conjugate pair
        out.push({ kind: "oscillatory", re, im, frequencyHz: mag / (2 * Math.PI),
                   dampingRatio: -re / mag });
      } else {
        out.push({ kind: "real", re, im: 0, timeConstant: -1 / re });
      }
    }
    return out;
  }

  /* H(j 2 pi f) from input `input` to output row `output`, for each f in freqsHz (Hz).
   * Returns {re, im}. Solved on the minimal part of (A, b, c) in balanced coordinates (the
   * part b reaches and c sees), so a pole the output does not see (a zero mode, say) does
   * not matter, as in LinearModel; at a pole it sees, H is Infinity.
   * (sI - A) x = b by complex Gaussian elimination with partial pivoting. */
  function frequencyResponse(model, freqsHz, input = 0, output = 0) {
    const { n, m } = model;
    const re = new Float64Array(freqsHz.length), im = new Float64Array(freqsHz.length);
    const d = model.D[output * m + input];
    const { Ab, d: scale } = balance(toMatrix(model.A, n, n));
    const size = norm1(Ab);
    const b = new Matrix(n, 1), c = new Matrix(1, n);
    for (let i = 0; i < n; i++) {
      b.set(i, 0, model.B[i * m + input] / scale[i]);
      c.set(0, i, model.C[output * n + i] * scale[i]);
    }
    const R = krylovBasis(Ab, b, 1e-10 * size);
    const Ar = R.transpose().mmul(Ab).mmul(R), cr = c.mmul(R);
    const O = krylovBasis(Ar.transpose(), cr.transpose(), 1e-10 * size);
    const Am = O.transpose().mmul(Ar).mmul(O);
    const bm = O.transpose().mmul(R.transpose()).mmul(b).getColumn(0);
    const cm = cr.mmul(O).getRow(0);
    const k = Am.rows, a = Am.to1DArray();
    const Mr = new Float64Array(k * k), Mi = new Float64Array(k * k);
    const xr = new Float64Array(k), xi = new Float64Array(k);
    for (let f = 0; f < freqsHz.length; f++) {
      const w = 2 * Math.PI * freqsHz[f];
      for (let i = 0; i < k; i++) {
        for (let j = 0; j < k; j++) { Mr[i * k + j] = -a[i * k + j]; Mi[i * k + j] = 0; }
        Mi[i * k + i] = w;
        xr[i] = bm[i]; xi[i] = 0;
      }
      if (!complexSolve(k, Mr, Mi, xr, xi)) { re[f] = Infinity; im[f] = 0; continue; }
      let hr = d, hi = 0;
      for (let j = 0; j < k; j++) { hr += cm[j] * xr[j]; hi += cm[j] * xi[j]; }
      re[f] = hr; im[f] = hi;
    }
    return { re, im };
  }

  function complexSolve(n, Mr, Mi, xr, xi) {
    for (let col = 0; col < n; col++) {
      let piv = col, best = -1;
      for (let r = col; r < n; r++) {
        const mag = Math.hypot(Mr[r * n + col], Mi[r * n + col]);
        if (mag > best) { best = mag; piv = r; }
      }
      if (best === 0) return false;
      if (piv !== col) {
        for (let j = 0; j < n; j++) {
          let t = Mr[col * n + j]; Mr[col * n + j] = Mr[piv * n + j]; Mr[piv * n + j] = t;
          t = Mi[col * n + j]; Mi[col * n + j] = Mi[piv * n + j]; Mi[piv * n + j] = t;
        }
        let t = xr[col]; xr[col] = xr[piv]; xr[piv] = t;
        t = xi[col]; xi[col] = xi[piv]; xi[piv] = t;
      }
      const pr = Mr[col * n + col], pi = Mi[col * n + col], den = pr * pr + pi * pi;
      for (let r = col + 1; r < n; r++) {
        const ar = Mr[r * n + col], ai = Mi[r * n + col];
        if (ar === 0 && ai === 0) continue;
        const fr = (ar * pr + ai * pi) / den, fi = (ai * pr - ar * pi) / den;
        for (let j = col; j < n; j++) {
          const br = Mr[col * n + j], bi = Mi[col * n + j];
          Mr[r * n + j] -= fr * br - fi * bi;
          Mi[r * n + j] -= fr * bi + fi * br;
        }
        xr[r] -= fr * xr[col] - fi * xi[col];
        xi[r] -= fr * xi[col] + fi * xr[col];
      }
    }
    for (let r = n - 1; r >= 0; r--) {
      let sr = xr[r], si = xi[r];
      for (let j = r + 1; j < n; j++) {
        const ar = Mr[r * n + j], ai = Mi[r * n + j];
        sr -= ar * xr[j] - ai * xi[j];
        si -= ar * xi[j] + ai * xr[j];
      }
      const pr = Mr[r * n + r], pi = Mi[r * n + r], den = pr * pr + pi * pi;
      xr[r] = (sr * pr + si * pi) / den;
      xi[r] = (si * pr - sr * pi) / den;
    }
    return true;
  }

  const PADE13 = [64764752532480000, 32382376266240000, 7771770303897600, 1187353796428800,
    129060195264000, 10559470521600, 670442572800, 33522128640, 1323241920, 40840800,
    960960, 16380, 182, 1];

  /* exp(M) by scaling and squaring with the degree-13 Pade approximant (Higham 2005). */
  function expm(M) {
    const n = M.rows;
    const nrm = norm1(M);
    const s = Math.max(0, Math.ceil(Math.log2(nrm / 5.371920351148152)));
    const A = M.mul(Math.pow(2, -s));
    const I = Matrix.eye(n);
    const A2 = A.mmul(A), A4 = A2.mmul(A2), A6 = A4.mmul(A2);
    const b = PADE13;
    const U1 = A6.clone().mul(b[13]).add(A4.clone().mul(b[11])).add(A2.clone().mul(b[9]));
    const U = A.mmul(A6.mmul(U1).add(A6.clone().mul(b[7])).add(A4.clone().mul(b[5]))
      .add(A2.clone().mul(b[3])).add(I.clone().mul(b[1])));
    const V1 = A6.clone().mul(b[12]).add(A4.clone().mul(b[10])).add(A2.clone().mul(b[8]));
    const V = A6.mmul(V1).add(A6.clone().mul(b[6])).add(A4.clone().mul(b[4]))
      .add(A2.clone().mul(b[2])).add(I.clone().mul(b[0]));
    let R = ml.solve(V.clone().sub(U), V.clone().add(U));
    for (let k = 0; k < s; k++) R = R.mmul(R);
    return R;
  }

  /* First-order-hold matrices for step dt: x+ = Phi x + G0 u_k + G1 (u_{k+1} - u_k),
   * exact for an input linear between samples (one exponential of a block matrix, in the
   * balanced coordinates of A: vehicle models mix 1/m with tyre stiffnesses). */
  function fohMatrices(model, dt) {
    const { n, m } = model;
    const { Ab, d } = balance(toMatrix(model.A, n, n));
    const N = n + 2 * m;
    const Z = new Matrix(N, N);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) Z.set(i, j, Ab.get(i, j) * dt);
      for (let j = 0; j < m; j++) Z.set(i, n + j, (model.B[i * m + j] / d[i]) * dt);
    }
    for (let j = 0; j < m; j++) Z.set(n + j, n + m + j, 1);
    const E = expm(Z);
    const Phi = new Matrix(n, n), G0 = new Matrix(n, m), G1 = new Matrix(n, m);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) Phi.set(i, j, (d[i] * E.get(i, j)) / d[j]);
      for (let j = 0; j < m; j++) {
        G0.set(i, j, d[i] * E.get(i, n + j));
        G1.set(i, j, d[i] * E.get(i, n + m + j));
      }
    }
    return { Phi, G0, G1 };
  }

  /* Response at uniform samples t (s) to inputs U (array of length-m arrays), from x0
   * (default rest). Returns {X, Y} as arrays of rows. */
  function timeResponse(model, t, U, x0) {
    const { n, m, q } = model;
    const K = t.length;
    const X = [], Y = [];
    let x = x0 ? Float64Array.from(x0) : new Float64Array(n);
    const dt = K > 1 ? (t[K - 1] - t[0]) / (K - 1) : 0;
    const { Phi, G0, G1 } = K > 1 && n ? fohMatrices(model, dt) : {};
    const P = Phi ? Phi.to1DArray() : null, g0 = G0 ? G0.to1DArray() : null;
    const g1 = G1 ? G1.to1DArray() : null;
    for (let k = 0; k < K; k++) {
      const u = U ? U[k] : new Array(m).fill(0);
      const y = new Float64Array(q);
      for (let i = 0; i < q; i++) {
        let s = 0;
        for (let j = 0; j < n; j++) s += model.C[i * n + j] * x[j];
        for (let j = 0; j < m; j++) s += model.D[i * m + j] * u[j];
        y[i] = s;
      }
      X.push(x); Y.push(y);
      if (k === K - 1 || !n) continue;
      const un = U ? U[k + 1] : u;
      const next = new Float64Array(n);
      for (let i = 0; i < n; i++) {
        let s = 0;
        for (let j = 0; j < n; j++) s += P[i * n + j] * x[j];
        for (let j = 0; j < m; j++) s += g0[i * m + j] * u[j] + g1[i * m + j] * (un[j] - u[j]);
        next[i] = s;
      }
      x = next;
    }
    return { X, Y };
  }

  /* Orthonormal basis (columns) of the Krylov space of (A, G): the part of the state space
   * that inputs through G reach. Directions below tol are dropped. */
  function krylovBasis(A, G, tol) {
    const n = A.rows;
    const basis = [];
    let block = [];
    for (let j = 0; j < G.columns; j++) block.push(G.getColumn(j));
    for (let power = 0; power <= n && block.length && basis.length < n; power++) {
      const kept = [];
      for (const v0 of block) {
        const v = v0.slice();
        for (let pass = 0; pass < 2; pass++) {
          for (const b of basis) {
            let dot = 0;
            for (let i = 0; i < n; i++) dot += b[i] * v[i];
            for (let i = 0; i < n; i++) v[i] -= dot * b[i];
          }
        }
        const len = Math.hypot(...v);
        if (len > tol) {
          const unit = v.map((x) => x / len);
          basis.push(unit); kept.push(unit);
          if (basis.length === n) break;
        }
      }
      block = kept.map((v) => A.mmul(Matrix.columnVector(v)).getColumn(0));
    }
    const Q = new Matrix(n, basis.length);
    basis.forEach((v, j) => v.forEach((x, i) => Q.set(i, j, x)));
    return Q;
  }

  /* P with A P + P A^T + G G^T = 0 (A Hurwitz), on the n(n+1)/2 symmetric unknowns. */
  function lyapunov(A, G) {
    return lyapunovSymmetric(A, G.mmul(G.transpose()));
  }

  /* P with A P + P A^T + S = 0 for a symmetric S (A Hurwitz): the same Kronecker form
   * (the Riccati kernel's Newton steps solve A_k^T P + P A_k + S_k = 0 with it). */
  function lyapunovSymmetric(A, S) {
    const n = A.rows;
    if (n === 0) return new Matrix(0, 0);
    const index = (i, j) => (i <= j ? i * n - (i * (i - 1)) / 2 + (j - i)
                                     : j * n - (j * (j - 1)) / 2 + (i - j));
    const N = (n * (n + 1)) / 2;
    const K = new Matrix(N, N), rhs = new Matrix(N, 1);
    for (let i = 0; i < n; i++) {
      for (let j = i; j < n; j++) {
        const row = index(i, j);
        // (A P)_ij + (P A^T)_ij = sum_k A_ik P_kj + P_ik A_jk
        for (let k = 0; k < n; k++) {
          K.set(row, index(k, j), K.get(row, index(k, j)) + A.get(i, k));
          K.set(row, index(i, k), K.get(row, index(i, k)) + A.get(j, k));
        }
        rhs.set(row, 0, -0.5 * (S.get(i, j) + S.get(j, i)));
      }
    }
    const p = ml.solve(K, rhs);
    const P = new Matrix(n, n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) P.set(i, j, p.get(index(i, j), 0));
    return P;
  }

  function eigRe(M) {
    if (M.rows === 0) return [];
    return new ml.EigenvalueDecomposition(M, { assumeSymmetric: false }).realEigenvalues;
  }

  /* Stationary mean squares of the outputs `rows` (indices into C) when the inputs are
   * independent white noises of intensities W (array, one per input). Only the part the
   * noise reaches is solved; an output that sees an excited mode that does not decay, or
   * that the noise reaches through D, gets Infinity. Returns an array of mean squares. */
  function meanSquare(model, W, rows) {
    const { n, m } = model;
    const A = toMatrix(model.A, n, n);
    const { Ab, d } = balance(A);
    const size = norm1(Ab);
    const G = new Matrix(n, m);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < m; j++) G.set(i, j, model.B[i * m + j] * Math.sqrt(W[j]) / d[i]);
    }
    const Q = krylovBasis(Ab, G, 1e-10 * size);
    const Ar = Q.transpose().mmul(Ab).mmul(Q), Gr = Q.transpose().mmul(G);
    const stable = eigRe(Ar).every((re) => re < -1e-7 * size);
    const Pr = stable ? lyapunov(Ar, Gr) : null;
    return rows.map((row) => {
      let through = 0;
      for (let j = 0; j < m; j++) through += model.D[row * m + j] ** 2 * W[j];
      if (through > 0) return Infinity;
      const cb = new Matrix(1, n);
      for (let j = 0; j < n; j++) cb.set(0, j, model.C[row * n + j] * d[j]);
      const cr = cb.mmul(Q);
      if (Pr) return Math.max(cr.mmul(Pr).mmul(cr.transpose()).get(0, 0), 0);
      return seenVariance(Ar, Gr, cr, size);
    });
  }

  /* Variance of y = cr x for x' = Ar x + Gr w: on the observable part only. */
  function seenVariance(Ar, Gr, cr, size) {
    const O = krylovBasis(Ar.transpose(), cr.transpose(), 1e-10 * size);
    if (O.columns === 0) return 0;
    const Am = O.transpose().mmul(Ar).mmul(O), Gm = O.transpose().mmul(Gr);
    if (!eigRe(Am).every((re) => re < -1e-7 * size)) return Infinity;
    const cm = cr.mmul(O);
    return Math.max(cm.mmul(lyapunov(Am, Gm)).mmul(cm.transpose()).get(0, 0), 0);
  }

  return { balance, eigenvalues, modes, frequencyResponse, expm, fohMatrices, timeResponse,
           meanSquare, lyapunov, lyapunovSymmetric, krylovBasis, toMatrix };
});
