#!/bin/sh
# gen_suites.sh tests/test_*.c - the SUITES X-macro list for runner.c
echo '#define SUITES(X) \'
for f in "$@"; do echo "  X($(basename "$f" .c)) \\"; done | sort
echo ''
