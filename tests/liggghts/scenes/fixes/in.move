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
variable	dx equal 0.002*sin(2*PI*step*dt/0.004)
variable	vx equal 0.002*2*PI/0.004*cos(2*PI*step*dt/0.004)
fix		mv1 pusher move linear 0.2 0.0 NULL
fix		mv2 wiggler move wiggle NULL NULL 0.0005 0.003
fix		integr free nve/sphere
fix		mv3 spinner move rotate 0.0 0.0 0.0 0.0 0.0 1.0 0.1 units box
fix		mv4 driven move variable v_dx NULL NULL v_vx NULL NULL
compute		cm all com
compute		c2 all reduce max z
compute		rot all erotate/sphere
thermo_style	custom step atoms ke c_rot c_cm[1] c_cm[2] c_cm[3] c_c2
thermo_modify	lost ignore norm no format float %.12g
thermo		${every}
run		${nsteps}
