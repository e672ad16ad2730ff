#!/bin/sh
# seed.sh DIR - seed the fuzz corpus from the built-in data, the test fixtures
# and, where present, the real-file corpus beside the repository
dir=$1
mkdir -p "$dir"
i=0
for f in data/*/* tests/bad/*.info ../shared/corpus/carmaker/*/*/*/* ../shared/corpus/carmaker/*/*/*/*/*; do
  [ -f "$f" ] || continue
  size=$(wc -c < "$f")
  [ "$size" -le 65536 ] || continue
  i=$((i + 1))
  cp "$f" "$dir/seed$i"
done
echo "seeded $i files into $dir"
