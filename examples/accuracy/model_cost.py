#!/usr/bin/env python3
"""Model only what a scene needs: the cost of the same settled bed (the servo_plate scene's
2500 spheres) with each model feature switched on or off, as the median over --repeat runs of
the run's "Cost = … ns per particle-step" line. Prints a Markdown table.

  examples/accuracy/model_cost.py --binary build/release/src/app/servodem \
      --bed tests/data/scenes/servo_plate/bed.data
  examples/accuracy/model_cost.py --callgrind   # instructions per particle-step instead

With --callgrind every variant runs under valgrind twice, for --steps and for 0 steps, and the
difference of the collected instruction counts divided by steps × particles is reported:
exact and independent of the machine's load.
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

PLATE = """solid plate
  facet normal 0 0 1
    outer loop
      vertex -0.049 -0.049 {z}
      vertex 0.049 -0.049 {z}
      vertex 0.049 0.049 {z}
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex -0.049 -0.049 {z}
      vertex 0.049 0.049 {z}
      vertex -0.049 0.049 {z}
    endloop
  endfacet
endsolid plate
"""


def script(tangential="history", rolling=False, mesh=False, gravity=True, steps=2000):
    model = f"model hertz tangential {tangential}" + (" rolling_friction cdt" if rolling else "")
    s = (
        "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
        "communicate single vel yes\nunits si\nread_data bed.data\n"
        "neighbor 0.001 bin\nneigh_modify delay 0\n"
        "fix m1 all property/global youngsModulus peratomtype 5.e6\n"
        "fix m2 all property/global poissonsRatio peratomtype 0.45\n"
        "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4\n"
        "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5\n"
    )
    if rolling:
        s += "fix m5 all property/global coefficientRollingFriction peratomtypepair 1 0.05\n"
    s += f"pair_style gran {model}\npair_coeff * *\ntimestep 2.e-5\n"
    if gravity:
        s += "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n"
    for name, plane in (("xw1", "xplane -0.05"), ("xw2", "xplane 0.05"), ("yw1", "yplane -0.05"),
                        ("yw2", "yplane 0.05"), ("zw1", "zplane 0.0")):
        s += f"fix {name} all wall/gran {model} primitive type 1 {plane}\n"
    s += "fix integr all nve/sphere\n"
    if mesh:
        # A plate resting on the bed top: its contacts are found and computed every step.
        s += ("fix lid all mesh/surface file plate.stl type 1\n"
              f"fix lidwall all wall/gran {model} mesh n_meshes 1 meshes lid\n")
    s += f"thermo_style custom step atoms ke\nthermo 1000\nrun {steps}\n"
    return s


def bed_top(bed):
    top = 0.0
    atoms = bed.split("Atoms", 1)[1].split("Velocities", 1)[0]
    for line in atoms.splitlines():
        w = line.split()
        if len(w) >= 7:
            top = max(top, float(w[6]) + 0.5 * float(w[2]))
    return top


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", default="build/release/src/app/servodem")
    ap.add_argument("--bed", default="tests/data/scenes/servo_plate/bed.data")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--callgrind", action="store_true",
                    help="count instructions with valgrind instead of timing")
    args = ap.parse_args()
    if args.callgrind and args.steps == 2000:
        args.steps = 200
    binary = os.path.abspath(args.binary)
    with open(args.bed) as fh:
        bed = fh.read()
    z = bed_top(bed)
    cases = [
        ("frictional: tangential history (the scene)", {}),
        ("tangential no_history", {"tangential": "no_history"}),
        ("frictionless: tangential off", {"tangential": "off"}),
        ("history + rolling_friction cdt", {"rolling": True}),
        ("history + a mesh plate resting on the bed", {"mesh": True}),
        ("history, no gravity fix", {"gravity": False}),
    ]
    work = tempfile.mkdtemp(prefix="servodem_model_cost_")
    rows = []
    try:
        with open(os.path.join(work, "bed.data"), "w") as fh:
            fh.write(bed)
        with open(os.path.join(work, "plate.stl"), "w") as fh:
            fh.write(PLATE.format(z=f"{z:.9e}"))
        for label, kw in cases:
            if args.callgrind:
                counts = []
                for steps in (args.steps, 0):
                    with open(os.path.join(work, "in.cost"), "w") as fh:
                        fh.write(script(steps=steps, **kw))
                    r = subprocess.run(["valgrind", "--tool=callgrind",
                                        "--callgrind-out-file=/dev/null", binary, "-in",
                                        "in.cost"], cwd=work, capture_output=True, text=True)
                    if r.returncode != 0:
                        sys.exit(f"model_cost: '{label}' failed under valgrind:\n{r.stderr}")
                    counts.append(int(re.search(r"Collected : ([0-9]+)", r.stderr).group(1)))
                rows.append((label, (counts[0] - counts[1]) / (args.steps * 2500.0)))
                continue
            with open(os.path.join(work, "in.cost"), "w") as fh:
                fh.write(script(steps=args.steps, **kw))
            costs, pair_share, mem = [], [], ""
            for _ in range(args.repeat):
                r = subprocess.run([binary, "-in", "in.cost"], cwd=work, capture_output=True,
                                   text=True)
                if r.returncode != 0:
                    sys.exit(f"model_cost: '{label}' failed:\n{r.stdout[-1500:]}{r.stderr}")
                costs.append(float(re.search(r"Cost = ([0-9.eE+-]+) ns", r.stdout).group(1)))
                m = re.search(r"Peak memory = ([0-9.]+) MB \(([0-9]+) bytes", r.stdout)
                mem = m.group(2) if m else "?"
                pair_share.append(float(re.search(r"Pair  time \(%\) = \S+ \(([0-9.]+)\)",
                                                  r.stdout).group(1)))
            rows.append((label, statistics.median(costs), min(costs), max(costs),
                         statistics.median(pair_share), mem))
    finally:
        shutil.rmtree(work)
    base = rows[0][1]
    if args.callgrind:
        print(f"| scene variant (2500 spheres, {args.steps} steps) | instructions per "
              "particle-step (callgrind) | vs the scene |")
        print("|---|---|---|")
        for label, ins in rows:
            print(f"| {label} | {ins:.0f} | {100 * (ins / base - 1):+.1f} % |")
        return
    print(f"| scene variant (2500 spheres, {args.steps} steps) | ns per particle-step, median of "
          f"{args.repeat} (min–max) | vs the scene | pair share | peak memory [bytes/particle] |")
    print("|---|---|---|---|---|")
    for label, med, lo, hi, pair, mem in rows:
        print(f"| {label} | {med:.0f} ({lo:.0f}–{hi:.0f}) | {100 * (med / base - 1):+.0f} % "
              f"| {pair:.0f} % | {mem} |")


if __name__ == "__main__":
    main()
