"""The blow-up guard's scenes (issue #20): runs LIGGGHTS 3.8 integrates stably, which the old
force-based guard (|F|·dt²/m > skin) stopped. Both programs must run them to the end."""

from checks import Case, Last, Series

CASES = [
    # r 1 m spheres in free fall at dt = 10 % of the Rayleigh time, default skin: the fall to
    # the floor digit for digit, and the settled Hertz overlap. LIGGGHTS begins the floor
    # contact one step late (the sphere enters it from farther than the skin in one step), so
    # the bounce itself is not compared.
    Case("guard_freefall_large", "in.freefall_large", folder="tests/liggghts/scenes/guard",
         checks=[Series("zmin", rel=1e-9, steps=(0, 25)), Series("zmax", rel=1e-9, steps=(0, 60)),
                 Last("Atoms"), Last("zmin", rel=1e-8), Last("zmax", rel=1e-8)]),
    # Hard spheres (E 1e10 Pa) at dt = 1e-4 s pressed by a servo plate towards 1e9 N: the
    # settled bed and the pressing, step for step until chaos may set in, and the last force.
    Case("guard_pressing_hard", "in.pressing_hard", folder="tests/liggghts/scenes/guard",
         checks=[Last("Atoms"), Series("zmax", rel=1e-6, steps=(0, 12000)),
                 Series("servo[3]", rel=1e-6, steps=(4500, 12000)),
                 Last("servo[3]", rel=0.01), Last("servo[9]", rel=0.001)]),
]
