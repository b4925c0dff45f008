# CLIs
rice_sim_exe = executable('rice-sim', 'rice-sim.cpp',
  dependencies : [rice_dep, opencv_dep],
  install : true)
