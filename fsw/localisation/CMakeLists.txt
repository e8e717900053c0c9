# Localisation on designated landmarks (beyond the paper): rocks, rows and walls in range maps.
rovernav_add_component(fsw_localisation SOURCES src/landmarks.cpp src/localiser.cpp
  DEPS fsw_estimation fsw_planning fsw_events fsw_geometry fsw_config platform)
