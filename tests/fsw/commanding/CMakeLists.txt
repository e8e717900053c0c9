# The command codec and its refusals, and the ingest against fake devices.
rovernav_add_unit_test(fsw_commanding
  SOURCES test_codec.cpp test_refusals.cpp test_ingest.cpp
  LIBS fsw_commanding)
# The dispatcher on the host-sim board's topology: with no world (the hardware absent), and with
# the simulated pit for the range-map downlink.
rovernav_add_unit_test(fsw_commanding_dispatcher
  SOURCES test_dispatcher.cpp test_dispatcher_map.cpp
  LIBS host_sim_topology)
