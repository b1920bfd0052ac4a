# optim: optimisers, parallel evaluation, checkpoints, fitting and model
# selection over generic problems. Knows no golf.
add_library(golfdrive_optim STATIC parallel.cpp least_squares.cpp model_selection.cpp cmaes.cpp evaluation_batch.cpp pattern_search.cpp genetic.cpp)
# Include directories: cmake/Install.cmake (the source root, or the installed include/golfdrive).
target_link_libraries(golfdrive_optim PUBLIC Threads::Threads PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
