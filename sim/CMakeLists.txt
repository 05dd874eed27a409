# sim: scenario, deployment, the co-simulation step and loop, metrics, steady flights, the
# parameter tables of scenario and airframe files with paths into them, and jobs and batches
# of runs (the batch seam, run through exec/).
add_library(sim study.cpp deployment.cpp association.cpp soft_association.cpp boundary_grid.cpp simulation.cpp metrics.cpp
            flight_model.cpp physical_energy.cpp steady_flight.cpp steady_power_curve.cpp energy_ledger.cpp metrics_accumulator.cpp
            run_context.cpp job.cpp run_codec.cpp batch.cpp reproduction.cpp scenario.cpp airframe.cpp pack_mass.cpp parameter_paths.cpp
            calibration_flights.cpp)
target_link_libraries(sim PUBLIC exec fire energy dynamics control wind core)
