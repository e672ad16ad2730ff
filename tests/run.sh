#!/bin/sh
# run.sh RUNNER CMSIM - runs the unit tests, then the CLI tests and bad-input
# fixtures; prints one combined "N passed, N failed" line last.
runner=$1
cmsim=$2
export CMSIM=$cmsim
pass=0
fail=0
out=$($runner 2>&1)
status=$?
printf '%s\n' "$out" | grep -v '^unit: '
line=$(printf '%s\n' "$out" | grep '^unit: ' | tail -1)
if [ -n "$line" ]; then
  p=$(echo "$line" | sed 's/unit: \([0-9]*\) passed, \([0-9]*\) failed/\1/')
  f=$(echo "$line" | sed 's/unit: \([0-9]*\) passed, \([0-9]*\) failed/\2/')
  pass=$((pass + p)); fail=$((fail + f))
  echo "$line"
else
  echo "unit test runner crashed (status $status)"
  fail=$((fail + 1))
fi
[ "$status" -ne 0 ] && [ -n "$line" ] && [ "$f" -eq 0 ] && fail=$((fail + 1))
for t in tests/cli/test_*.sh; do
  [ -f "$t" ] || continue
  res=$(sh "$t" 2>&1)
  st=$?
  printf '%s\n' "$res" | grep -v '^cli: '
  line=$(printf '%s\n' "$res" | grep '^cli: ' | tail -1)
  p=$(echo "$line" | sed -n 's/cli: \([0-9]*\) passed, \([0-9]*\) failed/\1/p')
  f=$(echo "$line" | sed -n 's/cli: \([0-9]*\) passed, \([0-9]*\) failed/\2/p')
  if [ -z "$p" ]; then echo "$t: no result line (status $st)"; fail=$((fail + 1)); continue; fi
  echo "$(basename "$t"): $p passed, $f failed"
  pass=$((pass + p)); fail=$((fail + f))
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
