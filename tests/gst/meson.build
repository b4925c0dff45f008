# GstHarness tests
