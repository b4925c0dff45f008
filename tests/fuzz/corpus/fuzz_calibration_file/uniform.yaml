%YAML:1.0
---
format: rice-calibration
version: 1
method: uniform
image_width: 0
image_height: 0
uniform:
   pixels_per_mm: 12.
