#!/bin/bash
# final figures: full scale (the paper scene), one thread then two, r0 (4b9079b) against r5 (db826a1), interleaved
cd /tmp/s15
out=final_full.txt
echo "# full scale (repose run, the paper scene), r0 = c94c14e's kernel, r5 = final kernel; $(date -u +%FT%TZ)" > $out
for t in 1 2; do for d in 0 0.0076; do for b in r0 r5; do
  ./$b run --no-progress --set simulation.threads=$t --set repose.d=$d --out fin_${b}_${t}_${d} > fin.log 2>&1
  echo "$b threads $t d $d $(grep -o 'simulated in [0-9.]* s' fin.log) $(python3 -c "import json;r=json.load(open('fin_${b}_${t}_${d}/result.json'));print(r['alpha_deg'], r['state_hash'], r['sphere_steps'])")" >> $out
done; done; done
echo "# done $(date -u +%FT%TZ)" >> $out
