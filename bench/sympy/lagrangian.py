#!/usr/bin/env python3
"""SymPy baseline for the generator benchmark: derive H(q) and C(q, qd) qd of a robot
with a plain SymPy Lagrangian - SymPy's faster path: kinetic energy from body Jacobians, H as its
Hessian in qd, C qd from the Christoffel symbols of the first kind
    c_i = sum_jk 1/2 (dH_ij/dq_k + dH_ik/dq_j - dH_jk/dq_i) qd_j qd_k      (paper 1 eq. 8)
then `cse` over every entry and C code emission (sympy.ccode of each CSE binding), which is what
`recoverdyn generate` is compared with. No trigsimp/simplify (they do not finish on these sizes).

Robots (the same structures as the YAML descriptions recoverdyn reads):
  planar N [fixed|free]   planar N-link chain, every parameter symbolic (l_i, r_i, m_i, I_i; base
                          m0, I0, r0), as robots/pd1991_*.yaml with N links; free-floating: the
                          base pose (x0, y0, theta0) as generalized coordinates, full (3+N) H.
  yaml PATH               a spatial chain from a recoverdyn description with numeric joint
                          placements (xyz, rpy, z axes) and inertials (iiwa7_*.yaml); free-floating
                          bases: the full (6+N) H in base-frame quasi-velocities (v0, w0, qd), and
                          the Christoffel bias over the joint coordinates only (a lower bound on
                          SymPy's work: the quasi-velocity terms are left out).
  rx90                    Staubli RX-90, Khalil modified DH, D3 / RL4 symbolic, the ten general
                          inertial parameters per link at the link origin symbolic (rx90_general.yaml).
Prints one line: "<case> seconds=<wall> ops=<count_ops of the CSE'd code>".
"""
import sys
import time

import sympy as sp


def skew(v):
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def rot_x(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def inertia_matrix(xx, yy, zz, xy, xz, yz):
    return sp.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


def mass_matrix(bodies, q, quasi=None):
    """bodies: (R, p, m, ms, J) with R body->world, p body origin, ms first moment and J inertia
    about the origin in body axes. Velocities (v, w) of every body are linear in the velocity
    variables; quasi(R, p) may supply them (free-floating bases), else they are dR/dt, dp/dt along q."""
    n = len(q)
    qd = sp.symbols(f"qd1:{n + 1}")
    H = sp.zeros(n, n)
    for R, p, m, ms, J in bodies:
        if quasi is None:
            Jv = p.jacobian(q)
            Jw = sp.zeros(3, n)
            for k in range(n):
                W = R.diff(q[k]) * R.T  # [z_k]x
                Jw[:, k] = sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])
        else:
            Jv, Jw = quasi(R, p)
        Jvb, Jwb = R.T * Jv, R.T * Jw
        S = skew(ms)
        H += m * Jvb.T * Jvb - Jvb.T * S * Jwb - Jwb.T * S.T * Jvb + Jwb.T * J * Jwb
    return H, qd


def christoffel_bias(H, coords, qd):
    n = len(coords)
    dH = [H[:n, :n].diff(c) for c in coords]
    c = []
    for i in range(n):
        ci = 0
        for j in range(n):
            for k in range(j, n):
                g = (dH[k][i, j] + dH[j][i, k] - dH[i][j, k]) / 2
                ci += (g if j == k else 2 * g) * qd[j] * qd[k]
        c.append(ci)
    return c


def planar(n, free):
    q = list(sp.symbols(f"q1:{n + 1}"))
    l = sp.symbols(f"l1:{n + 1}", positive=True)
    r = sp.symbols(f"r1:{n + 1}", positive=True)
    m = sp.symbols(f"m1:{n + 1}", positive=True)
    I = sp.symbols(f"I1:{n + 1}", positive=True)
    bodies = []
    coords = q
    if free:
        x0, y0, th0 = sp.symbols("x0 y0 theta0")
        m0, I0, r0 = sp.symbols("m0 I0 r0", positive=True)
        coords = [x0, y0, th0] + q
        origin, angle = sp.Matrix([x0, y0, 0]), th0
        bodies.append((rot_z(angle), origin, m0, sp.zeros(3, 1), inertia_matrix(0, 0, I0, 0, 0, 0)))
        origin = origin + rot_z(angle) * sp.Matrix([r0, 0, 0])
    else:
        origin, angle = sp.zeros(3, 1), 0
    for i in range(n):
        angle = angle + q[i]
        R = rot_z(angle)
        # CM at l_i from joint i on the link, joint i+1 at l_i + r_i.
        bodies.append((R, origin, m[i], sp.Matrix([m[i] * l[i], 0, 0]),
                       inertia_matrix(0, 0, I[i] + m[i] * l[i] ** 2, 0, 0, 0)))
        origin = origin + R * sp.Matrix([l[i] + r[i], 0, 0])
    H, qd = mass_matrix(bodies, coords)
    return H, christoffel_bias(H, coords, qd)


def yaml_chain(path):
    import yaml

    d = yaml.safe_load(open(path))
    n = len(d["links"])
    q = list(sp.symbols(f"q1:{n + 1}"))
    num = lambda v: sp.Float(v) if not isinstance(v, dict) else sp.Float(v["value"])
    free = d["base"]["mode"] != "fixed"
    bodies = []
    R, p = sp.eye(3), sp.zeros(3, 1)
    for i, link in enumerate(d["links"]):
        j = link["joint"]
        x = [num(v) for v in j["xyz"]]
        rpy = [num(v) for v in j["rpy"]]
        p = p + R * sp.Matrix(x)
        R = R * rot_z(rpy[2]) * rot_y(rpy[1]) * rot_x(rpy[0]) * rot_z(q[i])
        R = R.applyfunc(lambda e: sp.nsimplify(e, tolerance=1e-12) if e.is_number else e)
        mass = num(link["mass"])
        c = sp.Matrix([num(v) for v in link["com"]])
        Ic = inertia_matrix(*[num(v) for v in link["inertia"]])
        J = Ic + mass * ((c.T * c)[0] * sp.eye(3) - c * c.T)
        bodies.append((R, p, mass, mass * c, J))
    if not free:
        H, qd = mass_matrix(bodies, q)
        return H, christoffel_bias(H, q, qd)
    b = d["base"]
    mb = num(b["mass"]) if "mass" in b else num(b["m"])
    Ib = inertia_matrix(*[num(v) for v in b["inertia"]]) if "inertia" in b else sp.eye(3)
    # Base frame = world frame at the instant; velocities of a body point: v0 + w0 x p + J qd.
    def quasi(Rb, pb):
        Jv = sp.zeros(3, 6 + n)
        Jw = sp.zeros(3, 6 + n)
        Jv[:, 0:3] = sp.eye(3)
        Jv[:, 3:6] = -skew(pb)
        Jw[:, 3:6] = sp.eye(3)
        Jv[:, 6:] = pb.jacobian(q)
        for k in range(n):
            W = Rb.diff(q[k]) * Rb.T
            Jw[:, 6 + k] = sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])
        return Jv, Jw
    bodies.insert(0, (sp.eye(3), sp.zeros(3, 1), mb, sp.zeros(3, 1), Ib))
    H, _ = mass_matrix(bodies, [None] * (6 + n), quasi)
    Hq = H[6:, 6:]
    qd = sp.symbols(f"qd1:{n + 1}")
    return H, christoffel_bias(Hq, q, qd)


def rx90():
    # Khalil modified DH: T_{j-1,j} = Rx(alpha_j) Tx(d_j) Rz(theta_j) Tz(r_j).
    D3, RL4, G3 = sp.symbols("D3 RL4 G3")
    half = sp.pi / 2
    dh = [(0, 0, 0), (half, 0, 0), (0, D3, 0), (-half, 0, RL4), (half, 0, 0), (-half, 0, 0)]
    q = list(sp.symbols("q1:7"))
    R, p = sp.eye(3), sp.zeros(3, 1)
    bodies = []
    for j, (alpha, d, rr) in enumerate(dh, start=1):
        Rj = rot_x(alpha) * rot_z(q[j - 1])
        p = p + R * (rot_x(alpha) * sp.Matrix([d, 0, 0]) + Rj * sp.Matrix([0, 0, rr]))
        R = R * Rj
        XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M = sp.symbols(f"XX{j} XY{j} XZ{j} YY{j} YZ{j} ZZ{j} MX{j} MY{j} MZ{j} M{j}")
        bodies.append((R, p, M, sp.Matrix([MX, MY, MZ]), inertia_matrix(XX, YY, ZZ, XY, XZ, YZ)))
    H, qd = mass_matrix(bodies, q)
    return H, christoffel_bias(H, q, qd)


def main():
    start = time.perf_counter()
    kind = sys.argv[1]
    if kind == "planar":
        H, c = planar(int(sys.argv[2]), sys.argv[3] == "free")
        label = f"planar{sys.argv[2]}_{sys.argv[3]}"
    elif kind == "yaml":
        H, c = yaml_chain(sys.argv[2])
        label = sys.argv[2].rsplit("/", 1)[-1].removesuffix(".yaml")
    elif kind == "rx90":
        H, c = rx90()
        label = "rx90_general"
    else:
        raise SystemExit(__doc__)
    n = H.shape[0]
    outputs = [H[i, j] for i in range(n) for j in range(i + 1)] + list(c)
    bindings, reduced = sp.cse(outputs)
    code = [sp.ccode(e, assign_to=str(s)) for s, e in bindings]
    code += [sp.ccode(e, assign_to=f"out[{k}]") for k, e in enumerate(reduced)]
    ops = sum(sp.count_ops(e) for _, e in bindings) + sum(sp.count_ops(e) for e in reduced)
    print(f"{label} seconds={time.perf_counter() - start:.2f} ops={ops} lines={len(code)}")


if __name__ == "__main__":
    main()
