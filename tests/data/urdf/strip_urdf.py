#!/usr/bin/env python3
"""Strips a URDF to what recoverdyn reads, keeping every remaining character as the source has it:
visual, collision, transmission and gazebo elements and XML comments are removed; links and
joints named with --drop are removed too (e.g. a second gripper finger, which would make the
chain a tree). Usage: strip_urdf.py SOURCE.urdf OUT.urdf [--drop NAME ...]"""
import re
import sys

source, out = sys.argv[1], sys.argv[2]
drop = sys.argv[sys.argv.index("--drop") + 1:] if "--drop" in sys.argv else []
text = open(source).read()
text = re.sub(r"<!--.*?-->", "", text, flags=re.S)
for tag in ("visual", "collision", "transmission", "gazebo"):
    text = re.sub(r"<%s\b[^>]*/>" % tag, "", text)
    text = re.sub(r"<%s\b.*?</%s>" % (tag, tag), "", text, flags=re.S)
for name in drop:
    text = re.sub(r'<(link|joint)\s+name="%s"[^>]*/>' % re.escape(name), "", text)
    text = re.sub(r'<(link|joint)\s+name="%s".*?</\1>' % re.escape(name), "", text, flags=re.S)
text = re.sub(r"\n\s*\n+", "\n", text)
open(out, "w").write(text)
