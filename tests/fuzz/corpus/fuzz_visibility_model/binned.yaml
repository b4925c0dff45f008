%YAML:1.0
---
version: 1
intercept: 0.95
slope: -0.06
fitted_min_mm: 1.
fitted_max_mm: 8.
min_probability: 0.05
coverage: 0.042
kernels: 4000.
source: binned
var_intercept: 1.0e-4
cov_intercept_slope: -1.0e-5
var_slope: 2.0e-6
bin_mm: 2.
first_bin_centre_mm: 1.
bin_shares: [ 0.9, 0.8, -1., 0.6 ]
bin_kernels: [ 100., 400., 0., 900. ]
bin_share_covariance: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 9.0e-4, 0., 0., 0., 0., 4.0e-4, 0., 0., 0., 0., 0., 0., 0., 0., 0., 2.7e-4 ]
