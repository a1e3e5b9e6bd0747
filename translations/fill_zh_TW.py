#!/usr/bin/env python3
"""Fills translations/visgrasp_zh_TW.ts from the table in zh_TW_table.py (after lupdate):
every message gets its Traditional Chinese text and loses type="unfinished". Exits 1 and lists
the sources without a translation, so a new string cannot slip through untranslated."""
import os
import sys
import xml.etree.ElementTree as ET

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from zh_TW_table import T  # noqa: E402

path = os.path.join(here, "visgrasp_zh_TW.ts")
tree = ET.parse(path)
missing = []
for m in tree.iter("message"):
    src = m.find("source").text or ""
    tr = m.find("translation")
    if src not in T:
        missing.append(src)
        continue
    tr.attrib.pop("type", None)
    if m.get("numerus") == "yes":
        for child in list(tr):
            tr.remove(child)
        form = ET.SubElement(tr, "numerusform")
        form.text = T[src]
        tr.text = None
    else:
        tr.text = T[src]
ET.indent(tree)
with open(path, "wb") as f:
    f.write(b'<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n')
    tree.write(f, encoding="utf-8", xml_declaration=False)
    f.write(b"\n")
if missing:
    print("untranslated:", *missing, sep="\n  ", file=sys.stderr)
    sys.exit(1)
