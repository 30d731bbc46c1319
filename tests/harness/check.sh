# Sourced by the command-line tests: a temporary folder removed at exit, and check NAME CONDITION
# counting what passes and fails; `finish LABEL` prints the counts and sets the exit status.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {  # name, condition (command)
  if eval "$2"; then pass=$((pass + 1)); else echo "FAIL: $1"; fail=$((fail + 1)); fi
}
finish() {
  echo "$1: $pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
py=/usr/bin/python3
