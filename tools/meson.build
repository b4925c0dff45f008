tools_inc = include_directories('.')
# CLIs
rice_sim_exe = executable('rice-sim', 'rice-sim.cpp',
  include_directories : tools_inc,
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
  'rice-eval/eval_real_shape.cpp',
  'rice-eval/eval_photo_edges.cpp',
  'rice-eval/eval_corners.cpp',
)
rice_train_exe = executable('rice-train', 'rice-train.cpp',
  include_directories : tools_inc,
  dependencies : [rice_eval_dep, opencv_dep],
  install : true)

rice_eval_exe = executable('rice-eval', rice_eval_sources,
  dependencies : [rice_eval_dep, opencv_dep, eigen_dep],
  install : true)

# Batch statistics tools (thesis §4.4, §4.5).
rice_mass_fit_exe = executable('rice-mass-fit', 'rice-mass-fit.cpp',
  include_directories : tools_inc, dependencies : [rice_dep], install : true)
rice_visibility_exe = executable('rice-visibility', 'rice-visibility.cpp',
  include_directories : tools_inc, dependencies : [rice_dep, opencv_dep], install : true)
rice_plot_exe = executable('rice-plot', 'rice-plot.cpp',
  include_directories : tools_inc, dependencies : [rice_eval_dep, opencv_dep], install : true)

# A GigE Vision camera for tests and demonstrations (Aravis's fake device).
aravis_dep = dependency('aravis-0.8', version : '>= 0.8')
rice_fake_camera_exe = executable('rice-fake-camera', 'rice-fake-camera.cpp',
  include_directories : tools_inc, dependencies : [rice_dep, opencv_dep, aravis_dep], install : true)

# Kernel thumbnail folders back into labelled sets (thesis Exp. 4.8, 5.4).
rice_labels_exe = executable('rice-labels', 'rice-labels.cpp',
  include_directories : tools_inc, dependencies : [rice_dep, opencv_dep], install : true)

# rice-dashboard: a live page of every line publishing to an MQTT broker.
# HTTP by libsoup 3, MQTT by libmosquitto, JSON by json-glib; the page, script
# and style compiled in as a GResource (served from memory, never from disk).
gnome = import('gnome')
rice_dashboard_assets = gnome.compile_resources('rice-dashboard-assets',
  'rice-dashboard/assets/dashboard.gresource.xml',
  source_dir : 'rice-dashboard/assets')
json_glib_dep = dependency('json-glib-1.0')
soup_dep = dependency('libsoup-3.0')
rice_dashboard_inc = include_directories('.', 'rice-dashboard')
# The framework-free model and the message decoding, shared with the tests.
rice_dashboard_core = static_library('rice_dashboard_core',
  'rice-dashboard/line_state.cpp',
  'rice-dashboard/topic_route.cpp',
  'rice-dashboard/listen_address.cpp',
  'rice-dashboard/dashboard_json.cpp',
  'rice-dashboard/broker_message.cpp',
  include_directories : rice_dashboard_inc,
  dependencies : [rice_dep, json_glib_dep])
rice_dashboard_core_dep = declare_dependency(link_with : rice_dashboard_core,
  include_directories : rice_dashboard_inc, dependencies : [rice_dep, json_glib_dep])
rice_dashboard_exe = executable('rice-dashboard',
  'rice-dashboard/main.cpp',
  'rice-dashboard/mqtt_subscriber.cpp',
  'rice-dashboard/dashboard_server.cpp',
  rice_dashboard_assets,
  dependencies : [rice_dashboard_core_dep, soup_dep, dependency('libmosquitto'), dependency('threads')],
  install : true)
