# Hertz with tangential history; the floor and the side walls of the box.
pair_style	gran model hertz tangential history
pair_coeff	* *
fix		floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix		xw1 all wall/gran model hertz tangential history primitive type 1 xplane -${L}
fix		xw2 all wall/gran model hertz tangential history primitive type 1 xplane ${L}
fix		yw1 all wall/gran model hertz tangential history primitive type 1 yplane -${L}
fix		yw2 all wall/gran model hertz tangential history primitive type 1 yplane ${L}
fix		grav all gravity 9.81 vector 0.0 0.0 -1.0
fix		integr all nve/sphere
compute		zmax all reduce max z
compute		cm all com
thermo_style	custom step atoms ke c_zmax c_cm[1] c_cm[3]
thermo_modify	lost ignore norm no format float %.12g
thermo		${every}
run		${nsteps}
