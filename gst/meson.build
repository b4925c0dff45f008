# The "rice" GStreamer plugin: glue over librice.
gst_plugins_install_dir = get_option('libdir') / 'gstreamer-1.0'

rice_gst_sources = files(
  'plugin.cpp',
  'common/rice-element.cpp',
  'common/rice-stage.cpp',
  'common/rice-report-structure.cpp',
  'common/rice-sim-truth.cpp',
  'common/rice-batch-figures.cpp',
  'common/rice-batch-line-event.cpp',
  'common/rice-report-writer.cpp',
  'common/rice-warning-message.cpp',
  'meta/rice-frame-meta.cpp',
  'meta/rice-calibration-meta.cpp',
  'meta/rice-health-meta.cpp',
  'gstricecalib.cpp',
  'gstricesegment.cpp',
  'gstricesingles.cpp',
  'gstricelength.cpp',
  'gstriceclassify.cpp',
  'gstricebatch.cpp',
  'gstricesimsrc.cpp',
  'gstriceoverlay.cpp',
  'gstricepublish.cpp',
  'gstricehealth.cpp',
)

rice_gst_inc = include_directories('.')

gstrice = shared_module('gstrice',
  rice_gst_sources,
  include_directories : rice_gst_inc,
  dependencies : [rice_dep, rice_mqtt_dep, gst_dep, gst_base_dep, gst_video_dep],
  cpp_args : ['-DPACKAGE="rice-broken"'],
  link_args : get_option('b_lundef') ? ['-Wl,--no-undefined'] : [],  # clang's sanitizer build leaves __asan_* to the executable
  install : true,
  install_dir : gst_plugins_install_dir)

# The per-frame record, readable by appliances with only this header.
install_headers('meta/rice-frame-meta.h', subdir : 'gstreamer-1.0/gst/rice')
# Its pkg-config file: cflags for <gst/rice/rice-frame-meta.h>, and where the plugin is.
import('pkgconfig').generate(
  name : 'gstreamer-rice-1.0',
  filebase : 'gstreamer-rice-1.0',
  description : 'Per-frame record of the rice GStreamer plugin (header only; the plugin registers the meta)',
  subdirs : 'gstreamer-1.0',
  requires : ['gstreamer-1.0'],
  variables : ['pluginsdir=${libdir}/gstreamer-1.0'])

rice_plugin_dir = meson.current_build_dir()
