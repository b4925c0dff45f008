# make bench: Google Benchmark, never a timed test.
benchmark_dep = dependency('benchmark', required : get_option('benchmarks'))
if benchmark_dep.found()
  bench_chain = executable('bench_chain', 'bench_chain.cpp',
    dependencies : [rice_dep, opencv_dep, benchmark_dep, threads_dep])
  benchmark('bench_chain', bench_chain, timeout : 600)
endif
