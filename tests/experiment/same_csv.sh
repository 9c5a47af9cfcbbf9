#!/usr/bin/env bash
# Determinism of `row experiment`: the same seed gives byte-identical CSV files (fig9, fig10, table2) on 1 and on 2
# threads.
#   same_csv.sh ROW CMAKE
set -u
row=$1 cmake=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for t in 1 2; do
  timeout -k 5 600 "$row" experiment all --trials 12 --flows 600,1200 --budgets 20:180:40 --seed 5 --threads "$t" --out "$dir/t$t" \
    >"$dir/t$t.log" 2>&1 || { echo "FAIL: row experiment all --threads $t"; cat "$dir/t$t.log"; exit 1; }
done
for f in fig9.csv fig10.csv table2.csv comparison.md; do
  "$cmake" -E compare_files "$dir/t1/$f" "$dir/t2/$f" || { echo "FAIL: $f differs between 1 and 2 threads"; diff "$dir/t1/$f" "$dir/t2/$f"; exit 1; }
done
for f in fig9.png fig10.png; do
  [ -s "$dir/t1/$f" ] || { echo "FAIL: no $f"; exit 1; }
done
head -3 "$dir/t1/fig9.csv"
cat "$dir/t1/table2.csv"
echo "identical CSV files on 1 and 2 threads"
