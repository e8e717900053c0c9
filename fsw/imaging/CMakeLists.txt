# Haar wavelet, texture signatures and interest points (paper section 2.1.1).
rovernav_add_component(fsw_imaging SOURCES src/haar.cpp src/texture.cpp DEPS fsw_config platform)
