# fix move: a sphere pushed along x at constant speed into a resting one (linear, z left to
# gravity), one wiggled up and down on the floor (wiggle), one turned about a vertical axis
# (rotate) and one driven by equal-style variables (variable, y and z NULL); the others are
# integrated by nve/sphere. The rotating sphere is in nve/sphere's group as well, so both
# update it, in the order they are defined (as LIGGGHTS does, with its warning).
variable	nsteps index 6000
variable	every index 200
include		base.inc
group		pusher id 1
group		wiggler id 3
group		spinner id 4
group		driven id 5
group		free id 2 4 6
include		move_fixes.inc
run		${nsteps}
