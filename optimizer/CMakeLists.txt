# optimizer: pagmo problem adapter, NSGA-II driver with checkpoints, batch evaluators.
# It sees a simulation only as a fitness function (decision vector -> objectives).
add_library(optimizer fitness_problem.cpp thread_evaluator.cpp nsga2_driver.cpp pareto.cpp calibration.cpp)
target_link_libraries(optimizer PUBLIC core Pagmo::pagmo TBB::tbb)
