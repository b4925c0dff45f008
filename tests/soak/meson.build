# The endurance run (make soak; docs/endurance.md) and its report checker,
# which the fault tests use too.
rice_soak_exe = executable('rice-soak', 'rice_soak.cpp', 'report_check.cpp',
  dependencies : [rice_dep, gst_dep])
