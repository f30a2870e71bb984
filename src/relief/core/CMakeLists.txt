add_library(relief_core
  atomic_file.cpp
  parameter.cpp
  input_file.cpp
  mesh.cpp
  large_allocator.cpp
  log.cpp)
add_library(relief::core ALIAS relief_core)
target_include_directories(relief_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(relief_core PUBLIC glm::glm Threads::Threads PRIVATE relief_warnings)
