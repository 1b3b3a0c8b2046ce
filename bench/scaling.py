"""Thread scaling for bench/compare and bench/dense/compare.

Each code's higher/lower thread-count rate from each repeat's adjacent runs
(the VM's speed drifts over minutes, so not a ratio of medians taken apart),
beside how unequal the CPUs were at that repeat (bench/cpu-speeds, one line
"case,repeat,seconds per CPU" in cpu.csv).
"""
import statistics


def print_scaling(rows, case_of, cpu_csv, names, order, case_title=None):
    speeds = {}
    try:
        for line in open(cpu_csv):
            case, rep, s = line.strip().split(",", 2)
            speeds[(case, rep)] = [float(x) for x in s.split()] if s != "n/a" else []
    except OSError:
        pass

    def spread(case, rep):
        v = speeds.get((case, rep), [])
        return max(v) / min(v) if len(v) > 1 else None

    pairs = {}
    for r in rows:
        pairs.setdefault((case_of(r), r["code"], r["rep"]), {})[int(r["par"])] = float(r["pss"])
    pars = sorted(set(int(r["par"]) for r in rows))
    if len(pars) < 2:
        return
    lo, hi = pars[0], pars[-1]
    first = ("| %s " % case_title) if case_title else ""
    print()
    print(first + "| code | %d / %d threads (median of repeats) | each repeat | median of repeats with "
          "CPUs within 10 %% | slowest / fastest CPU loop (each repeat) |" % (hi, lo))
    print("|---" * (6 if case_title else 5) + "|")
    cases = sorted(set((k[0], k[1]) for k in pairs), key=lambda k: (int(k[0]) if k[0].isdigit() else 0, order[k[1]]))
    for case, code in cases:
        reps = [(k[2], p[hi] / p[lo]) for k, p in sorted(pairs.items())
                if k[:2] == (case, code) and lo in p and hi in p]
        if not reps:
            continue
        each = [x for _, x in reps]
        fair = [x for r, x in reps if spread(case, r) is not None and spread(case, r) <= 1.1]
        print((("| %s " % case) if case_title else "") + "| %s | %.2f | %s | %s | %s |" % (
            names[code], statistics.median(each), " / ".join("%.2f" % x for x in each),
            ("%.2f (%d)" % (statistics.median(fair), len(fair))) if fair else "none",
            " / ".join("%.2f" % spread(case, r) if spread(case, r) else "n/a" for r, _ in reps)))
