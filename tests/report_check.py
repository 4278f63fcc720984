#!/usr/bin/python3
"""Checks one of skjump's HTML reports (core/report_page.h) for the end-to-end tests.

  report_check.py PAGE.html [--min-charts N] [--render] [--screenshot PNG] [--data-out JSON]

Self-contained: no element loads anything (no src/href other than data: URLs and #anchors, no
<link>, no @import); the chart list and data parse as JSON. With --render, the page is opened in
headless Chromium with every host name unresolvable (so nothing can come from the network) and
the status line must read "charts rendered N/N" with N >= --min-charts. --data-out writes
{"charts": [...], "data": {...}} (as parsed from the page) for the caller's own checks.
Exit status 1 on any failure.
"""
import argparse
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile


class Elements(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.problems, self.scripts, self.styles, self._in = [], [], [], None

    def handle_starttag(self, tag, attrs):
        if tag == "link":
            self.problems.append("a <link> element")
        for name, value in attrs:
            if name in ("src", "href", "srcset", "data", "poster") and value is not None:
                if not (value.startswith("data:") or value.startswith("#")):
                    self.problems.append(f"<{tag} {name}={value[:60]!r}> loads a file")
        self._in = tag if tag in ("script", "style") else None
        if tag == "script":
            self.scripts.append("")
        if tag == "style":
            self.styles.append("")

    def handle_endtag(self, tag):
        self._in = None

    def handle_data(self, data):
        if self._in == "script":
            self.scripts[-1] += data
        elif self._in == "style":
            self.styles[-1] += data


def script_value(script, name):
    m = re.search(r"const " + name + r" = (.*?);\n", script, re.S)
    if not m:
        raise ValueError(f"no {name} in the page's script")
    return json.loads(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--min-charts", type=int, default=1)
    ap.add_argument("--render", action="store_true")
    ap.add_argument("--screenshot")
    ap.add_argument("--data-out")
    args = ap.parse_args()
    text = open(args.page, encoding="utf-8").read()
    parser = Elements()
    parser.feed(text)
    fails = list(parser.problems)
    if any("@import" in s for s in parser.styles):
        fails.append("@import in a style sheet")
    if len(parser.scripts) != 4:
        fails.append(f"{len(parser.scripts)} script elements, expected 4 (vega, vega-lite, vega-embed, the page's)")
    charts = script_value(parser.scripts[-1], "skjumpCharts")
    data = script_value(parser.scripts[-1], "skjumpData")
    if len(charts) < args.min_charts:
        fails.append(f"{len(charts)} charts < {args.min_charts}")
    for chart in charts:
        if f'id="{chart["id"]}"' not in text:
            fails.append(f"no element for chart {chart['id']}")
        for name in chart["datasets"]:
            if name not in data:
                fails.append(f"chart {chart['id']} names missing dataset {name}")
    print(f"{os.path.basename(args.page)}: {len(charts)} chart specs, {len(data)} datasets, self-contained"
          + ("" if not parser.problems else " NOT"))
    if args.data_out:
        json.dump({"charts": charts, "data": data}, open(args.data_out, "w"))

    if args.render or args.screenshot:
        work = tempfile.mkdtemp()
        try:
            chrome = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                      "--disable-background-networking", "--disable-component-update", "--disable-sync",
                      "--host-resolver-rules=MAP * ~NOTFOUND", "--virtual-time-budget=60000"]
            url = "file://" + os.path.abspath(args.page)
            if args.render:
                dom = subprocess.run(chrome + [f"--user-data-dir={work}/a", "--dump-dom", url], capture_output=True,
                                     text=True, timeout=240).stdout
                m = re.search(r'id="skjump-status"[^>]*>([^<]*)<', dom)
                status = m.group(1) if m else "(no status line)"
                print(f"  in headless Chromium: {status}")
                r = re.match(r"charts rendered (\d+)/(\d+)", status)
                if not r or r.group(1) != r.group(2) or int(r.group(2)) != len(charts) or "failed" in status:
                    fails.append(f"not every chart rendered: {status}")
            if args.screenshot:
                subprocess.run(chrome + [f"--user-data-dir={work}/b", "--window-size=1100,4000",
                                         f"--screenshot={args.screenshot}", url], capture_output=True, timeout=240)
                if not (os.path.exists(args.screenshot) and os.path.getsize(args.screenshot) > 0):
                    fails.append("no screenshot")
        finally:
            shutil.rmtree(work, ignore_errors=True)
    if fails:
        print("FAILED:", "; ".join(fails))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
