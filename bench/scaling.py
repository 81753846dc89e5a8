#!/usr/bin/env python3
"""Growth of the generator's commands with the number of joints.

Writes planar chains (fixed and free-floating base, numeric parameters, optionally some design
symbols) and spatial chains made of repeated iiwa-like links, then times recoverdyn commands on
them and records the peak resident memory and the CPU time (/usr/bin/time -f "%M %U %S"). Prints
a Markdown table and the growth exponents (wall and CPU time) fitted by least squares on log(time)
vs log(N) over the cases that finished.

  bench/scaling.py --recoverdyn build/recoverdyn --command evaluate --family planar_fixed --n 2,4,8,16,30
  bench/scaling.py --command analyze --family planar_free --n 2,3,4,5,6 --symbols 1
  bench/scaling.py --command generate-dynamics --family spatial_fixed --n 6,8,10,12,14
  bench/scaling.py --write-only --family planar_free --n 12 --out /tmp/chains   # descriptions only

Families: planar_fixed, planar_free, spatial_fixed, spatial_free.
Commands: evaluate (evaluate --json at a generic state), analyze (all joints), generate-dynamics
(generate --kernels dynamics), generate (the full library).
"""
import argparse
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import time

# One iiwa-like link cycle (robots/iiwa7_fixed.yaml, peer reference R3): placements alternate so
# that consecutive axes are perpendicular; repeated for chains longer than 7.
IIWA_LINKS = [
    ("[0, 0, 0.1575]", "[0, 0, 0]", 5.76, "[0, -0.03, 0.12]", "[0.0333, 0.033, 0.0123, 0.0002, 0.0001, -0.0008]"),
    ("[0, 0, 0.2025]", "[1.5707963267948966, 0, 3.141592653589793]", 6.35, "[0.0003, 0.059, 0.042]",
     "[0.0305, 0.0304, 0.011, 0.0001, -0.0001, 0.0007]"),
    ("[0, 0.2045, 0]", "[1.5707963267948966, 0, 3.141592653589793]", 3.5, "[0, 0.03, 0.13]",
     "[0.025, 0.0238, 0.0076, -0.0001, 0.0002, -0.0006]"),
    ("[0, 0, 0.2155]", "[1.5707963267948966, 0, 0]", 3.5, "[0, 0.067, 0.034]",
     "[0.017, 0.0164, 0.006, 0.0001, 0.0001, 0.0004]"),
    ("[0, 0.1845, 0]", "[-1.5707963267948966, 3.141592653589793, 0]", 3.5, "[0.0001, 0.021, 0.076]",
     "[0.01, 0.0087, 0.00449, 0.00005, 0.0001, -0.0003]"),
    ("[0, 0, 0.2155]", "[1.5707963267948966, 0, 0]", 1.8, "[0, 0.0006, 0.0004]",
     "[0.0049, 0.0047, 0.0036, 0.00002, 0.00001, 0.00002]"),
    ("[0, 0.081, 0]", "[-1.5707963267948966, 3.141592653589793, 0]", 1.2, "[0, 0, 0.02]",
     "[0.001, 0.001, 0.001, 0.00001, 0.00001, 0.00001]"),
]


def planar_chain(n, free, symbols):
    """Planar chain, paper 1 Table I values; the first `symbols` link lengths l_k are design symbols."""
    name = f"planar{n}_{'free' if free else 'fixed'}"
    lines = [f"robot: {name}", f"description: planar {n}-link chain (scaling benchmark)", "geometry: planar",
             "base:"]
    if free:
        lines += ["  mode: free-floating", "  m: 40", "  I: 6.667", "  r0: 0.5"]
    else:
        lines += ["  mode: fixed"]
    lines.append("links:")
    for i in range(1, n + 1):
        length = f"{{symbol: l{i}, value: 0.5}}" if i <= symbols else "0.5"
        mass, inertia = (4, 0.333) if i % 2 else (3, 0.25)
        lines += [f"  - name: link{i}", f"    joint: q{i}", f"    l: {length}", "    r: 0.5", f"    m: {mass}",
                  f"    I: {inertia}"]
    return name, "\n".join(lines) + "\n"


def spatial_chain(n, free):
    name = f"spatial{n}_{'free' if free else 'fixed'}"
    lines = [f"robot: {name}", f"description: {n}-link chain of iiwa-like links (scaling benchmark)",
             "geometry: spatial", "gravity: [0, 0, 0]", "base:"]
    if free:
        lines += ["  mode: free-floating", "  mass: 500.0", "  inertia: [100, 100, 80, 0, 0, 0]"]
    else:
        lines += ["  mode: fixed"]
    lines += ["mount: {xyz: [0, 0, 0.55], rpy: [0, 0, 0]}", "links:"]
    for i in range(n):
        xyz, rpy, mass, com, inertia = IIWA_LINKS[i % len(IIWA_LINKS)]
        if i > 0 and i % len(IIWA_LINKS) == 0:
            xyz, rpy = "[0, 0.081, 0.1]", "[1.5707963267948966, 0, 0]"  # link 8, 15, ...: after the flange
        lines += [f"  - name: link{i + 1}",
                  f"    joint: {{name: q{i + 1}, type: revolute, xyz: {xyz}, rpy: {rpy}, axis: [0, 0, 1]}}",
                  f"    mass: {mass}", f"    com: {com}", f"    inertia: {inertia}"]
    return name, "\n".join(lines) + "\n"


def describe(family, n, symbols):
    if family == "planar_fixed":
        return planar_chain(n, False, symbols)
    if family == "planar_free":
        return planar_chain(n, True, symbols)
    if family == "spatial_fixed":
        return spatial_chain(n, False)
    if family == "spatial_free":
        return spatial_chain(n, True)
    raise SystemExit(f"unknown family {family}")


def command_line(recoverdyn, command, path, n, workdir):
    if command == "evaluate":
        q = ",".join(f"{0.1 + 0.07 * k:.2f}" for k in range(n))
        qd = ",".join(f"{0.3 - 0.05 * k:.2f}" for k in range(n))
        return [recoverdyn, "evaluate", path, "--q", q, "--qd", qd, "--json"]
    if command == "analyze":
        return [recoverdyn, "analyze", path, "--json"]
    if command == "generate-dynamics":
        return [recoverdyn, "generate", path, "-o", os.path.join(workdir, "out"), "--kernels", "dynamics"]
    if command == "generate":
        return [recoverdyn, "generate", path, "-o", os.path.join(workdir, "out")]
    raise SystemExit(f"unknown command {command}")


def run_case(args, n, workdir):
    name, text = describe(args.family, n, args.symbols)
    path = os.path.join(workdir, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    cmd = command_line(args.recoverdyn, args.command, path, n, workdir)
    # peak RSS (kB), user and system CPU seconds: on a loaded machine the CPU time is the steadier
    # measure, the wall time includes the waits for a core.
    timed = ["/usr/bin/time", "-f", "%M %U %S", "-o", os.path.join(workdir, "time.txt")] + cmd
    start = time.monotonic()
    # Own process group, so that a timeout stops the measured command too, not only /usr/bin/time
    # (an orphan left running would load every later measurement).
    p = subprocess.Popen(timed, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        _, err = p.communicate(timeout=args.timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return {"n": n, "status": f"> {args.timeout:g} s (stopped)"}
    seconds = time.monotonic() - start
    try:
        fields = open(os.path.join(workdir, "time.txt")).read().split()[-3:]
        peak_mb = int(fields[0]) / 1024
        cpu = float(fields[1]) + float(fields[2])
    except (OSError, ValueError, IndexError):
        peak_mb, cpu = float("nan"), float("nan")
    status = "ok" if p.returncode == 0 else f"exit {p.returncode}: {err.decode()[-200:].strip()}"
    return {"n": n, "status": status, "seconds": seconds, "cpu_seconds": cpu, "peak_mb": peak_mb}


def fitted_exponent(rows, key="seconds"):
    pts = [(math.log(r["n"]), math.log(r[key])) for r in rows
           if r.get("status") == "ok" and r.get(key, 0) > 0.05]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sxx if sxx > 0 else None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--recoverdyn", default="build/recoverdyn")
    ap.add_argument("--command", default="evaluate")
    ap.add_argument("--family", default="planar_fixed")
    ap.add_argument("--n", default="2,4,8,16,30")
    ap.add_argument("--symbols", type=int, default=0, help="planar: design symbols l1..lk")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--json", help="append the rows to this JSON-lines file")
    ap.add_argument("--write-only", action="store_true", help="write the descriptions to --out and stop")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    sizes = [int(x) for x in args.n.split(",")]
    if args.write_only:
        os.makedirs(args.out or ".", exist_ok=True)
        for n in sizes:
            name, text = describe(args.family, n, args.symbols)
            with open(os.path.join(args.out or ".", name + ".yaml"), "w") as f:
                f.write(text)
        return
    rows = []
    print(f"| {args.command} | {args.family} | symbols {args.symbols} |")
    print("| N | time s | CPU s | peak MB | status |\n|---:|---:|---:|---:|---|")
    with tempfile.TemporaryDirectory() as workdir:
        for n in sizes:
            r = run_case(args, n, workdir)
            rows.append(r)
            secs = f"{r['seconds']:.2f}" if "seconds" in r else "-"
            cpu = f"{r['cpu_seconds']:.2f}" if "cpu_seconds" in r else "-"
            mem = f"{r['peak_mb']:.0f}" if "peak_mb" in r else "-"
            print(f"| {n} | {secs} | {cpu} | {mem} | {r['status']} |", flush=True)
            if r["status"] != "ok":
                break  # larger cases take longer still
    k = fitted_exponent(rows)
    kc = fitted_exponent(rows, "cpu_seconds")
    print(f"fitted exponent (time ~ N^k, cases > 0.05 s): wall {'-' if k is None else f'{k:.2f}'}, "
          f"CPU {'-' if kc is None else f'{kc:.2f}'}")
    if args.json:
        with open(args.json, "a") as f:
            f.write(json.dumps({"command": args.command, "family": args.family, "symbols": args.symbols,
                                "rows": rows, "exponent": k, "cpu_exponent": kc}) + "\n")


if __name__ == "__main__":
    sys.exit(main())
