# The fixes and output of in.move, also defined again after read_restart (in.move_second).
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
