# Haar wavelet, texture signatures and interest points (paper section 2.1.1); exposure check.
rovernav_add_component(fsw_imaging SOURCES src/exposure.cpp src/haar.cpp src/texture.cpp
  DEPS fsw_config platform)
