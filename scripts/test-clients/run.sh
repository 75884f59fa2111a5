#!/usr/bin/env bash
# make test-clients: the outputs opened by the tools people use.
#   1. a coarse Fig. 4a run of each scalar (two snapshots, all four fields) into OUT/runs/;
#   2. each run's NAME.xmf in ParaView's XDMF and XDMF3 readers (pvbatch under xvfb-run), every
#      attribute at every snapshot compared with the HDF5 datasets read by h5py;
#   3. a damage map warped by displacement rendered to OUT/fig4a-damage-warped.png;
#   4. the README's Python example on each run;
#   5. make report-html's site in headless Chromium: every image loads, every local link exists, the index shows the ledger figure.
# Usage: scripts/test-clients/run.sh BRITTLE OUT
set -euo pipefail
brittle=$(realpath "$1")
out=$(realpath -m "$2")
here=$(dirname "$(realpath "$0")")
repo=$(realpath "$here/../..")
python=/usr/bin/python3  # Debian's python3, the one python3-h5py and ParaView are built for
chromium=$(command -v chromium || command -v chromium-browser)
start=$(date +%s)
step() { echo "== $* ($(($(date +%s) - start)) s)"; }
rm -rf "$out" && mkdir -p "$out/runs"

step "coarse runs"
runs=()
for scalar in float double "long double" float128; do
  dir="$out/runs/${scalar// /_}"
  # One thread each: small runs, and on a loaded machine OpenMP waits cost more than they save.
  "$brittle" run "$repo/studies/scenes/fig4a.json" --out "$dir" --quiet --threads 1 \
    --set grid.nx=203 --set grid.ny=82 --set time.end=2e-5 --set 'outputs.snapshots=[1e-5,2e-5]' \
    --set 'outputs.fields=["damage","displacement","velocity","energy_density"]' --set "numerics.scalar=$scalar"
  runs+=("$dir/fig4a.xmf")
done

for reader in xdmf xdmf3; do
  step "ParaView reader $reader"
  xvfb-run -a pvbatch "$here/paraview_check.py" "$reader" "${runs[@]}" > "$out/paraview-$reader.log" 2>&1 \
    || { grep -v "^$" "$out/paraview-$reader.log" | tail -40; echo "FAIL: ParaView's $reader reader (log: $out/paraview-$reader.log)" >&2; exit 1; }
  grep -E "^  |FAIL" "$out/paraview-$reader.log"
done

step "render"
xvfb-run -a pvbatch "$here/render.py" "$out/runs/double/fig4a.xmf" "$out/fig4a-damage-warped.png" > "$out/render.log" 2>&1 \
  || { grep -v "^$" "$out/render.log" | tail -40; echo "FAIL: rendering (log: $out/render.log)" >&2; exit 1; }
grep -E "^  |FAIL" "$out/render.log"

step "README's Python example"
sed -n '/<!-- python-example:begin -->/,/<!-- python-example:end -->/p' "$repo/README.md" | sed '1,2d;$d' | sed '$d' > "$out/readme_example.py"
[ -s "$out/readme_example.py" ] || { echo "FAIL: no python-example block in README.md" >&2; exit 1; }
for xmf in "${runs[@]}"; do "$python" "$out/readme_example.py" "${xmf%.xmf}.h5"; done

step "report-html in Chromium"
make -C "$repo" --no-print-directory report-html REPORTS=reports > "$out/report-html.log"
"$python" "$here/site_check.py" "$repo/reports-html" "$chromium"

step "all clients passed; PNG in $out/fig4a-damage-warped.png"
