#!/usr/bin/env python3
"""Writes a recoverdyn description of a planar N-link chain with every parameter symbolic
(robots/pd1991_*.yaml extended to N links, Table I defaults repeated): planar_chain.py N fixed|free OUT.yaml"""
import sys

n, mode, out = int(sys.argv[1]), sys.argv[2], sys.argv[3]
lines = [f"robot: planar{n}_{mode}", f"description: planar {n}-link chain, symbolic parameters (benchmark)",
         "geometry: planar", "base:"]
if mode == "free":
    lines += ["  mode: free-floating", "  m: {symbol: m0, value: 40}", "  I: {symbol: I0, value: 6.667}",
              "  r0: {symbol: r0, value: 0.5}"]
else:
    lines += ["  mode: fixed"]
lines.append("links:")
for i in range(1, n + 1):
    lines += [f"  - name: link{i}", f"    joint: q{i}", f"    l: {{symbol: l{i}, value: 0.5}}",
              f"    r: {{symbol: r{i}, value: 0.5}}", f"    m: {{symbol: m{i}, value: 3}}",
              f"    I: {{symbol: I{i}, value: 0.25}}"]
open(out, "w").write("\n".join(lines) + "\n")
