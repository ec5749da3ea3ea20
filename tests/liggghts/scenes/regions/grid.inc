# 729 particles on a 9 x 9 x 9 grid of spacing 0.22 m in the box -1..1, each moved by up
# to 0.04 m by smooth functions of its index: neighbours 0.14 to 0.30 m apart. bxy: the
# boundary style of x and y (f, or p for periodic).
variable	bxy index f
atom_style	granular
atom_modify	map array
boundary	${bxy} ${bxy} f
newton		off
communicate	single vel yes
units		si
region		box block -1 1 -1 1 -1 1 units box
create_box	2 box
label		row
variable	k loop 729
variable	i equal (v_k-1)%9
variable	j equal floor((v_k-1)/9)%9
variable	l equal floor((v_k-1)/81)
create_atoms	1 single $(-0.88+0.22*v_i+0.04*sin(1.3*v_k)) $(-0.88+0.22*v_j+0.04*sin(2.1*v_k+1)) $(-0.88+0.22*v_l+0.04*cos(0.7*v_k))
next		k
jump		SELF row
set		group all diameter 0.1 density 2500
