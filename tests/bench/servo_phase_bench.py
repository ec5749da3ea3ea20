#!/usr/bin/env python3
"""Servo-phase cost: the compaction bed with the servo plate moving versus held still.

Issue 5: the servo phase of examples/servo_compaction may cost at most 10 % more than the same
bed with the plate held still (the controller and the mesh motion must be cheap). Both runs
continue from one restart file written after 10000 servo steps (plate in contact, near its
target), so they see the same bed and the same contacts; "still" only adds
`fix_modify servo integrate stop`. Prints the median ns per particle-step of each (the run's own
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

PHYSICS = """neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 2.e-5
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix xw1 all wall/gran model hertz tangential history primitive type 1 xplane -0.05
fix xw2 all wall/gran model hertz tangential history primitive type 1 xplane  0.05
fix yw1 all wall/gran model hertz tangential history primitive type 1 yplane -0.05
fix yw2 all wall/gran model hertz tangential history primitive type 1 yplane  0.05
fix zw1 all wall/gran model hertz tangential history primitive type 1 zplane  0.0
fix integr all nve/sphere
fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0. 0. 0.040 &
    ctrlPV force axis 0. 0. 1. target_val -20 vel_max 0.5 kp 0.3
fix servowall all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo
thermo_style custom step f_servo[3] f_servo[9]
thermo 1000
"""

HEADER = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
"""


def servodem(binary, cwd, script, extra=(), prefix=()):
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
        (work / "in.prep").write_text(HEADER + "read_data settled.data\n" + PHYSICS +
                                      "run 10000\nwrite_restart held.rst\n")
        servodem(args.servodem, work, "in.prep")
        scripts = {
            "moving": HEADER + "read_restart held.rst\n" + PHYSICS + "run ${n}\n",
            "still": HEADER + "read_restart held.rst\n" + PHYSICS +
                     "fix_modify servo integrate stop\nrun ${n}\n",
        }
        for name, text in scripts.items():
            (work / f"in.{name}").write_text(text)
        medians = {}
        for name in scripts:
            runs = [cost(servodem(args.servodem, work, f"in.{name}", ["-var", "n",
                                                                      str(args.steps)])[0])
                    for _ in range(args.repeat)]
            medians[name] = statistics.median(runs)
            print(f"{name:7s} median {medians[name]:8.1f} ns per particle-step "
                  f"(runs: {', '.join(f'{r:.1f}' for r in runs)})")
        print(f"ratio moving/still: {medians['moving'] / medians['still']:.3f}")
        if args.callgrind:
            counts = {}
            for name in scripts:
                _, err = servodem(args.servodem, work, f"in.{name}", ["-var", "n", "500"],
                                  prefix=["valgrind", "--tool=callgrind",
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
