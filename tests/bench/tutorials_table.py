#!/usr/bin/env python3
"""The LIGGGHTS tutorials of the compatibility suite, timed in servodem and LIGGGHTS 3.8 serial.

Usage: tutorials_table.py [--repeat N] [--servodem BIN] [CASE...]

Runs each tutorial case's script (tests/liggghts/cases.py: the same scratch copy, `before`
scripts and LIGGGHTS edits as compat.py) alternately in servodem and in Debian's `liggghts`
(serial), N pairs (default 3), the order of the two swapped every pair so that neither
program always runs first. Prints, per case, both programs' loop times (the sum of the run's
"Loop time of" lines, s) as medians, the ratio of the medians (LIGGGHTS / servodem) and the
lowest and highest ratio of one pair. Nothing is compared: compat.py checks the results.
Loop times on a shared machine are noisy; read the ratio, which both runs of a pair share.
"""

import argparse
import os
import shutil
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "tests", "liggghts"))
import cases as case_table  # noqa: E402
import compat  # noqa: E402


def edit_for_liggghts(case, work):
    """The case's LIGGGHTS-only script edits (compat.py applies the same)."""
    if not case.liggghts_edits:
        return
    path = os.path.join(work, case.script)
    with open(path) as f:
        text = f.read()
    for old, new in case.liggghts_edits:
        text = text.replace(old, new)
    with open(path, "w") as f:
        f.write(text)


def time_case(case, servodem, liggghts, repeat):
    """[(servodem s, LIGGGHTS s)] of `repeat` alternating pairs, or None if a run failed."""
    scratch = tempfile.mkdtemp(prefix=f"tutorials-{case.name}-")
    pairs = []
    try:
        base = os.path.join(scratch, "start")
        compat.prepare(compat.scene_source(case), base, case, servodem)
        for k in range(repeat):
            order = [("servodem", [servodem]), ("liggghts", [liggghts])]
            if k % 2:
                order.reverse()
            loop = {}
            for label, prefix in order:
                work = os.path.join(scratch, f"{label}{k}")
                shutil.copytree(base, work)
                if label == "liggghts":
                    edit_for_liggghts(case, work)
                run = compat.run_program(label, prefix, case, work)
                shutil.rmtree(work, ignore_errors=True)
                if not run["ok"] or run["loop"] <= 0:
                    return None
                loop[label] = run["loop"]
            pairs.append((loop["servodem"], loop["liggghts"]))
            print(f"  {case.name} pair {k + 1}: servodem {loop['servodem']:.3f} s,"
                  f" liggghts {loop['liggghts']:.3f} s", file=sys.stderr, flush=True)
        return pairs
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--servodem", default=os.path.join(REPO, "build", "release", "src",
                                                           "app", "servodem"))
    parser.add_argument("--repeat", type=int, default=3, help="alternating pairs per case")
    parser.add_argument("cases", nargs="*", help="case names (default: every tutorial case)")
    args = parser.parse_args()
    tutorials = [c for c in case_table.CASES if c.tutorial]
    by_name = {c.name: c for c in tutorials}
    chosen = [by_name[n] if n in by_name else parser.error(f"no tutorial case '{n}'")
              for n in args.cases] or tutorials
    liggghts = shutil.which("liggghts")
    if not liggghts or not compat.tutorial_root():
        print("LIGGGHTS 3.8 is not installed (Debian packages liggghts, liggghts-doc)")
        return 77
    servodem = os.path.abspath(args.servodem)
    print(f"{'tutorial case':<40} {'servodem s':>10} {'LIGGGHTS s':>10} {'ratio':>6}"
          f" {'min':>6} {'max':>6}   (medians of {args.repeat} alternating pairs)")
    ok = True
    for case in chosen:
        pairs = time_case(case, servodem, liggghts, args.repeat)
        if pairs is None:
            print(f"{case.name:<40} a run failed (compat.py {case.name} shows why)")
            ok = False
            continue
        sd = statistics.median(p[0] for p in pairs)
        lg = statistics.median(p[1] for p in pairs)
        ratios = [p[1] / p[0] for p in pairs]
        print(f"{case.name:<40} {sd:>10.3f} {lg:>10.3f} {lg / sd:>6.2f}"
              f" {min(ratios):>6.2f} {max(ratios):>6.2f}", flush=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
