# Force chains under the plate: the contacts of a slab 0.02 m thick (|y| < 0.01 m) seen from
# the side, each a segment between the two centres [m], coloured by the contact force [N],
# the strongest drawn last (on top). Reads a `dump local` file of pair/gran/local
# columns pos (1-6) and force (7-9):
#   gnuplot -e "contacts='post/contacts_42000.local'" force_chains.gp   (writes force_chains.png)
if (!exists("contacts")) contacts = "post/contacts_42000.local"
rows = sprintf("< tail -n +10 '%s' | awk '{y1=$2; y2=$5; if (y1 < 0.01 && y1 > -0.01 && y2 < 0.01 && y2 > -0.01) print $1, $3, $4, $6, sqrt($7*$7+$8*$8+$9*$9)}' | sort -g -k5", contacts)
stats rows using 5 nooutput
set terminal pngcairo size 1000,440 font ",11"
set output "force_chains.png"
set title sprintf("Force chains under the plate at 20 N: %d contacts with |y| < 0.01 m, mean force %.3f N", STATS_records, STATS_mean)
set xlabel "x [m]"
set ylabel "z [m]"
set cblabel "contact force |F| [N]"
set size ratio -1
set xrange [-0.05:0.05]
set yrange [0:0.032]
set palette defined (0 "#e8e8e8", 0.25 "#9ecae1", 0.6 "#3182bd", 1 "#08306b")
set cbrange [0:3*STATS_mean]
unset key
plot rows using 1:2:($3-$1):($4-$2):5 with vectors nohead lw 2 lc palette
