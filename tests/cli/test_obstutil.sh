#!/bin/sh
# test_obstutil.sh - obstutil (spec B.4): the examples, output layouts read back, -movie, errors
. tests/cli/lib.sh
OBSTUTIL=${OBSTUTIL:-$(dirname "$CMSIM")/obstutil}
# make test builds cmsim only: build the tool with the same settings (B, BIN, OPT via MAKEFLAGS)
make --no-print-directory -s "$OBSTUTIL" > "$TMP/make.log" 2>&1 || { cat "$TMP/make.log"; }

# two obstacles on a straight road defined in the same file (example 1 of B.4)
cat > "$TMP/example.info" <<'EOT'
#INFOFILE1.1 - Do not remove this line!
Road.Definition:
	Origin 0 0 0 0
	Default 1.5 1.5 1.5 2.0 1 1 - 0 0 - 0 0
	Straight 5000 - - - - 0 0 0
Traffic.N = 2
Traffic.0.Info = lead
Traffic.0.Kind = Bus
Traffic.0.Init.Road = 100 0
Traffic.0.Init.v = 10
Traffic.1.Init.Road = 0 1.5
Traffic.1.Man:
	t=10s v=20m/s
	t=90s
EOT
# the road alone (example 2 of B.4, -road)
sed -n '1,5p' "$TMP/example.info" > "$TMP/course.road"
sed '2,5d' "$TMP/example.info" > "$TMP/noroad.info"

run tend100 0 "$OBSTUTIL" -tend 100 "$TMP/example.info" &&
  has_text tend100-header "Time O0.isActive O0.sRoad" "$TMP/out"
# 0 .. 100 s every 0.1 s: 1001 rows + 2 header lines; at t = 100 obstacle 0 at 100 + 10*100,
# obstacle 1 at 10*10 (0 -> 20 m/s in 10 s) + 20*90 = 1900, lifetime over at t = 100
[ "$(wc -l < "$TMP/out")" -eq 1003 ] && ok || bad "tend100: $(wc -l < "$TMP/out") lines"
tail -1 "$TMP/out" | awk '{ if ($1 == 100 && $3 == 1100 && $12 == 1900) exit 0; exit 1 }' && ok ||
  bad "tend100: last row $(tail -1 "$TMP/out")"

run road 0 "$OBSTUTIL" -tend 100 -road "$TMP/course.road" -of "$TMP/res" -filetype ascii \
  "$TMP/noroad.info"
cmp -s "$TMP/out" /dev/null && ok || bad "road: stdout not empty with -of"
awk 'NR > 2' "$TMP/res.asc" | sed -n '51p' | awk '{ exit !($1 == 5 && $3 == 150 && $12 == 25) }' &&
  ok || bad "road: row at t = 5: $(awk 'NR == 53' "$TMP/res.asc")"

# fortran records: 4-byte length, data, 4-byte length; header (2 int32) + 11 rows of 19 doubles
run fortran 0 "$OBSTUTIL" -tend 1 -deltat 0.01 -deltatfile 0.1 -of "$TMP/f" "$TMP/example.info"
size=$(wc -c < "$TMP/f.bin")
[ "$size" -eq $((16 + 11 * (8 + 19 * 8))) ] && ok || bad "fortran: size $size"
[ "$(od -An -tu4 -N12 "$TMP/f.bin" | tr -s ' ')" = " 8 2 19" ] && ok || bad "fortran: header"

run movie 0 "$OBSTUTIL" -movie "$TMP/noroad.info" &&
  has_text movie-info "### BEGIN IPG-MOVIE-INFO" "$TMP/out"
[ "$(grep -c '^v ' "$TMP/out")" -eq 16 ] && [ "$(grep -c '^f ' "$TMP/out")" -eq 12 ] && ok ||
  bad "movie: 2 boxes of 8 vertices and 6 faces expected"
has_text movie-bus "v 12 1.25 3.6" "$TMP/out"

# errors: usage 2, input 1 with "path:line: key: message"
run noarg 2 "$OBSTUTIL" && has_text noarg "no obstacle definition file" "$TMP/err"
run badopt 2 "$OBSTUTIL" -x "$TMP/example.info" && has_text badopt "unknown option" "$TMP/err"
run badtype 2 "$OBSTUTIL" -filetype xls "$TMP/example.info"
run digi 2 "$OBSTUTIL" -roaddigi "$TMP/x.dig" "$TMP/example.info"
run noroad 1 "$OBSTUTIL" "$TMP/noroad.info" && has_text noroad "no road defined" "$TMP/err"
printf 'Traffic.N = 1\nTraffic.0.Man:\n\tt=1s w=3\n' > "$TMP/bad.info"
run badman 1 "$OBSTUTIL" -road "$TMP/course.road" "$TMP/bad.info" &&
  has_text badman "bad.info:3: Traffic.0.Man: maneuver 1: 'w=3': not a longitudinal" "$TMP/err"
finish
