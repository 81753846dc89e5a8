#!/usr/bin/env python3
"""Paper 1 failure recovery from Python: how a design parameter moves the recovery margin.

With joint q1 failed, the working joint q2 drives it only through the inertia coupling h_12
(Papadopoulos & Dubowsky 1991, eqs. 9-12: the law divides by h_12); the runtime's recovery law
is singular where |h_12| < threshold * sqrt(h_11 h_22). This script loads the Fig. 2 arm, sweeps
the length l2 of link 2, evaluates H over a batch of configurations q2 in [-180, 180] deg for
each value (one batched call per value), and plots the relative margin |h_12| / sqrt(h_11 h_22)
against q2, and where it vanishes against l2, next to the exact zero set of `recoverdyn analyze`
(cos q2 = -(l2^2 m2 + I2) / (l2 m2 (l1 + r1)), evaluated with SymPy where it is installed).

Usage: recovery_study.py [OUT_DIR]   (default ./out/python; needs numpy and matplotlib)
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import recoverdyn  # noqa: E402


def relative_coupling(robot, q2):
    """h_12 / sqrt(h_11 h_22) at q = (0, q2) for every q2 of the batch (H does not depend on q1)."""
    q = np.column_stack([np.zeros_like(q2), q2])
    H = robot.mass_matrix(q)
    return H[:, 0, 1] / np.sqrt(H[:, 0, 0] * H[:, 1, 1])


def zeros(q2, h):
    """Where h changes sign on the grid (linear interpolation), in degrees, q2 >= 0."""
    k = np.nonzero(np.sign(h[:-1]) * np.sign(h[1:]) < 0)[0]
    roots = q2[k] - h[k] * (q2[k + 1] - q2[k]) / (h[k + 1] - h[k])
    return np.degrees(roots[roots >= 0])


def exact_zero(report_symbolic, robot):
    """The analysis' exact zero set cos(q2) = f(parameters) at the robot's values (SymPy), if any."""
    try:
        import sympy
    except ImportError:
        return None
    text = report_symbolic.split("=", 1)[1].replace("^", "**")
    value = float(sympy.sympify(text).subs({sympy.Symbol(k): v for k, v in robot.parameters.items()}))
    return np.degrees(np.arccos(value)) if abs(value) <= 1 else float("nan")


def main(out):
    os.makedirs(out, exist_ok=True)
    robot = recoverdyn.load("pd1991_fixed_2link")
    report = recoverdyn.analyze(robot, failed=["q1"])
    failure = report["failures"][0]
    pair = failure["coupling"][0]
    coupling_symbolic = pair["vanishes"].get("symbolic", "")
    print("analyze: q1 failed -> %s (h_12 = %s; vanishes: %s)"
          % (failure["verdict"], pair["h"], pair["vanishes"].get("equation") or pair["vanishes"]))

    q2 = np.radians(np.linspace(-180.0, 180.0, 1441))
    lengths = np.linspace(0.1, 1.0, 10)
    rows = []
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    for l2 in lengths:
        robot.parameters["l2"] = l2  # every later kernel call uses it
        h = relative_coupling(robot, q2)
        root = zeros(q2, h)
        exact = exact_zero(coupling_symbolic, robot) if coupling_symbolic else None
        rows.append((l2, np.abs(h).min(), root[0] if len(root) else float("nan"),
                     float("nan") if exact is None else exact))
        left.plot(np.degrees(q2), np.abs(h), label="l2 = %.1f m" % l2)
    robot.parameters.reset("l2")
    left.axhline(1e-6, color="k", lw=0.8, ls=":")
    left.set(xlabel="q2 (deg)", ylabel="|h12| / sqrt(h11 h22)", yscale="log",
             title="Recovery margin of failed q1 through q2 (paper 1, Fig. 2 arm)")
    left.legend(fontsize=7, ncol=2)
    table = np.array(rows)
    right.plot(table[:, 0], table[:, 2], "o", label="h12 = 0 on the batch (interpolated)")
    if not np.all(np.isnan(table[:, 3])):
        right.plot(table[:, 0], table[:, 3], "-", label="exact: " + coupling_symbolic)
    right.set(xlabel="l2 (m)", ylabel="q2 where the margin vanishes (deg)",
              title="Where recovery through q2 is singular")
    right.legend(fontsize=7)
    fig.tight_layout()
    figure = os.path.join(out, "recovery_margins.png")
    fig.savefig(figure, dpi=110)
    np.savetxt(os.path.join(out, "recovery_margins.csv"), table, delimiter=",", header="l2,min_margin,q2_zero_deg,q2_zero_exact_deg",
               comments="", fmt="%.9g")
    for l2, low, where, exact in rows:
        print("l2 = %.2f m: min margin on the batch %.3g; h12 = 0 at q2 = %.3f deg (exact %.3f)" % (l2, low, where, exact))
    print("figure:", figure)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "python"))
