# librice: the framework-free algorithms (no GStreamer headers here).
rice_lib_sources = files(
  'core/object.cpp',
  'calib/calibration.cpp',
  'segment/histogram.cpp',
  'segment/smooth_hybrid_hist.cpp',
  'segment/post_filters.cpp',
  'segment/tile_histograms.cpp',
  'segment/global_threshold.cpp',
  'segment/hybrid_hist.cpp',
  'segment/local_threshold.cpp',
  'segment/edge_segment.cpp',
  'segment/segmenter.cpp',
  'segment/grey_binning.cpp',
  'singles/lwc.cpp',
  'singles/singles_limits.cpp',
  'length/principal_axis.cpp',
  'length/kernel_measure.cpp',
  'length/length_definition.cpp',
  'length/length_measure.cpp',
  'length/chords.cpp',
  'length/enclosing_box.cpp',
  'length/perimeter.cpp',
  'length/plane_outline.cpp',
  'length/subpixel_edge.cpp',
  'stats/batch_stats.cpp',
  'stats/batch_estimates.cpp',
  'stats/mass_model.cpp',
  'stats/visibility_model.cpp',
  'stats/band_edges.cpp',
  'stats/head_length_estimator.cpp',
  'stats/robust_mode.cpp',
  'stats/wilson_interval.cpp',
  'stats/bimodality.cpp',
  'stats/batch_warnings.cpp',
  'stats/warning_tracker.cpp',
  'io/json_writer.cpp',
  'io/report_fields.cpp',
  'io/report_json.cpp',
  'io/thumbnail_folder.cpp',
  'io/report_csv.cpp',
  'io/broker_address.cpp',
  'io/credentials_file.cpp',
  'io/line_spool.cpp',
  'io/json_object_fields.cpp',
  'io/stream_id.cpp',
  'io/snapshot_jpeg.cpp',
  'sim/kernel_outline.cpp',
  'sim/chute_sim.cpp',
  'sim/chute_frame.cpp',
  'sim/frame_truth.cpp',
  'sim/batch_truth.cpp',
  'sim/sim_random.cpp',
  'sim/iso_contour.cpp',
  'sim/kernel_photos.cpp',
  'sim/kernel_cut.cpp',
  'sim/real_kernel_scene.cpp',
  'sim/scene_singles.cpp',
  'sim/raster.cpp',
  'sim/lens_model.cpp',
  'sim/target_render.cpp',
  'calib/calibration_target.cpp',
  'calib/figures_of_merit.cpp',
  'calib/prm_model.cpp',
  'calib/lattice_scale_model.cpp',
  'calib/brown_model.cpp',
  'calib/calibration_fit.cpp',
  'calib/calibration_file.cpp',
  'shape/signature_start.cpp',
  'shape/contour_signature.cpp',
  'shape/curvature_histogram.cpp',
  'shape/shape_features.cpp',
  'knn/neighbours.cpp',
  'knn/posterior.cpp',
  'knn/posterior_combination.cpp',
  'knn/estimator_kind.cpp',
  'knn/prop_estimator.cpp',
  'knn/wprop_estimator.cpp',
  'knn/tabulated_estimators.cpp',
  'knn/knn_feature_model.cpp',
  'classify/shape_model.cpp',
  'classify/shape_model_file.cpp',
  'draw/overlay.cpp',
)

rice_lib_headers = {
  'core' : files('core/object.h', 'core/math_constants.h'),
  'calib' : files('calib/calibration.h', 'calib/calibration_target.h', 'calib/figures_of_merit.h', 'calib/prm_model.h',
    ),
  'segment' : files('segment/histogram.h', 'segment/smooth_hybrid_hist.h', 'segment/post_filters.h',
                    'segment/tile_histograms.h', 'segment/global_threshold.h', 'segment/hybrid_hist.h',
                    'segment/local_threshold.h', 'segment/edge_segment.h', 'segment/segmenter.h', 'segment/grey_binning.h'),
  'singles' : files('singles/lwc.h', 'singles/singles_limits.h'),
  'length' : files('length/principal_axis.h', 'length/kernel_measure.h', 'length/length_definition.h',
    'length/length_measure.h', 'length/chords.h', 'length/enclosing_box.h', 'length/perimeter.h',
    'length/plane_outline.h', 'length/subpixel_edge.h'),
  'classify' : files('classify/length_rule.h', 'classify/cascade_rule.h', 'classify/shape_model.h',
    'classify/shape_model_file.h'),
  'stats' : files('stats/batch_stats.h', 'stats/batch_estimates.h', 'stats/mass_model.h', 'stats/visibility_model.h', 'stats/band_edges.h', 'stats/head_length_estimator.h', 'stats/wilson_interval.h', 'stats/bimodality.h', 'stats/batch_warnings.h', 'stats/warning_tracker.h', 'stats/median.h', 'stats/robust_mode.h'),
  'io' : files('io/json_writer.h', 'io/thumbnail_folder.h', 'io/report_fields.h', 'io/report_json.h', 'io/report_csv.h', 'io/broker_address.h', 'io/credentials_file.h', 'io/line_spool.h', 'io/json_object_fields.h', 'io/stream_id.h', 'io/snapshot_jpeg.h'),
  'sim' : files('sim/kernel_outline.h', 'sim/chute_sim.h', 'sim/frame_truth.h', 'sim/batch_truth.h', 'sim/chute_frame.h', 'sim/sim_random.h',
    'sim/iso_contour.h', 'sim/kernel_photos.h', 'sim/kernel_cut.h', 'sim/real_kernel_scene.h', 'sim/raster.h', 'sim/lens_model.h', 'sim/target_render.h'),
  'shape' : files('shape/signature_start.h', 'shape/contour_signature.h', 'shape/curvature_histogram.h',
    'shape/shape_features.h'),
  'draw' : files('draw/overlay.h'),
  'knn' : files('knn/neighbours.h', 'knn/posterior.h', 'knn/posterior_combination.h', 'knn/estimator_kind.h',
    'knn/prop_estimator.h', 'knn/wprop_estimator.h', 'knn/tabulated_estimators.h', 'knn/knn_feature_model.h'),
}

rice_lib = shared_library('rice',
  rice_lib_sources,
  dependencies : [opencv_dep, eigen_dep],
  cpp_args : ['-Wshadow'],
  version : meson.project_version(),
  install : true)

foreach subdir_name, headers : rice_lib_headers
  install_headers(headers, subdir : 'rice' / subdir_name)
endforeach

rice_dep = declare_dependency(
  link_with : rice_lib,
  include_directories : include_directories('.'),
  dependencies : [opencv_dep, eigen_dep])

# The MQTT publisher over the spool (libmosquitto): its own small library, so
# that librice stays OpenCV + Eigen only. Used by ricepublish.
mosquitto_dep = dependency('libmosquitto')
rice_mqtt_lib = static_library('rice-mqtt', 'mqtt/spool_publisher.cpp',
  dependencies : [rice_dep, mosquitto_dep, threads_dep],
  cpp_args : ['-Wshadow'],
  pic : true)
rice_mqtt_dep = declare_dependency(link_with : rice_mqtt_lib,
  include_directories : include_directories('.'),
  dependencies : [rice_dep, mosquitto_dep, threads_dep])

pkgconfig = import('pkgconfig')
pkgconfig.generate(rice_lib,
  name : 'rice',
  description : 'Broken-rice measurement algorithms (segmentation, singles, length, statistics, simulator)',
  subdirs : 'rice',
  requires : ['opencv4'],
  requires_private : ['eigen3'])

# What only our tools and tests need (evaluation scenes and their scoring,
# cross-validation, feature tables, the singles error model, reading report
# lines back): an uninstalled static library, so the installed librice and
# its headers hold the product only.
rice_eval_lib = static_library('rice_eval',
  files('eval/eval_scenes.cpp', 'eval/segmentation_metrics.cpp', 'eval/cross_validation.cpp',
        'eval/feature_csv.cpp', 'eval/singles_error_model.cpp', 'eval/json_line_reader.cpp'),
  dependencies : [rice_dep],
  install : false)
rice_eval_dep = declare_dependency(link_with : rice_eval_lib, dependencies : [rice_dep])
