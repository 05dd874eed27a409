# sensitivity: samplers (Morris, Saltelli on a Sobol sequence, OAT), estimators, bootstrap
# intervals and noise floors, and the checkpointed study session; pure math on matrices,
# no simulation and no I/O (docs/design.md section 17): it sees a simulation only through a
# function, and its checkpoint only as text. core only, and Boost.Random's header-only
# Sobol sequence inside sobol.cpp.
add_library(sensitivity bootstrap.cpp factor.cpp ishigami.cpp morris.cpp oat.cpp sobol.cpp noise_floor.cpp
            study_session.cpp)
target_link_libraries(sensitivity PUBLIC core PRIVATE Boost::headers)
