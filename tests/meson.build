gtest_dep = dependency('gtest', main : true, required : get_option('tests'))

subdir('lib')
subdir('gst')
subdir('soak')
subdir('e2e')
if get_option('benchmarks').allowed()
  subdir('bench')
endif
