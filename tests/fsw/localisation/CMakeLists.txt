rovernav_add_unit_test(fsw_localisation SOURCES test_landmarks.cpp test_localiser.cpp
  LIBS fsw_localisation)
