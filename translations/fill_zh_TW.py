#!/usr/bin/env python3
"""Fills translations/visgrasp_zh_TW.ts from the table in zh_TW_table.py (after lupdate):
every message gets its Traditional Chinese text and loses type="unfinished". Exits 1 and lists
the sources without a translation, so a new string cannot slip through untranslated.

The descriptions of the parameters the tuning panel shows come from the parameter table at run
time (the window translates them in the context "visgrasp::params"): they are read from
`visgrasp-cli params` (argument: the visgrasp-cli binary, default build/ci/engine/visgrasp-cli)
and written as that context, replacing the one lupdate does not know of."""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from zh_TW_table import T  # noqa: E402

# The tuning panel's pages (TuningPanel::defaultPages; the window test checks every row).
PARAM_PREFIXES = ["far.", "near.", "behavior.", "grasp.", "control.", "vision."]
PARAM_CONTEXT = "visgrasp::params"

cli = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "build", "ci", "engine",
                                                          "visgrasp-cli")
args = [cli, "params"]
for p in PARAM_PREFIXES:
    args += ["--prefix", p]
table = subprocess.run(args, check=True, capture_output=True, text=True).stdout
descriptions = []
for line in table.splitlines()[2:]:  # after the header and the rule
    d = line.rstrip().removesuffix(" |").split(" | ")[-1]
    if d not in descriptions:
        descriptions.append(d)

path = os.path.join(here, "visgrasp_zh_TW.ts")
tree = ET.parse(path)
root = tree.getroot()
for c in root.findall("context"):
    if c.findtext("name") == PARAM_CONTEXT:
        root.remove(c)
context = ET.SubElement(root, "context")
ET.SubElement(context, "name").text = PARAM_CONTEXT
for d in descriptions:
    m = ET.SubElement(context, "message")
    ET.SubElement(m, "source").text = d
    ET.SubElement(m, "translation", type="unfinished")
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
