#!/usr/bin/env bash
# phase_report.sh TAG [DIR]: per-phase perf symbol shares of DIR/TAG.perf.data (DIR/TAG.times from phase_profile.py)
tag=$1; cd "${2:-.}"
read t0 < <(grep -v '^#' $tag.times | head -1 | awk '{print $1-1}')
t1=$(grep -v '^#' $tag.times | awk '$2>=0.3{print $1; exit}')
t2=$(grep -v '^#' $tag.times | awk '$2>=0.6{print $1; exit}')
t3=$(grep -v '^#' $tag.times | tail -1 | awk '{print $1+5}')
echo "phase wall times: fill $(echo "$t1-$t0-1"|bc) s, settle $(echo "$t2-$t1"|bc) s, lift $(echo "$t3-5-$t2"|bc) s"
for ph in "fill $t0 $t1" "settle $t1 $t2" "lift $t2 $t3"; do
  set -- $ph
  echo "== $1 (0-0.3 / 0.3-0.6 / 0.6-2.5 s simulated)"
  perf report -i $tag.perf.data --time $2,$3 --sort symbol --stdio -q 2>/dev/null | head -14 | cut -c1-120
  perf report -i $tag.perf.data --time $2,$3 --stdio 2>/dev/null | grep -m1 "of event"
done
