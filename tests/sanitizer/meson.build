# How the tests run in the sanitizer build (-Dfuzz=true, make sanitize,
# docs/robustness.md): the default test setup of that build, so a plain
# `meson test -C build-fuzz` stops at the first AddressSanitizer or UBSan
# report, checks for leaks, and knows the false positives in the system
# libraries (lsan.supp says why each is there).
add_test_setup('sanitizers', is_default : true,
  # Instrumented code runs 2 to 5 times slower (the slowest test program took 470 s with the
  # sanitizers on a loaded machine against 5.5 s in the release build).
  timeout_multiplier : 4,
  env : {
    # fast_unwind_on_malloc=0: the frame-pointer unwinder stops inside GLib (built without frame
    # pointers), so a leak's stack ended at g_malloc and the suppression below could not match it.
    'ASAN_OPTIONS' : 'detect_leaks=1:abort_on_error=1:print_summary=1:strict_string_checks=1:fast_unwind_on_malloc=0',
    'UBSAN_OPTIONS' : 'print_stacktrace=1:halt_on_error=1:print_summary=1',
    'LSAN_OPTIONS' : 'suppressions=' + meson.current_source_dir() / 'lsan.supp' + ':print_suppressions=0',
    # The plugin is built with the sanitizers and needs their runtime, which only the test
    # programs carry: scan it in the test's own process, not in gst-plugin-scanner.
    'GST_REGISTRY_FORK' : 'no',
  })
