# Instruction ceilings of the board benchmark's stages that are still over their flight budget
# (fsw/config/budget_config.hpp): the count measured on the emulated board plus 2 %, so that a
# change that makes a stage dearer fails here until the budget itself is met. A stage within its
# budget is held to the budget and has no ceiling.
set(ROVERNAV_BOARD_CEILINGS
    rangemap_level4=36832000
    rangemap_level1=495099000
    icp_1000=28204000
    icp_12000=404056000
    iteration_level4=65336000)
