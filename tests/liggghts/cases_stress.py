"""Compatibility cases of per-particle stress, averages, temperature and energy (compute
stress/atom, reduce/region, fix ave/time, compute temp and pe): one settled bed (in.bed, made
once by servodem) read by both programs, integrated to round-off by both."""

from checks import Case, Series  # noqa: F401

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
]
