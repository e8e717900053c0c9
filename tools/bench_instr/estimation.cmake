# Instructions per propagation step and per vision update of the state estimator.
rovernav_add_benchmark(estimation SOURCES bench_estimation.cpp LIBS fsw_estimation)
