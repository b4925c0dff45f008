# Embedding examples (docs/embedding.md). The C++ one is also built here
# against the build tree; the test compiles both against an installed copy.
measure_frames_exe = executable('measure-frames', 'measure-frames.cpp', dependencies : [rice_dep])

if get_option('tests').allowed()
test('test_examples_installed', find_program('test-installed.sh'),
  args : [meson.project_build_root(), meson.project_source_root(), get_option('prefix'), get_option('libdir'),
          gst_dep.get_variable(pkgconfig : 'pluginsdir')],
  suite : 'e2e', timeout : 300, depends : [gstrice, rice_lib])
endif
