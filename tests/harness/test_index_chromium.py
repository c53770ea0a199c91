#!/usr/bin/env python3
"""The sweep's index.html in headless Chromium (issue 17, "Reports you can open"):

  test_index_chromium.py --index OUT/index.html --out DIR

Opens the page written by test_sweep_report.py's mixed sweep (1 met, 1 known failure, 1 not
met): --dump-dom gives the DOM as the browser built it (the table has one row per run, failed
first, each with links; the contact sheet has one loaded-looking picture per run), and
--screenshot a 1200x900 picture in which the failed row's red and the trajectory pictures'
colours are present. Exit 77 (skipped) when there is no chromium.
"""
import argparse
import html.parser
import os
import sys

import chromium_page


class Dom(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows, self.imgs, self.links, self.in_tbody = [], [], [], False
        self.cell = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "tbody":
            self.in_tbody = True
        elif tag == "tr" and self.in_tbody:
            self.rows.append({"class": a.get("class"), "cells": []})
        elif tag == "td" and self.in_tbody:
            self.cell = ""
        elif tag == "img":
            self.imgs.append(a.get("src"))
        elif tag == "a":
            self.links.append(a.get("href"))

    def handle_endtag(self, tag):
        if tag == "tbody":
            self.in_tbody = False
        elif tag == "td" and self.cell is not None:
            self.rows[-1]["cells"].append(self.cell)
            self.cell = None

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
    bad = []
    dom = Dom()
    dom.feed(chromium_page.dump_dom(exe, a.index)[0])
    names = [r["cells"][0] if r["cells"] else None for r in dom.rows]
    print("rows:", [(r["class"], r["cells"][:2]) for r in dom.rows])
    if names != ["quick_not_met", "quick_known", "quick_met"]:
        bad.append(f"table rows {names}, expected the failed first")
    if [r["class"] for r in dom.rows] != ["not_met", "known_failure", "met"]:
        bad.append("row classes")
    if sorted(dom.imgs) != sorted(n + "/trajectory.png" for n in names if n):
        bad.append(f"contact sheet pictures {dom.imgs}")
    for n in names:
        if n and f"{n}/summary.json" not in dom.links:
            bad.append(f"no link to {n}/summary.json")
    here = os.path.dirname(os.path.abspath(a.index))
    for src in dom.imgs:
        if src and not os.path.isfile(os.path.join(here, src)):
            bad.append(f"picture {src} does not exist beside index.html")

    os.makedirs(a.out, exist_ok=True)
    img = chromium_page.screenshot(exe, a.index, os.path.join(a.out, "index.png"), 1200, 900)
    if img is None:
        bad.append("no screenshot")
    else:
        if img.shape[0] != 900 or img.shape[1] != 1200:
            bad.append(f"screenshot size {img.shape}")
        red_row = chromium_page.count_rgb(img, (0xff, 0xdd, 0xdd))
        px = (img * 255).round().astype(int).reshape(-1, 3)
        colours = len({tuple(c) for c in px[::7]})
        print(f"failed-row pixels {red_row}, distinct colours {colours}")
        if red_row < 500:
            bad.append("the failed row's background is not on the screenshot")
        if colours < 50:
            bad.append("the screenshot holds too few colours for the trajectory pictures")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
