# The response to a localized overload: static network (polish, linear solve), load
# points, the dynamic and static overload procedures, the stiffness of the network.
add_library(gsr_response STATIC static_network.cpp load_points.cpp overload.cpp network_stiffness.cpp
            response_study.cpp)
target_include_directories(gsr_response PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_response PUBLIC gsr_equilibrium gsr_dem gsr_core Eigen3::Eigen)
