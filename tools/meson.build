# CLIs
rice_sim_exe = executable('rice-sim', 'rice-sim.cpp',
  dependencies : [rice_dep, opencv_dep],
  install : true)

rice_calib_exe = executable('rice-calib', 'rice-calib.cpp',
  include_directories : include_directories('.'), dependencies : [rice_dep, opencv_dep], install : true)

# rice-eval: one source file per subcommand under tools/rice-eval/.
rice_eval_sources = files(
  'rice-eval/main.cpp',
  'rice-eval/eval_knn.cpp',
  'rice-eval/eval_cascade.cpp',
  'rice-eval/eval_batches.cpp',
  'rice-eval/eval_segment.cpp',
  'rice-eval/eval_segment_images.cpp',
  'rice-eval/eval_segment_scenes.cpp',
  'rice-eval/eval_segment_scoring.cpp',
  'rice-eval/eval_length.cpp',
  'rice-eval/eval_singles.cpp',
  'rice-eval/eval_tumbling.cpp',
  'rice-eval/eval_calibration.cpp',
  'rice-eval/eval_real.cpp',
  'rice-eval/eval_corners.cpp',
)
rice_train_exe = executable('rice-train', 'rice-train.cpp',
  dependencies : [rice_dep, opencv_dep],
  install : true)

rice_eval_exe = executable('rice-eval', rice_eval_sources,
  dependencies : [rice_dep, opencv_dep, eigen_dep],
  install : true)

# Batch statistics tools (thesis §4.4, §4.5).
tools_inc = include_directories('.')
rice_mass_fit_exe = executable('rice-mass-fit', 'rice-mass-fit.cpp',
  include_directories : tools_inc, dependencies : [rice_dep], install : true)
rice_visibility_exe = executable('rice-visibility', 'rice-visibility.cpp',
  include_directories : tools_inc, dependencies : [rice_dep, opencv_dep], install : true)
rice_plot_exe = executable('rice-plot', 'rice-plot.cpp',
  include_directories : tools_inc, dependencies : [rice_dep, opencv_dep], install : true)

# A GigE Vision camera for tests and demonstrations (Aravis's fake device).
aravis_dep = dependency('aravis-0.8', version : '>= 0.8')
rice_fake_camera_exe = executable('rice-fake-camera', 'rice-fake-camera.cpp',
  include_directories : tools_inc, dependencies : [rice_dep, opencv_dep, aravis_dep], install : true)

# Kernel thumbnail folders back into labelled sets (thesis Exp. 4.8, 5.4).
rice_labels_exe = executable('rice-labels', 'rice-labels.cpp',
  dependencies : [rice_dep, opencv_dep], install : true)
