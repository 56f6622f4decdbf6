add_executable(kinova_model_summary ModelSummary/main.cpp)
target_link_libraries(kinova_model_summary PRIVATE RAPTOR::raptor)
target_include_directories(kinova_model_summary PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(kinova_model_summary PRIVATE -Wall -Wextra)
target_compile_definitions(kinova_model_summary PRIVATE
  RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
