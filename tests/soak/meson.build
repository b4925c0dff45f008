# The endurance run (make soak; docs/endurance.md) and its report checker,
# which the fault tests use too.
rice_soak_exe = executable('rice-soak', 'rice_soak.cpp', 'report_check.cpp',
  dependencies : [rice_eval_dep, gst_dep])

# CI's soak: 20,000 frames of 320 x 240 (docs/endurance.md says why not the
# camera's 1360 x 1024: 17 times the time per frame).
soak_env = environment(gst_isolated_env + {'GST_REGISTRY_1_0' : meson.current_build_dir() / 'soak.registry'})
test('test_soak', rice_soak_exe, args : ['--frames', '20000'], env : soak_env, suite : 'e2e', timeout : 1800,
  depends : [gstrice])
