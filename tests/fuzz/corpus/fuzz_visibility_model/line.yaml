%YAML:1.0
---
version: 1
meaning: "p(v|l) = intercept + slope * length_mm, clamped to [min_probability, 1] (thesis eq. 4.11)"
intercept: 0.9512
slope: -0.0612
fitted_min_mm: 1.2
fitted_max_mm: 7.9
min_probability: 0.05
coverage: 0.042
kernels: 12000.
source: "thumbnails"
var_intercept: 1.2e-4
cov_intercept_slope: -1.5e-5
var_slope: 2.5e-6
