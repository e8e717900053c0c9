# Planning (paper section 5.2): instructions per planning step with 32 obstacles, per range-map
# obstacle extraction and per reactive decision.
rovernav_add_benchmark(planning SOURCES bench_planning.cpp LIBS fsw_planning fsw_motion fsw_reactive)
