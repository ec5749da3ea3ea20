# 27 spheres in a 3 x 3 x 3 stack, each a gap g above the one below and the lowest a gap g
# above the floor, sent down at speed v onto a plane: every sphere hits its neighbours and
# the floor within the first few thousand steps. Needs r (radius) [m], g [m], v [m/s], rho.
atom_style	granular
atom_modify	map array
boundary	f f f
newton		off
communicate	single vel yes
units		si
variable	L equal 8*${r}
region		box block -${L} ${L} -${L} ${L} 0 $(16*v_r) units box
create_box	1 box
neighbor	$(0.2*v_r) bin
neigh_modify	delay 0
variable	s equal 2*${r}+${g}
label		row
variable	k loop 27
variable	i equal (v_k-1)%3-1
variable	j equal floor((v_k-1)/3)%3-1
variable	z equal floor((v_k-1)/9)
create_atoms	1 single $(v_i*v_s+0.05*v_r*v_j) $(v_j*v_s-0.03*v_r*v_i) $(v_r+v_g+v_z*v_s)
next		k
jump		SELF row
set		group all diameter $(2*v_r) density ${rho}
velocity	all set 0 0 -${v}
