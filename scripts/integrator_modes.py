"""Cheaper integrators than the five-stage method of src/plant.rs, measured on the joint modes
(docs/model.md section 3, "Integrators that were measured and dropped").

    .venv-analysis/bin/python scripts/integrator_modes.py [--starts N]     # about 3 minutes

(.venv-analysis: scripts/requirements-analysis.txt, numpy and scipy.)

A control period costs one forward kinematics + ABA per stage whose configuration (base pose, q)
is new. The five-stage method has five such stages. Two ways of needing fewer were searched:

- a four-stage Runge-Kutta-Nystrom method for y'' = f(y, y') (all positions, the base quaternion
  included, as a second-order system), of order 4 for every such f, its free coefficients fitted
  to the joint modes;
- a five-stage partitioned method whose second stage keeps the configuration of the first (only
  the velocities, the motor angles and the spring torques change, so that stage would cost the
  bias pass of the ABA, not a forward kinematics), of order 4 for the structure of the plant
  (the configuration rate G(P) W is bilinear), fitted the same way.

The measure: one step of h = 1 ms on each joint mode, x'' = -w^2 x - 2 zeta w x', as the 2x2
propagator of (w x, x'), against the exact one (matrix exponential); spectral norm of the
difference. The modes are those of the default arm at q0 (test `joint_modes_of_the_default_arm`
of tests/integrators.rs prints them), zeta = w D / (2K) with D = 1e-3 K, the defaults. On these
numbers RK4 is 10-30x worse than the five-stage method per step, and RK4 fails the step-halving
criterion at 1 ms where the five-stage method passes with a 3-6x margin. Prints the error of
each method per mode, relative to the five-stage method's. The searches are local (SLSQP from
random starts around RK4); for the partitioned method an argument, not the search, is the
reason it cannot do better (see the printed note).

Neither family replaced the five-stage method; what did is not a Runge-Kutta tableau: RK4 with
the joint-mode term (docs/model.md section 3, "The joint-mode term") has the five-stage method's
polynomial on these modes, exactly, with four stages, so on this measure it equals the
five-stage method (test `joint_mode_term_gives_the_five_stage_polynomial` checks it on the plant).
"""
import argparse
from functools import lru_cache
from math import pi

import numpy as np
from scipy.linalg import expm
from scipy.optimize import least_squares, minimize

H = 1e-3
MODES_HZ = [32.5, 34.5, 40.9, 51.6, 68.1, 135.6, 141.0]
DAMPING_OVER_STIFFNESS = 1e-3

RK4 = (np.array([[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0]], float), np.array([1, 2, 2, 1]) / 6)
FIVE_STAGE = (np.array([
    [0.0, 0, 0, 0, 0],
    [0.331972534694127, 0, 0, 0, 0],
    [-0.5105286217684858, 1.054677149850855, 0, 0, 0],
    [0.9027097705917526, -0.834967689844304, 0.8929393940869531, 0, 0],
    [1.2637424836977837, -1.4447746718993781, 1.246011540293045, -0.06545845127735962, 0],
]), np.array([0.11433592628980617, 0.3830985511065134, 0.22607602421248735, 0.6836909837417173, -0.4072014853505243]))


def modes():
    for f in MODES_HZ:
        w = 2 * pi * f
        yield w, w * DAMPING_OVER_STIFFNESS / 2


def exact(w, z):
    return expm(np.array([[0.0, 1.0], [-w * w, -2 * z * w]]) * H)


def error(propagator, w, z):
    """Spectral norm of the propagator error in the coordinates (w x, x')."""
    t, ti = np.diag([w, 1.0]), np.diag([1 / w, 1.0])
    return np.linalg.norm(t @ (propagator - exact(w, z)) @ ti, 2)


def rk(a, b, w, z):
    """Propagator of an explicit Runge-Kutta method on the first-order form."""
    lh = np.array([[0.0, 1.0], [-w * w, -2 * z * w]]) * H
    out = np.zeros((2, 2))
    for e in range(2):
        x, k = np.eye(2)[e], []
        for i in range(len(b)):
            k.append(lh @ (x + sum(a[i, j] * k[j] for j in range(i))))
        out[:, e] = x + sum(bi * ki for bi, ki in zip(b, k))
    return out


# Bicolored rooted trees: (colour, sorted children); colour 0 = configuration part P (or, for
# Nystrom trees, the position), 1 = everything else W (the velocity).
@lru_cache(None)
def trees(n):
    if n == 1:
        return ((0, ()), (1, ()))
    return tuple(sorted({(c, kids) for c in (0, 1) for kids in forests(n - 1)}))


@lru_cache(None)
def forests(n):
    if n == 0:
        return ((),)
    return tuple(sorted({tuple(sorted((t,) + rest)) for k in range(1, n + 1) for t in trees(k) for rest in forests(n - k)}))


def gamma(t):
    g = 1 + sum(size(c) for c in t[1])
    for c in t[1]:
        g *= gamma(c)
    return g


def size(t):
    return 1 + sum(size(c) for c in t[1])


def bilinear(t):
    """Elementary differentials that do not vanish when the configuration rate G(P) W is linear
    in W and in the quaternion: a P node has at most one P child and one W child."""
    if t[0] == 0 and (sum(c[0] == 0 for c in t[1]) > 1 or sum(c[0] == 1 for c in t[1]) > 1):
        return False
    return all(bilinear(c) for c in t[1])


def nystrom(t):
    """Nystrom trees: a position node is a leaf or has exactly one velocity child."""
    if t[0] == 0 and (len(t[1]) > 1 or (len(t[1]) == 1 and t[1][0][0] != 1)):
        return False
    return all(nystrom(c) for c in t[1])


# --- Partitioned method: P with (a, b), W with (ah, bh); row 1 of a is zero (stage 2 keeps the
# configuration of stage 1).
def prk_phi(t, a, ah):
    v = np.ones(len(a))
    for c in t[1]:
        v = v * ((a if c[0] == 0 else ah) @ prk_phi(c, a, ah))
    return v


def prk_unpack(x, s=5):
    lower = [(i, j) for i in range(1, s) for j in range(i)]
    a, ah = np.zeros((s, s)), np.zeros((s, s))
    for n, (i, j) in enumerate(lower):
        ah[i, j] = x[n]
    for n, (i, j) in enumerate(lower[1:]):  # a[1, 0] = 0
        a[i, j] = x[len(lower) + n]
    k = 2 * len(lower) - 1
    return a, ah, x[k:k + s], x[k + s:k + 2 * s]


def prk_conditions(x):
    a, ah, b, bh = prk_unpack(x)
    ts = [t for n in range(1, 5) for t in trees(n) if bilinear(t)]
    return np.array([(b if t[0] == 0 else bh) @ prk_phi(t, a, ah) - 1 / gamma(t) for t in ts])


def prk(x, w, z):
    a, ah, b, bh = prk_unpack(x)
    out = np.zeros((2, 2))
    for e in range(2):
        y, v = np.eye(2)[e]
        ys, vs, gs = [], [], []
        for i in range(5):
            ys.append(y + H * sum(a[i, j] * vs[j] for j in range(i)))
            vs.append(v + H * sum(ah[i, j] * gs[j] for j in range(i)))
            gs.append(-w * w * ys[i] - 2 * z * w * vs[i])
        out[:, e] = [y + H * sum(bi * vi for bi, vi in zip(b, vs)), v + H * sum(bi * gi for bi, gi in zip(bh, gs))]
    return out


# --- Nystrom method: Y_i = y + c_i h y' + h^2 sum abar_ij F_j, Y'_i = y' + h sum a_ij F_j.
def rkn_phi(t, a, abar, c):
    v = np.ones(len(c))
    for ch in t[1]:
        if ch[0] == 1:
            v = v * (a @ rkn_phi(ch, a, abar, c))
        elif not ch[1]:
            v = v * c
        else:
            v = v * (abar @ rkn_phi(ch[1][0], a, abar, c))
    return v


def rkn_unpack(x, s=4):
    lower = [(i, j) for i in range(1, s) for j in range(i)]
    a, abar = np.zeros((s, s)), np.zeros((s, s))
    for n, (i, j) in enumerate(lower):
        a[i, j], abar[i, j] = x[n], x[len(lower) + n]
    k = 2 * len(lower)
    c = np.concatenate([[0.0], x[k:k + s - 1]])
    k += s - 1
    return a, abar, c, x[k:k + s], x[k + s:k + 2 * s]


def rkn_conditions(x):
    a, abar, c, b, bbar = rkn_unpack(x)
    out = []
    for n in range(1, 5):
        for t in trees(n):
            if not nystrom(t) or t == (0, ()):
                continue
            weight = b @ rkn_phi(t, a, abar, c) if t[0] == 1 else bbar @ rkn_phi(t[1][0], a, abar, c)
            out.append(weight - 1 / gamma(t))
    return np.array(out)


def rkn(x, w, z):
    a, abar, c, b, bbar = rkn_unpack(x)
    out = np.zeros((2, 2))
    for e in range(2):
        y, v = np.eye(2)[e]
        f = []
        for i in range(4):
            yi = y + c[i] * H * v + H * H * sum(abar[i, j] * f[j] for j in range(i))
            vi = v + H * sum(a[i, j] * f[j] for j in range(i))
            f.append(-w * w * yi - 2 * z * w * vi)
        out[:, e] = [y + H * v + H * H * (bbar @ f), v + H * (b @ f)]
    return out


def fit(propagator, conditions, x0, starts, rng, reference):
    def objective(x):
        return np.mean([(error(propagator(x, w, z), w, z) / r) ** 2 for (w, z), r in zip(modes(), reference)])

    best = None
    for trial in range(starts):
        start = x0 if trial == 0 else x0 + rng.normal(0, 0.3, len(x0))
        projected = least_squares(conditions, start, xtol=1e-15, ftol=1e-15, gtol=1e-15)
        if np.abs(projected.fun).max() > 1e-10:
            continue
        r = minimize(objective, projected.x, constraints=[{"type": "eq", "fun": conditions}], method="SLSQP",
                     options={"maxiter": 400, "ftol": 1e-14})
        if np.abs(conditions(r.x)).max() < 1e-10 and (best is None or objective(r.x) < objective(best)):
            best = r.x
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--starts", type=int, default=12, help="random starts per search (default 12)")
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    reference = [error(rk(*FIVE_STAGE, w, z), w, z) for w, z in modes()]

    a4, b4 = RK4
    # RK4 written as each family's member: the searches start there.
    rkn0 = np.concatenate([a4[np.tril_indices(4, -1)], (a4 @ a4)[np.tril_indices(4, -1)], a4.sum(1)[1:], b4, b4 @ a4])
    a5, b5 = FIVE_STAGE
    lower5 = np.tril_indices(5, -1)
    prk0 = np.concatenate([a5[lower5], a5[lower5][1:], b5, b5])
    rkn_best = fit(rkn, rkn_conditions, rkn0, args.starts, rng, reference)
    prk_best = fit(prk, prk_conditions, prk0, args.starts, rng, reference)

    rows = [("RK4 (4 configurations)", lambda w, z: rk(*RK4, w, z)),
            ("five-stage (5)", lambda w, z: rk(*FIVE_STAGE, w, z)),
            ("best 4-stage Nystrom found (4)", lambda w, z: rkn(rkn_best, w, z)),
            ("best partitioned, stage 2 at stage 1's configuration (4 + a bias pass)", lambda w, z: prk(prk_best, w, z))]
    print("one 1 ms step on the joint modes: error relative to the five-stage method's")
    print("%-72s %s" % ("method (new configurations per step)", " ".join("%6.1f Hz" % f for f in MODES_HZ)))
    for name, propagator in rows:
        print("%-72s %s" % (name, " ".join("%9.2f" % (error(propagator(w, z), w, z) / r) for (w, z), r in zip(modes(), reference))))
    print("five-stage absolute: " + " ".join("%.2e" % r for r in reference))
    print("note: with stage 2 at stage 1's configuration no stage velocity has a term beyond h^3, so the\n"
          "position update of an undamped mode stops at h^4 like RK4's: its h^5 term, w^4 h^5 x'/120, is\n"
          "missed whatever the coefficients.")


if __name__ == "__main__":
    main()
