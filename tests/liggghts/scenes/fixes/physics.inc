# Materials, contacts, the floor and gravity of base.inc's scene (also defined again after
# read_restart, which restores particles and groups only).
fix		m1 all property/global youngsModulus peratomtype 5e6 5e6
fix		m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix		m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix		m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
pair_style	gran model hertz tangential history
pair_coeff	* *
timestep	2e-6
fix		floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix		grav all gravity 9.81 vector 0.0 0.0 -1.0
