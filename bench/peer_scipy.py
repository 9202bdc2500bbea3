#!/usr/bin/python3
"""Peer for bench/run: the trapezoidal transcription of two known-optimum problems of tests/ocp, solved with
scipy.optimize.minimize(method='trust-constr') (Debian's python3-scipy; run with /usr/bin/python3).

  ideal-push  m_eff v' = F, x' = v, rest-to-rest over D = 1 m in T = 4 s, |F| <= 20 N, min int F^2 dt
              (problems/roll-effort.yaml: m_eff = M + I / r^2 = 25 + 1.6 / 0.4^2 = 35 kg; J* = 12 m_eff^2 D^2 / T^3;
              the force bound is inactive at the optimum but makes trust-constr use its interior-point method,
              as Ipopt handles it)
  block-move  p'' = a, (0, 0) -> (1, 0) in T = 1 s, min int a^2 dt (J* = 12)

Both are the NLP bench/ocp_case.c hands to Ipopt: states and control at the N + 1 nodes, the defects
x_{k+1} - x_k - (h/2)(f_k + f_{k+1}) = 0, the objective T * sum_q beta_q u_q^2 with the trapezoid's weights
beta = (1/2N, 1/N, ..., 1/N, 1/2N), boundary values as constraints, exact sparse derivatives.
Prints one JSON line per N: objective, iterations, CPU (time.process_time) and wall seconds of minimize().
"""
import argparse
import json
import sys
import time

import numpy as np
import scipy
import scipy.sparse as sp
from scipy.optimize import Bounds, LinearConstraint, minimize

CASES = {
    # name: (duration T [s], distance D [m], 1 / mass of the control's state, control bound, exact optimum)
    "ideal-push": (4.0, 1.0, 1.0 / 35.0, 20.0, 12 * 35.0**2 * 1.0**2 / 4.0**3),
    "block-move": (1.0, 1.0, 1.0, np.inf, 12.0),
}


def transcription(N, T, D, gain):
    """Variables z = (x_0..x_N, v_0..v_N, u_0..u_N); returns the linear equality constraint and the weights."""
    n1 = N + 1
    h = T / N
    rows, cols, vals = [], [], []

    def put(r, c, v):
        rows.append(r)
        cols.append(c)
        vals.append(v)

    r = 0
    for k in range(N):  # x defects: x_{k+1} - x_k - h/2 (v_k + v_{k+1})
        put(r, k + 1, 1.0); put(r, k, -1.0)
        put(r, n1 + k, -h / 2); put(r, n1 + k + 1, -h / 2)
        r += 1
    for k in range(N):  # v defects: v_{k+1} - v_k - h/2 gain (u_k + u_{k+1})
        put(r, n1 + k + 1, 1.0); put(r, n1 + k, -1.0)
        put(r, 2 * n1 + k, -h / 2 * gain); put(r, 2 * n1 + k + 1, -h / 2 * gain)
        r += 1
    rhs = [0.0] * (2 * N)
    for col, value in ((0, 0.0), (n1, 0.0), (N, D), (n1 + N, 0.0)):  # x(0), v(0), x(T), v(T)
        put(r, col, 1.0)
        rhs.append(value)
        r += 1
    A = sp.csr_matrix((vals, (rows, cols)), shape=(r, 3 * n1))
    beta = np.full(n1, 1.0 / N)
    beta[0] = beta[-1] = 0.5 / N
    return LinearConstraint(A, rhs, rhs), T * beta


def solve(case, N):
    T, D, gain, umax, exact = CASES[case]
    n1 = N + 1
    con, w = transcription(N, T, D, gain)
    hess = sp.diags(np.concatenate([np.zeros(2 * n1), 2 * w])).tocsr()

    def f(z):
        u = z[2 * n1:]
        return float(np.dot(w, u * u))

    def grad(z):
        g = np.zeros_like(z)
        g[2 * n1:] = 2 * w * z[2 * n1:]
        return g

    # the same start as tldr_ocp_initial_guess: a straight line in the states, the control at 0
    s = np.linspace(0.0, 1.0, n1)
    z0 = np.concatenate([D * s, np.zeros(n1), np.zeros(n1)])
    c0, w0 = time.process_time(), time.perf_counter()
    bounds = None
    if np.isfinite(umax):
        lo = np.concatenate([np.full(2 * n1, -np.inf), np.full(n1, -umax)])
        bounds = Bounds(lo, -lo)
    res = minimize(f, z0, jac=grad, hess=lambda z: hess, constraints=[con], bounds=bounds, method="trust-constr",
                   options={"maxiter": 100000, "gtol": 1e-9, "xtol": 1e-12})
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    return {"case": case, "N": N, "objective": res.fun, "exact": exact, "iterations": int(res.nit),
            "status": int(res.status), "success": bool(res.status in (1, 2)), "cpu_s": cpu, "wall_s": wall,
            "constr_violation": float(res.constr_violation), "scipy": scipy.__version__}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("N", type=int, nargs="+", help="intervals")
    args = ap.parse_args()
    for N in args.N:
        print(json.dumps(solve(args.case, N)))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
