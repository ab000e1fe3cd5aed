add_executable(labgrade labgrade.cpp grade_batch.cpp)
target_link_libraries(labgrade PRIVATE lab::compare CLI11::CLI11)
target_compile_options(labgrade PRIVATE -Wall -Wextra)
