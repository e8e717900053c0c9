# rovernav-plan: the potential-flow planner and step choice in closed loop on a user's obstacle
# field (paper section 5.2). plan_sim holds what the tool and its tests share.
add_library(plan_sim STATIC src/closed_loop.cpp src/random_field.cpp src/obstacle_csv.cpp
            src/plot.cpp)
target_include_directories(plan_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(plan_sim PUBLIC fsw_planning fsw_motion hal tools_common)

add_executable(rovernav-plan src/main.cpp)
target_link_libraries(rovernav-plan PRIVATE plan_sim)
