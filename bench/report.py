#!/usr/bin/env python3
"""Markdown tables for bench/README.md from the benchmark outputs.
  report.py kernels kernels.json     ns/call (medians) per kernel / robot / engine, and each
                                     peer's time as a multiple of recoverdyn's (x = peer / recoverdyn)
                                     plus recoverdyn / fastest peer and the issue's MuJoCo targets
  report.py generator generator.txt  recoverdyn generate vs SymPy: seconds, peak MiB, speed-up"""
import json
import sys

KERNELS = ["mass_matrix", "bias", "nonlinear_effects", "dynamics", "inverse_dynamics", "forward_dynamics",
           "full_mass_matrix"]
ROBOTS = ["pd1991_free_floating", "iiwa7_fixed", "iiwa7_free_floating", "rx90_general"]
ENGINES = ["recoverdyn", "MuJoCo", "DART", "KDL"]
# recoverdyn <= this fraction of MuJoCo's time (the constant-factor targets of the scaling work;
# bias + gravity against MuJoCo's RNEA at zero acceleration).
MUJOCO_TARGET = {"mass_matrix": 0.10, "inverse_dynamics": 0.10, "bias": 0.10, "nonlinear_effects": 0.10,
                 "forward_dynamics": 0.17}
# The peers' counterpart of a recoverdyn-only kernel: their sum of these calls.
PEER_KERNELS = {"full_mass_matrix": ["mass_matrix"], "nonlinear_effects": ["bias"],
                "dynamics": ["mass_matrix", "bias"]}


def peer_time(times, kernel, robot, engine):
    parts = [times.get((k, robot, engine)) for k in PEER_KERNELS.get(kernel, [kernel])]
    return None if any(t is None for t in parts) else sum(parts)


def kernels(path):
    data = json.load(open(path))
    times = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b.get("run_name", b["name"]).split("_median")[0]
        kernel, robot, engine = name.split("/")[:3]
        scale = {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
        # CPU time: on a shared machine the wall time also counts the time the thread waited.
        times[(kernel, robot, engine)] = b["cpu_time"] * scale
    print("| kernel | robot | recoverdyn ns | MuJoCo ns (x) | DART ns (x) | KDL ns (x) | recoverdyn / fastest peer | recoverdyn / MuJoCo (target) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for kernel in KERNELS:
        for robot in ROBOTS:
            rd = times.get((kernel, robot, "recoverdyn"))
            if rd is None:
                continue
            cells = [f"{rd:.0f}"]
            peers = []
            for engine in ENGINES[1:]:
                t = peer_time(times, kernel, robot, engine)
                if t is None:
                    cells.append("-")
                else:
                    peers.append(t)
                    cells.append(f"{t:.0f} ({t / rd:.1f}x)")
            fastest = f"{rd / min(peers):.2f}" if peers else "-"
            mj = peer_time(times, kernel, robot, "MuJoCo")
            target = MUJOCO_TARGET.get(kernel if kernel != "full_mass_matrix" else "mass_matrix")
            vs = "-"
            if mj:
                vs = f"{rd / mj:.2f}" + (f" (<= {target}: {'met' if rd / mj <= target else 'NOT met'})" if target else "")
            print(f"| {kernel} | {robot} | " + " | ".join(cells) + f" | {fastest} | {vs} |")


def generator(path):
    # Lines: name, recoverdyn --kernels dynamics (in-process s, process wall s, peak KiB), full
    # library (wall s, peak KiB), SymPy (s or ">cap", peak KiB).
    print("| robot | recoverdyn H + C qd s (in-process) | process wall s | peak MiB | full library s | "
          "SymPy s | SymPy peak MiB | SymPy / recoverdyn |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for line in open(path):
        name, dyn_s, dyn_wall, dyn_kb, rd_s, rd_kb, sp_s, sp_kb = line.split()
        rd = float(dyn_s)
        mib = lambda kb: f"{int(kb) / 1024:.0f}" if kb.isdigit() else "-"
        if sp_s.startswith(">"):
            ratio = f">{float(sp_s[1:]) / rd:.0f}x"
        else:
            ratio = f"{float(sp_s) / rd:.0f}x"
        print(f"| {name} | {rd:.4f} | {float(dyn_wall):.2f} | {mib(dyn_kb)} | {float(rd_s):.2f} | {sp_s} | "
              f"{mib(sp_kb)} | {ratio} |")


if __name__ == "__main__":
    {"kernels": kernels, "generator": generator}[sys.argv[1]](sys.argv[2])
