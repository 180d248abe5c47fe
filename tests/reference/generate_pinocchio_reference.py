#!/usr/bin/env python3
"""Independent rigid-body reference data for FreeFloatingServicer, computed with Pinocchio.

Loads resources/servicer.urdf with a free-flyer root, evaluates the dynamics at a fixed set of
states (deterministic seed) and writes tests/reference/pinocchio_reference.json in the
project's conventions (docs/model.md sections 1-2):

  configuration  x  = (c, quat_wxyz body->world, q)      c = base COM position (world)
  velocity       nu = [v_c (world); omega_b (world); qdot]  (13)
  dynamics       H nu_dot + b = [F_b; tau]               F_b = [f (world); n about base COM (world)]
                 b contains velocity and gravity terms for a uniform world gravity g.
  flange twist   [v_e; omega_e] = J nu   (flange origin velocity, angular velocity; world)
  momentum       [P; L about world origin] (world)

Pinocchio's free flyer uses v_pin = [R^T v_c; R^T omega; qdot] = P nu with
P = blockdiag(R^T, R^T, I7) and a_pin = d/dt v_pin = P nu_dot + [-omega_l x v_l; 0; 0].
Every conversion is verified numerically below against quantities computed without it
(Pinocchio kinetic/potential energy, centroidal momentum, finite differences of the flange
pose, a Lagrangian finite-difference derivation of b in Euler-angle coordinates, free fall,
and conservation laws along an RK4 integration in our own coordinates). The script aborts if
any check fails.

Usage:  python generate_pinocchio_reference.py      (from anywhere)
"""

import json
import os
import sys

import numpy as np
import pinocchio as pin
from quaternion import quat_mul, quat_to_R

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
URDF_REL = "resources/servicer.urdf"
URDF = os.path.join(REPO, URDF_REL)
OUT = os.path.join(HERE, "pinocchio_reference.json")

SEED = 20240611
N_SAMPLES = 32
Q0 = np.array([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0])

np.set_printoptions(precision=17)

# ----------------------------------------------------------------------------- model
model = pin.buildModelFromUrdf(URDF, pin.JointModelFreeFlyer())
data = model.createData()
assert model.nq == 14 and model.nv == 13, (model.nq, model.nv)
FLANGE = model.getFrameId("flange")
assert model.frames[FLANGE].name == "flange"
BASE_FRAME = model.getFrameId("base")
MTOT = sum(model.inertias[i].mass for i in range(model.njoints))

print("Pinocchio version:", pin.__version__)
print("numpy version:", np.__version__)
print("model: nq=%d nv=%d, total mass %.17g kg" % (model.nq, model.nv, MTOT))
I4 = model.inertias[model.getJointId("joint4")].inertia
ev = np.linalg.eigvalsh(I4)
print("link4 rotational inertia about COM accepted by Pinocchio: diag", np.diag(I4).tolist(),
      "eigenvalues", ev.tolist(), "triangle inequality Ixx <= Iyy+Izz:",
      bool(I4[0, 0] <= I4[1, 1] + I4[2, 2]))

# ----------------------------------------------------------------------------- helpers


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def R_to_quat_wxyz(R):
    c = pin.Quaternion(R).coeffs()  # x, y, z, w
    qw = np.array([c[3], c[0], c[1], c[2]])
    qw /= np.linalg.norm(qw)
    if qw[0] < 0.0:  # hemisphere convention of the reference data: w >= 0
        qw = -qw
    return qw


def to_pin_q(c, qw, q):
    w, x, y, z = qw / np.linalg.norm(qw)
    return np.concatenate([c, [x, y, z, w], q])


def Pmat(R):
    P = np.eye(13)
    P[0:3, 0:3] = R.T
    P[3:6, 3:6] = R.T
    return P


def set_gravity(g):
    model.gravity = pin.Motion(np.asarray(g, float), np.zeros(3))


def crba_full(qp):
    M = pin.crba(model, data, qp)
    return np.triu(M) + np.triu(M, 1).T


def ours(c, qw, q, nu, g):
    """H, b (our convention) plus helpers, from Pinocchio."""
    set_gravity(g)
    R = quat_to_R(qw)
    P = Pmat(R)
    qp = to_pin_q(c, qw, q)
    vp = P @ nu
    Hp = crba_full(qp)
    bp = pin.rnea(model, data, qp, vp, np.zeros(13))
    corr = np.zeros(13)
    corr[0:3] = -np.cross(vp[3:6], vp[0:3])  # a_pin = P nu_dot + corr
    H = P.T @ Hp @ P
    b = P.T @ (bp + Hp @ corr)
    return H, b, dict(R=R, P=P, qp=qp, vp=vp, Hp=Hp, bp=bp, corr=corr)


def fd_ours(c, qw, q, nu, g, Fb, tau):
    """Forward dynamics nu_dot via pin.aba, converted to our convention."""
    set_gravity(g)
    R = quat_to_R(qw)
    P = Pmat(R)
    qp = to_pin_q(c, qw, q)
    vp = P @ nu
    Qp = P @ np.concatenate([Fb, tau])  # = [R^T f; R^T n; tau]
    ap = pin.aba(model, data, qp, vp, Qp)
    corr = np.zeros(13)
    corr[0:3] = -np.cross(vp[3:6], vp[0:3])
    return P.T @ (ap - corr)


def flange_pose(c, qw, q):
    qp = to_pin_q(c, qw, q)
    pin.forwardKinematics(model, data, qp)
    pin.updateFramePlacements(model, data)
    M = data.oMf[FLANGE]
    return M.translation.copy(), M.rotation.copy()


def flange_jacobian(c, qw, q):
    qp = to_pin_q(c, qw, q)
    Jp = pin.computeFrameJacobian(model, data, qp, FLANGE, pin.LOCAL_WORLD_ALIGNED)
    return Jp @ Pmat(quat_to_R(qw))


def momentum_world_origin(c, qw, q, nu):
    """[P; L about world origin] from Pinocchio's centroidal momentum (independent of H)."""
    qp = to_pin_q(c, qw, q)
    vp = Pmat(quat_to_R(qw)) @ nu
    hg = pin.computeCentroidalMomentum(model, data, qp, vp)  # about COM, world axes
    com = data.com[0].copy()
    Pl = hg.linear.copy()
    Lc = hg.angular.copy()
    return np.concatenate([Pl, Lc + np.cross(com, Pl)]), com


def kinetic_energy_pin(c, qw, q, nu):
    qp = to_pin_q(c, qw, q)
    vp = Pmat(quat_to_R(qw)) @ nu
    return pin.computeKineticEnergy(model, data, qp, vp)


def potential_energy_pin(c, qw, q, g):
    set_gravity(g)
    return pin.computePotentialEnergy(model, data, to_pin_q(c, qw, q))


def rk4_free(rhs, x, g, Fb, tau, dt, nsteps):
    """nsteps classical RK4 steps of x' = rhs(x, g, Fb, tau), the base quaternion x[3:7] renormalized after each."""
    for _ in range(nsteps):
        k1 = rhs(x, g, Fb, tau)
        k2 = rhs(x + 0.5 * dt * k1, g, Fb, tau)
        k3 = rhs(x + 0.5 * dt * k2, g, Fb, tau)
        k4 = rhs(x + dt * k3, g, Fb, tau)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[3:7] /= np.linalg.norm(x[3:7])
    return x


def relerr(a, b):
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


# ---------------------------------------------------------------- Euler-angle coordinates
# s = [c (3); alpha = (yaw, pitch, roll) with R = Rz(a0) Ry(a1) Rx(a2); q (7)]  (holonomic)
# omega_world = E(alpha) alpha_dot, nu = T(alpha) s_dot with T = blockdiag(I3, E, I7).


def Rx(a):
    ca, sa = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])


def Ry(a):
    ca, sa = np.cos(a), np.sin(a)
    return np.array([[ca, 0, sa], [0, 1, 0], [-sa, 0, ca]])


def Rz(a):
    ca, sa = np.cos(a), np.sin(a)
    return np.array([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])


def euler_R(al):
    return Rz(al[0]) @ Ry(al[1]) @ Rx(al[2])


def euler_E(al):
    ez = np.array([0, 0, 1.0])
    ey = Rz(al[0]) @ np.array([0, 1.0, 0])
    ex = Rz(al[0]) @ Ry(al[1]) @ np.array([1.0, 0, 0])
    return np.column_stack([ez, ey, ex])


def s_to_state(s):
    c = s[0:3]
    qw = R_to_quat_wxyz(euler_R(s[3:6]))
    return c, qw, s[6:13]


def Tmat(al):
    T = np.eye(13)
    T[3:6, 3:6] = euler_E(al)
    return T


def T_kin_s(s, sd):
    c, qw, q = s_to_state(s)
    return kinetic_energy_pin(c, qw, q, Tmat(s[3:6]) @ sd)


def Ms_from_energy(s):
    """Mass matrix in s-coordinates by polarization of Pinocchio's kinetic energy (exact)."""
    n = 13
    Tii = np.array([T_kin_s(s, np.eye(n)[i]) for i in range(n)])
    M = np.zeros((n, n))
    for i in range(n):
        M[i, i] = 2.0 * Tii[i]
        for j in range(i + 1, n):
            e = np.zeros(n)
            e[i] = 1.0
            e[j] = 1.0
            M[i, j] = M[j, i] = T_kin_s(s, e) - Tii[i] - Tii[j]
    return M


def richardson(f, h):
    """Central difference with one Richardson step: (4 D(h/2) - D(h)) / 3, O(h^4)."""
    d1 = (f(h) - f(-h)) / (2 * h)
    d2 = (f(h / 2) - f(-h / 2)) / h
    return (4 * d2 - d1) / 3


def lagrange_bias_s(s, sd, g):
    """b_s = (dp/ds) sd - dT/ds + dV/ds with p = M_s(s) sd, all from Pinocchio energies."""
    h = 1e-3
    # (dp/ds) sd : directional derivative of p along sd
    dp = richardson(lambda e: Ms_from_energy(s + e * sd) @ sd, h)
    dT = np.zeros(13)
    dV = np.zeros(13)
    for k in range(13):
        ek = np.eye(13)[k]
        dT[k] = richardson(lambda e: T_kin_s(s + e * ek, sd), h)
        dV[k] = richardson(lambda e: potential_energy_pin(*s_to_state(s + e * ek), g), h)
    return dp - dT + dV


# ----------------------------------------------------------------------------- checks
rng = np.random.default_rng(SEED)
resid = {}
NEG = {}  # negative controls: residuals that MUST be large


def record(name, val):
    resid[name] = max(resid.get(name, 0.0), float(val))


def random_state(rng):
    c = rng.uniform(-1, 1, 3)
    u = rng.normal(size=4)
    qw = u / np.linalg.norm(u)
    if qw[0] < 0:
        qw = -qw
    q = rng.uniform(-2, 2, 7)
    nu = np.concatenate([rng.uniform(-0.5, 0.5, 3), rng.uniform(-0.5, 0.5, 3),
                         rng.uniform(-1.5, 1.5, 7)])
    return c, qw, q, nu


def random_gravity(rng):
    u = rng.normal(size=3)
    return 9.81 * u / np.linalg.norm(u)


def random_wrench(rng):
    return np.concatenate([rng.uniform(-50, 50, 3), rng.uniform(-20, 20, 3)])


def check_state(c, qw, q, nu, g, Fb, tau, deep):
    H, b, aux = ours(c, qw, q, nu, g)
    R = aux["R"]
    # 0. Pinocchio's base placement is (c, R): quaternion order / position convention.
    qp = aux["qp"]
    pin.forwardKinematics(model, data, qp)
    record("base placement vs (c, R)",
           max(relerr(data.oMi[1].translation, c), relerr(data.oMi[1].rotation, R)))
    # 1. kinetic energy 1/2 nu^T H nu vs pin.computeKineticEnergy
    Tp = kinetic_energy_pin(c, qw, q, nu)
    record("kinetic energy 1/2 nu'H nu vs computeKineticEnergy", relerr(0.5 * nu @ H @ nu, Tp))
    # 2. symmetry / definiteness
    record("H symmetry", relerr(H, H.T))
    assert np.linalg.eigvalsh(H).min() > 0
    # 3. momentum: H rows 0..5 give [P; L about base COM]; compare with centroidal momentum
    mom, com = momentum_world_origin(c, qw, q, nu)
    hb = H[0:6] @ nu
    mom_from_H = np.concatenate([hb[0:3], hb[3:6] + np.cross(c, hb[0:3])])
    record("momentum from H rows vs centroidal momentum", relerr(mom_from_H, mom))
    pin.centerOfMass(model, data, qp, aux["vp"])
    vcom = data.vcom[0].copy()
    record("P (centroidal) = m_tot * vcom", relerr(mom[0:3], MTOT * vcom))
    record("com vs pin.centerOfMass", relerr(com, data.com[0]))
    # 4. forward dynamics: aba (converted) vs solve with our H, b
    nd = fd_ours(c, qw, q, nu, g, Fb, tau)
    nd_solve = np.linalg.solve(H, np.concatenate([Fb, tau]) - b)
    record("nu_dot: aba converted vs solve(H, Q - b)", relerr(nd, nd_solve))
    record("H nu_dot + b vs [F_b; tau]", relerr(H @ nd + b, np.concatenate([Fb, tau])))
    # 5. free fall: nu_dot(g) - nu_dot(0) = [g; 0; 0]
    nd0 = fd_ours(c, qw, q, nu, np.zeros(3), Fb, tau)
    ff = np.concatenate([g, np.zeros(10)])
    record("free fall nu_dot(g) - nu_dot(0) = [g;0;0]", relerr(nd - nd0, ff))
    # 6. Newton-Euler of the whole system with the computed nu_dot:
    #    dP/dt = f + m g, dL_O/dt = c x f + n + m com x g  (directional FD along the motion)
    f, n = Fb[0:3], Fb[3:6]

    def mom_at(e):
        cc, qq, qj, vv = step_state(c, qw, q, nu, nd, e)
        return momentum_world_origin(cc, qq, qj, vv)[0]

    # step scaled with the acceleration (wrist joints reach ~1e3 rad/s^2 at random torques)
    h_acc = 1e-3 / max(1.0, np.sqrt(np.max(np.abs(nd)) / 10.0))
    dmom = richardson(mom_at, h_acc)
    expect = np.concatenate([f + MTOT * g, np.cross(c, f) + n + MTOT * np.cross(com, g)])
    record("d/dt[P; L_O] vs external wrench (FD along motion, Richardson)", relerr(dmom, expect))
    # 7. power: dT/dt = f.v_c + n.omega + tau.qdot + m g.vcom
    def T_at(e):
        return kinetic_energy_pin(*step_state(c, qw, q, nu, nd, e))

    dT = richardson(T_at, h_acc)
    power = f @ nu[0:3] + n @ nu[3:6] + tau @ nu[6:13] + MTOT * g @ vcom
    record("dT/dt (FD along motion) vs power of wrench, tau, gravity", relerr(dT, power))
    # 8. flange Jacobian vs finite differences of the flange pose along nu
    J = flange_jacobian(c, qw, q)

    def pose_at(e):
        cc, qq, qj, _ = step_state(c, qw, q, nu, np.zeros(13), e, first_order=True)
        return flange_pose(cc, qq, qj)

    hJ = 1e-4
    pp, Rp = pose_at(hJ)
    pm, Rm = pose_at(-hJ)
    p2p, R2p = pose_at(hJ / 2)
    p2m, R2m = pose_at(-hJ / 2)
    v1 = (pp - pm) / (2 * hJ)
    v2 = (p2p - p2m) / hJ
    w1 = pin.log3(Rp @ Rm.T) / (2 * hJ)
    w2 = pin.log3(R2p @ R2m.T) / hJ
    twist_fd = np.concatenate([(4 * v2 - v1) / 3, (4 * w2 - w1) / 3])
    record("flange J nu vs FD of flange pose (h=1e-4, Richardson)", relerr(J @ nu, twist_fd))
    # 9. Lagrangian FD of b in Euler coordinates (only for 'deep' samples: costly)
    if deep:
        # Represent the same state in Euler coordinates
        R = quat_to_R(qw)
        al = np.array([np.arctan2(R[1, 0], R[0, 0]), -np.arcsin(R[2, 0]),
                       np.arctan2(R[2, 1], R[2, 2])])
        assert relerr(euler_R(al), R) < 1e-14
        if abs(np.cos(al[1])) < 0.3:  # too close to the Euler singularity: skip
            return H, b, nd, J, mom, com, Tp
        resid["_deep_count"] = resid.get("_deep_count", 0) + 1
        s = np.concatenate([c, al, q])
        T = Tmat(al)
        sd = np.linalg.solve(T, nu)
        Ms = Ms_from_energy(s)
        record("M_s (energy polarization) vs T'HT", relerr(Ms, T.T @ H @ T))
        bs = lagrange_bias_s(s, sd, g)
        Tdot_sd = richardson(lambda e: Tmat(al + e * sd[3:6]) @ sd, 1e-3)
        bs_ours = T.T @ (b + H @ Tdot_sd)
        record("Lagrangian FD (Euler coords) b_s vs T'(b + H Tdot sd)", relerr(bs, bs_ours))
        # negative control: dropping the -omega_l x v_l term must be detected by this check
        b_wrong = aux["P"].T @ aux["bp"]
        neg = relerr(bs, T.T @ (b_wrong + H @ Tdot_sd))
        NEG["min over samples: residual if the -w_l x v_l term is dropped"] = min(
            NEG.get("min over samples: residual if the -w_l x v_l term is dropped", 1e300), neg)
        # generalized forces: virtual work gives Q_s = T' [F_b; tau]; checked implicitly.
    return H, b, nd, J, mom, com, Tp


def step_state(c, qw, q, nu, nd, e, first_order=False):
    """State at time e along a 2nd-order Taylor motion in OUR coordinates:
    c + e v + e^2/2 a, R = exp(e w + e^2/2 wdot) R0 (world-frame rotation), q likewise;
    nu + e nu_dot.  For velocity-level FD (first_order) only the linear part is used."""
    a = np.zeros(13) if first_order else nd
    cc = c + e * nu[0:3] + 0.5 * e * e * a[0:3]
    rot = e * nu[3:6] + 0.5 * e * e * a[3:6]
    # second-order correct: R(e) = exp(e w + e^2/2 wdot) R0 holds to O(e^3) for world w
    Rn = pin.exp3(rot) @ quat_to_R(qw)
    qq = R_to_quat_wxyz(Rn)
    qj = q + e * nu[6:13] + 0.5 * e * e * a[6:13]
    vv = nu + e * nd
    return cc, qq, qj, vv


# ----------------------------------------------------- RK4 integration in our coordinates
def rhs(x, g, Fb, tau):
    c, qw, q, nu = x[0:3], x[3:7], x[7:14], x[14:27]
    nd = fd_ours(c, qw / np.linalg.norm(qw), q, nu, g, Fb, tau)
    qwd = 0.5 * quat_mul(np.concatenate([[0.0], nu[3:6]]), qw)  # world-frame omega
    return np.concatenate([nu[0:3], qwd, nu[6:13], nd])


def rk4_conservation_check():
    c, qw, q, nu = random_state(np.random.default_rng(SEED + 1))
    x = np.concatenate([c, qw, q, nu])
    g0 = np.zeros(3)
    z6, z7 = np.zeros(6), np.zeros(7)
    mom0, _ = momentum_world_origin(c, qw, q, nu)
    T0 = kinetic_energy_pin(c, qw, q, nu)
    dt, nsteps = 1e-3, 1000
    x = rk4_free(rhs, x, g0, z6, z7, dt, nsteps)
    c, qw, q, nu = x[0:3], x[3:7], x[7:14], x[14:27]
    mom1, _ = momentum_world_origin(c, qw, q, nu)
    T1 = kinetic_energy_pin(c, qw, q, nu)
    resid["RK4 1 s (dt 1 ms, g=0, no input): max |[P;L_O](1s)-[P;L_O](0)| / scale"] = relerr(
        mom1, mom0)
    resid["RK4 1 s (dt 1 ms, g=0, no input): |T(1s)-T(0)| / T(0)"] = abs(T1 - T0) / T0

    # with gravity: total energy T + V conserved, P grows by m g t, L_O by m (com x g) dt
    c, qw, q, nu = random_state(np.random.default_rng(SEED + 2))
    g = random_gravity(np.random.default_rng(SEED + 3))
    x = np.concatenate([c, qw, q, nu])
    E0 = kinetic_energy_pin(c, qw, q, nu) + potential_energy_pin(c, qw, q, g)
    mom0, _ = momentum_world_origin(c, qw, q, nu)
    x = rk4_free(rhs, x, g, z6, z7, dt, nsteps)
    c, qw, q, nu = x[0:3], x[3:7], x[7:14], x[14:27]
    E1 = kinetic_energy_pin(c, qw, q, nu) + potential_energy_pin(c, qw, q, g)
    mom1, _ = momentum_world_origin(c, qw, q, nu)
    resid["RK4 1 s with gravity: |E(1s)-E(0)| / max(1,|E0|)"] = abs(E1 - E0) / max(1, abs(E0))
    resid["RK4 1 s with gravity: |P(1s)-P(0)-m g t| / scale"] = relerr(
        mom1[0:3] - mom0[0:3], MTOT * g * (nsteps * dt))


# ----------------------------------------------------------------------------- samples
def make_samples():
    samples = []
    for i in range(N_SAMPLES):
        if i == 0:
            c, qw, q, nu = np.zeros(3), np.array([1.0, 0, 0, 0]), Q0.copy(), np.zeros(13)
            g, Fb, tau = np.zeros(3), np.zeros(6), np.zeros(7)
        else:
            c, qw, q, nu = random_state(rng)
            tau = rng.uniform(-20, 20, 7)
            g = random_gravity(rng) if i % 2 == 1 else np.zeros(3)
            Fb = random_wrench(rng) if (i // 2) % 2 == 1 else np.zeros(6)
        deep = i > 0  # sample 0 has nu = 0 (trivial); all others get the Lagrangian check
        H, b, nd, J, mom, com, Tp = check_state(c, qw, q, nu, g, Fb, tau, deep)
        pe, Re = flange_pose(c, qw, q)
        samples.append({
            "index": i,
            "base_position": c.tolist(),
            "base_orientation_wxyz": qw.tolist(),
            "q": q.tolist(),
            "nu": nu.tolist(),
            "tau": tau.tolist(),
            "base_wrench": Fb.tolist(),
            "gravity": g.tolist(),
            "mass_matrix": H.tolist(),
            "bias": b.tolist(),
            "nu_dot": nd.tolist(),
            "flange_position": pe.tolist(),
            "flange_orientation_wxyz": R_to_quat_wxyz(Re).tolist(),
            "flange_jacobian": J.tolist(),
            "momentum": mom.tolist(),
            "kinetic_energy": float(0.5 * nu @ H @ nu),
            "com": com.tolist(),
        })
        if i == 0:
            print("sample 0 flange position:", [repr(float(v)) for v in pe])
            print("sample 0 flange orientation wxyz:", R_to_quat_wxyz(Re).tolist())
            print("sample 0 system COM:", com.tolist())
    return samples


CONVENTIONS = (
    "SI units. Configuration: base_position = base COM c in world; base_orientation_wxyz = unit "
    "quaternion (w,x,y,z), rotation base->world R_b (sample quaternions have w>=0); q joint1..7. "
    "nu = [v_c (base COM velocity, world); omega_b (base angular velocity, world); qdot] (13). "
    "Equations: mass_matrix * nu_dot + bias = [base_wrench; tau], base_wrench = [force (world); "
    "torque about base COM (world)]; bias includes velocity terms and uniform gravity 'gravity' "
    "(world, acts on all bodies); no flange wrench. nu_dot = forward dynamics. flange_jacobian "
    "(6x13): [v_e; omega_e] = J nu, v_e = velocity of the flange frame origin, omega_e angular "
    "velocity, both world. flange_orientation_wxyz = flange->world, w>=0. momentum = [P; L about "
    "world origin] (world). kinetic_energy = 1/2 nu' H nu. com = system centre of mass (world). "
    "Matrices are lists of rows."
)


def main():
    samples = make_samples()
    rk4_conservation_check()
    doc = {
        "generator": "tests/reference/generate_pinocchio_reference.py (Pinocchio free-flyer, "
                     "converted to project conventions; seed %d)" % SEED,
        "pinocchio_version": pin.__version__,
        "urdf": URDF_REL,
        "conventions": CONVENTIONS,
        "samples": samples,
    }
    with open(OUT, "w") as fh:
        json.dump(doc, fh, indent=1)  # json uses repr(): shortest round-trip (exact) doubles
        fh.write("\n")
    # round-trip check of the written file
    with open(OUT) as fh:
        back = json.load(fh)
    assert back["samples"] == samples
    print("\nverification residuals (max over samples, relative to max(1, |reference|)):")
    width = max(len(k) for k in resid)
    worst_ok = True
    print("  (Lagrangian FD check done on %d samples)" % resid.pop("_deep_count", 0))
    width = max(len(k) for k in resid)
    for k, v in resid.items():
        tol = 1e-7 if ("FD" in k or "RK4" in k) else 1e-12
        ok = v < tol
        worst_ok &= ok
        print("  %-*s  %.3e  (tol %.0e) %s" % (width, k, v, tol, "ok" if ok else "FAIL"))
    for k, v in NEG.items():
        ok = v > 1e-4
        worst_ok &= ok
        print("  negative control, %s: %.3e (must be > 1e-4) %s" % (k, v, "ok" if ok else "FAIL"))
    print("wrote", OUT, "with", len(samples), "samples")
    if not worst_ok:
        print("VERIFICATION FAILED", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
