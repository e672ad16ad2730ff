# lib.sh - helpers for the CLI tests: each check prints nothing on success,
# a description on failure; the script ends with "cli: N passed, N failed".
: "${CMSIM:=bin/cmsim}"
ROOT=$(pwd)
TMP=$(mktemp -d /tmp/cmsim-cli-XXXXXX)
trap 'rm -rf "$TMP"' EXIT
npass=0
nfail=0

ok() { npass=$((npass + 1)); }
bad() { nfail=$((nfail + 1)); echo "FAIL $*"; }

# run NAME STATUS CMD... : run CMD, keep stdout/stderr in $TMP/out, $TMP/err
run() {
  name=$1; want=$2; shift 2
  "$@" > "$TMP/out" 2> "$TMP/err"
  st=$?
  sed "s|$ROOT|@ROOT@|g" "$TMP/err" > "$TMP/err.n"
  if [ "$st" -ne "$want" ]; then bad "$name: exit status $st, expected $want"; sed 's/^/    /' "$TMP/err"; return 1; fi
  ok
  return 0
}

# same_text NAME FILE_EXPECTED FILE_ACTUAL
same_text() {
  if cmp -s "$2" "$3"; then ok; else bad "$1: output differs"; diff "$2" "$3" | sed 's/^/    /' | head -20; fi
}

# has_text NAME TEXT FILE
has_text() {
  if grep -qF -- "$2" "$3"; then ok; else bad "$1: '$2' not in output"; sed 's/^/    /' "$3" | head -10; fi
}

finish() { echo "cli: $npass passed, $nfail failed"; [ "$nfail" -eq 0 ]; }
