#!/usr/bin/env bash
# lsgrain study triaxial on a tiny two-level study (levels 0 and 20 %, 2 synthetic shapes x 4 copies,
# as tinyConfig in tests/test_triaxial_study.cpp), then scripts/plot_study_triaxial.py --dump: every
# PNG exists with the pixel size dumped (read from its header), every level is named in the legend
# of each per-level figure, fig13 draws the fresh and the 20 % specimen, report.md links every figure;
# scripts/compare_studies.py prints every level of two studies with levels.csv's values. With
# study.seeds (three seeds): fig11's phi_c-alpha_p fit runs over the six runs with slope and
# intercept intervals equal to a recomputation here, report.md and compare_studies.py give the
# means with their 95 % half-widths. scripts/check_claims.py: a verdict per claim on both studies
# (intervals with seeds), and on synthetic tables a verdict flips where a number crosses its criterion.
# Exit 77 (skipped) where Debian's python3-matplotlib is absent.
# usage: study_triaxial_plots.sh LSGRAIN_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1; src=$2; work=$3
py=/usr/bin/python3
fail() { echo "FAIL: $*"; exit 1; }
if ! "$py" -c "import matplotlib, numpy" 2>/dev/null; then
  echo "skip: $py lacks matplotlib or numpy (Debian python3-matplotlib): figures of the study not checked"
  exit 77
fi
rm -rf "$work"; mkdir -p "$work"
"$bin" generate --out "$work/shapes" --count 2 --seed 5 >/dev/null 2>"$work/log" || fail "generate: $(cat "$work/log")"
cat > "$work/study.toml" <<'EOF'
[shapes]
files = ["shapes"]
copies = 4
nodes = 300
resolution = 20
[contact]
mode = "deepest"
kn = 4e6
ks = 4e6
restitution = 0.5
friction = 0.5
[specimen]
solid_fraction = 0.04
seed = 1
[isotropic]
stress = 1e5
tolerance = 0.02
kinetic_ratio = 1e-8
max_steps = 400000
[shear]
strain_rate = 0.2
axial_strain = 0.45
[servo]
alpha = 0.05
max_speed = 0.2
[integration]
time_step_factor = 0.2
local_damping = 0.3
density_scaling = 100.0
[output]
every = 500
checkpoint_every = 2000
contacts_every = 2000
[study]
levels = [0, 20]
EOF
out=$work/out
"$bin" study triaxial "$work/study.toml" --out "$out" 2>"$work/log" || fail "study run: $(cat "$work/log")"
[ -s "$out/levels.csv" ] || fail "no levels.csv"
"$py" "$src/scripts/plot_study_triaxial.py" "$out" --dump "$work/drawn.json" >"$work/plot.log" 2>&1 \
  || fail "plot_study_triaxial.py: $(cat "$work/plot.log")"
"$py" - "$out" "$work/drawn.json" <<'EOF'
import csv, json, os, struct, sys
out, dump = sys.argv[1], sys.argv[2]
drawn = json.load(open(dump))
figs = drawn["figures"]
levels = [float(r["level_pct"]) for r in csv.DictReader(open(os.path.join(out, "levels.csv")))]
errors = []
expected = ["fig9_study", "fig10_study", "fig11_study", "fig13_study", "fig14_study", "fig15_study", "fig17_study"]
for stem in expected:
    if stem not in figs:
        errors.append("%s not drawn" % stem)
        continue
    f = figs[stem]
    path = os.path.join(out, stem + ".png")
    if not os.path.isfile(path) or os.path.abspath(f["path"]) != os.path.abspath(path):
        errors.append("%s: %s missing or not the dumped path %s" % (stem, path, f["path"]))
        continue
    head = open(path, "rb").read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        errors.append("%s: not a PNG" % path)
        continue
    w, h = struct.unpack(">II", head[16:24])
    if (w, h) != (f["width_px"], f["height_px"]):
        errors.append("%s: %dx%d px, the dump says %dx%d" % (stem, w, h, f["width_px"], f["height_px"]))
    if min(w, h) < 500 or max(w, h) > 4000:
        errors.append("%s: %dx%d px is not a readable size" % (stem, w, h))
    labels = " | ".join(f["legend_labels"])
    if f["per_level"]:
        for lv in levels:  # every level named in the legend: "$A_l$ = 20 %"
            if "$A_l$ = %g %%" % lv not in labels:
                errors.append("%s: level %g %% not in the legend (%s)" % (stem, lv, labels))
if figs.get("fig13_study", {}).get("levels_drawn") != ["A00.0", "A20.0"]:
    errors.append("fig13_study: not the fresh and the 20 %% specimen: %s" % figs.get("fig13_study", {}).get("levels_drawn"))
if "R^2" not in " ".join(figs.get("fig11_study", {}).get("legend_labels", [])):
    errors.append("fig11_study: no R^2 in the legend")
if not any("paper" in l for l in figs.get("fig15_study", {}).get("legend_labels", [])):
    errors.append("fig15_study: the paper's end points not in the legend")
# Eq. 10 split: weights + inside groups = the change of sum_j w_j qp_j, recomputed here from levels.csv.
rows = sorted(csv.DictReader(open(os.path.join(out, "levels.csv"))), key=lambda r: float(r["level_pct"]))
def eq10(r):
    t = 0.0
    for k in r:
        if k.startswith("w_") and k.endswith("_c") and float(r[k]) > 0:
            t += float(r[k]) * float(r["qp_" + k[2:]])
    return t
splits = drawn.get("eq10_split", [])
if len(splits) != 1:
    errors.append("eq10_split: %d pairs for 2 levels" % len(splits))
for sp in splits:
    want = eq10(rows[1]) - eq10(rows[0])
    if abs(sp["weights"] + sp["ratios"] - sp["change"]) > 1e-12 or abs(sp["change"] - want) > 1e-7:
        errors.append("eq10_split: %s, recomputed change %g" % (sp, want))
report = open(os.path.join(out, "report.md")).read()
if "Eq. 10 split" not in report:
    errors.append("report.md: no Eq. 10 split table")
for stem in expected:
    if "(%s.png)" % stem not in report:
        errors.append("report.md does not link %s.png" % stem)
for word in ("15 D_max", "1e-3", "| 20 |"):
    if word not in report:
        errors.append("report.md lacks %r" % word)
if errors:
    print("FAIL: " + "\nFAIL: ".join(errors))
    sys.exit(1)
EOF
# scripts/compare_studies.py: the study against itself, every level twice, its cells the table's
"$py" "$src/scripts/compare_studies.py" "$out" "$out" >"$work/compare.md" 2>"$work/log" \
  || fail "compare_studies.py: $(cat "$work/log")"
"$py" - "$out" "$work/compare.md" <<'EOF'
import csv, json, os, sys
out, md = sys.argv[1], sys.argv[2]
text = open(md).read().splitlines()
head = text[0].split(" | ")
lines = [l for l in text[2:] if l.startswith("| ")]
rows = list(csv.DictReader(open(os.path.join(out, "levels.csv"))))
errors = []
if len(lines) != 2 * len(rows):
    errors.append("compare.md: %d rows for %d levels x 2" % (len(lines), len(rows)))
for r in rows:
    mine = [l.split(" | ") for l in lines if l.startswith("| %s | " % r["level_pct"])]
    steps = json.load(open(os.path.join(out, "A%04.1f" % float(r["level_pct"]), "summary.json")))["steps"]
    for cells in mine:
        # printed to 1 decimal: the cell is levels.csv's value rounded, not recomputed
        if cells[head.index("φ_c °")] != "%.1f" % float(r["phi_c_deg"]):
            errors.append("level %s: phi_c %s, levels.csv %s" % (r["level_pct"], cells[head.index("φ_c °")], r["phi_c_deg"]))
        if cells[head.index("steps")].replace(",", "") != str(steps):
            errors.append("level %s: steps %s, summary.json %d" % (r["level_pct"], cells[head.index("steps")], steps))
    if len(mine) != 2:
        errors.append("level %s: %d rows, not 2" % (r["level_pct"], len(mine)))
if errors:
    print("FAIL: " + "\nFAIL: ".join(errors))
    sys.exit(1)
EOF
"$py" "$src/scripts/compare_studies.py" "$work/nowhere" >/dev/null 2>"$work/log" && fail "compare_studies.py: a missing study accepted"
grep -q "nowhere/levels.csv" "$work/log" || fail "compare_studies.py: the error does not name the file: $(cat "$work/log")"
# The same study with three seeds per level.
sed 's/^levels = \[0, 20\]$/levels = [0, 20]\nseeds = [1, 2, 3]/' "$work/study.toml" > "$work/seeds.toml"
grep -q "^seeds = " "$work/seeds.toml" || fail "seeds.toml: no seeds line"
sout=$work/seeds
"$bin" study triaxial "$work/seeds.toml" --out "$sout" 2>"$work/log" || fail "seeded study run: $(cat "$work/log")"
"$py" "$src/scripts/plot_study_triaxial.py" "$sout" --dump "$work/sdrawn.json" >"$work/splot.log" 2>&1 \
  || fail "plot_study_triaxial.py on the seeded study: $(cat "$work/splot.log")"
"$py" "$src/scripts/compare_studies.py" "$sout" >"$work/scompare.md" 2>"$work/log" || fail "compare_studies.py, seeds: $(cat "$work/log")"
"$py" - "$sout" "$work/sdrawn.json" "$work/scompare.md" <<'EOF'
import csv, json, math, os, sys
import numpy as np
out, dump, md = sys.argv[1:4]
f11 = json.load(open(dump))["figures"]["fig11_study"]
runs = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
levels = list(csv.DictReader(open(os.path.join(out, "levels.csv"))))
errors = []
if len(runs) != 6 or sorted({r["seed"] for r in runs}) != ["1", "2", "3"]:
    errors.append("runs.csv: %d rows, seeds %s" % (len(runs), sorted({r["seed"] for r in runs})))
# The fit recomputed: ordinary least squares over the 6 runs, t(0.975, 4) = 2.776445.
x = np.array([float(r["alpha_p_mean_deg"]) for r in runs]); y = np.array([float(r["phi_c_deg"]) for r in runs])
a, b = np.polyfit(x, y, 1)
s2 = np.sum((y - a * x - b) ** 2) / 4; sxx = np.sum((x - x.mean()) ** 2)
da, db = 2.776445 * math.sqrt(s2 / sxx), 2.776445 * math.sqrt(s2 * (1 / 6 + x.mean() ** 2 / sxx))
for k, want in (("slope", a), ("intercept", b), ("slope_ci95", da), ("intercept_ci95", db)):
    got = f11.get(k)
    if got is None or abs(got - want) > 1e-6 * max(1.0, abs(want)):  # runs.csv holds 9 digits
        errors.append("fig11: %s %s, recomputed %s" % (k, got, want))
if f11.get("points") != 6:
    errors.append("fig11: the fit over %s points, not the 6 runs" % f11.get("points"))
if "±" not in " ".join(f11.get("legend_labels", [])):
    errors.append("fig11: no interval in the legend: %s" % f11.get("legend_labels"))
report = open(os.path.join(out, "report.md")).read()
if "95 % interval of the mean" not in report or "± %.1f" % float(levels[0]["phi_c_deg_ci95"]) not in report:
    errors.append("report.md: no seeds note or phi_c interval")
text = open(md).read()
if "%.1f ± %.1f" % (float(levels[0]["phi_c_deg"]), float(levels[0]["phi_c_deg_ci95"])) not in text:
    errors.append("compare_studies.py: no 'phi_c ± ci' cell for the fresh level: %s" % text.splitlines()[2:3])
if errors:
    print("FAIL: " + "\nFAIL: ".join(errors))
    sys.exit(1)
EOF
# scripts/check_claims.py: every claim gets a verdict, with seeds an interval; synthetic tables flip verdicts.
"$py" "$src/scripts/check_claims.py" "$sout" --out "$work/claims.csv" 2>"$work/log" || fail "check_claims.py: $(cat "$work/log")"
"$py" - "$work/claims.csv" "$sout/levels.csv" "$src/scripts/check_claims.py" "$work" <<'EOF'
import csv, subprocess, sys
claims, table, script, work = sys.argv[1:5]
errors = []
rows = list(csv.DictReader(open(claims)))
if len(rows) < 15 or any(r["verdict"] not in ("holds", "does not hold", "not measurable") for r in rows):
    errors.append("claims.csv: %d rows, verdicts %s" % (len(rows), sorted({r["verdict"] for r in rows})))
byid = {r["id"]: r for r in rows}
levels = list(csv.DictReader(open(table)))
want = float(levels[1]["e0"]) - float(levels[0]["e0"])
if abs(float(byid["S5.1-c"]["value"]) - want) > 1e-3 * max(1e-3, abs(want)) or not byid["S5.1-c"]["ci95"]:
    errors.append("S5.1-c: value %s ci %s, the table gives %g with an interval" % (byid["S5.1-c"]["value"], byid["S5.1-c"]["ci95"], want))
def verdict(edit, cid):
    """check_claims on a copy of the table with edit(rows) applied; the verdict of claim cid."""
    rs = [dict(r) for r in levels]
    edit(rs)
    path = work + "/synthetic.csv"
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(levels[0].keys())); w.writeheader(); w.writerows(rs)
    out = subprocess.run(["/usr/bin/python3", script, path], capture_output=True, text=True, check=True).stdout
    return {r["id"]: r for r in csv.DictReader(out.splitlines())}[cid]["verdict"]
def setcol(key, values):
    def f(rs):
        for r, v in zip(rs, values): r[key] = str(v)
    return f
for cid, key, good, bad in (("S5.1-a", "phi_c_deg", (30, 28), (30, 30.2)), ("S5.3-b", "I_m_c", (0.42, 0.3), (0.46, 0.3)),
                            ("S5.1-d", "e_c", (0.8, 0.7), (0.8, 0.81)), ("S5.3-c", "I_m_c", (0.4, 0.36), (0.4, 0.3))):
    g, b = verdict(setcol(key, good), cid), verdict(setcol(key, bad), cid)
    if (g, b) != ("holds", "does not hold"):
        errors.append("%s: %s %s -> %s, %s -> %s" % (cid, key, good, g, bad, b))
if verdict(lambda rs: rs.__delitem__(1), "S5.1-a") != "not measurable":
    errors.append("S5.1-a on one level: not 'not measurable'")
bad = subprocess.run(["/usr/bin/python3", script, work + "/nowhere.csv"], capture_output=True, text=True)
if bad.returncode == 0 or "nowhere.csv" not in bad.stderr:
    errors.append("a missing table: rc %d, %r" % (bad.returncode, bad.stderr))
if errors:
    print("FAIL: " + "\nFAIL: ".join(errors))
    sys.exit(1)
EOF
"$py" "$src/scripts/check_claims.py" "$out" > /dev/null 2>"$work/log" || fail "check_claims.py without seeds: $(cat "$work/log")"
echo "study triaxial plots: ok"
