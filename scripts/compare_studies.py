#!/usr/bin/python3
"""Two or more triaxial studies side by side, level by level, as a markdown table (e.g. the same
specimens under two contact laws, docs/validation.md "Contact law: node vs deepest").

    /usr/bin/python3 scripts/compare_studies.py STUDY_DIR [STUDY_DIR ...]

Reads each STUDY_DIR/levels.csv (lsgrain study triaxial) and, per level, A*/summary.json for the
step count and time step (with study.seeds: A*/seed_*/summary.json, the steps summed over the seeds,
and the values are the seeds' means with their 95 % half-widths after ±). Writes the table to
standard output; levels in the first study's order.
"""
import csv
import json
import os
import sys

COLS = [("e0", "e0", "{:.3f}"), ("e_c", "e_c", "{:.3f}"), ("phi_p_deg", "φ_p °", "{:.1f}"),
        ("phi_c_deg", "φ_c °", "{:.1f}"), ("I_m_c", "I_m,c", "{:.3f}"), ("coordination_c", "Z_c", "{:.2f}"),
        ("mean_overlap_over_D50_end_compression", "δ̄/D50 end comp.", "{:.1e}"),
        ("mean_overlap_over_D50_c", "δ̄/D50 crit.", "{:.1e}"), ("q_over_p_c_bodies", "(q/p)_c bodies", "{:.3f}")]


def main(dirs):
    if not dirs:
        sys.exit("usage: compare_studies.py STUDY_DIR [STUDY_DIR ...]")
    rows = {}
    for d in dirs:
        path = os.path.join(d, "levels.csv")
        try:
            with open(path) as f:
                for r in csv.DictReader(f):
                    level = os.path.join(d, "A%04.1f" % float(r["level_pct"]))
                    runs = sorted(os.path.join(level, e) for e in os.listdir(level) if e.startswith("seed_")) or [level]
                    summaries = []
                    for run in runs:
                        with open(os.path.join(run, "summary.json")) as s:
                            summaries.append(json.load(s))
                    r.update({"steps": sum(x["steps"] for x in summaries), "dt_s": summaries[0]["dt_s"]})
                    rows.setdefault(r["level_pct"], []).append((d, r))
        except (OSError, KeyError, ValueError) as e:
            sys.exit(f"compare_studies: {path}: {e}")
    print("| A_l % | study | " + " | ".join(c[1] for c in COLS) + " | steps | dt s |")
    print("|---" * (len(COLS) + 4) + "|")
    for level, rs in rows.items():
        for d, r in rs:
            cells = [f.format(float(r[k])) + (" ± " + f.format(float(r[k + "_ci95"])) if k + "_ci95" in r else "") for k, _, f in COLS]
            cells += [f"{int(r['steps']):,}", f"{float(r['dt_s']):.2e}"]
            print(f"| {level} | {os.path.basename(os.path.normpath(d))} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
