# The navigation sequencer: the stop-look-think-move iteration's state machine over the stages.
rovernav_add_component(fsw_navigation SOURCES src/mission.cpp src/sequencer.cpp
  DEPS fsw_rangemap fsw_registration fsw_estimation fsw_localisation fsw_guidance fsw_motion
       fsw_health fsw_imaging fsw_sched fsw_camera fsw_geometry hal)
