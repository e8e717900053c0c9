rovernav_add_unit_test(fsw_navigation SOURCES test_executive.cpp test_landmarks.cpp
  LIBS fsw_navigation hal_null hal_loopback)
