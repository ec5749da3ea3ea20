"""Compatibility cases of per-particle stress, averages, temperature and energy (compute
stress/atom, reduce/region, fix ave/time, compute temp and pe): one settled bed (in.bed, made
once by servodem) read by both programs, integrated to round-off by both."""

import os

from checks import Case, Check, Series  # noqa: F401


def _same_line(a, b, rel):
    """Two lines agree: the same words, numbers within `rel` of each other (0: equal text)."""
    wa, wb = a.split(), b.split()
    if len(wa) != len(wb):
        return False
    for x, y in zip(wa, wb):
        if x == y:
            continue
        try:
            fx, fy = float(x), float(y)
        except ValueError:
            return False
        if abs(fx - fy) > rel * max(abs(fx), abs(fy)):
            return False
    return True


class SameFile(Check):
    """A text file both programs write (fix ave/time, fix print) has the same lines, numbers
    equal (rel=0: the same text) or within `rel`; the first line that differs is reported."""

    def __init__(self, name, rel=0.0, mpi=True):
        self.name, self.rel, self.mpi = name, rel, mpi

    def compare(self, sd, lg):
        def lines(run):
            path = os.path.join(run["dir"], self.name)
            if not os.path.exists(path):
                return None
            with open(path, errors="replace") as f:
                return [ln.rstrip("\n") for ln in f]
        a, b = lines(sd), lines(lg)
        if a is None or b is None:
            yield (f"file {self.name} (missing)", a is not None, b is not None, 1, 0, False)
            return
        first = next((k for k in range(max(len(a), len(b)))
                      if k >= len(a) or k >= len(b) or not _same_line(a[k], b[k], self.rel)),
                     None)
        what = f"file {self.name}, {len(a)} lines"
        if first is not None:
            what += f", differs at {first + 1}: {a[first] if first < len(a) else '-'!r}" \
                    f" vs {b[first] if first < len(b) else '-'!r}"
        yield (what, len(a), len(b), 0 if first is None else 1, self.rel,
               first is None and len(a) > 0)


STRESS_COLUMNS = ["r[1]", "r[2]", "r[3]", "r[4]", "r[5]", "r[6]", "rp[1]", "rp[2]", "rk",
                  "rl[1]", "rl[2]", "al"]

CASES = [
    # Sums of stress/atom's columns over the bed (the pair term from the step's own force pass,
    # wall contacts adding nothing) and over the lower half (reduce/region): 1e-6 relative at
    # every printed step of 400; the two programs agree to ~1e-13 as they sum in other orders.
    Case("stress_atom_bed", "in.stress", folder="tests/liggghts/scenes/stress_bed",
         prepare=("in.bed", {}),
         checks=[Series("KinEng", rel=1e-6)] +
                [Series(c, rel=1e-6, floor=1e-9) for c in STRESS_COLUMNS]),
    # compute temp (3N - 3 degrees of freedom) and pe (gravity's energy by fix_modify energy
    # yes; none with keywords): 1e-6 relative at every printed step.
    Case("temp_pe_bed", "in.energy", folder="tests/liggghts/scenes/stress_bed",
         prepare=("in.bed", {}),
         checks=[Series(c, rel=1e-6, floor=1e-12)
                 for c in ["KinEng", "t", "th", "p", "pp", "grav", "etot"]]),
    # fix ave/time: the thermo columns at every printed step (also the last step of a run,
    # which prints the last average) to 1e-6, and its files (%g, 6 digits) line for line
    # exactly; two runs, the second starting between sampling steps.
    Case("ave_time_bed", "in.avetime", folder="tests/liggghts/scenes/stress_bed",
         prepare=("in.bed", {}),
         checks=[Series(c, rel=1e-6, floor=1e-12)
                 for c in ["KinEng", "at[1]", "at[2]", "at[3]", "av[3]", "ar", "aw", "ax[1]",
                           "ax[2]"]] +
                [SameFile(f) for f in ["at.txt", "av.txt", "ax.txt"]] +
                # fix print writes 15 digits, the last of which differ by summation order.
                [SameFile("print.txt", rel=1e-12)]),
    # The same with a servo plate pressing on the bed: both programs leave the mesh contacts
    # out of stress/atom. The plate's trajectories agree to 1e-9 up to step 400 (they part
    # later, as in servo_plate), so 1e-6 over those steps.
    Case("stress_atom_mesh", "in.stress_mesh", folder="tests/liggghts/scenes/stress_bed",
         prepare=("in.bed", {}),
         checks=[Series(c, rel=1e-6, floor=1e-9, mpi=False)
                 for c in ["KinEng", "servo[9]", "r[1]", "r[2]", "r[3]"]]),
]
