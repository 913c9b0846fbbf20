# The command-line tests' two checks, sourced by them (bash):
#   fail WORDS...                 print "FAIL: WORDS" and end the test with status 1
#   expect STATUS WORDS COMMAND…  the command exits STATUS and its output says WORDS
fail() {
  echo "FAIL: $*"
  exit 1
}
expect() {
  local want=$1 words=$2
  shift 2
  set +e
  out=$("$@" 2>&1)
  status=$?
  set -e
  [ "$status" -eq "$want" ] && grep -qF -- "$words" <<<"$out" ||
    fail "$*: status $status (expected $want), no '$words' in: $out"
}
