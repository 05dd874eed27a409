# dynamics: fleet models behind one interface (kinematic now; Bullet rigid body later).
add_library(dynamics kinematic_fleet.cpp)
target_link_libraries(dynamics PUBLIC core)
