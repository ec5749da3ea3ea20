# The floor (its own model line comes from the script), gravity, the integrator and the
# printed state.
fix		grav all gravity 9.81 vector 0.0 0.0 -1.0
fix		integr all nve/sphere
compute		rot all erotate/sphere
compute		zmax all reduce max z
compute		om all property/atom omegay
compute		wy all reduce sum c_om
compute		cm all com
thermo_style	custom step atoms ke c_rot c_zmax c_wy c_cm[1] c_cm[3]
thermo_modify	lost ignore norm no format float %.12g
thermo		${every}
run		${nsteps}
