# rice-dashboard's model, message decoding, JSON and addresses (framework-free
# but for json-glib), one test file per source file.
foreach t : ['test_topic_route', 'test_listen_address', 'test_line_state', 'test_broker_message',
             'test_dashboard_json']
  test(t, executable(t, t + '.cpp', dependencies : [rice_dashboard_core_dep, gtest_dep]),
    suite : 'dashboard', timeout : 60)
endforeach
