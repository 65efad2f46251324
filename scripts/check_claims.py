#!/usr/bin/python3
"""The paper's statements of sections 3.2 and 5 checked against a triaxial study's tables.

    /usr/bin/python3 scripts/check_claims.py STUDY [--out claims.csv]

STUDY: a study folder (lsgrain study triaxial; its levels.csv, with study.seeds also the 95 %
half-widths there) or a levels.csv file. Writes one CSV row per claim (standard output, or --out,
written to a temporary name and renamed): id, section, figure, the statement (quoted briefly),
the quantity, our value, its 95 % half-width (where the study has seeds; for a difference of two
levels the half-widths added in quadrature), the criterion, the verdict (holds / does not hold /
not measurable) and whether the interval resolves it (yes: the whole interval is on the verdict's
side of the criterion; no: it straddles it; "-": no interval). Every number comes from the table:
nothing is typed by hand. Exit 0 whatever the verdicts; 1 for an unreadable table.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from eq10_split import eq10_split, write_csv  # noqa: E402

JIANG_IM = 0.42  # I_m,c of fresh ballast in the paper (section 5.3, Fig. 15b)


def load(path):
    table = os.path.join(path, "levels.csv") if os.path.isdir(path) else path
    try:
        with open(table) as f:
            rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    except (OSError, ValueError) as e:
        sys.exit("check_claims: %s: %s" % (table, e))
    if not rows:
        sys.exit("check_claims: %s: no levels" % table)
    for k in ("level_pct", "phi_c_deg", "alpha_p_mean_deg"):
        if k not in rows[0]:
            sys.exit("check_claims: %s: lacks the column %s (not a study's levels.csv)" % (table, k))
    return sorted(rows, key=lambda r: r["level_pct"])


class Levels:
    def __init__(self, rows):
        self.rows = rows
        self.fresh, self.last = rows[0], rows[-1]

    def has(self, *keys):
        return all(k in self.rows[0] for k in keys)

    def ci(self, row, key):
        return row.get(key + "_ci95")

    def change(self, key):
        """last level - fresh, with the half-widths in quadrature (None without seeds)."""
        a, b = self.ci(self.fresh, key), self.ci(self.last, key)
        return self.last[key] - self.fresh[key], (math.hypot(a, b) if a is not None and b is not None else None)

    def steps(self, key):
        return [b[key] - a[key] for a, b in zip(self.rows, self.rows[1:])]


def sign_claim(value, half, negative):
    """Verdict and resolution of 'value < 0' (negative) or 'value > 0'."""
    ok = value < 0 if negative else value > 0
    if half is None:
        return ok, "-"
    return ok, "yes" if abs(value) > half else "no"


def claims(lv):
    """(id, section, figure, statement, quantity, criterion, evaluate) with evaluate() -> (value, half, ok, resolved) or None."""
    two = len(lv.rows) >= 2
    last = "A_l %g %%" % lv.last["level_pct"]

    def change_claim(key, negative):
        def ev():
            if not two or not lv.has(key):
                return None
            v, h = lv.change(key)
            ok, res = sign_claim(v, h, negative)
            return v, h, ok, res
        return ev

    def monotone(key, negative):
        def ev():
            if len(lv.rows) < 2 or not lv.has(key):
                return None
            s = lv.steps(key)
            worst = max(s) if negative else min(s)  # the step closest to breaking the trend
            v, h = lv.change(key)
            ok = all(x < 0 for x in s) if negative else all(x > 0 for x in s)
            return worst, h, ok, ("-" if h is None else "yes" if ok and abs(v) > h else "no")
        return ev

    def form_little():
        if not two or not lv.has("flakiness_F_mean", "elongation_E_mean"):
            return None
        v = max(abs(lv.last["flakiness_F_mean"] - lv.fresh["flakiness_F_mean"]), abs(lv.last["elongation_E_mean"] - lv.fresh["elongation_E_mean"]))
        return v, None, v < 0.05, "-"

    def phi_p_fresh_highest():
        if not two:
            return None
        v = lv.fresh["phi_p_deg"] - max(r["phi_p_deg"] for r in lv.rows[1:])
        h = lv.ci(lv.fresh, "phi_p_deg")
        ok, res = sign_claim(v, h, False)
        return v, h, ok, res

    def linear_fit():
        x = [r["alpha_p_mean_deg"] for r in lv.rows]
        y = [r["phi_c_deg"] for r in lv.rows]
        n = len(x)
        if n < 3:
            return None
        mx, my = sum(x) / n, sum(y) / n
        sxx = sum((a - mx) ** 2 for a in x)
        if sxx == 0:
            return None
        slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx
        ss = sum((b - my - slope * (a - mx)) ** 2 for a, b in zip(x, y))
        tot = sum((b - my) ** 2 for b in y)
        r2 = 1 - ss / tot if tot > 0 else 1.0
        return r2, None, slope > 0 and r2 >= 0.8, "-"

    def qp_groups():
        groups = [k for k in lv.rows[0] if k.startswith("qp_") and k.endswith("_c") and k[3:-2].replace("_", "").isdigit()]
        wk = lambda g: "w_" + g[3:]
        used = [g for g in groups if wk(g) in lv.fresh and lv.fresh[wk(g)] >= 0.01]
        if len(used) < 2:
            return None
        v = lv.fresh[used[-1]] - lv.fresh[used[0]]  # the highest alpha_c group with weight against the lowest, fresh
        return v, None, v > 0, "-"

    def qp_halved():
        if not lv.has("qp_0_10_c", "qp_70_80_c", "w_70_80_c") or lv.fresh["w_70_80_c"] < 0.01 or lv.fresh["qp_0_10_c"] == 0:
            return None
        v = lv.fresh["qp_70_80_c"] / lv.fresh["qp_0_10_c"]
        return v, None, 0.4 <= v <= 0.6, "-"

    def weights_primary():
        if not two or not any(k.startswith("w_") and k.endswith("_c") for k in lv.rows[0]):
            return None
        sp = eq10_split(lv.fresh, lv.last)
        ok = sp["weights"] * sp["change"] > 0 and abs(sp["weights"]) > abs(sp["ratios"])
        return sp["weights"] / sp["change"] if sp["change"] != 0 else 0.0, None, ok, "-"

    def w_high():
        keys = [k for k in lv.rows[0] if k.startswith("w_") and k.endswith("_c") and k[2:-2].replace("_", "").isdigit()]
        high = [k for k in keys if int(k.split("_")[1]) >= 40]
        if not two or not high:
            return None
        v = sum(lv.last[k] for k in high) - sum(lv.fresh[k] for k in high)
        return v, None, v < 0, "-"

    def im_fresh():
        if not lv.has("I_m_c"):
            return None
        v, h = lv.fresh["I_m_c"], lv.ci(lv.fresh, "I_m_c")
        d = abs(v - JIANG_IM)
        ok = d <= 0.03
        return v, h, ok, ("-" if h is None else "yes" if (d + h <= 0.03 if ok else d - h > 0.03) else "no")

    def im_retained():
        if not two or not lv.has("I_m_c") or lv.fresh["I_m_c"] <= 0:
            return None
        v = lv.last["I_m_c"] / lv.fresh["I_m_c"]
        return v, None, 0.85 <= v <= 0.95, "-"

    def eq11():
        if not lv.has("eq11_sum_c", "q_over_p_c_bodies"):
            return None
        v = max(abs(r["eq11_sum_c"] / r["q_over_p_c_bodies"] - 1) for r in lv.rows if r["q_over_p_c_bodies"] != 0)
        return v, None, v <= 0.1, "-"

    def primary():
        if not lv.has("a_c_c", "a_n_c", "a_t_c", "a_cf_c", "a_s_c"):
            return None
        ok = all(min(r["a_c_c"], r["a_n_c"]) > max(r["a_t_c"], r["a_cf_c"]) and r["a_s_c"] < 0 for r in lv.rows)
        v = min(min(r["a_c_c"], r["a_n_c"]) - max(r["a_t_c"], r["a_cf_c"]) for r in lv.rows)
        return v, None, ok, "-"

    def a_c_largest_drop():
        keys = ["a_c_c", "a_n_c", "a_t_c", "a_cf_c"]
        if not two or not lv.has(*keys):
            return None
        d = {k: lv.last[k] - lv.fresh[k] for k in keys}
        others = min(d[k] for k in keys[1:])
        return d["a_c_c"] - others, None, d["a_c_c"] < others, "-"

    return [
        ("S3.2-a", "3.2", "Fig. 4a-b", "the cumulative distributions of E and F display only little change up to 30 %",
         "max |change of mean F|, |change of mean E|, fresh to " + last, "< 0.05", form_little),
        ("S3.2-b", "3.2", "Fig. 4c", "h(alpha_p) shifts left with increasing A_l",
         "largest level-to-level change of mean alpha_p (deg)", "every step < 0", monotone("alpha_p_mean_deg", True)),
        ("S5.1-a", "5.1", "Fig. 10a", "phi_c decreases monotonically with increasing A_l",
         "largest level-to-level change of phi_c (deg)", "every step < 0", monotone("phi_c_deg", True)),
        ("S5.1-b", "5.1", "Fig. 10a", "fresh ballast shows a slightly higher phi_p",
         "phi_p fresh - the highest abraded phi_p (deg)", "> 0", phi_p_fresh_highest),
        ("S5.1-c", "5.1", "Fig. 10b", "e_0 decreases as the particles abrade",
         "e0 at " + last + " - fresh", "< 0", change_claim("e0", True)),
        ("S5.1-d", "5.1", "Fig. 10b", "e_c decreases as the particles abrade",
         "e_c at " + last + " - fresh", "< 0", change_claim("e_c", True)),
        ("S5.1-e", "5.1", "Fig. 9", "q/p decreases with increasing A_l (critical state)",
         "largest level-to-level change of (q/p)_c from body contacts", "every step < 0", monotone("q_over_p_c_bodies", True)),
        ("S5.1-f", "5.1", "Fig. 11", "phi_c tracks alpha_p linearly",
         "R^2 of the least-squares line phi_c(alpha_p) over the levels", "slope > 0 and R^2 >= 0.8", linear_fit),
        ("S5.2-a", "5.2", "Fig. 13", "at the critical state contacts with larger alpha_c have higher q^j/p^j",
         "(q^j/p^j)_c of the highest alpha_c group with w >= 0.01 - the lowest group's, fresh", "> 0", qp_groups),
        ("S5.2-c", "5.2", "Fig. 14a", "(q^j/p^j)_c decreases with increasing alpha_c, nearly halved from [0, 10] to [70, 80] deg "
         "(the paper's own text; Fig. 13's paragraph says the opposite: S5.2-a)",
         "(q^j/p^j)_c of alpha_c in [70, 80] / in [0, 10] deg, fresh (not measurable where w_c of [70, 80] < 0.01)", "0.4 to 0.6", qp_halved),
        ("S5.2-b", "5.2", "Fig. 14b", "w_c^j of contacts with alpha_c >= 40 deg decreases as abrasion progresses",
         "sum of w_c^j over alpha_c >= 40 deg, " + last + " - fresh", "< 0", w_high),
        ("S5.2-d", "5.2", "Fig. 14", "abrasion's primary effect on (q/p)_c is on the proportions w_c^j of the contact groups",
         "share of the change in (q/p)_c, fresh to " + last + ", from the weights (Eq. 10 split: weights + inside groups = 1)",
         "> 0.5", weights_primary),
        ("S5.3-a", "5.3", "Fig. 15a", "a larger A_l leads to lower I_m",
         "I_m,c at " + last + " - fresh", "< 0", change_claim("I_m_c", True)),
        ("S5.3-b", "5.3", "Fig. 15b", "I_m,c is 0.42 for fresh railway ballast",
         "I_m,c fresh", "within 0.03 of 0.42", im_fresh),
        ("S5.3-c", "5.3", "Fig. 15b", "after 30 % mass loss the specimen retains nearly 90 % of its intact I_m,c",
         "I_m,c at " + last + " / fresh", "0.85 to 0.95", im_retained),
        ("S5.4-a", "5.4", "Fig. 17a", "(q/p)_c lies near the Eq. 11 sum of the anisotropies",
         "largest |Eq. 11 sum / (q/p)_c bodies - 1| over the levels", "<= 0.1", eq11),
        ("S5.4-b", "5.4", "Fig. 17b", "a_c,c and a_n,c are the primary positive contributors; a_s,c is negative",
         "smallest min(a_c, a_n) - max(a_t, a_cf) over the levels", "> 0 and a_s < 0 at every level", primary),
        ("S5.4-c", "5.4", "Fig. 17b", "a_c,c has the most significant reduction with increasing A_l",
         "change of a_c,c - the smallest change of a_n, a_t, a_cf, fresh to " + last, "< 0", a_c_largest_drop),
    ]


def main(argv):
    ap = argparse.ArgumentParser(prog="check_claims.py", description="the paper's claims checked against a study's table")
    ap.add_argument("study", help="a study folder (its levels.csv) or a levels.csv file")
    ap.add_argument("--out", help="write the claims CSV here (temporary name, then renamed) instead of standard output")
    a = ap.parse_args(argv)
    out = a.out
    lv = Levels(load(a.study))
    lines = [["id", "section", "figure", "statement", "quantity", "value", "ci95", "criterion", "verdict", "resolved"]]
    for cid, sec, fig, text, quantity, criterion, ev in claims(lv):
        r = ev()
        if r is None:
            lines.append([cid, sec, fig, text, quantity, "", "", criterion, "not measurable", "-"])
            continue
        v, h, ok, res = r
        lines.append([cid, sec, fig, text, quantity, "%.4g" % v, "" if h is None else "%.3g" % h, criterion,
                      "holds" if ok else "does not hold", res])
    if out:
        write_csv(out, lines)
    else:
        csv.writer(sys.stdout).writerows(lines)


if __name__ == "__main__":
    main(sys.argv[1:])
