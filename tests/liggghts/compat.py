#!/usr/bin/env python3
"""servodem against LIGGGHTS 3.8 on the same script: the compatibility suite.

Each case (cases.py) copies its scene to a fresh scratch folder per program, runs it unchanged
in servodem, in LIGGGHTS serial and in LIGGGHTS with `mpirun -np 2`, and compares what both
print: thermo columns step by step, means over a stretch of steps, the last value, the number
of dump files. Every comparison prints one row (case, run, what, servodem, LIGGGHTS, relative
difference, tolerance, verdict); the case fails if any row fails or any program fails.

Usage: compat.py --servodem BIN CASE...      run cases (names from --list)
       compat.py --list                       print the case names, one a line

LIGGGHTS is used as a black box: the Debian package `liggghts` (binary `liggghts`) and the
tutorials of `liggghts-doc`, copied to scratch at test time; nothing of LIGGGHTS is kept in the
repository. Without the binary a case exits 77 (ctest: skipped), unless
SERVODEM_REQUIRE_LIGGGHTS=1 (CI), where a missing oracle is a failure.
"""

import argparse
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cases as case_table  # noqa: E402
from checks import loop_seconds, thermo_blocks  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SKIP = 77


# ---- running ---------------------------------------------------------------------------------

def tutorial_root():
    for root in ("/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public",
                 "/usr/share/doc/liggghts-doc/examples/LIGGGHTS/Tutorials_public"):
        if os.path.isdir(root):
            return root
    return None


def scene_source(case):
    if case.tutorial:
        root = tutorial_root()
        return os.path.join(root, case.tutorial) if root else None
    return os.path.join(REPO, case.folder)


def var_args(case):
    out = []
    for k, v in case.vars.items():
        out += ["-var", k, str(v)]
    return out


def run_program(label, prefix, case, cwd):
    """Runs the case's `before` scripts (each its own log), then its script (log.run)."""
    for i, script in enumerate(case.before):
        rc = subprocess.run(prefix + ["-in", script, "-log", f"log.before{i}"] + var_args(case),
                            cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, timeout=case.timeout).returncode
        if rc != 0:
            print(f"  {label}: {script} (run first) exited {rc}")
            return {"ok": False, "dir": cwd, "wall": 0.0, "blocks": [], "loop": 0.0}
    command = prefix + ["-in", case.script, "-log", "log.run"] + var_args(case)
    start = time.monotonic()
    with open(os.path.join(cwd, "screen.txt"), "w") as screen:
        try:
            rc = subprocess.run(command, cwd=cwd, stdout=screen, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, timeout=case.timeout).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    wall = time.monotonic() - start
    log = os.path.join(cwd, "log.run")
    ok = rc == 0 and os.path.exists(log)
    if not ok:
        print(f"  {label}: exit {rc} after {wall:.1f} s; last lines of its screen output:")
        with open(os.path.join(cwd, "screen.txt"), errors="replace") as f:
            for line in f.readlines()[-15:]:
                print("    | " + line.rstrip())
    return {"ok": ok, "dir": cwd, "wall": wall,
            "blocks": thermo_blocks(log) if os.path.exists(log) else [],
            "loop": loop_seconds(log) if os.path.exists(log) else 0.0}


def prepare(src, dst, case, servodem):
    """The case's folder as both programs start from it; `prepare` runs once, in servodem
    (or in LIGGGHTS, serial or -np 2, as case.prepare_with says)."""
    shutil.copytree(src, dst)
    os.makedirs(os.path.join(dst, "post"), exist_ok=True)
    if case.prepare:  # a state both programs start from, made by one program (deterministic)
        script, prep_vars = case.prepare
        program = {"servodem": [servodem], "liggghts": [shutil.which("liggghts")],
                   "liggghts -np 2": [shutil.which("mpirun"), "--allow-run-as-root",
                                      "--oversubscribe", "-np", "2", shutil.which("liggghts")]}
        cmd = program[case.prepare_with] + ["-in", script, "-log", "log.prepare"]
        for k, v in prep_vars.items():
            cmd += ["-var", k, str(v)]
        rc = subprocess.run(cmd, cwd=dst, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL).returncode
        if rc != 0:
            raise RuntimeError(f"preparing {case.name} with {script} failed (exit {rc})")


def run_case(case, servodem, keep):
    src = scene_source(case)
    if src is None or not os.path.isdir(src):
        print(f"{case.name}: scene folder missing ({case.tutorial or case.folder})")
        return False
    scratch = tempfile.mkdtemp(prefix=f"compat-{case.name}-")
    liggghts = shutil.which("liggghts")
    mpirun = shutil.which("mpirun")
    runs = {}
    try:
        base = os.path.join(scratch, "start")
        prepare(src, base, case, servodem)
        work = os.path.join(scratch, "servodem")
        shutil.copytree(base, work)
        runs["servodem"] = run_program("servodem", [servodem], case, work)
        variants = [("liggghts", [liggghts])]
        if case.mpi and mpirun:
            variants.append(("liggghts -np 2", [mpirun, "--allow-run-as-root", "--oversubscribe",
                                                "-np", "2", liggghts]))
        for label, prefix in variants:
            work = os.path.join(scratch, label.replace(" ", "_"))
            shutil.copytree(base, work)
            if case.liggghts_edits:
                path = os.path.join(work, case.script)
                with open(path) as f:
                    text = f.read()
                for old, new in case.liggghts_edits:
                    if old not in text:
                        raise RuntimeError(f"{case.name}: '{old}' is not in {case.script}")
                    text = text.replace(old, new)
                with open(path, "w") as f:
                    f.write(text)
            runs[label] = run_program(label, prefix, case, work)

        ok = all(r["ok"] for r in runs.values())
        sd = runs["servodem"]
        # Each LIGGGHTS run knows the other: statistical checks allow LIGGGHTS' own spread.
        if "liggghts" in runs and "liggghts -np 2" in runs:
            runs["liggghts"]["peer"] = runs["liggghts -np 2"]
            runs["liggghts -np 2"]["peer"] = runs["liggghts"]
        print(f"{'case':<28} {'run':<15} {'what':<52} {'servodem':>14} {'LIGGGHTS':>14}"
              f" {'diff':>9} {'tol':>8}")
        for label, lg in runs.items():
            if label == "servodem" or not (sd["ok"] and lg["ok"]):
                continue
            for check in case.checks:
                if label != "liggghts" and not check.mpi:
                    continue
                for what, a, b, d, tol, good in check.compare(sd, lg):
                    ok = ok and good
                    print(f"{case.name:<28} {label:<15} {what:<52} {a:>14.8g} {b:>14.8g}"
                          f" {d:>9.2e} {tol:>8.2g} {'ok' if good else 'FAIL'}")
        times = "  ".join(f"{k} {v['loop']:.2f} s" for k, v in runs.items())
        ratio = (runs["liggghts"]["loop"] / sd["loop"]
                 if "liggghts" in runs and sd["loop"] > 0 else math.nan)
        print(f"{case.name}: loop times {times}; LIGGGHTS serial / servodem = {ratio:.2f}")
        print(f"{case.name}: {'passed' if ok else 'FAILED'}")
        return ok
    finally:
        if keep:
            print(f"{case.name}: scratch kept in {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--servodem", help="the servodem binary under test")
    parser.add_argument("--list", action="store_true", help="print the case names")
    parser.add_argument("--keep", action="store_true", help="keep the scratch folders")
    parser.add_argument("cases", nargs="*")
    args = parser.parse_args()
    by_name = {c.name: c for c in case_table.CASES}
    if args.list:
        print("\n".join(by_name))
        return 0
    if not args.servodem or not args.cases:
        parser.error("give --servodem BIN and at least one case (--list names them)")
    required = os.environ.get("SERVODEM_REQUIRE_LIGGGHTS") == "1"
    for name in args.cases:
        case = by_name.get(name)
        if case is None:
            parser.error(f"no case '{name}' (--list names them)")
        if not shutil.which("liggghts") or (case.tutorial and not tutorial_root()):
            print(f"{name}: LIGGGHTS 3.8 is not installed (Debian packages liggghts, liggghts-doc)")
            return 1 if required else SKIP
    results = [run_case(by_name[n], os.path.abspath(args.servodem), args.keep) for n in args.cases]
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
