# librice: the framework-free algorithms (no GStreamer headers here).
rice_lib_sources = files(
  'core/object.cpp',
  'segment/histogram.cpp',
  'segment/smooth_hybrid_hist.cpp',
  'segment/post_filters.cpp',
  'singles/lwc.cpp',
  'length/principal_axis.cpp',
  'length/kernel_measure.cpp',
  'stats/batch_stats.cpp',
  'io/json_writer.cpp',
  'io/report_fields.cpp',
  'io/report_json.cpp',
  'sim/kernel_outline.cpp',
  'sim/chute_sim.cpp',
)

rice_lib_headers = {
  'core' : files('core/object.h'),
  'segment' : files('segment/histogram.h', 'segment/smooth_hybrid_hist.h', 'segment/post_filters.h'),
  'singles' : files('singles/lwc.h'),
  'length' : files('length/principal_axis.h', 'length/kernel_measure.h'),
  'classify' : files('classify/length_rule.h'),
  'stats' : files('stats/batch_stats.h'),
  'io' : files('io/json_writer.h', 'io/report_fields.h', 'io/report_json.h'),
  'sim' : files('sim/kernel_outline.h', 'sim/chute_sim.h'),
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

pkgconfig = import('pkgconfig')
pkgconfig.generate(rice_lib,
  name : 'rice',
  description : 'Broken-rice measurement algorithms (segmentation, singles, length, statistics, simulator)',
  subdirs : 'rice',
  requires : ['opencv4'],
  requires_private : ['eigen3'])
