#!/usr/bin/env bash
# Runs one hostile-input case of cases.txt (README.md): prepares its files in a fresh scratch
# folder, runs the command, and checks the contract for bad input: exit status 2, exactly one
# line on stderr that matches the case's pattern, nothing on stdout, and the output folder
# either absent (when it did not exist) or byte-for-byte as it was, with no staging leftovers.
# usage: run_case.sh CASES NAME WORKABILITY ROOT SHARED SCRATCH
# Exit 0: the contract held; 1: it did not; 77: skipped (the case needs ../shared/data).
set -u
cases="$1" name="$2"
W="$3" ROOT="$4" SHARED="$5" SCRATCH="$6"
line="$(grep -E "^${name} ;; " "$cases" | head -1)"
if [ -z "$line" ]; then echo "no case '$name' in $cases"; exit 1; fi
rest="${line#* ;; }"; pattern="${rest%% ;; *}"
rest="${rest#* ;; }"; prepare="${rest%% ;; *}"
args="${rest#* ;; }"
case "$prepare $args" in *'$SHARED'*)
  if [ ! -d "$SHARED" ]; then echo "skipped: $SHARED (the team's reference data) is absent"; exit 77; fi ;;
esac
T="$SCRATCH/$name"
OUT="$T/out"
rm -rf "$T" && mkdir -p "$T"
export W ROOT SHARED T OUT
# shellcheck source=prepare.sh
. "$(dirname "${BASH_SOURCE[0]}")/prepare.sh"
if [ "$prepare" != "-" ]; then
  if ! (cd "$T" && eval "$prepare") >"$T.prepare.log" 2>&1; then echo "prepare failed:"; cat "$T.prepare.log"; exit 1; fi
fi
snapshot() { [ -e "$OUT" ] && (cd "$OUT" && find . -print0 | sort -z | xargs -0 ls -ld --time-style=+%s.%N 2>&1; find . -type f -print0 | sort -z | xargs -0 -r md5sum); }
before="$(snapshot)"
existed=0; [ -e "$OUT" ] && existed=1
eval "set -- $args"
"$W" "$@" >"$T.stdout" 2>"$T.stderr"; status=$?
err="$(cat "$T.stderr")"
lines=$(grep -c '' "$T.stderr")
fail() { echo "FAIL $name: $*"; echo "command: $W $args"; echo "stderr: $err"; exit 1; }
[ "$status" -eq 2 ] || fail "expected exit status 2, got $status"
[ "$lines" -eq 1 ] || fail "expected exactly one line on stderr, got $lines"
[ ! -s "$T.stdout" ] || fail "expected nothing on stdout, got: $(head -c 200 "$T.stdout")"
printf '%s' "$err" | grep -qE -- "$pattern" || fail "stderr does not match '$pattern'"
if [ "$existed" -eq 1 ]; then
  [ "$before" = "$(snapshot)" ] || fail "the existing output folder $OUT was changed"
else
  [ ! -e "$OUT" ] || fail "output folder $OUT was left behind"
fi
leftovers="$(find "$T" -maxdepth 1 -name '.out.*' | head -3)"
[ -z "$leftovers" ] || fail "staging left behind: $leftovers"
echo "ok $name: $err"
