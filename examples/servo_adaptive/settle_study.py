#!/usr/bin/env python3
"""Settle study: how each servo controller drives the compaction plate to its target.

Runs the servo_compaction (and servo_stirrer) scene once to settle the bed (written to a data
file), then the servo phase from that same packing once per controller setting, with the force
(torque) traced every step. For each setting it prints the steps until the force stays within 1 % (and 2 %) of the
target for the rest of the run, the overshoot, the largest plate speed and whether servodem
warned about chatter. Output: a Markdown table on stdout (and in settle_table.md).

    python3 settle_study.py [--servodem PATH] [--steps N] [--scene compaction|stirrer|all]
                            [--workdir DIR]

Only the Python standard library is used; the numbers are exact (servodem is deterministic).
"""
import argparse
import os
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
COMPACTION = REPO / "examples" / "servo_compaction"

# Each scene: the example it starts from, the servo line's fixed part, the set point s = -target
# (the process value at equilibrium: f_servo[3] in force mode, f_servo[6] in torque mode), and
# the controller settings to compare (servo keywords after vel_max).
SCENES = {
    "compaction": {
        "example": "servo_compaction",
        "script": "in.servo_compaction",
        "mesh": "plate.stl",
        "settle_vars": ["-var", "nservo", "0"],
        "data": "compacted.data",
        "servo": "file plate.stl type 1 com 0. 0. 0.040 ctrlPV force axis 0. 0. 1. "
                 "target_val -20 vel_max 0.5",
        "set_point": 20.0,
        "pv": "f_servo[3]",
        "pv_name": "force of the bed on the plate along z",
        "dt": "2e-5",
        "unit": "N",
        "settings": [
            ("P, kp 0.1", "kp 0.1"),
            ("P, kp 0.3 (the example)", "kp 0.3"),
            ("P, kp 1", "kp 1"),
            ("P, kp 5", "kp 5"),
            ("PID, kp 0.3 ki 0.1 kd 1e-6", "kp 0.3 ki 0.1 kd 1e-6"),
            ("PID, kp 0.3 ki 1 kd 1e-6", "kp 0.3 ki 1 kd 1e-6"),
            ("auto, ratio 0.004", "mode auto ratio 0.004"),
            ("adaptive", "mode adaptive"),
        ],
    },
    "stirrer": {
        "example": "servo_stirrer",
        "script": "in.servo_stirrer",
        "mesh": "paddle.stl",
        "settle_vars": ["-var", "nstir", "0"],
        "data": None,  # the stirrer example writes no data file: the study adds write_data
        "servo": "file paddle.stl type 1 com 0. 0. 0.017 ctrlPV torque axis 0. 0. 1. "
                 "target_val 0.005 vel_max 0.05",
        "set_point": -0.005,
        "pv": "f_servo[6]",
        "pv_name": "torque of the bed on the paddle about z",
        "dt": "2e-5",
        "unit": "N m",
        "settings": [
            ("P, kp 0.3", "kp 0.3"),
            ("P, kp 1", "kp 1"),
            ("auto, ratio 0.0002 (the example)", "mode auto ratio 0.0002"),
            ("auto, ratio 0.002", "mode auto ratio 0.002"),
            ("adaptive", "mode adaptive"),
        ],
    },
}

# The servo phase itself: in.servo_phase beside this script, with the scene's servo line and
# the controller passed as variables.
SERVO_PHASE = HERE / "in.servo_phase"


def run(servodem, workdir, script_name, args):
    result = subprocess.run([servodem, "-in", script_name, *args], cwd=workdir,
                            capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"servodem failed in {workdir} ({script_name}):\n{result.stderr}")
    return result


def settle_step(values, set_point, band):
    """First step after which |pv - s| <= band |s| holds to the end (None if never)."""
    last_outside = None
    for k, f in enumerate(values):
        if abs(f - set_point) > band * abs(set_point):
            last_outside = k
    if last_outside is None:
        return 1
    return None if last_outside == len(values) - 1 else last_outside + 2


def study(servodem, scene_name, workdir, steps):
    scene = SCENES[scene_name]
    example = REPO / "examples" / scene["example"]
    workdir.mkdir(parents=True, exist_ok=True)
    mesh = (example / scene["mesh"]).read_bytes()
    (workdir / scene["mesh"]).write_bytes(mesh)
    settled = workdir / "settled.data"
    if not settled.exists():
        script = (example / scene["script"]).read_text()
        script = (script.replace(scene["data"], "settled.data") if scene["data"]
                  else script + "\nwrite_data settled.data\n")
        (workdir / "in.settle").write_text(script)
        run(servodem, workdir, "in.settle",
            [*scene["settle_vars"], "-log", "settle.log", "-screen", "none"])
    s = scene["set_point"]
    rows = []
    for label, keywords in scene["settings"]:
        case_dir = workdir / keywords.replace(" ", "_")
        case_dir.mkdir(exist_ok=True)
        (case_dir / scene["mesh"]).write_bytes(mesh)
        (case_dir / "settled.data").write_bytes(settled.read_bytes())
        result = run(servodem, case_dir, str(SERVO_PHASE),
                     ["-var", "servo", scene["servo"], "-var", "controller", keywords,
                      "-var", "pv", scene["pv"], "-var", "steps", str(steps),
                      "-log", "log.case", "-screen", "none"])
        trace = [line.split() for line in (case_dir / "trace.txt").read_text().splitlines()
                 if line and not line.startswith("#")]
        values = [float(t[0]) for t in trace]
        speeds = [abs(float(t[1])) for t in trace]
        # Progress towards s is measured along sgn(s), so the same rules hold for both signs.
        along = [v * (1 if s > 0 else -1) for v in values]
        first_contact = next((k + 1 for k, v in enumerate(along) if v > 0), None)
        reached = next((k + 1 for k, v in enumerate(along) if v >= abs(s)), None)
        overshoot = 100.0 * (max(along) - abs(s)) / abs(s)
        tail = values[len(values) // 2:]
        log = (case_dir / "log.case").read_text() + result.stderr
        rows.append({
            "trace": case_dir / "trace.txt",
            "label": label,
            "contact": first_contact,
            "reached": reached,
            "settle1": settle_step(values, s, 0.01),
            "settle2": settle_step(values, s, 0.02),
            "overshoot": overshoot if reached else None,
            "spread": 100.0 * (max(tail) - min(tail)) / abs(s),
            "vmax": max(speeds),
            "chatter": "chatter" in log,
            "loop_gain_warning": "loop gain" in log,
        })
    return rows


def table(rows, steps, scene):
    def steps_or(v):
        return f"{v}" if v is not None else f"not in {steps}"

    target = f"{abs(scene['set_point']):g} {scene['unit']}"
    speed_unit = "m/s" if scene["unit"] == "N" else "rad/s"
    lines = [
        f"| controller | first contact | reaches {target} | settled within 1 % | within 2 % "
        f"| overshoot | spread, 2nd half | top speed [{speed_unit}] | warnings |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        warnings = ", ".join(w for w, on in (("chatter", r["chatter"]),
                                             ("loop gain", r["loop_gain_warning"])) if on)
        overshoot = f"{r['overshoot']:.1f} %" if r["overshoot"] is not None else "—"
        lines.append(
            f"| {r['label']} | {steps_or(r['contact'])} | {steps_or(r['reached'])} | "
            f"{steps_or(r['settle1'])} | {steps_or(r['settle2'])} | {overshoot} | "
            f"{r['spread']:.2f} % | {r['vmax']:.3g} | {warnings or '—'} |")
    return "\n".join(lines)


def moving_mean(values, window):
    """Mean of each value with the window-1 before it (fewer at the start)."""
    out, total = [], 0.0
    for k, v in enumerate(values):
        total += v
        if k >= window:
            total -= values[k - window]
        out.append(total / min(k + 1, window))
    return out


CHATTER_WINDOW = 200  # steps: a chattering curve is drawn as its mean over this many


def plot(rows, scene, name, png, first_steps):
    """Process value against step for every setting, one curve each (gnuplot, pngcairo). A
    chattering controller reverses at +-vel_max every step and its raw trace fills a band as
    high as the plot: it is drawn as its moving mean instead (labelled so), and the y range
    follows the target and the other curves."""
    s = scene["set_point"]
    curves, shown = [], [s]
    for r in rows:
        values = [float(line.split()[0]) for line in r["trace"].read_text().splitlines()
                  if line and not line.startswith("#")][:first_steps + 1]
        label = r["label"]
        if r.get("chatter", False):
            values = moving_mean(values, CHATTER_WINDOW)
            label += f" (chatters; {CHATTER_WINDOW}-step mean)"
        else:
            shown += values
        data = r["trace"].with_name("plotted.txt")
        data.write_text("".join(f"{v!r}\n" for v in values))
        curves.append(f"'{data}' using 0:1 with lines lw 1.5 title '{label}'")
    low, high = min(shown), max(shown)
    pad = 0.08 * (high - low)
    script = f"""set terminal pngcairo size 900,640 noenhanced
set output '{png}'
set title 'settle study, {name}: {scene["pv"]} against step for each controller (target_val {-s:g} {scene["unit"]})'
set xlabel 'step of the servo phase [steps of {scene["dt"]} s]'
set ylabel '{scene["pv"]}: {scene["pv_name"]} [{scene["unit"]}]'
set yrange [{low - pad}:{high + pad}]
set key below
set grid
plot {s} with lines dt 2 lc rgb 'black' title 'set point (-target)', {", ".join(curves)}
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--servodem", default=str(REPO / "build" / "release" / "src" / "app" /
                                                  "servodem"))
    parser.add_argument("--steps", type=int, default=20000, help="servo-phase steps")
    parser.add_argument("--scene", choices=[*SCENES, "all"], default="all")
    parser.add_argument("--plot", action="store_true",
                        help="also write <scene>_settle.png (gnuplot) beside this script")
    parser.add_argument("--plot-steps", type=int, default=8000)
    parser.add_argument("--workdir", default="settle_study_runs",
                        help="where the runs go (created; default ./settle_study_runs)")
    args = parser.parse_args()
    for name in SCENES if args.scene == "all" else [args.scene]:
        workdir = pathlib.Path(args.workdir) / name
        rows = study(os.path.abspath(args.servodem), name, workdir, args.steps)
        text = f"{name} ({args.steps} servo steps)\n\n" + table(rows, args.steps, SCENES[name])
        print(text + "\n", flush=True)
        (workdir / "settle_table.md").write_text(text + "\n")
        if args.plot:
            plot(rows, SCENES[name], name, HERE / f"{name}_settle.png", args.plot_steps)


if __name__ == "__main__":
    main()
