#!/bin/sh
# Regenerates docs/bench/ (docs/performance.md, "Time ratio vs states and panels"): the full default sweep of
# `rotorsim bench` pinned to core 0, its Fig. 18 plots (wall and CPU time ratio), and the 33/62-state table's run.
# Run from the source tree after building the rotorsim target; keep the machine idle (the command warns above load 1).
set -e
bin=${ROTORSIM_BIN:-build/release/bin/rotorsim}
py=${ROTORSIM_PYTHON:-/usr/bin/python3}
mkdir -p docs/bench
# exit 1 = some combination failed to trim or diverged (its row says so): still plotted
taskset -c 0 "$bin" bench --out docs/bench/fig18.csv --plot docs/bench/fig18.png || [ $? -eq 1 ]
"$py" tools/plot_bench.py docs/bench/fig18.csv docs/bench/fig18_cpu.png cpu_time_ratio
# the 33/62-state table, with the load-robust panel comparison (the flights of each state count and speed in
# alternating 50-frame blocks, 40 rounds: interleaved_* columns)
taskset -c 0 "$bin" bench --states 33,62 --panels 0,625,1600 --speeds-kt 0,80 --seconds 5 --interleave 40 --out docs/bench/reference_table.csv
# issue 17's start-up target: 62 states, the 900-panel Neumann operator, the trim at 80 kt (wall and CPU time)
taskset -c 0 "$bin" bench --states 62 --panels 900 --speeds-kt 80 --fuselage neumann --seconds 1 --out docs/bench/startup_neumann900.csv
