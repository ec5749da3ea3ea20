#!/usr/bin/env python3
"""The run-start restitution prediction against the measured impact: for e = 0.1, 0.5, 0.9 at
1, 5, 20 and 40 % of the Rayleigh time, servodem's own "Restitution at this time step" line
(a two-body impact integrated at set-up, mean of 4 onset phases) next to the head-on impact
that study.py measures with the binary (mean and worst of 8 onset phases). Rewrites the table
between the prediction markers of README.md (about 10 s).
  examples/accuracy/restitution_prediction.py --binary build/release/src/app/servodem \\
      --readme examples/accuracy/README.md
"""
import argparse
import os
import re
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study  # noqa: E402  (the impact scene and runner of the accuracy study)

E_VALUES = (0.1, 0.5, 0.9)
FRACTIONS = (0.01, 0.05, 0.20, 0.40)
PHASES = 8
LINE = re.compile(r"Restitution at this time step \(head-on, ([0-9.e+-]+) m/s\): type 1-1 e "
                  r"[0-9.]+ gives ([0-9.e+-]+) \(([+-][0-9.]+) %, ([0-9.]+) steps in contact\)")


def predicted(runner, e, fraction):
    """servodem's run-start prediction for the impact scene: (e_eff, steps in contact, speed)."""
    log = runner.last_log
    m = LINE.search(log)
    if not m:
        sys.exit(f"restitution_prediction: no prediction line for e={e} dt={fraction} t_R")
    return float(m.group(2)), float(m.group(4)), float(m.group(1))


class KeepingRunner(study.Runner):
    """study.Runner that also keeps the last log (the prediction line is in it)."""

    def run(self, name, script, files=None):
        log, wall = super().run(name, script, files)
        self.last_log = log
        return log, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", required=True)
    ap.add_argument("--readme", help="README.md whose prediction table to rewrite")
    args = ap.parse_args()
    t0 = time.time()
    rows = []
    with tempfile.TemporaryDirectory() as work:
        runner = KeepingRunner(args.binary, work)
        for e in E_VALUES:
            for fraction in FRACTIONS:
                mean = study.impact_point(runner, e, fraction, study.E_REAL, PHASES)
                pred, steps, speed = predicted(runner, e, fraction)
                rows.append((e, fraction, pred, mean["e"], mean["e_worst"], steps, speed))
    lines = [
        "| e | dt / t_R | steps in contact | predicted at set-up e_eff (error) | measured e_eff, "
        f"mean of {PHASES} phases (error) | prediction − measurement | measured worst |",
        "|---|---|---|---|---|---|---|",
    ]
    for e, fraction, pred, meas, worst, steps, speed in rows:
        lines.append(
            f"| {e} | {100 * fraction:g} % | {steps:.1f} | {pred:.4f} ({100 * (pred - e) / e:+.2f} %) "
            f"| {meas:.4f} ({100 * (meas - e) / e:+.2f} %) | {100 * (pred - meas) / e:+.2f} % "
            f"| {100 * worst / e:.2f} % |")
    table = "\n".join(lines)
    note = (f"\n\n{len(rows)} points, {runner.count} runs in {time.time() - t0:.0f} s "
            f"(head-on, r {study.R_IMPACT} m, E {study.E_REAL:g} Pa, {speed:g} m/s).\n")
    print(table + note)
    if args.readme:
        with open(args.readme) as fh:
            text = fh.read()
        begin, end = "<!-- prediction:begin -->\n", "<!-- prediction:end -->"
        a, b = text.index(begin) + len(begin), text.index(end)
        with open(args.readme, "w") as fh:
            fh.write(text[:a] + table + note + "\n" + text[b:])


if __name__ == "__main__":
    main()
