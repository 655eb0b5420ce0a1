set terminal pngcairo size 900,600 noenhanced
set output 'lights-depth-complexity-1920x1080.png'
set title 'lighting cost, depth-complexity, 1920x1080, NVIDIA H200'
set logscale xy
set xlabel 'lights'
set ylabel 'lighting ms (frame minus G-buffer pass), median'
set key top left
set grid
plot 'lights-depth-complexity-1920x1080.dat' index 0 using 1:2 with linespoints title 'deferred-tiled', \
     'lights-depth-complexity-1920x1080.dat' index 1 using 1:2 with linespoints title 'deferred-clustered'
