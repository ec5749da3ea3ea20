# Soft beads (E 5 MPa), Hertz with tangential history, gravity and the box's five walls.
fix		m1 all property/global youngsModulus peratomtype 5.e6
fix		m2 all property/global poissonsRatio peratomtype 0.45
fix		m3 all property/global coefficientRestitution peratomtypepair 1 0.4
fix		m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style	gran model hertz tangential history
pair_coeff	* *
timestep	2.e-5
fix		grav all gravity 9.81 vector 0.0 0.0 -1.0
fix		xw1 all wall/gran model hertz tangential history primitive type 1 xplane -0.01
fix		xw2 all wall/gran model hertz tangential history primitive type 1 xplane  0.01
fix		yw1 all wall/gran model hertz tangential history primitive type 1 yplane -0.01
fix		yw2 all wall/gran model hertz tangential history primitive type 1 yplane  0.01
fix		zw1 all wall/gran model hertz tangential history primitive type 1 zplane  0.0
