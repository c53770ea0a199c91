#!/usr/bin/env python3
"""oa-sil thesis' index.html in headless Chromium (issue 16):

  check_thesis_page.py --index OUT/index.html --out DIR

--dump-dom gives the DOM as the browser built it: the table has one row per experiment of
thesis.json (beside the page), in its order, each with the thesis' section, figure and reported result, both
policies' cells and a verdict cell of "reproduced" or "differs" with its reason, matching thesis.json; every
picture the page shows exists beside it, and each experiment's section shows at least one
trajectory per policy. --screenshot gives a 1400x4000 picture (the whole table) that holds the verdict colours
(green reproduced rows, red differs rows). Exit 77 (skipped) when there is no chromium.
"""
import argparse
import html.parser
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "harness"))
import chromium_page  # noqa: E402


class Dom(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows, self.imgs, self.in_tbody, self.cell = [], [], False, None
        self.sections, self.section = {}, None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "tbody":
            self.in_tbody = True
        elif tag == "tr" and self.in_tbody:
            self.rows.append({"class": a.get("class"), "id": a.get("id"), "cells": []})
        elif tag == "td" and self.in_tbody:
            self.cell = ""
        elif tag == "section":
            self.section = a.get("id")
            self.sections[self.section] = []
        elif tag == "img":
            self.imgs.append(a.get("src"))
            if self.section:
                self.sections[self.section].append(a.get("src"))

    def handle_endtag(self, tag):
        if tag == "tbody":
            self.in_tbody = False
        elif tag == "td" and self.cell is not None:
            self.rows[-1]["cells"].append(self.cell.strip())
            self.cell = None
        elif tag == "section":
            self.section = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--index", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    exe = chromium_page.executable()
    if not exe:
        print("SKIP: no chromium (tools/setup.sh installs it)")
        return 77
    here = os.path.dirname(os.path.abspath(a.index))
    doc = json.load(open(os.path.join(here, "thesis.json")))
    bad = []
    dom = Dom()
    dom.feed(chromium_page.dump_dom(exe, a.index)[0])
    want = [e["id"] for e in doc["experiments"]]
    got = [(r["id"] or "")[len("row-"):] for r in dom.rows]
    print("rows:", [(r["id"], r["cells"][-1:] if r["cells"] else None) for r in dom.rows])
    if got != want:
        bad.append(f"table rows {got}, expected {want}")
    for r, e in zip(dom.rows, doc["experiments"]):
        cells = r["cells"]
        if len(cells) != 7:
            bad.append(f"{e['id']}: {len(cells)} cells, expected 7")
            continue
        if cells[1] != e["section"] or cells[2] != e["figure"]:
            bad.append(f"{e['id']}: section/figure {cells[1:3]}")
        if cells[3] != e["thesis_reports"]:
            bad.append(f"{e['id']}: thesis cell {cells[3][:40]!r}")
        verdict = next((v for v in ("reproduced", "differs") if cells[6].startswith(v)), "")
        if verdict != e["verdict"]:
            bad.append(f"{e['id']}: verdict cell {cells[6][:40]!r}, thesis.json {e['verdict']!r}")
        if e["reason"] not in cells[6]:
            bad.append(f"{e['id']}: the verdict cell does not give the reason")
        if r["class"] != e["verdict"]:
            bad.append(f"{e['id']}: row class {r['class']}")
        for c in cells[4:6]:
            if not (c.startswith("holds") or c.startswith("does not hold")):
                bad.append(f"{e['id']}: policy cell {c[:40]!r}")
        pics = dom.sections.get(e["id"], [])
        for pol in ("thesis", "default"):
            if not any(f"/{pol}/" in p for p in pics):
                bad.append(f"{e['id']}: no {pol} policy trajectory in its section")
    for src in dom.imgs:
        if not src or not os.path.isfile(os.path.join(here, src)):
            bad.append(f"picture {src} does not exist beside index.html")

    os.makedirs(a.out, exist_ok=True)
    img = chromium_page.screenshot(exe, a.index, os.path.join(a.out, "index.png"), 1400, 4000)
    if img is None:
        bad.append("no screenshot")
    else:
        green = chromium_page.count_rgb(img, (0xdd, 0xff, 0xdd))
        red = chromium_page.count_rgb(img, (0xff, 0xdd, 0xdd))
        print(f"reproduced-row pixels {green}, differs-row pixels {red}")
        if "reproduced" in [e["verdict"] for e in doc["experiments"]] and green < 500:
            bad.append("no reproduced (green) row on the screenshot")
        if "differs" in [e["verdict"] for e in doc["experiments"]] and red < 500:
            bad.append("no differs (red) row on the screenshot")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
