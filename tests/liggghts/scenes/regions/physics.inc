# Materials and contact law (needed before delete_atoms overlap, which initialises the system).
fix		m1 all property/global youngsModulus peratomtype 5e6 5e6
fix		m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix		m3 all property/global coefficientRestitution peratomtypepair 2 0.9 0.9 0.9 0.9
fix		m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
pair_style	gran model hertz tangential history
pair_coeff	* *
timestep	1e-6
neighbor	0.1 bin
neigh_modify	delay 0
