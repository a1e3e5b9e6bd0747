%YAML:1.0
---
camera:
   lx: 590
   ly: 588.5
   cx: 322.4
   cy: 237.6
   width: 640
   height: 480
