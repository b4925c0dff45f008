gtest_dep = dependency('gtest', main : true, required : get_option('tests').enabled() or get_option('fuzz'))

# One GoogleTest file per library file.
lib_tests = [
  'test_histogram',
  'test_smooth_hybrid_hist',
  'test_tile_histograms',
  'test_global_threshold',
  'test_hybrid_hist',
  'test_local_threshold',
  'test_edge_segment',
  'test_segmenter',
  'test_empty_frames',
  'test_grey_binning',
  'test_segmentation_metrics',
  'test_eval_scenes',
  'test_post_filters',
  'test_lwc',
  'test_singles_limits',
  'test_sorted_window',
  'test_principal_axis',
  'test_kernel_measure',
  'test_subpixel_edge',
  'test_plane_outline',
  'test_length_definition',
  'test_length_measure',
  'test_chords',
  'test_enclosing_box',
  'test_convex_hull',
  'test_perimeter',
  'test_singles_error_model',
  'test_thumbnail_folder',
  'test_length_rule',
  'test_batch_stats',
  'test_report_json',
  'test_report_csv',
  'test_line_file',
  'test_checked_file_node',
  'test_json_line_reader',
  'test_broker_address',
  'test_credentials_file',
  'test_line_spool',
  'test_json_object_fields',
  'test_stream_id',
  'test_snapshot_jpeg',
  'test_band_edges',
  'test_head_length_estimator',
  'test_robust_mode',
  'test_median',
  'test_approximate_angle',
  'test_wilson_interval',
  'test_bimodality',
  'test_batch_warnings',
  'test_warning_tracker',
  'test_drift_tracker',
  'test_background_level',
  'test_kernel_brightness',
  'test_edge_width',
  'test_static_objects',
  'test_frame_gaps',
  'test_feed_density',
  'test_rig_fault',
  'test_rig_health',
  'test_health_report',
  'test_mass_model',
  'test_visibility_model',
  'test_batch_estimates',
  'test_kernel_outline',
  'test_chute_sim',
  'test_frame_truth',
  'test_batch_truth',
  'test_signature_start',
  'test_contour_signature',
  'test_curvature_histogram',
  'test_shape_features',
  'test_neighbours',
  'test_posterior',
  'test_posterior_combination',
  'test_estimator_kind',
  'test_prop_estimator',
  'test_wprop_estimator',
  'test_tabulated_estimators',
  'test_knn_feature_model',
  'test_cross_validation',
  'test_feature_csv',
  'test_shape_model',
  'test_shape_model_file',
  'test_cascade_rule',
  'test_overlay',
  'test_calibration',
  'test_calibration_target',
  'test_figures_of_merit',
  'test_prm_model',
  'test_lattice_scale_model',
  'test_brown_model',
  'test_calibration_fit',
  'test_calibration_file',
  'test_lens_model',
  'test_raster',
  'test_target_render',
  'test_iso_contour',
  'test_kernel_photos',
  'test_kernel_cut',
  'test_real_kernel_scene',
  'test_contact_placement',
  'test_scene_singles',
]

foreach t : lib_tests
  exe = executable(t, 'lib' / t + '.cpp',
    dependencies : [rice_eval_dep, gtest_dep],
    include_directories : include_directories('.'),
    cpp_args : ['-DRICE_TEST_DATA_DIR="' + meson.current_source_dir() / 'data' + '"'])
  test(t, exe, suite : 'lib', timeout : 300)
endforeach

# Fuzz test of contour extraction under AddressSanitizer and UBSan: the
# lib/segment sources compiled into the test itself, not the shared library.
segment_fuzz_sanitize = ['-fsanitize=address,undefined', '-fno-omit-frame-pointer', '-fno-sanitize-recover=undefined']
segment_fuzz_exe = executable('test_segment_fuzz', 'lib/test_segment_fuzz.cpp',
  files('../lib/core/object.cpp', '../lib/segment/histogram.cpp', '../lib/segment/tile_histograms.cpp',
        '../lib/segment/smooth_hybrid_hist.cpp', '../lib/segment/hybrid_hist.cpp',
        '../lib/segment/global_threshold.cpp', '../lib/segment/local_threshold.cpp',
        '../lib/segment/edge_segment.cpp', '../lib/segment/segmenter.cpp', '../lib/segment/grey_binning.cpp',
        '../lib/segment/post_filters.cpp', '../lib/segment/bordered_binary.cpp',
        '../lib/eval/segmentation_metrics.cpp'),
  dependencies : [opencv_dep, gtest_dep],
  include_directories : include_directories('../lib'),
  cpp_args : segment_fuzz_sanitize,
  link_args : segment_fuzz_sanitize)
test('test_segment_fuzz', segment_fuzz_exe, suite : 'lib', timeout : 300)

subdir('mqtt')
subdir('gst')
# The sanitizer build (-Dfuzz=true) runs the library's, MQTT and element tests only.
if get_option('fuzz')
  subdir_done()
endif

subdir('dashboard')
subdir('soak')
subdir('e2e')
if get_option('benchmarks').allowed()
  subdir('bench')
endif
