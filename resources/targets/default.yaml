%YAML:1.0
---
# The default visgrasp target (ID 0): a 70 mm soda can with the band pattern of thesis 3.2.
# Millimetres. Geometry and conventions: docs/target.md and engine/vision/target_spec.h.
# Print it 1:1 with: visgrasp-cli target --spec resources/targets/default.yaml --out target.svg
target:
  id: 0
  name: "default"
  diameter_mm: 70
  can_height_mm: 120
  pattern_top_mm: 10      # can rim to the top of V1
  quiet_mm: 8             # white margin printed above V1 and below V5
  bands_mm: [14, 14, 44, 14, 14]   # V1 black, V2 white, V3 black, V4 white, V5 black
  stripe_count: 12        # white vertical stripes in V3, equally spaced around the can
  stripe_white_fraction: 0.35
  stripe_margin_mm: 6     # black above and below the stripes inside V3
  can_albedo: 0.55
