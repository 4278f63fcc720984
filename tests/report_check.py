#!/usr/bin/python3
"""Checks one of skjump's HTML reports (core/report_page.h) for the end-to-end tests.

  report_check.py PAGE.html [--min-charts N] [--render] [--screenshot PNG] [--data-out JSON]
                  [--quality RESULTS_JSON]

Self-contained: no element loads anything (no src/href other than data: URLs and #anchors, no
<link>, no @import); the chart list and data parse as JSON. With --render, the page is opened in
headless Chromium with every host name unresolvable (so nothing can come from the network) and
the status line must read "charts rendered N/N" with N >= --min-charts. --data-out writes
{"charts": [...], "data": {...}} (as parsed from the page) for the caller's own checks.
--quality: the quality box (id="quality", analysis/quality.h) comes before the first section and
lists every item of the results' "quality" list, in order, by its code (data-code) and message;
with --render the same holds in the DOM Chromium built, and with --screenshot the box's
background is visible near the top of the page.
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


def quality_problems(page, quality, where):
    """Differences between the quality box in `page` (HTML text) and the results' quality list."""
    m = re.search(r'<div id="quality" class="quality">(.*?)</div>', page, re.S)
    if not m:
        return [f"{where}: no quality box (id=\"quality\")"]
    problems = []
    if page.find('id="quality"') > page.find("<h2>Athlete and trial</h2>"):
        problems.append(f"{where}: the quality box is not at the top")
    box = m.group(1)
    items = re.findall(r'<li class="q-(warning|note)" data-code="([a-z_]+)">(.*?)</li>', box, re.S)
    warnings = sum(1 for q in quality if q["severity"] == "warning")
    head = re.search(r"<h2>(.*?)</h2>", box)
    if not head or f"Quality: {warnings} warning" not in head.group(1):
        problems.append(f"{where}: headline {head.group(1) if head else None!r}, expected {warnings} warnings")
    if [(s, c) for s, c, _ in items] != [(q["severity"], q["code"]) for q in quality]:
        problems.append(f"{where}: box items {[c for _, c, _ in items]} != results {[q['code'] for q in quality]}")
    for (_, _, text), q in zip(items, quality):
        if html.unescape(re.sub(r"<[^>]*>", "", text)).strip().split(" ", 3)[-1] != q["message"]:
            problems.append(f"{where}: item {q['code']} does not show the message {q['message'][:60]!r}")
    return problems


def box_visible(png):
    """Share of the top 700 px of a screenshot in the quality box's background colour (#fff7e6)."""
    import cv2
    image = cv2.imread(png)
    if image is None:
        return 0.0
    top = image[:700].astype(int)
    box = (abs(top[:, :, 0] - 0xe6) <= 3) & (abs(top[:, :, 1] - 0xf7) <= 3) & (abs(top[:, :, 2] - 0xff) <= 3)
    return float(box.mean())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--min-charts", type=int, default=1)
    ap.add_argument("--render", action="store_true")
    ap.add_argument("--screenshot")
    ap.add_argument("--data-out")
    ap.add_argument("--quality")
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
    quality = json.load(open(args.quality))["quality"] if args.quality else None
    if quality is not None:
        fails += quality_problems(text, quality, "page")
        print(f"  quality box: {len(quality)} items checked against {args.quality}")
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
                if quality is not None:
                    problems = quality_problems(dom, quality, "in Chromium")
                    fails += problems
                    print(f"  in headless Chromium: quality box {'found with every item' if not problems else 'WRONG'}")
            if args.screenshot:
                subprocess.run(chrome + [f"--user-data-dir={work}/b", "--window-size=1100,4000",
                                         f"--screenshot={args.screenshot}", url], capture_output=True, timeout=240)
                if not (os.path.exists(args.screenshot) and os.path.getsize(args.screenshot) > 0):
                    fails.append("no screenshot")
                elif quality is not None:
                    share = box_visible(args.screenshot)
                    print(f"  screenshot: {share * 100:.1f} % of the top 700 px in the quality box's colour")
                    if share < 0.02:
                        fails.append(f"the quality box is not visible at the top of the screenshot ({share * 100:.1f} %)")
        finally:
            shutil.rmtree(work, ignore_errors=True)
    if fails:
        print("FAILED:", "; ".join(fails))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
