#!/usr/bin/env python3
"""Servo-phase cost: the compaction bed with the servo plate moving versus held still.

Issue 5: the servo phase of examples/servo_compaction may cost at most 10 % more than the same
bed with the plate held still (the controller and the mesh motion must be cheap). Both runs
continue from one data file written after 10000 servo steps (plate in contact, near its
target; examples/servo_adaptive/in.servo_phase), so they see the same bed and the same
contacts; "still" only sets `fix_modify servo integrate stop`. Prints the median ns per particle-step of each (the run's own
"Cost" line) over --repeat runs, their ratio, and with --callgrind the instruction counts of
the run loop (deterministic, unlike times on a shared machine).

    python3 tests/bench/servo_phase_bench.py [--servodem PATH] [--steps N] [--repeat K]
                                             [--callgrind]
"""
import argparse
import pathlib
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "servo_compaction"

PHASE = REPO / "examples" / "servo_adaptive" / "in.servo_phase"
# Both timed runs: no per-step trace, thermo as in the example.
TIMED = ["-var", "trace_every", "1000000000"]


def servodem(binary, cwd, script, extra=(), prefix=()):  # returns (log text, stderr)
    result = subprocess.run([*prefix, binary, "-in", script, "-log", "log.txt", "-screen", "none",
                             *extra], cwd=cwd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{script} failed:\n{result.stderr}")
    return (pathlib.Path(cwd) / "log.txt").read_text(), result.stderr


def cost(log):
    return float(re.search(r"Cost = ([0-9.eE+-]+) ns per particle-step", log).group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--servodem",
                        default=str(REPO / "build" / "release" / "src" / "app" / "servodem"))
    parser.add_argument("--steps", type=int, default=5000, help="timed steps per run")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--callgrind", action="store_true",
                        help="also count run-loop instructions over 500 steps (valgrind)")
    args = parser.parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="servo_phase_"))
    try:
        shutil.copy(EXAMPLE / "plate.stl", work / "plate.stl")
        (work / "in.settle").write_text((EXAMPLE / "in.servo_compaction").read_text()
                                        .replace("compacted.data", "settled.data"))
        servodem(args.servodem, work, "in.settle", ["-var", "nservo", "0"])
        shutil.copy(PHASE, work / "in.servo_phase")
        # The plate's position is in the mesh, not in a data file: continue from a restart.
        (work / "in.prep").write_text((work / "in.servo_phase").read_text() +
                                      "write_restart held.rst\n")
        servodem(args.servodem, work, "in.prep", ["-var", "steps", "10000", *TIMED])
        cases = {"moving": "start", "still": "stop"}

        def timed(name, steps, prefix=()):
            return servodem(args.servodem, work, "in.servo_phase",
                            ["-var", "from_restart", "1", "-var", "integrate", cases[name],
                             "-var", "steps", str(steps), *TIMED], prefix)

        medians = {}
        for name in cases:
            runs = [cost(timed(name, args.steps)[0]) for _ in range(args.repeat)]
            medians[name] = statistics.median(runs)
            print(f"{name:7s} median {medians[name]:8.1f} ns per particle-step "
                  f"(runs: {', '.join(f'{r:.1f}' for r in runs)})")
        print(f"ratio moving/still: {medians['moving'] / medians['still']:.3f}")
        if args.callgrind:
            counts = {}
            for name in cases:
                _, err = timed(name, 500, ["valgrind", "--tool=callgrind",
                                           "--callgrind-out-file=/dev/null",
                                           "--toggle-collect=servodem::core::Simulation::"
                                           "one_step()"])
                counts[name] = int(re.search(r"Collected : (\d+)", err).group(1))
                print(f"{name:7s} {counts[name]:,} instructions in 500 steps "
                      f"({counts[name] / (2500 * 500):.1f} per particle-step)")
            print(f"instruction ratio moving/still: {counts['moving'] / counts['still']:.5f}")
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
