# optimizer: pagmo problem adapter, NSGA-II driver, the evolution session (one-generation
# loop, fingerprint, checkpoints, resume), fronts, the airframe calibration fit. It sees a
# simulation only as a function (decision vectors -> objectives).
add_library(optimizer fitness_problem.cpp nsga2_driver.cpp checkpoint_text.cpp checkpoint_format.cpp evolution_session.cpp nsga2_settings.cpp pareto.cpp calibration.cpp)
target_link_libraries(optimizer PUBLIC core Pagmo::pagmo)
