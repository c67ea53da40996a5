#!/bin/sh
# One case of the bad-input table (cases.txt): runs `offtrack ARGS...` in a fresh directory
# holding copies of tests/bad/files/, after the case's setup command, and checks
#  - the exit code,
#  - that stderr holds the message fragment ("!TEXT": does not hold TEXT), and no "internal
#    error" unless the exit code is 3,
#  - that stdout holds no "nan"/"inf",
#  - that nothing was written: the directory holds the same entries as before the run.
# The run is limited to 60 s and 4 GiB of address space (4 GiB resident under ASan), so a runaway
# fails the case instead of exhausting the machine.
# usage: run_case.sh OFFTRACK FILES_DIR EXIT FRAGMENT SETUP ARGS...
set -u
offtrack=$1 files=$2 expected=$3 fragment=$4 setup=$5
shift 5
dir=$(mktemp -d "${TMPDIR:-/tmp}/offtrack-bad.XXXXXX") || exit 99
trap 'rm -rf "$dir"' EXIT
cp -R "$files"/. "$dir"/
cd "$dir" || exit 99
if [ -n "$setup" ]; then sh -c "$setup" || { echo "setup failed: $setup"; exit 1; }; fi
before=$(ls -A | sort)
if [ -n "${ASAN_OPTIONS:-}" ]; then
  # Under AddressSanitizer (tools/sanitize.sh) the address-space limit cannot apply: ASan reserves
  # terabytes of shadow space at start. Its own resident-memory limit stands in for it.
  ( ASAN_OPTIONS="$ASAN_OPTIONS:hard_rss_limit_mb=4096" exec timeout 60 "$offtrack" "$@" ) \
    >stdout.txt 2>stderr.txt </dev/null
else
  ( ulimit -v 4194304; exec timeout 60 "$offtrack" "$@" ) >stdout.txt 2>stderr.txt </dev/null
fi
code=$?
after=$(ls -A | grep -v -x -e stdout.txt -e stderr.txt | sort)
fail=0
if [ "$code" != "$expected" ]; then echo "exit code $code, expected $expected"; fail=1; fi
case $fragment in
  !*) if grep -q -F -e "${fragment#!}" stderr.txt; then echo "stderr holds: ${fragment#!}"; fail=1; fi ;;
  *) if ! grep -q -F -e "$fragment" stderr.txt; then echo "stderr lacks: $fragment"; fail=1; fi ;;
esac
if [ "$expected" != 3 ] && grep -q "internal error" stderr.txt; then echo "internal error"; fail=1; fi
if grep -q -i -w -e nan -e inf stdout.txt; then echo "nan/inf in the output"; fail=1; fi
if [ "$before" != "$after" ]; then echo "files changed:"; echo "$before" >before.txt; echo "$after" | diff before.txt - ; fail=1; fi
if [ $fail != 0 ]; then
  echo "--- offtrack $*"; echo "--- stderr:"; cat stderr.txt; echo "--- stdout (head):"; head -c 2000 stdout.txt
fi
exit $fail
