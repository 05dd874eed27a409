# env: the co-simulation as a reinforcement-learning environment (docs/python.md): a run
# stepped with velocity commands from outside, its observation, reward and episode ends, and K
# such environments stepped together on threads. What Python's firetrack.Env binds.
add_library(env environment.cpp observation.cpp vector_environment.cpp)
target_link_libraries(env PUBLIC sim exec core)
