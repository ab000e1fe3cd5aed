# The grader's logic as a library: labgrade's command line over it, and the fuzz targets.
add_library(lab_grade STATIC grade_common.cpp report.cpp grade_batch.cpp batch_report.cpp grade_assignment.cpp class_references.cpp class_report.cpp assignment.cpp
            run_program.cpp jail.cpp roster.cpp)
target_compile_definitions(lab_grade PRIVATE LAB_VERSION="${PROJECT_VERSION}" LAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
find_package(ZLIB REQUIRED)  # the CRC of the picture labglut reports
target_link_libraries(lab_grade PUBLIC lab::compare lab::i18n PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::NETTLE)
target_compile_options(lab_grade PRIVATE -Wall -Wextra)
add_executable(labgrade labgrade.cpp)
target_compile_definitions(labgrade PRIVATE LAB_VERSION="${PROJECT_VERSION}" LAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(labgrade PRIVATE lab_grade CLI11::CLI11)
add_dependencies(labgrade labglut lab-jail)  # `labgrade run` links students' programs with labglut
# The sandbox's first step (limits, root dropped to nobody, then bwrap): beside labgrade in bin/.
add_executable(lab-jail lab_jail.c)
set_target_properties(lab-jail PROPERTIES C_STANDARD 99)
target_compile_options(lab-jail PRIVATE -Wall -Wextra -Werror -fno-sanitize=all)
target_link_options(lab-jail PRIVATE -fno-sanitize=all)
target_compile_options(labgrade PRIVATE -Wall -Wextra)

# Installed as in the build tree: labgrade finds lab-jail beside it and labglut in ../lib.
install(TARGETS labgrade lab-jail RUNTIME DESTINATION bin)
install(TARGETS labglut ARCHIVE DESTINATION lib)
