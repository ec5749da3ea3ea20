#!/usr/bin/env python3
"""Speed against accuracy: sweeps the time step, Young's modulus and the skin for head-on hertz
impacts and a reduced servo compaction scene, runs the servodem binary for every point, and
writes the tables (results.md), the data files and the plot (error_vs_cost.png) into --out.

Everything is measured with the real binary; only the standard library and gnuplot are used.

  examples/accuracy/study.py --binary build/release/src/app/servodem --out examples/accuracy
  examples/accuracy/study.py --quick ...   # a 1-point smoke version (seconds)
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

# Material and geometry of the reference scene (tests/data/scenes/servo_plate): the "real"
# value of Young's modulus in this study is the scene's 5 MPa.
RHO, NU, E_REAL = 2500.0, 0.45, 5.0e6
R_IMPACT, V_REL = 0.002, 1.0  # impact radius [m], approach speed [m/s] (±0.5 m/s each)
R_SMALL, R_LARGE = 0.0022, 0.0028  # bed radii [m]
SCENE_DT = 2.0e-5  # the scene's time step [s]


def rayleigh(radius, young, rho=RHO, nu=NU):
    """Rayleigh time [s] as LIGGGHTS' check/timestep/gran computes it."""
    g = young / (2.0 * (1.0 + nu))
    return math.pi * radius * math.sqrt(rho / g) / (0.1631 * nu + 0.8766)


def hertz_contact_time(young, radius=R_IMPACT, v=V_REL, rho=RHO, nu=NU):
    """Elastic Hertz contact time [s] of two equal spheres at approach speed v."""
    m_eff = 0.5 * 4.0 / 3.0 * math.pi * radius**3 * rho
    r_eff = 0.5 * radius
    y_eff = young / (2.0 * (1.0 - nu * nu))
    c = 2.0 * math.sqrt(math.pi) * math.gamma(1.4) / math.gamma(0.9) * (15.0 / 16.0) ** 0.4
    return c * (m_eff * m_eff / (r_eff * y_eff * y_eff * v)) ** 0.2


# Scene fraction: the servo scene runs at 2e-5 s, 7.2 % of the small spheres' Rayleigh time.
SCENE_FRACTION = SCENE_DT / rayleigh(R_SMALL, E_REAL)


def num(v):
    return repr(float(v))


def material_lines(young, e, mu):
    soft = young < 5e6
    return (
        f"fix m1 all property/global youngsModulus peratomtype {num(young)}\n"
        f"fix m2 all property/global poissonsRatio peratomtype {NU}\n"
        f"fix m3 all property/global coefficientRestitution peratomtypepair 1 {num(e)}\n"
        f"fix m4 all property/global coefficientFriction peratomtypepair 1 {num(mu)}\n",
        " soft_particles yes" if soft else "",
    )


class Runner:
    def __init__(self, binary, workdir):
        self.binary = os.path.abspath(binary)
        self.workdir = workdir
        self.count = 0

    def run(self, name, script, files=None):
        """Runs one script in a fresh folder; returns (log text, wall seconds)."""
        self.count += 1
        d = os.path.join(self.workdir, f"{self.count:04d}_{name}")
        os.makedirs(d, exist_ok=True)
        for fname, text in (files or {}).items():
            with open(os.path.join(d, fname), "w") as fh:
                fh.write(text)
        with open(os.path.join(d, "in.study"), "w") as fh:
            fh.write(script)
        t0 = time.perf_counter()
        r = subprocess.run(
            [self.binary, "-in", "in.study"], cwd=d, capture_output=True, text=True
        )
        wall = time.perf_counter() - t0
        if r.returncode != 0:
            sys.exit(f"study: run {d} failed ({r.returncode}):\n{r.stdout[-2000:]}{r.stderr}")
        with open(os.path.join(d, "log.servodem")) as fh:
            return fh.read(), wall


def thermo_rows(log):
    """Numeric thermo rows of all blocks: list of (columns, rows)."""
    blocks, cols, rows = [], None, []
    for line in log.splitlines():
        words = line.split()
        if words and words[0] == "Step":
            cols, rows = words, []
            continue
        if cols is not None:
            if line.startswith("Loop time"):
                blocks.append((cols, rows))
                cols = None
                continue
            try:
                rows.append([float(w) for w in words])
            except ValueError:
                pass
    return blocks


def cost_ns(log):
    m = re.findall(r"Cost = ([0-9.eE+-]+) ns per particle-step", log)
    return float(m[-1]) if m else float("nan")


# ---------------------------------------------------------------- single head-on impacts


def impact(runner, e, fraction, young=E_REAL, phase=0.5):
    """Two equal spheres at ±V/2. dt = fraction of the Rayleigh time of `young`. The gap is
    (2 + phase) steps of approach, so `phase` sets where in a step the contact begins."""
    dt = fraction * rayleigh(R_IMPACT, young)
    gap = (2.0 + phase) * V_REL * dt
    tc = hertz_contact_time(young)
    steps = int(1.6 * tc / dt) + 10
    mats, soft = material_lines(young, e, 0.0)
    s = (
        "atom_style granular\natom_modify map array\nboundary f f f\nunits si\n"
        "region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box\ncreate_box 1 box\n"
        "neighbor 0.001 bin\nneigh_modify delay 0\n" + mats +
        f"pair_style gran model hertz tangential no_history{soft}\npair_coeff * *\n"
        f"create_atoms 1 single {num(-R_IMPACT - gap / 2)} 0 0\n"
        f"create_atoms 1 single {num(R_IMPACT + gap / 2)} 0 0\n"
        f"set atom 1 diameter {num(2 * R_IMPACT)} density {RHO} vx {num(V_REL / 2)}\n"
        f"set atom 2 diameter {num(2 * R_IMPACT)} density {RHO} vx {num(-V_REL / 2)}\n"
        "variable x1 equal x[1]\nvariable x2 equal x[2]\nvariable v1 equal vx[1]\n"
        "variable v2 equal vx[2]\nvariable f1 equal fx[1]\n"
        f"fix integr all nve/sphere\ntimestep {num(dt)}\n"
        "thermo_style custom step v_x1 v_x2 v_v1 v_v2 v_f1\n"
        f"thermo_modify format float %.17g\nthermo 1\nrun {steps}\n"
    )
    log, _ = runner.run("impact", s)
    (_, rows), = thermo_rows(log)
    peak, t_start, t_end, prev = 0.0, None, None, None
    for row in rows:
        step, x1, x2, v1, v2, f1 = row
        overlap = 2 * R_IMPACT - (x2 - x1)
        peak = max(peak, abs(f1))
        if prev is not None:
            t = step * dt
            if overlap > 0 and prev <= 0 and t_start is None:
                t_start = t - dt * overlap / (overlap - prev)
            if overlap <= 0 < prev and t_start is not None and t_end is None:
                t_end = t - dt * overlap / (overlap - prev)
        prev = overlap
    last = rows[-1]
    if t_end is None:
        sys.exit(f"study: impact e={e} fraction={fraction} did not separate")
    return {
        "e": (last[4] - last[3]) / V_REL,
        "peak": peak,
        "tc": t_end - t_start,
        "steps": steps,
        "contact_steps": (t_end - t_start) / dt,
    }


def impact_point(runner, e, fraction, young, phases):
    """Mean of the impact figures over `phases` contact-onset phases, and the largest
    restitution deviation from the input e."""
    results = [impact(runner, e, fraction, young, (k + 0.5) / phases) for k in range(phases)]
    mean = {k: sum(r[k] for r in results) / phases for k in ("e", "peak", "tc", "contact_steps")}
    mean["e_worst"] = max((abs(r["e"] - e) for r in results))
    return mean


# ---------------------------------------------------------------- reduced servo compaction

BOX = 0.04  # side of the reduced box [m] (the scene's is 0.1 m)
N_BED = 400
TARGET = 20.0 * (BOX / 0.1) ** 2  # the scene's 20 N scaled to the smaller plate [N]


def plate_stl(z, half):
    def facet(a, b, c):
        v = "".join(f"      vertex {p[0]:.9e} {p[1]:.9e} {z:.9e}\n" for p in (a, b, c))
        return f"  facet normal 0 0 1\n    outer loop\n{v}    endloop\n  endfacet\n"

    a, b, c, d = (-half, -half), (half, -half), (half, half), (-half, half)
    return "solid plate\n" + facet(a, b, c) + facet(a, c, d) + "endsolid plate\n"


def scene_head(young, mu=0.5, e=0.4, skin=0.001):
    mats, soft = material_lines(young, e, mu)
    h = BOX / 2
    walls = "".join(
        f"fix {name} all wall/gran model hertz tangential history{soft} primitive type 1 {plane}\n"
        for name, plane in (
            ("xw1", f"xplane {-h}"), ("xw2", f"xplane {h}"), ("yw1", f"yplane {-h}"),
            ("yw2", f"yplane {h}"), ("zw1", "zplane 0.0"))
    )
    return (
        "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
        "communicate single vel yes\nunits si\n"
        f"region domain block {-h} {h} {-h} {h} 0.0 0.12 units box\ncreate_box 1 domain\n"
        f"neighbor {num(skin)} bin\nneigh_modify delay 0\n" + mats +
        f"pair_style gran model hertz tangential history{soft}\npair_coeff * *\n"
        "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n" + walls
    )


def make_bed(runner, n_bed=N_BED, settle_steps=30000, ke_max=1e-6):
    """Pours and settles the reduced bed once at the scene's material and dt; returns the data
    file text and the bed top [m]."""
    h = BOX / 2
    s = (
        scene_head(E_REAL) + f"timestep {SCENE_DT}\n"
        "fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 "
        f"radius constant {R_SMALL}\n"
        "fix pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 "
        f"radius constant {R_LARGE}\n"
        "fix pdd all particledistribution/discrete 32452843 2 pts1 0.4 pts2 0.6\n"
        f"region insreg block {-h} {h} {-h} {h} 0.002 0.11 units box\n"
        "fix ins all insert/pack seed 32452867 distributiontemplate pdd maxattempt 200 "
        "insert_every once overlapcheck yes all_in yes vel constant 0. 0. 0. "
        f"region insreg particles_in_region {n_bed}\n"
        "fix integr all nve/sphere\ncompute zmax all reduce max z\n"
        "thermo_style custom step atoms ke c_zmax\nthermo_modify format float %.10g\n"
        f"thermo 5000\nrun 1\nunfix ins\nrun {settle_steps}\nwrite_data bed.data\n"
    )
    log, _ = runner.run("bed", s)
    d = os.path.join(runner.workdir, f"{runner.count:04d}_bed")
    with open(os.path.join(d, "bed.data")) as fh:
        data = fh.read()
    (_, rows) = thermo_rows(log)[-1]
    ke = rows[-1][2]
    if ke > ke_max:
        sys.exit(f"study: the bed did not settle (ke {ke} J)")
    return data, rows[-1][3]


def servo_point(runner, bed, bed_top, dt, young=E_REAL, skin=0.001, t_end=0.3):
    """Servo compaction of the reduced bed; figures from the thermo table (every 0.5 ms)."""
    z0 = bed_top + R_LARGE + 0.002
    steps = int(round(t_end / dt))
    every = max(1, int(round(5e-4 / dt)))
    steps = (steps // every) * every
    s = (
        scene_head(young, skin=skin).replace(
            "create_box 1 domain\n", "").replace(
            f"region domain block {-BOX / 2} {BOX / 2} {-BOX / 2} {BOX / 2} 0.0 0.12 units box\n",
            "read_data bed.data\n")
        + f"timestep {num(dt)}\nfix integr all nve/sphere\n"
        f"fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0. 0. {num(z0)} "
        f"ctrlPV force axis 0. 0. 1. target_val {num(-TARGET)} vel_max 0.5 kp 0.3\n"
        "fix servowall all wall/gran model hertz tangential history"
        + (" soft_particles yes" if young < 5e6 else "")
        + " mesh n_meshes 1 meshes servo\n"
        "thermo_style custom step time atoms ke f_servo[3] f_servo[9]\n"
        f"thermo_modify lost ignore norm no format float %.12g\nthermo {every}\nrun {steps}\n"
    )
    files = {"bed.data": bed, "plate.stl": plate_stl(z0, BOX / 2 - 0.001)}
    log, wall = runner.run("servo", s, files)
    (_, rows) = thermo_rows(log)[-1]
    n = int(rows[0][2])
    times = [r[1] for r in rows]
    force = [r[4] for r in rows]
    wall_z = [r[5] for r in rows]
    tail = [z for t, z in zip(times, wall_z) if t >= 2.0 * t_end / 3.0]
    z_settled = sum(tail) / len(tail)
    # Settled: from this row on the force stays within 1 % of the target.
    settle_row = len(rows) - 1
    for k in range(len(rows) - 1, -1, -1):
        if abs(force[k] - TARGET) > 0.01 * TARGET:
            break
        settle_row = k
    t_settle = times[settle_row]
    ns = cost_ns(log)
    volume = 0.0
    for line in bed.split("Atoms", 1)[1].splitlines():
        w = line.split()
        if len(w) >= 7:
            volume += math.pi / 6.0 * float(w[2]) ** 3
    return {
        "z": z_settled,
        "overshoot": max(force) / TARGET - 1.0,
        "phi": volume / (BOX * BOX * z_settled),
        "t_settle": t_settle,
        "ns": ns,
        "wall_settle": ns * 1e-9 * n * t_settle / dt,
        "wall": wall,
        "n": n,
    }


# ---------------------------------------------------------------- output


def pct(v):
    return f"{100.0 * v:+.3f} %"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", default="build/release/src/app/servodem")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--quick", action="store_true", help="one point of each sweep (smoke test)")
    ap.add_argument("--phases", type=int, default=8, help="contact-onset phases per impact point")
    ap.add_argument("--keep", action="store_true", help="keep the run folders")
    ap.add_argument("--replot", action="store_true",
                    help="only redraw error_vs_cost.png from error_vs_cost.dat in --out")
    args = ap.parse_args()
    if args.replot:
        draw(args.out)
        return
    work = tempfile.mkdtemp(prefix="servodem_accuracy_")
    runner = Runner(args.binary, work)
    os.makedirs(args.out, exist_ok=True)
    out_md, data = [], {}
    t_start = time.perf_counter()

    fractions = [0.2] if args.quick else [0.01, 0.05, 0.1, 0.2, 0.4]
    youngs = [E_REAL] if args.quick else [E_REAL, E_REAL / 10, E_REAL / 100, E_REAL / 1000]
    es = [0.5] if args.quick else [0.1, 0.5, 0.9]
    phases = 1 if args.quick else args.phases

    # Impacts: dt sweep for each e; the reference is dt = 0.5 % of the Rayleigh time.
    out_md.append("### Head-on hertz impacts: time step (E 5 MPa, r 2 mm, 1 m/s)\n")
    out_md.append(
        f"Mean over {phases} contact-onset phases; errors against dt = 0.5 % of the Rayleigh "
        "time; *e worst* is the largest |e_eff - e|/e over the phases.\n")
    out_md.append("| e | dt / t_R | steps per contact | restitution e_eff | error vs input e "
                  "| error vs reference | e worst | peak force error | contact time error |")
    out_md.append("|---|---|---|---|---|---|---|---|---|")
    data["impact_dt"] = {}
    for e in es:
        ref = impact_point(runner, e, 0.005, E_REAL, phases)
        rows = []
        for fr in [0.005] + fractions:
            p = ref if fr == 0.005 else impact_point(runner, e, fr, E_REAL, phases)
            err = (p["e"] - ref["e"]) / ref["e"]
            rows.append((fr, p, err))
            out_md.append(
                f"| {e} | {100 * fr:g} % | {p['contact_steps']:.1f} | {p['e']:.5f} | "
                f"{pct((p['e'] - e) / e)} | {pct(err)} | {100 * p['e_worst'] / e:.2f} % | "
                f"{pct(p['peak'] / ref['peak'] - 1)} | {pct(p['tc'] / ref['tc'] - 1)} |")
        data["impact_dt"][e] = rows

    out_md.append("\n### Head-on hertz impacts: softer material (e 0.5, dt following the "
                  f"Rayleigh time at {100 * SCENE_FRACTION:.1f} %)\n")
    out_md.append("Errors against the real material (5 MPa) at dt = 0.5 % of its Rayleigh time.\n")
    out_md.append("| E [Pa] | dt [s] | steps per contact | e_eff | restitution error | "
                  "peak force error | contact time error | peak overlap / r |")
    out_md.append("|---|---|---|---|---|---|---|---|")
    ref = impact_point(runner, 0.5, 0.005, E_REAL, phases)
    data["impact_e"] = []
    for y in youngs:
        p = impact_point(runner, 0.5, SCENE_FRACTION, y, phases)
        m_eff = 0.5 * 4.0 / 3.0 * math.pi * R_IMPACT**3 * RHO
        y_eff = y / (2 * (1 - NU * NU))
        dmax = (15 * m_eff * V_REL**2 / (16 * y_eff * math.sqrt(R_IMPACT / 2))) ** 0.4
        err = (p["e"] - ref["e"]) / ref["e"]
        data["impact_e"].append((y, p, err))
        out_md.append(
            f"| {y:.3g} | {SCENE_FRACTION * rayleigh(R_IMPACT, y):.3g} | {p['contact_steps']:.1f} "
            f"| {p['e']:.5f} | {pct(err)} | {pct(p['peak'] / ref['peak'] - 1)} | "
            f"{pct(p['tc'] / ref['tc'] - 1)} | {dmax / R_IMPACT:.3f} |")

    # Servo compaction.
    bed, top = make_bed(runner, 100, 10000, 1e-3) if args.quick else make_bed(runner)
    t_r = rayleigh(R_SMALL, E_REAL)
    ref_fraction = 0.1 if args.quick else 0.005
    t_end = 0.1 if args.quick else 0.3
    ref = servo_point(runner, bed, top, ref_fraction * t_r, t_end=t_end)
    out_md.append(f"\n### Reduced servo compaction ({ref['n']} spheres, box {BOX} m, target "
                  f"{TARGET:g} N, {t_end:g} s)\n")
    out_md.append(f"Errors against dt = {100 * ref_fraction:g} % of the Rayleigh time, E 5 MPa, "
                  "skin 1 mm "
                  f"(settled plate height {ref['z']:.6f} m, packing fraction {ref['phi']:.4f}). "
                  "*wall time to settle* = ns per particle-step × particles × steps until the "
                  "force stays within 1 % of the target.\n")
    out_md.append("| knob | value | dt [s] | ns per particle-step | wall time to settle [s] | "
                  "settled plate z error [µm] | force overshoot | packing fraction error |")
    out_md.append("|---|---|---|---|---|---|---|---|")

    def servo_row(knob, value, dt, p):
        out_md.append(
            f"| {knob} | {value} | {dt:.3g} | {p['ns']:.0f} | {p['wall_settle']:.3g} | "
            f"{1e6 * (p['z'] - ref['z']):+.1f} | {pct(p['overshoot'])} | "
            f"{pct(p['phi'] / ref['phi'] - 1)} |")

    servo_row("reference", f"{100 * ref_fraction:g} % t_R", ref_fraction * t_r, ref)
    data["servo"] = {"dt": [], "E": [], "skin": []}
    # The packing is history-dependent: whether a sphere slips during compaction changes with
    # any detail, so a 0.1 % or 1 % change of dt already moves the settled plate. Differences
    # below that spread are not resolved by one run.
    spread = 0.0
    if not args.quick:
        scene = servo_point(runner, bed, top, SCENE_DT)
        servo_row("scene dt", "2e-5 s", SCENE_DT, scene)
        for scale in (1 + 1e-3, 1 - 1e-3, 1 + 1e-2, 1 - 1e-2):
            p = servo_point(runner, bed, top, SCENE_DT * scale)
            servo_row("spread: scene dt ×", f"{scale:g}", SCENE_DT * scale, p)
            spread = max(spread, abs(p["z"] - scene["z"]))
    data["spread_um"] = 1e6 * spread
    for fr in fractions:
        p = servo_point(runner, bed, top, fr * t_r, t_end=t_end)
        data["servo"]["dt"].append((fr, p))
        servo_row("dt / t_R", f"{100 * fr:g} %", fr * t_r, p)
    for y in youngs[1:] if not args.quick else []:
        dt = SCENE_FRACTION * rayleigh(R_SMALL, y)
        p = servo_point(runner, bed, top, dt, young=y)
        data["servo"]["E"].append((y, p))
        servo_row("E (dt follows t_R)", f"{y:.3g} Pa", dt, p)
    for skin in [0.0002, 0.0005, 0.001, 0.002] if not args.quick else []:
        p = servo_point(runner, bed, top, SCENE_DT, skin=skin)
        data["servo"]["skin"].append((skin, p))
        servo_row("skin (dt 2e-5 s)", f"{1e3 * skin:g} mm", SCENE_DT, p)

    elapsed = time.perf_counter() - t_start
    out_md.append(f"\n{runner.count} runs in {elapsed:.0f} s.\n")
    text = "\n".join(out_md) + "\n"
    with open(os.path.join(args.out, "results.md"), "w") as fh:
        fh.write(text)
    print(text)
    # A README beside the results with the markers gets the new tables in place.
    readme = os.path.join(args.out, "README.md")
    begin, end = "<!-- study:begin -->\n", "<!-- study:end -->"
    if not args.quick and os.path.exists(readme):
        with open(readme) as fh:
            old = fh.read()
        if begin in old and end in old:
            head, rest = old.split(begin, 1)
            with open(readme, "w") as fh:
                fh.write(head + begin + text + rest[rest.index(end):])

    if not args.quick and shutil.which("gnuplot"):
        plot(args.out, data, ref)
    if args.keep:
        print(f"run folders kept in {work}")
    else:
        shutil.rmtree(work)


def plot(out, data, servo_ref):
    """error_vs_cost.png: left, impacts (|restitution error| against steps per contact), right,
    servo (|plate z error| against wall time to settle); one curve per knob."""
    dat = os.path.join(out, "error_vs_cost.dat")
    with open(dat, "w") as fh:
        for e, rows in data["impact_dt"].items():
            fh.write(f"# impact dt e={e}: steps_per_contact abs_err_percent\n")
            for fr, p, err in rows[1:]:
                fh.write(f"{p['contact_steps']:.6g} {max(abs(100 * err), 1e-4):.6g} {fr}\n")
            fh.write("\n\n")
        fh.write("# impact E: steps_per_contact abs_err_percent\n")
        for y, p, err in data["impact_e"]:
            fh.write(f"{p['contact_steps']:.6g} {max(abs(100 * err), 1e-4):.6g} {y}\n")
        fh.write("\n\n")
        for knob in ("dt", "E", "skin"):
            fh.write(f"# servo {knob}: wall_time_to_settle abs_z_err_um\n")
            for v, p in data["servo"][knob]:
                fh.write(f"{p['wall_settle']:.6g} "
                         f"{max(abs(1e6 * (p['z'] - servo_ref['z'])), 0.01):.6g} {v}\n")
            fh.write("\n\n")
        # The dashed line of the servo panel: the spread of the settled plate height [µm].
        fh.write(f"# spread_um {max(data['spread_um'], 0.01):.6g}\n")
    draw(out)


def draw(out):
    """Draws error_vs_cost.png from error_vs_cost.dat (its blocks as plot() writes them)."""
    dat = os.path.join(out, "error_vs_cost.dat")
    with open(dat) as fh:
        text = fh.read()
    heads = [line for line in text.splitlines() if line.startswith("# impact dt e=")]
    es = [h.split("=")[1].split(":")[0] for h in heads]
    spread = float(text.split("# spread_um ")[1].split()[0])
    n_e = len(es)
    curves = ", ".join(
        f"'{dat}' index {k} with linespoints title 'time step, e = {e}'"
        for k, e in enumerate(es))
    curves += (f", '{dat}' index {n_e} with linespoints "
               "title 'softer E (dt follows t_R), e = 0.5'")
    servo = ", ".join(
        f"'{dat}' index {n_e + 1 + k} with linespoints title '{t}'"
        for k, t in enumerate(["time step", "softer E (dt follows t_R)", "skin"]))
    servo += (f", {spread} with lines dashtype 2 lc rgb 'gray' "
              "title 'run-to-run spread: scene dt × (1 ± 0.1 %, 1 %)'")
    script = f"""set terminal pngcairo size 1200,600 font ',10'
set output '{os.path.join(out, "error_vs_cost.png")}'
set multiplot layout 1,2 title 'Accuracy study: error against cost, one curve per knob (examples/accuracy/study.py)'
set logscale xy
set grid
set key below
set title 'head-on hertz impact (E 5 MPa, r 2 mm, 1 m/s)'
set xlabel 'cost: time steps per contact [-]'
set ylabel '|restitution error| against dt = 0.5 % t_R [%]'
plot {curves}
set title 'reduced servo compaction (400 spheres, target 3.2 N)'
set xlabel 'cost: wall time until the servo settles [s]'
set ylabel '|settled plate height error| [µm]'
plot {servo}
unset multiplot
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


if __name__ == "__main__":
    main()
