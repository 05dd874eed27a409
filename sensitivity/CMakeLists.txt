# sensitivity: samplers (Morris, Saltelli on a Sobol sequence, OAT), estimators and bootstrap
# intervals, and the checkpointed study session (DESIGN section 17). Pure math on matrices:
# it sees a simulation only through a function; core only.
add_library(sensitivity study_session.cpp noise_floor.cpp)
target_link_libraries(sensitivity PUBLIC core)
