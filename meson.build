project('rice-broken', 'cpp',
  version : '0.1.0',
  license : 'LGPL-2.1-or-later',
  meson_version : '>= 1.0',
  default_options : ['cpp_std=c++17', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

cxx = meson.get_compiler('cpp')

opencv_dep = dependency('opencv4', version : '>= 4.5')
eigen_dep = dependency('eigen3', version : '>= 3.3')
threads_dep = dependency('threads')

# The sanitizer build (make fuzz, docs/robustness.md): the library with
# libFuzzer's coverage, the fuzz targets and the library's tests only, in a
# build directory of its own.
if get_option('fuzz')
  if cxx.get_id() != 'clang'
    error('-Dfuzz=true needs clang with libFuzzer: CC=clang-14 CXX=clang++-14 meson setup build-fuzz -Dfuzz=true ' +
          '-Db_sanitize=address,undefined -Db_lundef=false (scripts/fuzz.sh does this)')
  endif
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'cpp')
endif

subdir('lib')
if get_option('fuzz')
  subdir('tests/fuzz')
endif

gst_dep = dependency('gstreamer-1.0', version : '>= 1.20')
gst_base_dep = dependency('gstreamer-base-1.0', version : '>= 1.20')
gst_video_dep = dependency('gstreamer-video-1.0', version : '>= 1.20')
gst_check_dep = dependency('gstreamer-check-1.0', version : '>= 1.20', required : get_option('tests'))

subdir('gst')
if get_option('fuzz')
  # The library's, the MQTT spool's and the elements' tests under the same
  # sanitizers (make sanitize, docs/robustness.md); no tools, e2e or benchmarks.
  subdir('tests/sanitizer')
  subdir('tests')
  subdir_done()
endif
subdir('tools')
subdir('examples')
if get_option('tests').allowed()
  subdir('tests')
endif
