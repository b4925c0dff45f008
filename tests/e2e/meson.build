# End-to-end tests: the whole chain against the simulator's truth.
e2e_env = environment(gst_isolated_env + {
  'GST_REGISTRY_1_0' : meson.current_build_dir() / 'e2e.registry',
  'RICE_SIM' : rice_sim_exe.full_path(),
})

exe = executable('test_chain_vs_truth', 'test_chain_vs_truth.cpp',
  include_directories : [rice_gst_inc, include_directories('../gst')],
  link_with : gst_test_support,
  dependencies : [gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
test('test_chain_vs_truth', exe, env : e2e_env, suite : 'e2e', timeout : 900,
  depends : [gstrice, rice_sim_exe])

exe = executable('test_calibrated_chain', 'test_calibrated_chain.cpp',
  include_directories : [rice_gst_inc, include_directories('../gst')],
  link_with : gst_test_support,
  dependencies : [gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
test('test_calibrated_chain', exe, env : e2e_env, suite : 'e2e', timeout : 600, depends : [gstrice])

exe = executable('test_health_faults', 'test_health_faults.cpp',
  include_directories : [rice_gst_inc, include_directories('../gst')],
  link_with : gst_test_support,
  dependencies : [gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
test('test_health_faults', exe, env : e2e_env, suite : 'e2e', timeout : 900, depends : [gstrice])

pipelines_env = environment()
pipelines_env.set('GST_PLUGIN_SYSTEM_PATH_1_0', '')
pipelines_env.set('GST_PLUGIN_PATH_1_0', gst_system_plugins_dir)
pipelines_env.set('GST_REGISTRY_1_0', meson.current_build_dir() / 'pipelines.registry')
pipelines_env.set('RICE_BUILD', meson.project_build_root())
test('test_pipelines', find_program('test_pipelines.sh'),
  args : [meson.project_source_root(), rice_sim_exe.full_path()],
  env : pipelines_env, suite : 'e2e', timeout : 600, depends : [gstrice, rice_sim_exe])

stats_env = environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / 'stats.registry'})
test('test_stats_tools', find_program('test_stats_tools.sh'),
  args : [meson.project_build_root(), meson.project_source_root()],
  env : stats_env, suite : 'e2e', timeout : 600,
  depends : [gstrice, rice_mass_fit_exe, rice_visibility_exe, rice_plot_exe, rice_eval_exe])

labels_env = environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / 'labels.registry'})
test('test_rice_labels', find_program('test_rice_labels.sh'),
  args : [meson.project_build_root()], env : labels_env, suite : 'e2e', timeout : 300,
  depends : [gstrice, rice_labels_exe])

real_shape_env = environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / 'real-shape.registry'})
test('test_real_shape', find_program('test_real_shape.sh'),
  args : [meson.project_build_root(), meson.project_source_root()],
  env : real_shape_env, suite : 'e2e', timeout : 900,
  depends : [gstrice, rice_eval_exe, rice_train_exe])

test('test_calib_tool', find_program('test_calib_tool.sh'),
  args : [meson.project_build_root()], suite : 'e2e', timeout : 300,
  depends : [rice_sim_exe, rice_calib_exe])

# From a GigE Vision camera: rice-fake-camera on 127.0.0.1 read by aravissrc
# (the system's plugin). Not parallel: one camera listens on 127.0.0.1:3956.
camera_env = environment(gst_isolated_env + {
  'GST_REGISTRY_1_0' : meson.current_build_dir() / 'camera.registry',
  'RICE_FAKE_CAMERA' : rice_fake_camera_exe.full_path(),
  'RICE_SIM' : rice_sim_exe.full_path(),
  'RICE_BUILD' : meson.project_build_root(),
  'RICE_SOURCE_ROOT' : meson.project_source_root(),
})
test_camera_exe = executable('test_camera', 'test_camera.cpp',
  include_directories : [rice_gst_inc, include_directories('../gst'), include_directories('../../tools')],
  link_with : gst_test_support,
  dependencies : [gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
test('test_camera', test_camera_exe, env : camera_env, suite : 'e2e', timeout : 300, is_parallel : false,
  depends : [gstrice, rice_fake_camera_exe, rice_sim_exe])

# Recording: the pipeline scripts against this build, decoded back with uridecodebin.
recording_env = environment(gst_isolated_env + {
  'GST_REGISTRY_1_0' : meson.current_build_dir() / 'recording.registry',
  'RICE_BUILD' : meson.project_build_root(),
  'RICE_SOURCE_ROOT' : meson.project_source_root(),
})
test_recording_exe = executable('test_recording', 'test_recording.cpp',
  include_directories : [rice_gst_inc, include_directories('../gst')],
  link_with : gst_test_support,
  dependencies : [gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
test('test_recording', test_recording_exe, env : recording_env, suite : 'e2e', timeout : 300,
  depends : [gstrice])

# rice-dashboard in headless Chromium against a test broker fed by two
# simulated lines (the real chain's batch lines and JPEG snapshots). The page's
# screenshot goes to the build folder (docs/img/dashboard.png is one of them).
dashboard_browser_env = environment(gst_isolated_env + {
  'GST_REGISTRY_1_0' : meson.current_build_dir() / 'dashboard.registry',
  'RICE_DASHBOARD' : rice_dashboard_exe.full_path(),
  'RICE_DASHBOARD_SCREENSHOT' : meson.current_build_dir() / 'dashboard.png',
})
test_dashboard_browser_exe = executable('test_dashboard_browser',
  'test_dashboard_browser.cpp', 'headless_chromium.cpp', 'dashboard_test_support.cpp',
  dependencies : [mqtt_test_support_dep, rice_eval_dep, json_glib_dep, soup_dep, gtest_dep])
test('test_dashboard_browser', test_dashboard_browser_exe, env : dashboard_browser_env, suite : 'e2e',
  timeout : 600, depends : [gstrice, rice_dashboard_exe])

# rice-dashboard against a test broker, no browser: TLS with a test CA and a
# password file, a wrong password, malformed messages.
test_dashboard_broker_exe = executable('test_dashboard_broker',
  'test_dashboard_broker.cpp', 'dashboard_test_support.cpp',
  dependencies : [mqtt_test_support_dep, json_glib_dep, soup_dep, gtest_dep])
test('test_dashboard_broker', test_dashboard_broker_exe,
  env : {'RICE_DASHBOARD' : rice_dashboard_exe.full_path()}, suite : 'e2e',
  timeout : 300, depends : [rice_dashboard_exe])

# The installed librice headers hold the product: no evaluation code, and no
# installed header includes one that is not installed.
test('test_installed_headers', find_program('test_installed_headers.py'),
  args : [meson.project_build_root()], suite : 'e2e', timeout : 60)

# Faults (docs/robustness.md): SIGKILL, a full disk, SIGINT with gst-launch-1.0 -e.
faults_env = environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / 'faults.registry'})
test('test_faults', find_program('test_faults.sh'), args : [rice_soak_exe.full_path()],
  env : faults_env, suite : 'e2e', timeout : 300, depends : [gstrice, rice_soak_exe])
