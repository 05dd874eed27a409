# sensitivity: samplers (Morris, Saltelli on a Sobol sequence, OAT), estimators and bootstrap
# intervals; pure math on matrices, no simulation and no I/O (DESIGN section 17). core only,
# and Boost.Random's header-only Sobol sequence inside sobol.cpp.
add_library(sensitivity bootstrap.cpp factor.cpp ishigami.cpp morris.cpp oat.cpp sobol.cpp)
target_link_libraries(sensitivity PUBLIC core PRIVATE Boost::headers)
