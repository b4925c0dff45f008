# A broker each test starts itself (loopback, free port, own configuration),
# a test CA for TLS and a collecting subscriber: shared by the MQTT tests
# (ricepublish, rice-dashboard).
mqtt_test_support = static_library('mqtt_test_support',
  'mqtt_test_broker.cpp', 'mqtt_test_subscriber.cpp', 'test_ca.cpp',
  dependencies : [mosquitto_dep, dependency('threads')])
mqtt_test_support_dep = declare_dependency(link_with : mqtt_test_support,
  include_directories : include_directories('.'),
  dependencies : [mosquitto_dep, dependency('threads')])

test('test_mqtt_test_broker',
  executable('test_mqtt_test_broker', 'test_mqtt_test_broker.cpp',
    dependencies : [mqtt_test_support_dep, gtest_dep]),
  suite : 'mqtt', timeout : 120)

test('test_spool_publisher',
  executable('test_spool_publisher', 'test_spool_publisher.cpp',
    dependencies : [rice_mqtt_dep, mqtt_test_support_dep, gtest_dep]),
  suite : 'mqtt', timeout : 120)

test('test_resend_window',
  executable('test_resend_window', 'test_resend_window.cpp',
    dependencies : [rice_mqtt_dep, gtest_dep]),
  suite : 'mqtt')
