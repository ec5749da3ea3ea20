"""Box changes: fix deform, and a servo wall in a deforming periodic box (cases.py runs these).

periodic_compression: a bed settled by servodem (in.bed, periodic in x and y) is squeezed
laterally by fix deform (x, y erate -0.5 1/s, remap x) under a servo plate that fix_modify
retargets to a ramp. The box follows the same ramp in both programs to the last digit, at
every step and with -np 2 too. The bed agrees to ~1e-9 until the plate lands (step ~2350),
1e-7 at 2500, and round-off grows as in any dense bed (1e-5 by 3000, 1e-2 by 4500): the
exact checks stop at 2500 (kinetic energy, servo force) and 3000 (plate position), the
compressed state is compared by means. The mesh is not remapped by the box (as in LIGGGHTS).
The same with z shrink-wrapped (`m`, shortened to 3000 steps) agrees as closely: the z range
is re-wrapped at every rebuild, and stays the initial one, its minimum, since bed and plate
lie inside it. (With `s` the bed and servo part at 1e-3 from step 1000 on with or without
fix deform: servodem's shrink-wrapped z range around a moving servo mesh is 2e-4 m shorter
than LIGGGHTS' after the first rebuilds; not a deform matter, left open.)
"""

from checks import Case, Mean, Series

CASES = [
    Case("periodic_compression_deform_servo", "in.compress",
         folder="tests/liggghts/scenes/periodic_compression", prepare=("in.bed", {}),
         checks=[Series("Lx", rel=1e-12), Series("Ly", rel=1e-12), Series("Lz", rel=0.0),
                 Series("Volume", rel=1e-12),
                 Series("KinEng", rel=1e-6, steps=(0, 2500), mpi=False),
                 Series("servo[3]", rel=1e-6, floor=1e-3, steps=(0, 2500), mpi=False),
                 Series("servo[9]", rel=1e-6, steps=(0, 3000), mpi=False),
                 Mean("servo[3]", rel=0.01, steps=(4000, 6000)),
                 Mean("servo[9]", rel=0.001, steps=(4000, 6000))]),
    Case("periodic_compression_deform_servo_shrink_wrapped_z", "in.compress",
         folder="tests/liggghts/scenes/periodic_compression", prepare=("in.bed", {}),
         vars={"zside": "m", "nrun": 3000},
         checks=[Series("Lx", rel=1e-12), Series("Ly", rel=1e-12), Series("Lz", rel=1e-12),
                 Series("Volume", rel=1e-12),
                 Series("KinEng", rel=1e-6, steps=(0, 2500), mpi=False),
                 Series("servo[3]", rel=1e-6, floor=1e-3, steps=(0, 2500), mpi=False),
                 Series("servo[9]", rel=1e-6, steps=(0, 3000), mpi=False)]),
]
