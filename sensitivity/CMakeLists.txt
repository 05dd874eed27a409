# sensitivity: samplers (Morris, Saltelli on a Sobol sequence, OAT), estimators and bootstrap
# intervals; pure math on matrices, no simulation and no I/O (DESIGN section 17). core only.
add_library(sensitivity bootstrap.cpp factor.cpp morris.cpp)
target_link_libraries(sensitivity PUBLIC core)
