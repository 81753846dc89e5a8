#!/usr/bin/env bash
# The main job (README's first command, after building): the papers' examples end to end into
# one output folder - exact failure-recoverability reports (`recoverdyn analyze`, Markdown and
# JSON) for robots/pd1991_*.yaml, every scenario of robots/scenarios/ simulated
# (`recoverdyn simulate`) and plotted (`recoverdyn plot`), and an index.md / index.html that
# links everything. Usage: scripts/main_job.sh [OUT_DIR]   (default ./out)
# The recoverdyn binary is $RECOVERDYN (default build/recoverdyn). A scenario whose robot has no
# generated kernels, or a run stopped early, is reported in the index; the job goes on.
set -uo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-out}"
bin="${RECOVERDYN:-$repo/build/recoverdyn}"
case "$bin" in /*) ;; *) bin="$PWD/$bin" ;; esac
if [ ! -x "$bin" ]; then
  echo "main_job: no recoverdyn binary at $bin (build first, or set RECOVERDYN)" >&2
  exit 2
fi
mkdir -p "$out/analysis" "$out/simulations" "$out/figures"
out="$(cd "$out" && pwd)"
index="$out/index.md"
html_body=""
md() { printf '%s\n' "$*" >> "$index"; }
html() { html_body+="$*"$'\n'; }
esc() { sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g'; }

: > "$index"
md "# recoverdyn main job"
md ""
md "Papadopoulos & Dubowsky (1991), *Failure recovery control for space robotic systems*: exact"
md "recoverability analysis of the paper's robots, and the simulations of its examples (Figs. 2, 4-7);"
md "the UR5 (URDF) through the same pipeline; Nanos & Papadopoulos (2015), flexible-joint space"
md "manipulators: the decoupling singularities (eq. 47, Fig. 10), Examples 1-2 (Figs. 6-9, 12-16)."
md "Generated $(date -u '+%Y-%m-%d %H:%M UTC') by \`scripts/main_job.sh\` with \`$("$bin" --version 2>/dev/null)\`."
md ""
html "<h1>recoverdyn main job</h1><p>Papadopoulos &amp; Dubowsky (1991), <i>Failure recovery control for space robotic systems</i>: exact recoverability analysis and simulations of the paper's examples.</p>"

# ------------------------------------------------------------------ analysis reports
md "## Failure-recoverability analysis"
md ""
html "<h2>Failure-recoverability analysis</h2><ul>"
if "$bin" analyze --help > /dev/null 2>&1; then
  for robot in "$repo"/robots/pd1991_*.yaml; do
    name="$(basename "$robot" .yaml)"
    echo "main_job: analyze $name" >&2
    "$bin" analyze "$robot" --markdown > "$out/analysis/$name.md" 2> "$out/analysis/$name.log"
    markdown_status=$?
    "$bin" analyze "$robot" --json > "$out/analysis/$name.json" 2>> "$out/analysis/$name.log"
    json_status=$?
    echo "analyze --markdown: exit status $markdown_status; --json: exit status $json_status" >> "$out/analysis/$name.log"
    if [ $markdown_status -eq 0 ] && [ $json_status -eq 0 ]; then
      md "- **$name**: [report](analysis/$name.md) · [JSON](analysis/$name.json)"
      html "<li><b>$name</b>: <a href=\"analysis/$name.md\">report</a> · <a href=\"analysis/$name.json\">JSON</a></li>"
    else
      md "- **$name**: analysis failed, see [log](analysis/$name.log)"
      html "<li><b>$name</b>: analysis failed, see <a href=\"analysis/$name.log\">log</a></li>"
    fi
  done
else
  md "- \`recoverdyn analyze\` is not available in this build."
  html "<li><code>recoverdyn analyze</code> is not available in this build.</li>"
fi
md ""
html "</ul>"

# ------------------------------------------------------------------ a real arm
# The UR5 of robots/ur5.urdf through the whole pipeline: `import` (URDF -> YAML, fixed and with the
# free-floating overlay), `analyze` of the URDF itself and of the overlay (Markdown + JSON), a
# check that the imported YAML gives the same report as the URDF, and the failure scenario
# robots/scenarios/ur5_failure.yaml, which the simulations loop below runs and plots.
md "## A real arm: the UR5 from its URDF"
md ""
html "<h2>A real arm: the UR5 from its URDF</h2><ul>"
ur5_log="$out/analysis/ur5_pipeline.log"
: > "$ur5_log"
# ur5_step LABEL FILE COMMAND...: runs `recoverdyn COMMAND...` (its stdout goes to analysis/FILE
# unless the command writes FILE itself with -o), logs it, and writes one index line.
ur5_step() {
  local label="$1" target="$2"
  shift 2
  local started=$SECONDS stdout="$out/analysis/$target"
  case " $* " in *" -o "*) stdout="$ur5_log" ;; *) : > "$stdout" ;; esac
  echo "\$ recoverdyn ${*//$repo\//}" >> "$ur5_log"
  if "$bin" "$@" >> "$stdout" 2>> "$ur5_log" || { [ "$stdout" != "$ur5_log" ] && rm -f "$stdout"; false; }; then
    md "- $label: [$target](analysis/$target) ($((SECONDS - started)) s)"
    html "<li>$label: <a href=\"analysis/$target\">$target</a> ($((SECONDS - started)) s)</li>"
  else
    md "- $label: **failed**, see [ur5_pipeline.log](analysis/ur5_pipeline.log)"
    html "<li>$label: <b>failed</b>, see <a href=\"analysis/ur5_pipeline.log\">ur5_pipeline.log</a></li>"
  fi
}
echo "main_job: UR5 pipeline" >&2
ur5_step "\`import robots/ur5.urdf\` (fixed base)" ur5_imported.yaml \
  import "$repo/robots/ur5.urdf" -o "$out/analysis/ur5_imported.yaml"
ur5_step "\`import robots/ur5.urdf --overlay robots/ur5_free_floating.yaml\` (free-floating spacecraft, elbow failed)" \
  ur5_free_floating_imported.yaml \
  import "$repo/robots/ur5.urdf" --overlay "$repo/robots/ur5_free_floating.yaml" -o "$out/analysis/ur5_free_floating_imported.yaml"
ur5_step "\`analyze robots/ur5.urdf --markdown\`" ur5_urdf.md analyze "$repo/robots/ur5.urdf" --markdown
ur5_step "\`analyze robots/ur5.urdf --json\`" ur5_urdf.json analyze "$repo/robots/ur5.urdf" --json
ur5_step "\`analyze robots/ur5_free_floating.yaml --markdown\` (URDF + overlay)" ur5_free_floating.md \
  analyze "$repo/robots/ur5_free_floating.yaml" --markdown
ur5_step "\`analyze robots/ur5_free_floating.yaml --json\`" ur5_free_floating.json \
  analyze "$repo/robots/ur5_free_floating.yaml" --json
md ""
html "</ul>"
# The imported YAML is the same model: its report equals the URDF's (but for the timing line).
if [ -f "$out/analysis/ur5_imported.yaml" ] &&
   "$bin" analyze "$repo/robots/ur5.urdf" 2>> "$ur5_log" | grep -v '^analysis time' > "$out/analysis/ur5_urdf.txt" &&
   "$bin" analyze "$out/analysis/ur5_imported.yaml" 2>> "$ur5_log" | grep -v '^analysis time' > "$out/analysis/ur5_imported.txt"; then
  if cmp -s "$out/analysis/ur5_urdf.txt" "$out/analysis/ur5_imported.txt"; then same="identical"; else same="**different**"; fi
  md "Report of the imported YAML against the URDF's: $same ([URDF](analysis/ur5_urdf.txt), [imported](analysis/ur5_imported.txt))."
  md ""
  md "Verdicts, fixed base (the exact method of each is in the reports):"
  md ""
  md '```'
  sed -n '3,/^$/p' "$out/analysis/ur5_urdf.txt" | sed '/^$/d' >> "$index"
  md '```'
  md ""
  html "<p>Report of the imported YAML against the URDF's: $same.</p><pre>$(sed -n '3,/^$/p' "$out/analysis/ur5_urdf.txt" | esc)</pre>"
fi
if "$bin" analyze "$repo/robots/ur5_free_floating.yaml" > "$out/analysis/ur5_free_floating.txt" 2>> "$ur5_log"; then
  md "Verdicts on the free-floating spacecraft (elbow passive; H* by momentum conservation, eqs. A2-A4), [text report](analysis/ur5_free_floating.txt):"
  md ""
  md '```'
  sed -n '4,/^$/p' "$out/analysis/ur5_free_floating.txt" | sed '/^$/d' >> "$index"
  md '```'
  md ""
  html "<p>Verdicts on the free-floating spacecraft (elbow passive):</p><pre>$(sed -n '4,/^$/p' "$out/analysis/ur5_free_floating.txt" | esc)</pre>"
fi
md "The failure scenario \`robots/scenarios/ur5_failure.yaml\` (shoulder pan joint failed, recoverable_stable, driven by"
md "the recovery law (12) through the elbow) is simulated below: [ur5_failure](#ur5_failure)."
md ""
html "<p>The failure scenario <code>robots/scenarios/ur5_failure.yaml</code> is simulated below.</p>"

# ------------------------------------------------------------------ kinematic trees
# Two arms on one free-floating spacecraft: the analysis across branches (which joints of the
# other arm couple with a failed joint through the base, and for which design values that
# coupling would vanish), and the cross-arm recovery scenario simulated below.
md "## Two arms on one spacecraft: recovery through the other arm"
md ""
html "<h2>Two arms on one spacecraft: recovery through the other arm</h2><ul>"
for name in dual_arm_free_floating dual_arm_spatial_free_floating; do
  robot="$repo/robots/$name.yaml"
  [ -f "$robot" ] || continue
  echo "main_job: analyze $name" >&2
  if "$bin" analyze "$robot" --markdown > "$out/analysis/$name.md" 2> "$out/analysis/$name.log" &&
     "$bin" analyze "$robot" --json > "$out/analysis/$name.json" 2>> "$out/analysis/$name.log"; then
    md "- **$name**: [report](analysis/$name.md) · [JSON](analysis/$name.json) (keys \`branches\`, \`cross_branch\`)"
    html "<li><b>$name</b>: <a href=\"analysis/$name.md\">report</a> · <a href=\"analysis/$name.json\">JSON</a></li>"
  else
    md "- **$name**: analysis failed, see [log](analysis/$name.log)"
    html "<li><b>$name</b>: analysis failed, see <a href=\"analysis/$name.log\">log</a></li>"
  fi
done
md ""
md "The scenario \`robots/scenarios/dual_arm_cross_recovery.yaml\` (arm A's shoulder failed, driven by the"
md "recovery law (12) through arm B's shoulder) is simulated below: [dual_arm_cross_recovery](#dual_arm_cross_recovery)."
md ""
html "</ul><p>The scenario <code>robots/scenarios/dual_arm_cross_recovery.yaml</code> is simulated below.</p>"

# ------------------------------------------------------------------ simulations
md "## Simulations"
md ""
html "<h2>Simulations</h2>"
for scenario in "$repo"/robots/scenarios/*.yaml; do
  name="$(basename "$scenario" .yaml)"
  csv="$out/simulations/$name.csv"
  log="$out/simulations/$name.log"
  description="$(sed -n 's/^description: *//p' "$scenario" | head -1)"
  echo "main_job: simulate $name" >&2
  "$bin" simulate "$scenario" -o "$csv" > "$log" 2>&1
  status=$?
  md "### $name"
  md ""
  md "$description"
  md ""
  html "<h3>$name</h3><p>$(printf '%s' "$description" | esc)</p>"
  if [ $status -eq 0 ] || [ $status -eq 3 ]; then
    [ $status -eq 3 ] && md "**Stopped early:** $(grep 'stopped early' "$log" | sed 's/^recoverdyn: //')" && md ""
    md "Scenario: \`robots/scenarios/$name.yaml\` · data: [CSV](simulations/$name.csv) · [log](simulations/$name.log)"
    md ""
    html "<p>Scenario <code>robots/scenarios/$name.yaml</code> · <a href=\"simulations/$name.csv\">CSV</a> · <a href=\"simulations/$name.log\">log</a></p>"
    if "$bin" plot "$csv" -o "$out/figures/$name" >> "$log" 2>&1; then
      md "![$name time histories](figures/${name}_time.png)"
      md ""
      md "![$name inertial motion](figures/${name}_motion.png)"
      md ""
      html "<p><img src=\"figures/${name}_time.svg\" width=\"800\"><br><img src=\"figures/${name}_motion.svg\" width=\"800\"></p>"
    else
      md "Plotting failed, see the log."
      html "<p>Plotting failed, see the log.</p>"
    fi
  else
    md "Not simulated: \`$(tail -1 "$log" | sed 's/^recoverdyn: //')\`"
    md ""
    html "<p>Not simulated: <code>$(tail -1 "$log" | sed 's/^recoverdyn: //' | esc)</code></p>"
  fi
done

# ------------------------------------------------------------------ paper 2
# Model-based motor PID gains (eqs. 36-39) next to the paper's (40), and the Example 2 motion as a
# sequence of inertial frames (Fig. 16).
md "## Paper 2: flexible-joint structure and controllers"
md ""
html "<h2>Paper 2: flexible-joint structure and controllers</h2>"
# The exact structure of the flexible-joint model: H_q,theta_m triangularity (31a/31b), det A(q) of
# the decoupling matrix (44) and its singular set (47) with a20*, a21*, a22*, and Fig. 10.
flexible="$repo/robots/np2015_flexible_planar.yaml"
echo "main_job: analyze np2015_flexible_planar" >&2
if "$bin" analyze "$flexible" --markdown --figures "$out/figures" > "$out/analysis/np2015_flexible_planar.md" 2> "$out/analysis/np2015_flexible_planar.log" &&
   "$bin" analyze "$flexible" --json > "$out/analysis/np2015_flexible_planar.json" 2>> "$out/analysis/np2015_flexible_planar.log"; then
  md "Decoupling matrix A(q) (eq. 44), its determinant and the singular set det A = 0 (eq. 47) with a20*, a21*, a22*: [report](analysis/np2015_flexible_planar.md) · [JSON](analysis/np2015_flexible_planar.json) (key \`decoupling\`)"
  md ""
  md "$(grep -m1 'numerically a20' "$out/analysis/np2015_flexible_planar.md" | sed 's/^ *//')"
  md ""
  md "![det A = 0 (Fig. 10)](figures/np2015_flexible_planar_decoupling.png)"
  html "<p>Decoupling matrix A(q) (eq. 44) and its singular set (eq. 47): <a href=\"analysis/np2015_flexible_planar.md\">report</a> · <a href=\"analysis/np2015_flexible_planar.json\">JSON</a><br><img src=\"figures/np2015_flexible_planar_decoupling.svg\" width=\"800\"></p>"
else
  md "- **np2015_flexible_planar**: analysis failed, see [log](analysis/np2015_flexible_planar.log)"
  html "<p>np2015_flexible_planar: analysis failed, see <a href=\"analysis/np2015_flexible_planar.log\">log</a></p>"
fi
md ""
if "$bin" tune "$repo/robots/np2015_flexible_planar.yaml" > "$out/analysis/np2015_tune.txt" 2>&1; then
  md "Motor PID gains by pole placement (eqs. 36-39) against the paper's (40): [np2015_tune.txt](analysis/np2015_tune.txt)"
  html "<p>Motor PID gains (eqs. 36-39) against the paper's (40): <a href=\"analysis/np2015_tune.txt\">np2015_tune.txt</a></p>"
fi
md ""
if [ -f "$out/simulations/np2015_ex2_circle.csv" ] &&
   "$bin" plot "$out/simulations/np2015_ex2_circle.csv" -o "$out/figures/np2015_ex2_frames" --figures 24 \
     --animation 100 --animation-seconds 12 >> "$out/simulations/np2015_ex2_circle.log" 2>&1; then
  md "Example 2 motion (Fig. 16), 24 inertial frames: ![Example 2 frames](figures/np2015_ex2_frames_motion.png)"
  md ""
  md "Example 2 motion animation (Fig. 16), 100 frames: ![Example 2 animation](figures/np2015_ex2_frames_animation.gif) ([animated SVG](figures/np2015_ex2_frames_animation.svg))"
  md ""
  html "<p>Example 2 motion (Fig. 16), 24 inertial frames:<br><img src=\"figures/np2015_ex2_frames_motion.svg\" width=\"800\"></p>"
  html "<p>Example 2 motion animation (Fig. 16), 100 frames:<br><img src=\"figures/np2015_ex2_frames_animation.svg\" width=\"800\"></p>"
fi

# ------------------------------------------------------------------ Python (docs/python.md)
# examples/python/recovery_study.py through the module the build placed next to the binary
# (build/python): a design-parameter sweep of the recovery margin |h_12| with batched kernels.
python_dir="$(dirname "$bin")/python"
python="${RECOVERDYN_PYTHON:-$( [ -x /usr/bin/python3 ] && echo /usr/bin/python3 || echo python3 )}"
if [ -f "$python_dir/recoverdyn/__init__.py" ]; then
  mkdir -p "$out/python"
  echo "main_job: examples/python/recovery_study.py" >&2
  md "## Python: a design sweep of the recovery margin"
  md ""
  if PYTHONPATH="$python_dir" RECOVERDYN_CLI="$bin" "$python" "$repo/examples/python/recovery_study.py" "$out/python" \
       > "$out/python/recovery_study.log" 2>&1; then
    md "[examples/python/recovery_study.py](python/recovery_study.log): l2 swept, H batched over q2 (\`robot.mass_matrix\`), the zero of h12 against \`analyze\`'s exact set ([CSV](python/recovery_margins.csv))"
    md ""
    md "![recovery margins](python/recovery_margins.png)"
    html "<h2>Python: a design sweep of the recovery margin</h2><p><a href=\"python/recovery_study.log\">recovery_study.py</a> · <a href=\"python/recovery_margins.csv\">CSV</a><br><img src=\"python/recovery_margins.png\" width=\"800\"></p>"
  else
    md "- recovery_study.py failed, see [log](python/recovery_study.log)"
    html "<h2>Python</h2><p>recovery_study.py failed, see <a href=\"python/recovery_study.log\">log</a></p>"
  fi
  md ""
fi

# ------------------------------------------------------------------ design study (docs/sweep_format.md)
# robots/sweeps/pd1991_l2_counterweight.yaml: paper 1 Fig. 3 with joint 2 failed under the PD law
# (23), l2 from 0 to 0.5 m, 200 random initial states each (`recoverdyn sweep`, all cores), its
# figures (`recoverdyn plot-sweep`) and the fraction that converges without drift against l2.
if "$bin" sweep --help > /dev/null 2>&1; then
  study="$out/sweeps/pd1991_l2_counterweight"
  mkdir -p "$study"
  echo "main_job: sweep pd1991_l2_counterweight" >&2
  md "## Design study: drift-free recovery against the counterweight (l2)"
  md ""
  html "<h2>Design study: drift-free recovery against the counterweight (l2)</h2>"
  if "$bin" sweep "$repo/robots/sweeps/pd1991_l2_counterweight.yaml" -o "$study" > "$study/sweep.log" 2>&1 &&
     "$bin" plot-sweep "$study" >> "$study/sweep.log" 2>&1; then
    md "Paper 1 Fig. 3, joint 2 failed, PD law (23); 11 designs l2 = 0 .. 0.5 m x 200 random initial states ([cases.csv](sweeps/pd1991_l2_counterweight/cases.csv), [summary.json](sweeps/pd1991_l2_counterweight/summary.json)). The paper's claim: only l2 = 0 (q2 ignorable) recovers without drift."
    md ""
    md "| l2 (m) | cases | drift-free | exact verdict |"
    md "| --- | --- | --- | --- |"
    # Columns by name; drift_free is the last one (a quoted stop_reason may hold commas, never after it).
    awk -F, 'NR == 1 { for (c = 1; c <= NF; c++) col[$c] = c; next }
             { k = $col["l2"]; n[k]++; ok[k] += ($NF == "1"); v[k] = $col["verdict"] } END { for (k in n) printf "| %s | %d | %.3f | %s |\n", k, n[k], ok[k] / n[k], v[k] }' \
      "$study/cases.csv" | sort -t'|' -k2 -g >> "$index"
    md ""
    md "![success rate](sweeps/pd1991_l2_counterweight/success_rate.png)"
    md ""
    md "![success map](sweeps/pd1991_l2_counterweight/success_map.png) ![metric histograms](sweeps/pd1991_l2_counterweight/histograms.png)"
    html "<p><a href=\"sweeps/pd1991_l2_counterweight/cases.csv\">cases.csv</a> · <a href=\"sweeps/pd1991_l2_counterweight/summary.json\">summary.json</a><br><img src=\"sweeps/pd1991_l2_counterweight/success_rate.svg\" width=\"800\"><br><img src=\"sweeps/pd1991_l2_counterweight/success_map.svg\" width=\"800\"><br><img src=\"sweeps/pd1991_l2_counterweight/histograms.svg\" width=\"800\"></p>"
  else
    md "- the sweep failed, see [log](sweeps/pd1991_l2_counterweight/sweep.log)"
    html "<p>the sweep failed, see <a href=\"sweeps/pd1991_l2_counterweight/sweep.log\">log</a></p>"
  fi
  md ""
fi

{
  echo "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>recoverdyn main job</title>"
  echo "<style>body{font-family:sans-serif;max-width:900px;margin:2em auto}img{border:1px solid #ddd}</style></head><body>"
  printf '%s' "$html_body"
  echo "</body></html>"
} > "$out/index.html"
echo "main job done: open $out/index.md (or $out/index.html)"
