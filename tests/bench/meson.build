# make bench: Google Benchmark, never a timed test.
benchmark_dep = dependency('benchmark', required : get_option('benchmarks'))
if benchmark_dep.found()
  bench_chain = executable('bench_chain', 'bench_chain.cpp',
    dependencies : [rice_dep, opencv_dep, benchmark_dep, threads_dep])
  benchmark('bench_chain', bench_chain, timeout : 600)
  bench_segment = executable('bench_segment', 'bench_segment.cpp',
    dependencies : [rice_dep, opencv_dep, benchmark_dep, threads_dep])
  benchmark('bench_segment', bench_segment, timeout : 600)
  bench_knn = executable('bench_knn', 'bench_knn.cpp',
    dependencies : [rice_dep, opencv_dep, benchmark_dep, threads_dep])
  benchmark('bench_knn', bench_knn, timeout : 600)
endif

# The elements' overhead over the library chain (not Google Benchmark: two
# chains alternated in one process; make bench runs it).
gst_app_dep = dependency('gstreamer-app-1.0', version : '>= 1.20')
bench_elements = executable('bench_elements', 'bench_elements.cpp',
  dependencies : [rice_dep, opencv_dep, gst_dep, gst_app_dep])

# Every measurement of the library chain on a folder of frames, to compare two
# builds of the library (docs/performance.md, "Same measurements").
chain_fingerprint = executable('chain_fingerprint', 'chain_fingerprint.cpp',
  dependencies : [rice_dep, opencv_dep])
