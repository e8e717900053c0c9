rovernav_add_component(fsw_ccsds
  SOURCES src/crc16.cpp src/space_packet.cpp src/cuc_time.cpp src/packet.cpp src/cobs.cpp
  DEPS fsw_config)
