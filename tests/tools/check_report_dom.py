"""Checks the DOM a browser built from a campaign's report.html against the campaign's files.

Usage: check_report_dom.py DOM_HTML OUT_DIR
DOM_HTML is what `chromium --headless --dump-dom` printed. Checks: every property of
summary.json has one row (data-property) with its successes/trials, estimate and interval;
every requirement one row (data-requirement) with its verdict; the counterexample's reproduce
command is in <pre id="reproduce">; the failing trials with a kept trace link to it; nothing is
loaded from elsewhere (no script, stylesheet link, or http(s) URL). Prints each failure; exits 1
on any.
"""
import json
import os
import sys
from html.parser import HTMLParser


class Dom(HTMLParser):
    """Elements with their attributes and their text content (nested text included)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.elements = []  # [tag, attrs, text]
        self.open = []

    def handle_starttag(self, tag, attrs):
        element = [tag, dict(attrs), ""]
        self.elements.append(element)
        if tag not in ("br", "img", "meta", "link", "input", "hr", "wbr"):
            self.open.append(element)

    def handle_endtag(self, tag):
        for i in range(len(self.open) - 1, -1, -1):
            if self.open[i][0] == tag:
                del self.open[i:]
                break

    def handle_data(self, data):
        for element in self.open:
            element[2] += data


def main():
    dom_path, out = sys.argv[1], sys.argv[2]
    dom = Dom()
    with open(dom_path, encoding="utf-8") as f:
        dom.feed(f.read())
    failures = []

    def fail(message):
        failures.append(message)
        print("FAIL: " + message)

    def rows(attribute, value):
        return [e for e in dom.elements if e[0] == "tr" and e[1].get(attribute) == value]

    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    if not summary["properties"]:
        fail("summary.json has no properties to look for")
    for name, p in summary["properties"].items():
        found = rows("data-property", name)
        if len(found) != 1:
            fail(f"property {name}: {len(found)} rows, expected 1")
            continue
        text = " ".join(found[0][2].split())
        interval = f"[{p['interval']['lower']:.4f}, {p['interval']['upper']:.4f}]"
        for expected in (f"{p['successes']}/{p['trials']}", f"{p['estimate']:.4f}", interval):
            if expected not in text:
                fail(f"property {name}: '{expected}' not in its row '{text}'")
    shown = {e[1]["data-property"] for e in dom.elements if e[0] == "tr" and "data-property" in e[1]}
    for extra in sorted(shown - set(summary["properties"])):
        fail(f"a row for {extra}, which summary.json does not report")

    for r in summary.get("requirements", []):
        found = rows("data-requirement", r["property"])
        if len(found) != 1:
            fail(f"requirement {r['property']}: {len(found)} rows, expected 1")
            continue
        if found[0][1].get("data-verdict") != r["verdict"] or r["verdict"] not in found[0][2]:
            fail(f"requirement {r['property']}: verdict {r['verdict']} not shown: {found[0][2]!r}")
    if summary.get("requirements"):
        verdicts = [e for e in dom.elements if e[1].get("id") == "verdicts"]
        counts = {v: sum(r["verdict"] == v for r in summary["requirements"])
                  for v in ("met", "violated", "undecided")}
        line = f"{counts['met']} met, {counts['violated']} violated, {counts['undecided']} undecided"
        if not verdicts or line not in verdicts[0][2]:
            fail(f"the verdict counts '{line}' are not shown")

    counterexample = os.path.join(out, "counterexample.json")
    if os.path.exists(counterexample):
        with open(counterexample, encoding="utf-8") as f:
            reproduce = json.load(f)["reproduce"]
        pre = [e for e in dom.elements if e[0] == "pre" and e[1].get("id") == "reproduce"]
        if len(pre) != 1 or pre[0][2].strip() != reproduce:
            fail("the counterexample's reproduce command is not in <pre id=reproduce>: " +
                 (repr(pre[0][2]) if pre else "no such element"))
    else:
        fail("the campaign wrote no counterexample.json (the test needs a failing trial)")

    links = [e[1]["href"] for e in dom.elements if e[0] == "a" and "href" in e[1]]
    for trace in sorted(os.listdir(os.path.join(out, "failures"))):
        if trace.endswith(".csv") and f"failures/{trace}" not in links:
            fail(f"no link to the kept trace failures/{trace}")
    for href in links:
        if not href.startswith("#") and not os.path.exists(os.path.join(out, href)):
            fail(f"link {href} points to no file")
    for e in dom.elements:
        for key in ("src", "href"):
            if e[1].get(key, "").startswith(("http:", "https:", "//")):
                fail(f"<{e[0]} {key}={e[1][key]}> loads from elsewhere")
        if e[0] in ("script", "link", "img", "iframe"):
            fail(f"a <{e[0]}> element: the report must be self-contained")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
