rovernav_add_unit_test(fsw_ccsds
  SOURCES test_crc16.cpp test_space_packet.cpp test_cuc_time.cpp test_packet.cpp test_cobs.cpp
          test_wire.cpp
  LIBS fsw_ccsds)
