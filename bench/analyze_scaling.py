#!/usr/bin/env python3
"""Time and peak memory of `recoverdyn analyze --json` (all joints) on the free-floating planar
chains of bench/scaling.py and on described robots, with the methods that decided the verdicts.

  bench/analyze_scaling.py --recoverdyn build/recoverdyn --n 2,3,4,5,6 --symbols 0,1 \\
      --robots robots/iiwa7_free_floating.yaml [--baseline OLD/recoverdyn] [--timeout 300]

Each case runs under /usr/bin/time -v (wall time, maximum resident set size); --baseline runs the
same cases with a second binary right after each one, so both see the same machine load. Prints
a Markdown table; the chains are written to a temporary folder (bench/scaling.py describes them).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scaling import planar_chain  # noqa: E402  (the same chains as the scaling benchmark)


def timed(binary, path, timeout):
    cmd = ["/usr/bin/time", "-v", binary, "analyze", path, "--json"]
    env = dict(os.environ, RECOVERDYN_PROGRESS="never")
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return {"status": f"> {timeout:g} s (stopped)"}
    err = p.stderr.decode()
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", err)
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", err)
    seconds = sum(float(x) * 60 ** k for k, x in enumerate(reversed(wall.group(1).split(":")))) if wall else float("nan")
    row = {"status": "ok" if p.returncode == 0 else f"exit {p.returncode}", "seconds": seconds,
           "peak_mb": int(rss.group(1)) / 1024 if rss else float("nan")}
    if p.returncode == 0:
        report = json.loads(p.stdout)
        row["ignorable"] = ",".join(report["ignorable_coordinates"]) or "-"
        row["verdicts"] = ",".join(sorted({f["verdict"] for f in report["failures"]}))
        row["survey"] = ",".join(sorted({s["method"].split(",")[0] for s in report["ignorability_survey"]}))
    return row


def cell(row):
    if "seconds" not in row:
        return f"{row['status']} | -"
    return f"{row['seconds']:.2f} | {row['peak_mb']:.0f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--recoverdyn", default="build/recoverdyn")
    ap.add_argument("--baseline", help="a second binary, run on each case right after --recoverdyn")
    ap.add_argument("--n", default="2,3,4,5,6")
    ap.add_argument("--symbols", default="0", help="comma list: design symbols l1..lk of the planar chains")
    ap.add_argument("--robots", default="", help="comma list of robot descriptions")
    ap.add_argument("--timeout", type=float, default=300)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        cases = []
        for k in [int(x) for x in args.symbols.split(",")]:
            for n in [int(x) for x in args.n.split(",")]:
                name, text = planar_chain(n, True, k)
                path = os.path.join(work, f"{name}_s{k}.yaml")
                with open(path, "w") as f:
                    f.write(text)
                cases.append((f"planar free-floating N = {n}, {k} symbol(s)", path))
        cases += [(os.path.basename(r), r) for r in args.robots.split(",") if r]
        head = "| case | s | peak MB |" + (" baseline s | baseline MB |" if args.baseline else "")
        print(head + " ignorable | verdicts | survey method |")
        print("|---|---:|---:|" + ("---:|---:|" if args.baseline else "") + "---|---|---|")
        for label, path in cases:
            row = timed(args.recoverdyn, path, args.timeout)
            base = f" {cell(timed(args.baseline, path, args.timeout))} |" if args.baseline else ""
            print(f"| {label} | {cell(row)} |{base} {row.get('ignorable', '-')} | {row.get('verdicts', '-')} | "
                  f"{row.get('survey', '-')} |", flush=True)


if __name__ == "__main__":
    sys.exit(main())
