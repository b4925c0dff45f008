%YAML:1.0
---
format: rice-calibration
version: 1
method: bdm
image_width: 640
image_height: 480
bdm:
   camera_matrix: !!opencv-matrix
      rows: 3
      cols: 3
      dt: d
      data: [ 640., 0., 3.1727911585474345e+02, 0., 640.,
          2.2707936247353359e+02, 0., 0., 1. ]
   distortion: [ -4.1480342588846524e-02, 6.4481096415385061e-02,
       4.5682462325716500e-04, 3.3849034511113405e-04,
       -9.1938805951094368e-02 ]
   plane_from_normalised: !!opencv-matrix
      rows: 3
      cols: 3
      dt: d
      data: [ 1.0000258936652959e+00, 5.1014869336373474e-05,
          -1.2849808960982839e-02, 1.3310881034611878e-05,
          1.0000390161600134e+00, -1.3164469339799171e-02,
          -3.5243069219552454e-05, -5.0467526080478235e-05,
          1.8767397989248813e-02 ]
   inverse_iterations: 20
figures_of_merit:
   pair_distance_mm: 12.
   horizontal:
      pairs: 377
      true_mm: 12.
      mean_mm: 1.1999867549015365e+01
      eps_sigma_um: 4.8409532265810418e+00
      eps_mu_um: 1.3245098464216751e-01
   vertical:
      pairs: 333
      true_mm: 12.
      mean_mm: 1.1999889930941942e+01
      eps_sigma_um: 5.1314131878392537e+00
      eps_mu_um: 1.1006905805920218e-01
   orthogonal:
      pai+02, 0., 0., 1. ]
   distortion: [ -4.1480342588846524e-02, 6.4481096415385061e-02,
       4.5682462325716500e-04, 3.3849034511113405e-04,
       -9.1938805951094368e-02 ]
   plane_from_normalised: !!opencv-matrix
      rows: 3
      cols: 3
      dt: d
      data: [ 1.0000258936652959e+00, 5.1014869336373474e-05,
          -1.2849808960982839e-02, 1.3310881034611878e-05,
          1.0000390161600134e+00, -1.3164469339799171e-02,
          -3.5243069219552454e-05, -5.0467526080478235e-05,
          1.8767397989248813e-02 ]
   inverse_iterations: 20
figures_of_merit:
   pair_distance_mm: 12.
   horizontal:
      pairs: 377
      true_mm: 12.
      mean_mm: 1.1999867549015365e+01
      eps_sigma_um: 4.8409532265810418e+00
      eps_mu_um: 1.3245098464216751e-01
   vertical:
      pairs: 333
      true_mm: 12.
      mean_mm: 1.1999889930941942e+01
      eps_sigma_um: 5.1314131878392537e+00
      eps_mu_um: 1.1006905805920218e-01
   orthogonal:
      pairs: 710
      true_mm: 12.
      mean_mm: 1.1999878046454166e+01
      eps_sigma_um: 4.9757676816828349e+00
      eps_mu_rs: 710
      true_mm: 12.
      mean_mm: 1.1999878046454166e+01
      eps_sigma_um: 4.9757676816828349e+00
      eps_mu_um: 1.2195354583635420e-01
   diagonal:
      pairs: 515
      true_mm: 1.6970562748477139e+01
      mean_mm: 1.6970514166412389e+01
      eps_sigma_um: 4.5503647181801608e+00
      eps_mu_um: 4.8582064767054109e-02
   all:
      pairs: 1225
      true_mm: 0.
      mean_mm: 1.4089574047905986e+01
      eps_sigma_um: 4.7997486892203112e+00
      eps_mu_um: 9.1107576243954561e-02
