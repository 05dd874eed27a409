# sim: scenario, deployment, the co-simulation loop and its metrics.
add_library(sim deployment.cpp association.cpp simulation.cpp metrics.cpp evaluation.cpp flight_model.cpp
            physical_energy.cpp steady_flight.cpp)
target_link_libraries(sim PUBLIC fire energy dynamics control core PRIVATE TBB::tbb)
# Parameter tables of the scenario and airframe files, and parameter paths into them.
target_sources(sim PRIVATE scenario.cpp airframe.cpp parameter_paths.cpp)
