# Range-map registration: k-d tree build, target preparation and ICP at 1,000 and 12,000 points,
# on the synthetic terrain of the registration tests.
rovernav_add_benchmark(registration SOURCES bench_registration.cpp LIBS fsw_registration)
target_include_directories(bench_registration PRIVATE ${PROJECT_SOURCE_DIR}/tests/fsw/registration)
