#!/usr/bin/python3
"""Checks that a report (report.html of analyze, compare.html of compare) names what it shows
(core/quantities.h): every quantity row reads "name [symbol] (unit)" with a definition on hover,
values are rounded as the row's unit says, every time chart's x axis is the one time axis, no axis
mixes units, the photocell lines are labelled, a legend section defines the quantities, nothing
for tests is visible, and the page without its videos is small.

  report_names.py PAGE.html [--compare N] [--max-mb 5]

--compare N: the page compares N jumps: the posture table has N value columns and N-1 difference
columns, each difference the later value minus the first as shown (to the last decimal).
Exit 1 on any failure.
"""
import argparse
import html
import json
import re
import sys

DECIMALS = {"deg": 1, "m/s": 2, "N/kg": 2, "mm": 0}
TIME_AXIS = "time from the take-off t (s)"


def script_value(text, name):
    return json.loads(re.search(r"const " + name + r" = (.*?);\n", text, re.S).group(1))


def rows_of(text, table_id):
    m = re.search(r'<table class="quantities" id="' + table_id + r'">(.*?)</table>', text, re.S)
    if not m:
        return None, []
    header = [html.unescape(re.sub(r"<[^>]*>", "", h)).strip() for h in re.findall(r"<th>(.*?)</th>", m.group(1).split("</tr>")[0])]
    rows = re.findall(r'<tr data-key="([^"]*)"><th title="([^"]*)">([^<]*)</th>(.*?)</tr>', m.group(1), re.S)
    return header, [(key, html.unescape(title), html.unescape(label), [html.unescape(re.sub(r"<[^>]*>", "", c)) for c in
                                                                     re.findall(r"<td>(.*?)</td>", cells)]) for key, title, label, cells in rows]


def decimals(cell):
    return len(cell.split(".")[1]) if "." in cell else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--compare", type=int, default=0)
    ap.add_argument("--max-mb", type=float, default=5.0)
    args = ap.parse_args()
    text = open(args.page, encoding="utf-8").read()
    fails = []

    # Quantity rows: "name (unit)" labels with a definition, values rounded as the unit says.
    tables = re.findall(r'<table class="quantities"(?: id="([^"]*)")?>', text)
    checked = 0
    for table_id in [t for t in tables if t]:
        header, rows = rows_of(text, table_id)
        for key, title, label, cells in rows:
            unit = re.search(r"\(([^()]*)\)$", label)
            if key != "jump" and not title.startswith(label + ": ") or len(title) < len(label) + 10:
                fails.append(f"{table_id}/{key}: no definition on hover ({title[:60]!r})")
            if unit and unit.group(1) in DECIMALS:
                for cell in cells:
                    if re.fullmatch(r"[+-]?\d+(\.\d+)?", cell) and decimals(cell) != DECIMALS[unit.group(1)]:
                        fails.append(f"{table_id}/{key}: {cell!r} is not rounded to {DECIMALS[unit.group(1)]} decimals ({unit.group(1)})")
            checked += 1
    if checked < 20:
        fails.append(f"only {checked} quantity rows found")
    posture_header, posture = rows_of(text, "posture")
    labels = {key: label for key, _, label, _ in posture}
    for key, want in (("epsilon", "hip angle (trunk to leg) ε (deg)"), ("Vx", "horizontal CoG velocity Vx (m/s)"), ("CGy", "vertical CoG position CGy (mm)")):
        if labels.get(key) != want:
            fails.append(f"posture row {key} reads {labels.get(key)!r}, expected {want!r}")
    if args.compare:
        values = {key: cells for key, _, _, cells in posture}
        if len(posture_header) != 1 + 2 * args.compare - 1:
            fails.append(f"posture table columns {posture_header}, expected quantity, {args.compare} jumps, {args.compare - 1} differences")
        differ = 0
        for key, cells in values.items():
            for j in range(1, args.compare):
                a, b, d = cells[0], cells[j], cells[args.compare + j - 1]
                if re.fullmatch(r"-?\d+(\.\d+)?", a) and re.fullmatch(r"-?\d+(\.\d+)?", b):
                    if abs(float(d) - (float(b) - float(a))) > 1e-9:
                        fails.append(f"posture {key}: difference {d} != {b} - {a}")
                    differ += float(d) != 0
        print(f"  posture side by side: {len(values)} quantities x {args.compare} jumps, {differ} differences not zero")
    else:
        athlete = re.search(r'<tr data-key="height">.*?<td>([^<]*)</td>', text)
        if not athlete or athlete.group(1) != "1.75":
            fails.append(f"body height reads {athlete.group(1) if athlete else None!r}, expected 1.75")

    # Charts: one time axis, units in every axis title, none mixing two, labelled photocells.
    charts = script_value(text, "skjumpCharts")
    linked = [c for c in charts if c.get("linked")]
    for chart in linked:
        for layer in chart["spec"]["layer"]:
            x = layer.get("encoding", {}).get("x", {})
            if x.get("title") not in (TIME_AXIS,):
                fails.append(f"{chart['id']}: x axis titled {x.get('title')!r}")
            y = layer.get("encoding", {}).get("y", {}).get("title")
            if y is not None and (not re.search(r"\([^()]+\)$", y) or re.search(r", *(m|mm|s|deg|m/s)\b", y)):
                fails.append(f"{chart['id']}: y axis {y!r} does not name one unit")
        marks = [l for l in chart["spec"]["layer"] if l.get("mark", {}).get("type") == "text"]
        if not marks or not any(re.fullmatch(r"\d+ m", v.get("label", "")) for v in marks[0]["data"]["values"]):
            fails.append(f"{chart['id']}: the photocell lines are not labelled")
    print(f"  {checked} quantity rows named with units and definitions; {len(linked)} time charts on '{TIME_AXIS}'")
    if len(linked) < 9:
        fails.append(f"{len(linked)} time charts")

    if 'id="quantities"' not in text or "<dl class=\"legend\">" not in text:
        fails.append("no legend section of the quantities")
    if not re.search(r'<p id="skjump-status" hidden>', text):
        fails.append("the test status element is not hidden")
    videos = sum(len(m) for m in re.findall(r'src="data:video/mp4;base64,([^"]*)"', text))
    size = (len(text.encode()) - videos) / 1e6
    frames = max((len(v) for v in script_value(text, "skjumpData").values()), default=0)
    print(f"  page without its videos: {size:.2f} MB (largest dataset {frames} rows)")
    if size > args.max_mb:
        fails.append(f"the page without its videos is {size:.2f} MB > {args.max_mb} MB")
    if fails:
        print("FAILED:", "; ".join(fails[:12]))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
