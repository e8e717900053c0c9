# Instructions per stage of Level 16, 8, 4 and 1 range maps of a 256 x 243 pair.
rovernav_add_benchmark(rangemap SOURCES bench_rangemap.cpp LIBS fsw_rangemap tools_common)
