%YAML:1.0
---
# The visgrasp target family: IDs 0..3, told apart far by (V2, V3, V4) (ratio code) and near by
# the number of white stripes in V3. Millimetres; see docs/target.md. Print one with:
#   visgrasp-cli target --spec resources/targets/family.yaml --id 2 --out id2.svg
targets:
  - id: 0
    name: "default"
    diameter_mm: 70
    can_height_mm: 120
    pattern_top_mm: 10
    quiet_mm: 8
    bands_mm: [14, 14, 44, 14, 14]
    stripe_count: 12
    stripe_white_fraction: 0.35
    stripe_margin_mm: 6
    can_albedo: 0.55
  - id: 1
    name: "id1"
    diameter_mm: 70
    can_height_mm: 120
    pattern_top_mm: 10
    quiet_mm: 8
    bands_mm: [14, 26, 32, 14, 14]
    stripe_count: 8
    stripe_white_fraction: 0.35
    stripe_margin_mm: 6
    can_albedo: 0.55
  - id: 2
    name: "id2"
    diameter_mm: 70
    can_height_mm: 120
    pattern_top_mm: 10
    quiet_mm: 8
    bands_mm: [14, 14, 32, 26, 14]
    stripe_count: 16
    stripe_white_fraction: 0.35
    stripe_margin_mm: 6
    can_albedo: 0.55
  - id: 3
    name: "id3"
    diameter_mm: 70
    can_height_mm: 120
    pattern_top_mm: 10
    quiet_mm: 8
    bands_mm: [14, 26, 20, 26, 14]
    stripe_count: 10
    stripe_white_fraction: 0.35
    stripe_margin_mm: 6
    can_albedo: 0.55
