"""read_restart of LIGGGHTS' own restart files: LIGGGHTS writes a gas (prepare, serial or
-np 2, one file or the '%' form), then servodem and LIGGGHTS both read that file and fly it
on. No sphere touches another, so the contact history LIGGGHTS restores and servodem starts
afresh plays no part: the continued runs agree to the printed digit (15 significant; the
centre of mass differs in the 16th). Count, box, radius and mass sums must match exactly."""

from checks import Case, Series

SCENE = "tests/liggghts/scenes/restart_gas"


def continuation_checks():
    exact = [Series(c, rel=0.0) for c in ("Atoms", "rsum", "msum", "Lx", "Ly", "Lz", "Xlo", "Zhi")]
    close = [Series(c, rel=1e-12, floor=1e-3) for c in ("KinEng", "rke", "cm[1]", "cm[2]",
                                                          "cm[3]")]
    return exact + close


CASES = [
    Case("restart_liggghts_serial", "in.continue", folder=SCENE,
         prepare=("in.gas", {}), prepare_with="liggghts", checks=continuation_checks()),
    # One file holding the two processors' atom chunks one after the other.
    Case("restart_liggghts_np2", "in.continue", folder=SCENE,
         prepare=("in.gas", {}), prepare_with="liggghts -np 2", checks=continuation_checks()),
    # The '%' form: restart.gasbase (header, groups, fixes), restart.gas0 and restart.gas1.
    Case("restart_liggghts_percent", "in.continue", folder=SCENE, vars={"file": "restart.gas%"},
         prepare=("in.gas", {"out": "restart.gas%"}), prepare_with="liggghts -np 2",
         checks=continuation_checks()),
]
