#!/usr/bin/env bash
# Issue 21 item 3: the HTML campaign report, checked in a real browser. A small default campaign
# writes report.html beside summary.json; `handover report` writes the same bytes and leaves
# summary.json's alone; headless Chromium renders it and check_report_dom.py finds every
# property row, the requirements' verdicts and the reproduce command in the DOM, and fails on a
# copy with one property row dropped. Bad inputs: no campaign output, malformed JSON.
# Skipped (exit 77) when Chromium is not installed or cannot start, after the checks without it.
# Usage: test_report.sh <handover binary> <configs dir>
set -uo pipefail
cli="$1" configs="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/cli_test_lib.sh"
python=/usr/bin/python3

sed -e "s|\.\./|$configs/|g" -e 's/^trials: 200/trials: 8/' "$configs/campaigns/default.yaml" > small.yaml
grep -q '^trials: 8$' small.yaml || fail "small.yaml does not run 8 trials"
"$cli" campaign small.yaml -o out --threads 2 > campaign.log 2>&1
status=$?
case "$status" in 0 | 2 | 3) ;; *) fail "the campaign exited $status: $(tail -n 3 campaign.log)" ;; esac
grep -q "^Report written to out/report.html.$" campaign.log || fail "the campaign did not say it wrote the report"
[ -s out/report.html ] || fail "the campaign wrote no out/report.html"

# handover report rewrites the same page and never touches summary.json.
cp out/report.html campaign_report.html
before="$(sha256sum < out/summary.json)"
"$cli" report out > report.log 2>&1 || fail "handover report out failed: $(cat report.log)"
grep -q "^Report of out written to out/report.html (.* KB): .* properties, 5 requirements, .* failing trials.$" report.log ||
  fail "unexpected report line: $(cat report.log)"
cmp -s out/report.html campaign_report.html || fail "handover report out differs from the campaign's report"
[ "$before" = "$(sha256sum < out/summary.json)" ] || fail "handover report changed summary.json"
"$cli" report out -o elsewhere.html > /dev/null 2>&1 || fail "handover report -o elsewhere.html failed"
grep -q 'href="out/failures/trial_' elsewhere.html || fail "a report outside OUT_DIR does not link into it"

# Bad inputs: a clear error, exit 1, nothing written.
mkdir not_a_campaign
"$cli" report not_a_campaign > bad.log 2>&1
status=$?
[ "$status" = 1 ] || fail "a directory without summary.json exited $status"
grep -q "not_a_campaign: not a finished campaign's output: no summary.json" bad.log ||
  fail "the error does not name the directory and summary.json: $(cat bad.log)"
[ -z "$(ls not_a_campaign)" ] || fail "something was written into not_a_campaign"
cp -r out cut
head -c 300 out/summary.json > cut/summary.json
rm cut/report.html
"$cli" report cut > cut.log 2>&1
status=$?
[ "$status" = 1 ] || fail "a cut summary.json exited $status"
grep -q "^handover: error: cut/summary.json:[0-9]*: not valid JSON" cut.log ||
  fail "the error does not name the file and line: $(cat cut.log)"
[ ! -e cut/report.html ] || fail "a report was written from a cut summary.json"
sed -i '3s/.*/not a trial/' cut/trials.jsonl
cp out/summary.json cut/summary.json
"$cli" report cut > cut_log.log 2>&1
grep -q "^handover: error: cut/trials.jsonl:3: not valid JSON" cut_log.log ||
  fail "a malformed trial log line is not named: $(cat cut_log.log)"

if [ "$failures" != 0 ]; then exit "$failures"; fi

# The browser.
browser=""
for name in chromium chromium-browser google-chrome; do
  if command -v "$name" > /dev/null; then browser="$name"; break; fi
done
if [ -z "$browser" ]; then
  echo "SKIP: no Chromium on PATH to render the report (Debian: apt-get install chromium)"
  exit 77
fi
render() {  # render HTML DOM: as root Chromium needs --no-sandbox
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --dump-dom "file://$work/$1" \
    > "$2" 2> "$2.stderr"
}
if ! render out/report.html dom.html || ! grep -q 'data-property=' dom.html; then
  echo "SKIP: $browser cannot start or render (exit status, stderr's end below)"
  tail -n 5 dom.html.stderr
  exit 77
fi
"$python" "$here/check_report_dom.py" dom.html out || fail "the rendered report misses what summary.json says"

# The check fails on a broken report: one property row dropped; one verdict changed.
sed '/<tr data-property="task.safe"/d' out/report.html > out/broken.html
render out/broken.html broken_dom.html || fail "$browser could not render broken.html"
"$python" "$here/check_report_dom.py" broken_dom.html out > broken.log 2>&1 &&
  fail "the DOM check passed a report without the task.safe row"
grep -q "property task.safe: 0 rows" broken.log || fail "the dropped row is not named: $(cat broken.log)"
sed '0,/data-verdict="[a-z]*"/s//data-verdict="wrong"/' out/report.html > out/broken.html
cmp -s out/report.html out/broken.html && fail "no verdict was changed in broken.html"
render out/broken.html broken_dom.html || fail "$browser could not render broken.html"
"$python" "$here/check_report_dom.py" broken_dom.html out > /dev/null 2>&1 &&
  fail "the DOM check passed a report with the wrong verdicts"
rm -f out/broken.html

exit "$failures"
