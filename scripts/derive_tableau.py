"""Derives the five-stage fourth-order Runge-Kutta method of src/plant.rs (RK4_FIVE_STAGE,
docs/model.md section 3).

    .venv-analysis/bin/python scripts/derive_tableau.py     # 5–12 minutes

(.venv-analysis: scripts/requirements-analysis.txt, numpy and scipy.)

Unknowns: the ten a_ij (i > j) and five b_i of an explicit five-stage method, c = A 1.
Constraints: the eight order conditions of order <= 4 and the tall tree of order 5,
b.A^3 c = 1/120, which makes the stability polynomial the Taylor polynomial of degree 5 of e^z
(the same as Butcher's RK5: fifth order on linear dynamics). Objective: the other eight error
coefficients of order 5, (Phi(t) - 1/gamma(t)) / sigma(t), in the least-squares sense (plus 1e-8
|x|^2 to keep the coefficients moderate). SLSQP from 400 random starts, the best with every
coefficient below 3 in magnitude, then Newton on the constraints to round-off. Prints the
tableau as Rust literals and the error norms (RK4: 1.45e-2 over all nine trees).
"""
import numpy as np
from scipy.optimize import minimize

S = 5


def unpack(x):
    A = np.zeros((S, S))
    k = 0
    for i in range(1, S):
        for j in range(i):
            A[i, j] = x[k]
            k += 1
    return A, x[k:k + S], A.sum(1)


def constraints(x):
    A, b, c = unpack(x)
    return np.array([b.sum() - 1, b @ c - 1 / 2, b @ c**2 - 1 / 3, b @ A @ c - 1 / 6, b @ c**3 - 1 / 4,
                     b @ (c * (A @ c)) - 1 / 8, b @ A @ c**2 - 1 / 12, b @ A @ A @ c - 1 / 24,
                     b @ A @ A @ A @ c - 1 / 120])


def fifth_order_errors(x):
    """The eight fifth-order error coefficients besides the tall tree's."""
    A, b, c = unpack(x)
    Ac = A @ c
    return np.array([(b @ c**4 - 1 / 5) / 24, (b @ (c * c * Ac) - 1 / 10) / 2, (b @ (c * (A @ c**2)) - 1 / 15) / 2,
                     b @ (c * (A @ Ac)) - 1 / 30, (b @ (Ac * Ac) - 1 / 20) / 2, (b @ A @ c**3 - 1 / 20) / 6,
                     b @ A @ (c * Ac) - 1 / 40, (b @ A @ A @ c**2 - 1 / 60) / 2])


def main():
    rng = np.random.default_rng(1)
    best = None
    for _ in range(400):
        r = minimize(lambda x: np.sum(fifth_order_errors(x)**2) + 1e-8 * np.sum(x**2), rng.uniform(-0.5, 1.0, 15),
                     constraints=[{"type": "eq", "fun": constraints}], method="SLSQP",
                     options={"maxiter": 2000, "ftol": 1e-16})
        if r.success and np.abs(constraints(r.x)).max() < 1e-12 and np.abs(r.x).max() < 3:
            norm = np.linalg.norm(fifth_order_errors(r.x))
            if best is None or norm < best[0]:
                best = (norm, r.x)
    x = best[1]
    for _ in range(20):  # Newton (minimum-norm steps) on the constraints
        jac = np.array([(constraints(x + 1e-7 * e) - constraints(x - 1e-7 * e)) / 2e-7 for e in np.eye(15)]).T
        x = x - np.linalg.pinv(jac) @ constraints(x)
    A, b, c = unpack(x)
    print(f"constraint residual {np.abs(constraints(x)).max():.1e}, "
          f"fifth-order error norm {np.linalg.norm(fifth_order_errors(x)):.3e}")
    for i in range(S):
        print("[" + ", ".join(repr(float(v)) for v in A[i]) + "],")
    print("b: [" + ", ".join(repr(float(v)) for v in b) + "]")
    print("c: [" + ", ".join(repr(float(v)) for v in c) + "]")


if __name__ == "__main__":
    main()
