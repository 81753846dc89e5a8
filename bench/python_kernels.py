#!/usr/bin/env python3
"""The Python module's cost (docs/python.md), in one process: batched mass_matrix and
inverse_dynamics over N = 100000 random states against the C++ loop over the same states
(recoverdyn._core._native_seconds: the generated kernel through the raw KernelTable into one
reused output, and into an N-state output array), per state, on 1 and 2 threads, with a fresh
result array and with out= (a preallocated one); and the cost of one single-state call beside a
plain pybind11 no-op call.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_kernels.py [ROBOT ...] [--n N]
Results: bench/README.md (Python module).
"""

import argparse
import os
import time
import timeit

import numpy as np

import recoverdyn
from recoverdyn import _core


def best(f, repeat):
    return min(timeit.repeat(f, number=1, repeat=repeat))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("robots", nargs="*", default=["iiwa7_fixed", "pd1991_free_floating", "dual_arm_spatial_free_floating"])
    parser.add_argument("--n", type=int, default=100000)
    parser.add_argument("--repeat", type=int, default=5)
    a = parser.parse_args()
    print("load average before: %.2f %.2f %.2f; cores: %d" % (os.getloadavg() + (os.cpu_count(),)))
    print("%-31s %-16s %8s %8s %8s %8s %8s %8s %8s %7s %7s" % (
        "robot", "kernel", "C++ tab", "C++ N", "C++ mod", "py 1", "py 1 out", "py 2", "py 2 out", "1out/N", "1/2 out"))
    for name in a.robots:
        robot = recoverdyn.load(name)
        rng = np.random.default_rng(7)
        q, qd, qdd = (rng.uniform(-1, 1, (a.n, robot.dof)) for _ in range(3))
        states = np.ascontiguousarray(np.hstack([q, qd, qdd]))
        H = np.empty((a.n, robot.dof, robot.dof))
        tau = np.empty((a.n, robot.dof))
        calls = {
            "mass_matrix": lambda threads, out=None: robot.mass_matrix(q, threads=threads, out=out),
            "inverse_dynamics": lambda threads, out=None: robot.inverse_dynamics(q, qd, qdd, threads=threads, out=out),
        }
        outs = {"mass_matrix": H, "inverse_dynamics": tau}
        for kernel, call in calls.items():
            try:
                table, batch, model = (_core._native_seconds(robot, kernel, mode, states, a.repeat) / a.n
                                       for mode in ("table", "batch", "model"))
            except ValueError:
                continue
            one = best(lambda: call(1), a.repeat) / a.n
            one_out = best(lambda: call(1, outs[kernel]), a.repeat) / a.n
            two = best(lambda: call(2), a.repeat) / a.n
            two_out = best(lambda: call(2, outs[kernel]), a.repeat) / a.n
            print("%-31s %-16s %8s %8s %8s %8s %8s %8s %8s %7.2f %7.2f" % (
                name, kernel, *("%.0fns" % (t * 1e9) for t in (table, batch, model, one, one_out, two, two_out)),
                one_out / batch, one_out / two_out))
    # Whether a 2-thread call runs on two cores at all on this machine: process CPU time / wall.
    robot = recoverdyn.load("iiwa7_fixed")
    q = np.random.default_rng(3).uniform(-1, 1, (a.n, robot.dof))
    for threads in (1, 2):
        wall, cpu = time.perf_counter(), time.process_time()
        for _ in range(a.repeat):
            robot.mass_matrix(q, threads=threads)
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        print("iiwa7_fixed mass_matrix, threads=%d: CPU / wall = %.2f" % (threads, cpu / wall))
    q0 = np.zeros(robot.dof)
    loops = 100000
    noop = best(lambda: [_core._noop() for _ in range(loops)], a.repeat) / loops
    single = best(lambda: [robot.mass_matrix(q0) for _ in range(loops)], a.repeat) / loops
    kernel = _core._native_seconds(robot, "mass_matrix", "table", np.zeros((loops, 3 * robot.dof)), a.repeat) / loops
    print("single-state call, iiwa7_fixed mass_matrix(q) on a (7,) array: %.2f us (kernel %.2f us); "
          "pybind11 no-op call: %.3f us; overhead %.2f us" % (single * 1e6, kernel * 1e6, noop * 1e6,
                                                             (single - kernel) * 1e6))
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
