"""Reading LIGGGHTS-style logs and comparing two runs of one script (compat.py, cases.py)."""

import glob
import math
import os
import re


class Case:
    def __init__(self, name, script, tutorial=None, folder=None, vars=None, checks=(),
                 before=(), prepare=None, prepare_with="servodem", mpi=True, timeout=900,
                 liggghts_edits=()):
        self.name = name
        self.script = script
        self.tutorial = tutorial  # folder under liggghts-doc's Tutorials_public
        self.folder = folder      # or a folder of this repository
        self.vars = vars or {}
        self.checks = list(checks)
        self.before = list(before)  # scripts each program runs first in the same folder
        self.prepare = prepare      # (script, vars) run once by servodem to make a shared state
        # ... or by LIGGGHTS ("liggghts", "liggghts -np 2"): a state LIGGGHTS wrote, e.g. a
        # restart file both programs read
        self.prepare_with = prepare_with
        self.mpi = mpi
        self.timeout = timeout
        # (old, new) replacements in the script for the LIGGGHTS runs only, made in the scratch
        # copy: to compare servodem with LIGGGHTS set up to avoid one of its artefacts
        self.liggghts_edits = list(liggghts_edits)


# ---- reading logs ----------------------------------------------------------------------------

def column_key(name):
    """LIGGGHTS prints `servo[3]` for f_servo[3] and `zmax` for c_zmax: compare by the bare name."""
    return re.sub(r"^[cfv]_", "", name)


def thermo_blocks(path):
    """Thermo blocks of a log: [{'cols': [...], 'rows': [[...], ...]}], one per run."""
    blocks = []
    current = None
    with open(path, errors="replace") as f:
        for line in f:
            words = line.split()
            if words and words[0] == "Step":
                current = {"cols": [column_key(w) for w in words], "rows": []}
                blocks.append(current)
                continue
            if current is None:
                continue
            if line.startswith("Loop time"):
                current = None
                continue
            try:
                values = [float(w) for w in words]
            except ValueError:
                continue  # a message printed between two rows
            if len(values) == len(current["cols"]):
                current["rows"].append(values)
    return blocks


def loop_seconds(path):
    """Sum of the 'Loop time of X on N procs' figures of a log, in s."""
    total = 0.0
    with open(path, errors="replace") as f:
        for line in f:
            m = re.match(r"Loop time of ([0-9.eE+-]+)", line)
            if m:
                total += float(m.group(1))
    return total


def series(blocks, column, block=None):
    """[(block index, step, value)] of one column, over all blocks or one."""
    out = []
    for bi, b in enumerate(blocks):
        if block is not None and bi != block % len(blocks):
            continue
        if column not in b["cols"]:
            continue
        ci = b["cols"].index(column)
        si = b["cols"].index("Step")
        for row in b["rows"]:
            out.append((bi, int(row[si]), row[ci]))
    return out


# ---- comparisons -----------------------------------------------------------------------------

def rel_diff(a, b, floor):
    if math.isnan(a) or math.isnan(b):
        return math.inf
    return abs(a - b) / max(abs(a), abs(b), floor)


class Check:
    """One comparison; `compare` yields (what, servodem value, LIGGGHTS value, diff, tol, ok)."""

    mpi = True  # also compared on the mpirun -np 2 run

    def describe_tol(self):
        return f"{self.rel:g}"


class Series(Check):
    """The column at every step both print (in the same block), relative to max(|a|, |b|, floor)."""

    def __init__(self, column, rel, floor=1e-300, block=None, steps=None, mpi=True):
        self.column, self.rel, self.floor, self.block, self.steps, self.mpi = (
            column, rel, floor, block, steps, mpi)

    def compare(self, sd, lg):
        a = {(b, s): v for b, s, v in series(sd["blocks"], self.column, self.block)}
        b = {(bi, s): v for bi, s, v in series(lg["blocks"], self.column, self.block)}
        keys = sorted(k for k in a if k in b and (self.steps is None or
                                                   self.steps[0] <= k[1] <= self.steps[1]))
        if not keys:
            yield (f"{self.column} (no common steps)", math.nan, math.nan, math.inf, self.rel, False)
            return
        worst = max(keys, key=lambda k: rel_diff(a[k], b[k], self.floor))
        d = rel_diff(a[worst], b[worst], self.floor)
        yield (f"{self.column} at {len(keys)} steps, worst at {worst[1]}", a[worst], b[worst], d,
               self.rel, d <= self.rel)


def spread_tolerance(check, value, sd, lg):
    """A statistical check's tolerance: its own, or twice what LIGGGHTS' serial and MPI runs
    differ by on the same script (different random draws; `lg["peer"]` is the other run),
    whichever is larger. Two draws of LIGGGHTS disagree by that much, so servodem's draw
    can too."""
    if not getattr(check, "spread", False) or "peer" not in lg:
        return check.rel
    other = value(lg["peer"])
    return max(check.rel, 2.0 * rel_diff(value(lg), other, check.floor))


class Mean(Check):
    """The mean of a column over steps [first, last] (all blocks), relative. `spread`: the
    value is statistical (random insertion), see spread_tolerance."""

    def __init__(self, column, rel, steps=(0, 1 << 62), floor=1e-300, mpi=True, spread=True):
        self.column, self.rel, self.steps, self.floor, self.mpi = column, rel, steps, floor, mpi
        self.spread = spread

    def value(self, run):
        vals = [v for _, s, v in series(run["blocks"], self.column)
                if self.steps[0] <= s <= self.steps[1]]
        return sum(vals) / len(vals) if vals else math.nan

    def compare(self, sd, lg):
        a, b = self.value(sd), self.value(lg)
        d = rel_diff(a, b, self.floor)
        tol = spread_tolerance(self, self.value, sd, lg)
        span = ("all steps" if self.steps == (0, 1 << 62)
                else f"steps {self.steps[0]}..{self.steps[1]}")
        yield (f"mean {self.column} {span}", a, b, d, tol, d <= tol)


class Last(Check):
    """The column's last printed value, relative (or absolute with `abs_tol`). `spread`: the
    value is statistical (random insertion), see spread_tolerance."""

    floor = 1e-300

    def __init__(self, column, rel=0.0, abs_tol=None, mpi=True, spread=False):
        self.column, self.rel, self.abs_tol, self.mpi = column, rel, abs_tol, mpi
        self.spread = spread

    def value(self, run):
        s = series(run["blocks"], self.column)
        return s[-1][2] if s else math.nan

    def compare(self, sd, lg):
        a, b = self.value(sd), self.value(lg)
        if self.abs_tol is not None:
            d = abs(a - b) if not (math.isnan(a) or math.isnan(b)) else math.inf
            yield (f"last {self.column} (absolute)", a, b, d, self.abs_tol, d <= self.abs_tol)
        else:
            d = rel_diff(a, b, self.floor)
            tol = spread_tolerance(self, self.value, sd, lg)
            yield (f"last {self.column}", a, b, d, tol, d <= tol)


class FirstStep(Check):
    """The first step at which |column| exceeds `threshold`, within `tol_steps` steps."""

    def __init__(self, column, threshold, tol_steps, mpi=True):
        self.column, self.threshold, self.tol_steps, self.mpi = column, threshold, tol_steps, mpi

    def compare(self, sd, lg):
        def first(run):
            for _, s, v in series(run["blocks"], self.column):
                if abs(v) > self.threshold:
                    return s
            return math.nan
        a, b = first(sd), first(lg)
        d = abs(a - b) if not (math.isnan(a) or math.isnan(b)) else math.inf
        yield (f"first step with |{self.column}| > {self.threshold:g}", a, b, d, self.tol_steps,
               d <= self.tol_steps)


class Files(Check):
    """The number of files matching a glob (dumps) is the same."""

    def __init__(self, pattern, mpi=True):
        self.pattern, self.mpi = pattern, mpi

    def compare(self, sd, lg):
        a = len(glob.glob(os.path.join(sd["dir"], self.pattern)))
        b = len(glob.glob(os.path.join(lg["dir"], self.pattern)))
        yield (f"files {self.pattern}", a, b, abs(a - b), 0, a == b and a > 0)


class Lines(Check):
    """The log lines that match `pattern` (print output, messages) are the same, in order."""

    def __init__(self, pattern, mpi=True):
        self.pattern, self.mpi = re.compile(pattern), mpi

    def compare(self, sd, lg):
        def lines(run):
            with open(os.path.join(run["dir"], "log.run"), errors="replace") as f:
                return [ln.rstrip("\n") for ln in f if self.pattern.search(ln)]
        a, b = lines(sd), lines(lg)
        first = next((k for k in range(max(len(a), len(b)))
                      if k >= len(a) or k >= len(b) or a[k] != b[k]), None)
        what = f"lines /{self.pattern.pattern}/"
        if first is not None:
            what += f" differ at {first + 1}: {a[first] if first < len(a) else '-'!r}" \
                    f" vs {b[first] if first < len(b) else '-'!r}"
        yield (what, len(a), len(b), 0 if first is None else 1, 0, first is None and len(a) > 0)
