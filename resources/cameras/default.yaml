%YAML:1.0
---
camera:
   # Focal length over pixel width, f/s_x (3.4) (10 to 20000 px)
   lx: 580.12
   # Focal length over pixel height, f/s_y (3.5) (10 to 20000 px)
   ly: 596.16
   # Principal point, column (from the top-left pixel) (0 to 10000 px)
   cx: 319.5
   # Principal point, row (from the top-left pixel) (0 to 10000 px)
   cy: 239.5
   # Image width (16 to 8192 px)
   width: 640
   # Image height (16 to 8192 px)
   height: 480
