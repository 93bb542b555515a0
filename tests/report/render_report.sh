#!/usr/bin/env bash
# The report as a user sees it: write two synthetic sweeps, regular (report_fixture) and
# focused_impact (transient_fixture.py), make their report with `twinflume report`, check the
# focused_impact page states the numbers the fixture built in (the overturning at dx 0.04 m with
# its air gap and none at 0.1 m, the probe peak, time, suction and impulse of the runs' records,
# the unstable and the unfinished run not plotted, the variant scene's probes drawn with the
# scene's, its branched run's parent named in the provenance), check the index's stability map
# lists every run with how far the unstable and the unfinished ones got, render both pages with
# headless Chromium and check each screenshot is a real page (a PNG of some size, with
# many colours, not blank). Exit 77 (skipped) when chromium is not installed.
# TWINFLUME_SCREENSHOT=PREFIX keeps the screenshots as PREFIX<page>.png.
#   Usage: render_report.sh REPORT_FIXTURE TWINFLUME
set -euo pipefail
fixture=$1
tf=$2
here=$(cd "$(dirname "$0")" && pwd)
benchmarks=$(cd "$here/../../benchmarks" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$fixture" "$work/sweeps/regular"
mkdir -p "$work/sweeps/regular/theory"
for scene in U15 U24; do
  "$tf" theory "$benchmarks/regular/$scene.toml" --out "$work/sweeps/regular/theory/$scene.csv" > /dev/null
done
mkdir -p "$work/sweeps/focused_impact/theory"
"$tf" theory "$benchmarks/focused_impact/focused_impact.toml" \
  --out "$work/sweeps/focused_impact/theory/focused_impact.csv" > /dev/null
/usr/bin/python3 "$here/transient_fixture.py" "$benchmarks/focused_impact/focused_impact.toml" \
  "$work/sweeps/focused_impact"
"$tf" report "$work/sweeps" --out "$work/report"
test -s "$work/report/index.html"
for page in "$work/report/regular.html" "$work/report/focused_impact.html"; do
  test -s "$page"
  if grep -q "http://\|https://" "$page"; then
    echo "$page refers to the network:"; grep -o "https\?://[^\"' )]*" "$page" | head; exit 1
  fi
done

# The numbers transient_fixture.py built in (its constants), as the page states them.
/usr/bin/python3 - "$work/report/focused_impact.html" <<'PY'
import html, math, re, sys
text = open(sys.argv[1]).read()
def rows(table_class):
    """Cells of each data row of the page's table of that class, as plain text."""
    found = re.search(r"<table class='" + table_class + r"'>(.*?)</table>", text, re.S)
    table = found.group(1) if found else ""
    return [[html.unescape(re.sub(r"<[^>]+>", "", c)).strip() for c in re.findall(r"<td[^>]*>(.*?)</td>", r, re.S)]
            for r in re.findall(r"<tr>(.*?)</tr>", table, re.S)[1:]]
def num(text):
    try:
        return float(text.split()[0])
    except (ValueError, IndexError):
        return math.nan
failures = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)
# Breaking: an air pocket 0.18 m high from t = 18.69 s, centred at x_f + c (t - t_f) + 0.15 = 12.082 m:
# found at dx 0.04 m (2 dx = 0.08 m of air needed), not at 0.1 m (0.2 m needed), with its height.
breaking = {r[0]: r for r in rows("breaking")}
for solver in ("SPH", "PFEM"):
    r = breaking.get(f"{solver} dx = 0.04 m", ["?"] * 4)
    ok = abs(num(r[2]) - 18.69) < 1e-3 and len(r) > 3 and abs(num(r[3]) - 12.082) < 0.08
    check(ok, f"{solver} dx 0.04 m: overturning at t_b = 18.69 s, x_b = 12.08 m +- 2 dx (page: {r[2:4]})")
    # its size: the pocket's 0.18 m to within the fixture's lattice spacing (SPH measures between
    # the particles' extents, PFEM between the kept triangles, whose edges end on lattice nodes)
    ok = len(r) > 4 and abs(num(r[4]) - 0.18) <= 0.04 + 1e-9 and "of the crest's rise" in r[4]
    check(ok, f"{solver} dx 0.04 m: air gap 0.18 m on the lattice, set against the crest's rise (page: {r[4:5]})")
check("no overturning" in breaking.get("SPH dx = 0.1 m", ["", "", ""])[2], "SPH dx 0.1 m: no overturning")
check("PFEM dx = 0.1 m" not in breaking, "the unstable PFEM dx 0.1 m run is not searched")
# Probe FP1 of SPH dx 0.04, as the run's record in metrics.json gives it: a Gaussian pulse of
# 3000 Pa at 18.74 s + lag 0.2 dx, width 0.02 s, impulse 3000 * 0.02 * sqrt(pi) = 106.3 Pa s.
peaks = {(r[0], r[1]): r for r in rows("probe-peaks")}
r = peaks.get(("SPH dx = 0.04 m", "FP1"), ["?"] * 7)
check(abs(num(r[2]) - 3.0) < 0.01 and abs(num(r[3]) - 18.748) < 1.5e-3, f"FP1 peak 3 kPa at 18.748 s (page: {r[2:4]})")
check(abs(num(r[6]) - 3000 * 0.02 * math.sqrt(math.pi)) < 0.5, f"FP1 impulse 106.3 Pa s (page: {r[6]})")
# Suction as the runner defines it, the lowest pressure within the event window: FP1's pulse
# never goes below zero, so its record names the window's start, 0.78 s before the peak (the
# lowest sample of the whole record is at t = 0); BP1's dip of -800 Pa at 18.95 s + lag 0.2 dx.
check(abs(num(r[5]) - 17.968) < 1.5e-3, f"FP1 suction time 17.968 s, the record's (page: {r[5]})")
r = peaks.get(("SPH dx = 0.04 m", "BP1"), ["?"] * 7)
check(abs(num(r[4]) + 0.8) < 1e-3 and abs(num(r[5]) - 18.958) < 1.5e-3, f"BP1 suction -0.8 kPa at 18.958 s (page: {r[4:6]})")
check(not any(k[0].startswith("PFEM dx = 0.1 m") for k in peaks), "the unstable run has no probe peaks")
check("Not plotted (not results): PFEM dx = 0.1 m" in html.unescape(re.sub(r"<[^>]+>", "", text)),
      "the unstable PFEM run is listed as not plotted")
plain = html.unescape(re.sub(r"<[^>]+>", "", text))
check("SPH dx = 0.02 m UNFINISHED not measured (--measure-only)" in plain and "(reached 9.5 of 20 s)" in plain,
      "the unfinished SPH run of the variant is listed as not plotted, with how far it got")
check(not any(k[0].startswith("SPH dx = 0.02 m") for k in peaks) and "SPH dx = 0.02 m" not in breaking,
      "the unfinished run has no probe peaks and is not searched for breaking")
check("t = 18.00 s of focused_impact (abcdef0)" in plain,
      "the provenance table says which run the variant's branched run went on from, and when")
across = re.search(r"<h2>Probes across the scenes</h2>(.*?)<h2>", text, re.S)
check(bool(across) and "dx = 0.04 m" in across.group(1) and "<img" in across.group(1),
      "the probes of focused_impact and its variant drawn together at dx 0.04 m, the finest both completed")
# The variant's pictures frame the box, as the scene's do: its file is read through its base.
windows = {m.group(1): m.group(2) for m in re.finditer(r"<h2>Scene (\w+):.*?(Window x [^<]*)", text, re.S)}
check(windows.get("focused_impact_shifting") == windows.get("focused_impact") is not None,
      f"the variant's pictures framed as the scene's, round the box of its base file (page: {windows})")
cost = re.search(r"<h3>Accuracy against cost</h3>(.*?)<h3>", text, re.S)
check(bool(cost) and "<img" in cost.group(1), "the accuracy-against-cost chart is drawn (the completed runs have NRMSE)")
sys.exit(1 if failures else 0)
PY

# The index's stability map: every run of both sweeps, the unstable ones with the scene time a
# guard stopped them at against the scene's end, and the guard's reason, the unfinished one with
# the time its manifest had reached.
/usr/bin/python3 - "$work/report/index.html" <<'PY'
import html, re, sys
text = open(sys.argv[1]).read()
found = re.search(r"<h2>Stability map</h2>(.*?)<table class='stability'>(.*?)</table>", text, re.S)
if not found or "<img" not in found.group(1):
    sys.exit("index.html: no stability map drawn")
rows = {tuple(html.unescape(re.sub(r"<[^>]+>", "", c)).strip() for c in re.findall(r"<td[^>]*>(.*?)</td>", r, re.S))
        for r in re.findall(r"<tr>(.*?)</tr>", found.group(2), re.S)[1:]}
expected = {("focused_impact PFEM", "0.1", "UNSTABLE", "17.2 of 20 s", "6.1", "fluid area drift 6.1 % above 5 %"),
            ("focused_impact SPH", "0.04", "COMPLETED", "20 s, the end", "0.01", ""),
            ("regular: U15 PFEM", "0.1", "UNSTABLE", "51 of 51 s", "-0.3", "test status"),
            ("regular: U24 SPH", "0.025", "COMPLETED", "56 s, the end", "0.001", ""),
            ("focused_impact: focused_impact_shifting SPH", "0.02", "UNFINISHED", "9.5 of 20 s", "\u2013",
             "not measured (--measure-only): killed or paused at its restart's t = 9.5 s")}
missing = expected - rows
print(f"stability map: {len(rows)} runs listed")
if missing or len(rows) != 6 + 12:
    sys.exit(f"index.html's stability table lacks {sorted(missing)} (or has not the 18 runs): {sorted(rows)}")
PY

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium is not installed (Debian package chromium, listed in scripts/debian-packages)"
  exit 77
fi
for name in regular focused_impact; do
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --user-data-dir="$work/profile" \
    --hide-scrollbars --window-size=1280,2400 --screenshot="$work/$name.png" "file://$work/report/$name.html" \
    >"$work/chromium.log" 2>&1 || { cat "$work/chromium.log"; exit 1; }
  test -s "$work/$name.png" || { echo "no screenshot of $name"; cat "$work/chromium.log"; exit 1; }
  if [ -n "${TWINFLUME_SCREENSHOT:-}" ]; then cp "$work/$name.png" "$TWINFLUME_SCREENSHOT$name.png"; fi
done
/usr/bin/python3 - "$work/regular.png" "$work/focused_impact.png" <<'PY'
import os, sys
import matplotlib.image as mpimg
import numpy as np
ok = True
for path in sys.argv[1:]:
    size = os.path.getsize(path)
    img = mpimg.imread(path)[:, :, :3]
    colours = len(np.unique((img * 255).astype(np.uint8).reshape(-1, 3), axis=0))
    non_white = float(np.mean(np.any(img < 0.95, axis=2)))
    print(f"{os.path.basename(path)}: {img.shape[1]}x{img.shape[0]}, {size} bytes, {colours} colours, "
          f"{non_white:.1%} not white")
    ok &= size > 50_000 and colours > 200 and 0.03 < non_white < 0.9 and img.shape[0] >= 2000
sys.exit(0 if ok else 1)
PY
