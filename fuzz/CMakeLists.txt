# Fuzz targets for what reads untrusted input (README, "Fuzzing"): each defines
# LLVMFuzzerTestOneInput. In the ordinary build they are linked with replay_main.cpp and CTest
# replays their seed corpus (fuzz/corpus/<target>/: real screenshots, the grading tests' hostile
# files, assignment files, values) in seconds: fuzz.replay.*. With -DLAB_FUZZ_ENGINE=ON (clang:
# bench/fuzz.sh configures build-fuzz/ so) they are libFuzzer programs that search for new inputs.
option(LAB_FUZZ_ENGINE "Link the fuzz targets with libFuzzer (clang's -fsanitize=fuzzer)" OFF)

set(_fuzz_targets fuzz_image fuzz_compare fuzz_assignment fuzz_set fuzz_metadata)
set(LAB_FUZZ_CORPUS "${CMAKE_BINARY_DIR}/fuzz-corpus")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME fuzz.make_corpus COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py"
         "${CMAKE_BINARY_DIR}/bin" "${LAB_FUZZ_CORPUS}")
set_tests_properties(fuzz.make_corpus PROPERTIES LABELS "fuzz" FIXTURES_SETUP fuzz_corpus)
foreach(t IN LISTS _fuzz_targets)
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE "${CMAKE_SOURCE_DIR}")
  target_compile_options(${t} PRIVATE -Wall -Wextra)
  if(LAB_FUZZ_ENGINE)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${t} PRIVATE replay_main.cpp)
  endif()
  add_test(NAME fuzz.replay.${t} COMMAND ${t} -runs=0 "${LAB_FUZZ_CORPUS}/${t}")
  set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS "fuzz" TIMEOUT 120 FIXTURES_REQUIRED fuzz_corpus)
endforeach()
target_link_libraries(fuzz_image PRIVATE lab::compare)
target_link_libraries(fuzz_compare PRIVATE lab::compare)
target_link_libraries(fuzz_assignment PRIVATE lab_grade)
target_link_libraries(fuzz_metadata PRIVATE lab_grade)
# The parameter parser without the GL framework around it (as unit_tests does).
target_sources(fuzz_set PRIVATE "${CMAKE_SOURCE_DIR}/common/app/params.cpp")
target_link_libraries(fuzz_set PRIVATE lab::math lab::i18n)  # params.cpp words its errors through tr()
