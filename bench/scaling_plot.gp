# The scaling plot of docs/PERFORMANCE.md from bench_crazyflie's "scale"
# lines:  bench_crazyflie --benchmark_filter=BM_Scale | grep '^scale' > s.dat
#         gnuplot -e "data='s.dat'; out='docs/scaling.png'" bench/scaling_plot.gp
# columns: 2 N, 4 single (CPU), 5 partitioned (CPU), 6 single (wall),
# 7 partitioned 1 thread (wall), 8 partitioned 2 threads (wall)
set terminal pngcairo size 900,560 font ",11"
set output out
set logscale x 2
set xrange [3:1400]
set yrange [0:*]
set xlabel "drones N (firmware on every drone, lean plant, video off)"
set ylabel "drone-steps per second (steps/s x N), thousands"
set key top right
set grid
plot data using 2:($4>0 ? $4/1000 : 1/0) with linespoints lw 2 pt 7 title "single world, per CPU second", \
     data using 2:($5/1000) with linespoints lw 2 pt 5 title "partitioned, 1 thread, per CPU second", \
     data using 2:($6>0 ? $6/1000 : 1/0) with linespoints lw 1 pt 6 dt 2 title "single world, wall clock", \
     data using 2:($7/1000) with linespoints lw 1 pt 4 dt 2 title "partitioned, 1 thread, wall clock", \
     data using 2:($8/1000) with linespoints lw 2 pt 9 title "partitioned, 2 threads, wall clock"
