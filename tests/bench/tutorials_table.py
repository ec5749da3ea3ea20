#!/usr/bin/env python3
"""The LIGGGHTS tutorials of the compatibility suite, timed in servodem and LIGGGHTS 3.8 serial.

Usage: tutorials_table.py [--repeat N] [--servodem BIN] [--baseline BIN] [CASE...]

Runs each tutorial case's script (tests/liggghts/cases.py: the same scratch copy, `before`
scripts and LIGGGHTS edits as compat.py) alternately in servodem and in Debian's `liggghts`
(serial), N rounds (default 3), the order turned every round so that neither program
always runs first. Prints, per case, both programs' loop times (the sum of the run's
"Loop time of" lines, s) as medians, the ratio of the medians (LIGGGHTS / servodem) and the
lowest and highest ratio of one round. Nothing is compared: compat.py checks the results.
Loop times on a shared machine are noisy; read the ratio, which both runs of a pair share.
--baseline BIN adds a third run to each round, another servodem build (say, before a change):
its median, LIGGGHTS / baseline and baseline / servodem (the change's speed-up).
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


def time_case(case, programs, repeat):
    """[{label: loop s}] of `repeat` rounds of the programs (label, command prefix), the order
    turned by one each round, or None if a run failed."""
    scratch = tempfile.mkdtemp(prefix=f"tutorials-{case.name}-")
    pairs = []
    try:
        base = os.path.join(scratch, "start")
        compat.prepare(compat.scene_source(case), base, case, programs[0][1][0])
        for k in range(repeat):
            shift = k % len(programs)
            order = programs[shift:] + programs[:shift]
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
            pairs.append(loop)
            print(f"  {case.name} round {k + 1}: "
                  + ", ".join(f"{label} {loop[label]:.3f} s" for label, _ in programs),
                  file=sys.stderr, flush=True)
        return pairs
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--servodem", default=os.path.join(REPO, "build", "release", "src",
                                                           "app", "servodem"))
    parser.add_argument("--repeat", type=int, default=3, help="alternating rounds per case")
    parser.add_argument("--baseline", help="another servodem binary, timed in the same rounds")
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
    programs = [("servodem", [servodem]), ("liggghts", [liggghts])]
    extra = ""
    if args.baseline:
        programs.append(("baseline", [os.path.abspath(args.baseline)]))
        extra = f" {'baseline s':>10} {'LIG/base':>8} {'base/sd':>7}"
    print(f"{'tutorial case':<40} {'servodem s':>10} {'LIGGGHTS s':>10} {'ratio':>6}"
          f" {'min':>6} {'max':>6}{extra}   (medians of {args.repeat} alternating rounds)")
    ok = True
    for case in chosen:
        rounds = time_case(case, programs, args.repeat)
        if rounds is None:
            print(f"{case.name:<40} a run failed (compat.py {case.name} shows why)")
            ok = False
            continue
        med = {label: statistics.median(r[label] for r in rounds) for label, _ in programs}
        sd, lg = med["servodem"], med["liggghts"]
        ratios = [r["liggghts"] / r["servodem"] for r in rounds]
        row = (f"{case.name:<40} {sd:>10.3f} {lg:>10.3f} {lg / sd:>6.2f}"
               f" {min(ratios):>6.2f} {max(ratios):>6.2f}")
        if args.baseline:
            base = med["baseline"]
            row += f" {base:>10.3f} {lg / base:>8.2f} {base / sd:>7.2f}"
        print(row, flush=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
