# The telemetry layouts, the queue's drop policy and sequence counts, and the downlink's framing.
rovernav_add_unit_test(fsw_telemetry
  SOURCES test_packets.cpp test_queue.cpp test_downlink.cpp
  LIBS fsw_telemetry)
