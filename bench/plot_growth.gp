# Growth with the number of joints, before/after the recursions (bench/growth.dat):
#   gnuplot bench/plot_growth.gp   (from the project root) -> bench/results/growth.png
set terminal pngcairo size 1200,480 font ",10"
set output "bench/results/growth.png"
set multiplot layout 1,2
set logscale xy
set xlabel "joints N"
set ylabel "CPU s"
set xrange [4:34]
set yrange [0.01:100]
set key top left
set grid
titles = "planar_fixed planar_free_floating"
do for [b=0:1] {
  set title sprintf("%s chain (dashed: before, solid: after)", word(titles, b + 1)) noenhanced
  plot "bench/growth.dat" index b using 1:2 with linespoints dt 2 lc 1 pt 6 title "evaluate before", \
       "" index b using 1:3 with linespoints dt 1 lc 1 pt 7 title "evaluate after", \
       "" index b using 1:4 with linespoints dt 2 lc 2 pt 4 title "generate --kernels dynamics before", \
       "" index b using 1:5 with linespoints dt 1 lc 2 pt 5 title "generate --kernels dynamics after", \
       "" index b using 1:6 with linespoints dt 2 lc 3 pt 8 title "generate (full) before", \
       "" index b using 1:7 with linespoints dt 1 lc 3 pt 9 title "generate (full) after", \
       3.25*(x/30)**3 with lines dt 3 lc rgb "gray" title "N^3 (through the full library at N = 30)", 0.09*(x/30)**2 with lines dt 4 lc rgb "black" title "N^2 (through evaluate at N = 30)"
}
unset multiplot
