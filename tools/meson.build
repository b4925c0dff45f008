# CLIs
rice_sim_exe = executable('rice-sim', 'rice-sim.cpp',
  dependencies : [rice_dep, opencv_dep],
  install : true)

# rice-eval: one source file per subcommand under tools/rice-eval/.
rice_eval_sources = files(
  'rice-eval/main.cpp',
)
rice_eval_exe = executable('rice-eval', rice_eval_sources,
  dependencies : [rice_dep, opencv_dep, eigen_dep],
  install : true)
