# Sourced by the CLI tests after they read their arguments: a scratch directory, removed on exit,
# as the working directory, and fail(), which prints a failure and counts it in $failures for the
# test's exit status.
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
