#!/bin/bash
# fl.sh OUT ROUNDS: the same build, double and float law, scale 0.6, 1.2 s, one thread, in turn
out=$1; n=$2
for r in $(seq $n); do for prec in double float; do
  ./repose_rows2 run --no-progress --set simulation.threads=1 --set repose.scale=0.6 --set simulation.duration=1.2 --set simulation.precision=$prec --out /tmp/s11/fl_$prec > /tmp/s11/fl_$prec.log 2>&1
  echo "$r $prec $(grep -o 'simulated in [0-9.]* s' /tmp/s11/fl_$prec.log)" >> $out
done; done
