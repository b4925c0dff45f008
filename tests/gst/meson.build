# Element tests (GstHarness), against this build's plugin only.
gst_tests = [
  'test_ricesegment',
  'test_ricesingles',
  'test_ricelength',
  'test_riceclassify',
  'test_ricebatch',
  'test_ricesimsrc',
  'test_ricesimsrc_tumbling',
  'test_rice_frame_meta',
  'test_riceoverlay',
]

gtest_nomain_dep = dependency('gtest', main : false)
gst_system_plugins_dir = gst_dep.get_variable(pkgconfig : 'pluginsdir')
# An isolated registry: this build's plugin, the system's stock plugins, no
# other copy of ours (GUIDE convention 7). Each test adds its own registry file.
gst_isolated_env = {
  'GST_PLUGIN_SYSTEM_PATH_1_0' : '',
  'GST_PLUGIN_PATH_1_0' : rice_plugin_dir + ':' + gst_system_plugins_dir,
  'RICE_EXPECTED_PLUGIN_DIR' : rice_plugin_dir,
}

gst_test_support = static_library('gst_test_support', 'gst_test_support.cpp',
  include_directories : rice_gst_inc,
  dependencies : [gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])

# The sanitizer build (-Dfuzz=true) has no tools: the shape tests of
# riceclassify, which train a model with rice-train, run in the main build only.
gst_tests_needing_tools = {'test_riceclassify' : '-RiceClassifyShape.*'}

foreach t : gst_tests
  exe = executable(t, t + '.cpp',
    include_directories : rice_gst_inc,
    link_with : gst_test_support,
    dependencies : [gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep],
    cpp_args : ['-DRICE_TEST_DATA_DIR="' + meson.current_source_dir() / '..' / 'data' + '"'])
  env = environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / t + '.registry'})
  if get_option('fuzz') and t in gst_tests_needing_tools
    env.set('GTEST_FILTER', gst_tests_needing_tools[t])
  endif
  test(t, exe, env : env, suite : 'gst', timeout : 300, depends : gstrice)
endforeach

# Element tests that also need the library (calibration files, rendered targets).
foreach t : ['test_ricecalib']
  exe = executable(t, t + '.cpp',
    include_directories : rice_gst_inc,
    link_with : gst_test_support,
    dependencies : [rice_dep, gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
  env = environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / t + '.registry'})
  test(t, exe, env : env, suite : 'gst', timeout : 300, depends : gstrice)
endforeach

# ricepublish against a broker each test starts itself (tests/mqtt).
test_ricepublish_exe = executable('test_ricepublish', 'test_ricepublish.cpp',
  files('../../gst/common/rice-batch-line-event.cpp'),
  include_directories : rice_gst_inc,
  link_with : gst_test_support,
  dependencies : [rice_eval_dep, mqtt_test_support_dep, gst_check_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
test('test_ricepublish', test_ricepublish_exe,
  env : environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / 'test_ricepublish.registry'}),
  suite : 'gst', timeout : 300, depends : gstrice)

# The typed contracts of gst/common, without a pipeline.
test_rice_sim_truth_exe = executable('test_rice_sim_truth', 'test_rice_sim_truth.cpp',
  files('../../gst/common/rice-sim-truth.cpp', '../../gst/meta/rice-frame-meta.cpp'),
  include_directories : rice_gst_inc,
  dependencies : [rice_dep, gst_dep, gst_video_dep, opencv_dep, gtest_nomain_dep])
test('test_rice_sim_truth', test_rice_sim_truth_exe, suite : 'gst', timeout : 60)
test_rice_report_writer_exe = executable('test_rice_report_writer', 'test_rice_report_writer.cpp',
  files('../../gst/common/rice-report-writer.cpp'),
  include_directories : rice_gst_inc,
  dependencies : [rice_dep, gst_dep, gtest_nomain_dep])
test('test_rice_report_writer', test_rice_report_writer_exe, suite : 'gst', timeout : 60)
test_rice_warning_message_exe = executable('test_rice_warning_message', 'test_rice_warning_message.cpp',
  files('../../gst/common/rice-warning-message.cpp', '../../gst/common/rice-element.cpp'),
  include_directories : rice_gst_inc,
  dependencies : [rice_dep, gst_dep, gst_base_dep, gst_video_dep, gtest_nomain_dep])
test('test_rice_warning_message', test_rice_warning_message_exe, suite : 'gst', timeout : 60,
  env : environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / 'test_rice_warning_message.registry'}))
