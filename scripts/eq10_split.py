"""Helpers of the study-table scripts (scripts/plot_study_triaxial.py, check_claims.py,
make_shape_set.py): Eq. 10's split of the change in (q/p)_c between two study levels (rows of
levels.csv), and a CSV writer that fails cleanly. Standard library only."""
import csv
import math
import os
import sys


def eq10_split(a, b):
    """Eq. 10, (q/p)_c = sum_j w_j (q^j/p^j), from level a to level b, split exactly with the two levels'
    means: the change = sum_j dw_j mean(q^j/p^j) (the weights) + sum_j mean(w_j) d(q^j/p^j) (inside the
    groups). Groups empty at a level (w = 0, no ratio) count with the ratio 0."""
    groups = [k[2:-2] for k in a if k.startswith("w_") and k.endswith("_c") and "qp_" + k[2:] in a]

    def wq(lv, g):
        w, q = float(lv["w_%s_c" % g]), float(lv["qp_%s_c" % g])
        return (w, q) if w > 0 and math.isfinite(q) else (0.0, 0.0)
    total = weights = ratios = 0.0
    for g in groups:
        (wa, qa), (wb, qb) = wq(a, g), wq(b, g)
        total += wb * qb - wa * qa
        weights += (wb - wa) * (qa + qb) / 2
        ratios += (wa + wb) / 2 * (qb - qa)
    return {"from": a["level_pct"], "to": b["level_pct"], "change": total, "weights": weights, "ratios": ratios}


def write_csv(path, rows, header=""):
    """rows to path through a temporary file; a failed write (a full disk) removes the temporary,
    leaves an older file as it was and exits with one line."""
    tmp = path + ".tmp"
    try:
        with open(tmp, "w", newline="") as f:
            f.write(header)
            csv.writer(f).writerows(rows)
        os.replace(tmp, path)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        sys.exit("%s: %s: %s" % (os.path.basename(sys.argv[0]), path, e.strerror or e))
