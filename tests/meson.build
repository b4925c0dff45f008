gtest_dep = dependency('gtest', main : true, required : get_option('tests'))

# One GoogleTest file per library file.
lib_tests = [
  'test_histogram',
  'test_smooth_hybrid_hist',
  'test_post_filters',
  'test_lwc',
  'test_principal_axis',
  'test_kernel_measure',
  'test_length_rule',
  'test_batch_stats',
  'test_report_json',
  'test_kernel_outline',
  'test_chute_sim',
]

foreach t : lib_tests
  exe = executable(t, 'lib' / t + '.cpp',
    dependencies : [rice_dep, gtest_dep],
    include_directories : include_directories('.'))
  test(t, exe, suite : 'lib', timeout : 300)
endforeach

subdir('gst')
subdir('e2e')
if get_option('benchmarks').allowed()
  subdir('bench')
endif
