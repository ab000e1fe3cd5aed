# The test suite beyond the per-scene image tests (those are registered by add_lab()).
# Labels: unit, cli, exercises, grading, browser, and the chapter name.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(GoogleTest)

add_executable(unit_tests unit/test_i18n.cpp unit/test_geometry.cpp unit/test_raster.cpp unit/test_assembly.cpp
               unit/test_compare.cpp unit/test_params.cpp unit/test_lighting.cpp unit/test_texture.cpp
               unit/test_projective.cpp unit/test_viewing.cpp unit/test_blend.cpp
               unit/test_conic.cpp unit/test_bezier.cpp unit/test_image_files.cpp unit/test_evaluate.cpp)
target_sources(unit_tests PRIVATE "${CMAKE_SOURCE_DIR}/common/app/params.cpp")
target_link_libraries(unit_tests PRIVATE lab::math lab::model lab::compare lab::i18n PNG::PNG GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE LAB_REFERENCE_DIR="${LAB_REFERENCE_ROOT}")
gtest_discover_tests(unit_tests PROPERTIES LABELS "unit")
# labgrade's text handling (roster, names, one clean line, safe names, key names): over lab_grade.
add_executable(grade_unit_tests unit/test_grade_text.cpp)
target_link_libraries(grade_unit_tests PRIVATE lab_grade GTest::gtest_main)
target_include_directories(grade_unit_tests PRIVATE "${CMAKE_SOURCE_DIR}")
gtest_discover_tests(grade_unit_tests PROPERTIES LABELS "unit")

# The framework's GL-free helpers (common/app).
add_executable(app_unit_tests unit/test_app.cpp unit/test_labels.cpp)
target_link_libraries(app_unit_tests PRIVATE lab::common GTest::gtest_main)
gtest_discover_tests(app_unit_tests PROPERTIES LABELS "unit")

# The model drawn modern and by its legacy twin beyond what the chapters use yet.
add_executable(model_twin_tests model/test_model_twin.cpp)
target_link_libraries(model_twin_tests PRIVATE lab::common GTest::gtest_main)
gtest_discover_tests(model_twin_tests PROPERTIES LABELS "model")

set(T "${CMAKE_CURRENT_SOURCE_DIR}")
set(W "${CMAKE_BINARY_DIR}/test-output/cli")

# Each chapter's exercises and examples against the values worked by hand (ctest/test_exercises_<chapter>.py).
foreach(ch IN LISTS LAB_CHAPTERS)
  add_test(NAME exercises.${ch} COMMAND Python3::Interpreter "${T}/test_exercises_${ch}.py" $<TARGET_FILE:${ch}>)
  set_tests_properties(exercises.${ch} PROPERTIES LABELS "exercises;${ch}")
endforeach()

# The students' language (issue 32): the catalogue complete and current, and every chapter's
# --list-scenes and --help in Romanian with --lang ro or a Romanian locale.
add_test(NAME i18n.catalogue COMMAND Python3::Interpreter "${T}/i18n_catalogue.py" "${CMAKE_SOURCE_DIR}")
# The course's terms (po/terms.tsv, issue 49): no forbidden word in ro.po, every English term in the notes' word.
add_test(NAME i18n.terms COMMAND Python3::Interpreter "${T}/i18n_terms.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(i18n.terms PROPERTIES LABELS "i18n;unit")
set(_chapter_exes "")
foreach(ch IN LISTS LAB_CHAPTERS)
  list(APPEND _chapter_exes $<TARGET_FILE:${ch}>)
endforeach()
add_test(NAME i18n.chapters COMMAND Python3::Interpreter "${T}/cli/lang.py" ${_chapter_exes})
# Every scene rendered in Romanian (and in English): no label cut off at the edge, none over another.
add_test(NAME i18n.labels_fit COMMAND Python3::Interpreter "${T}/i18n_labels.py" "${W}/labels-fit" ${_chapter_exes})
add_test(NAME i18n.glossary COMMAND Python3::Interpreter "${T}/i18n_glossary.py" "${CMAKE_SOURCE_DIR}" ${_chapter_exes})
# The printed code (--print-gl, the panel's code view, --export-glut) with Romanian comments and the
# same statements as in English; gcc reads every Romanian export.
add_test(NAME i18n.code COMMAND Python3::Interpreter "${T}/i18n_code.py" "${W}/i18n-code" ${_chapter_exes})
# The answer's line in Romanian: every key and value of the answers translated; --json's answers unchanged.
add_test(NAME i18n.answers COMMAND Python3::Interpreter "${T}/i18n_answers.py" "${CMAKE_SOURCE_DIR}" ${_chapter_exes})
set_tests_properties(i18n.catalogue i18n.chapters i18n.labels_fit i18n.glossary i18n.code i18n.answers PROPERTIES LABELS "cli;i18n")

# Bad input: one line naming the value and what is allowed, exit 2 (3 for runtime failures),
# and no file written.
function(lab_bad_input name code)
  add_test(NAME cli.${name} COMMAND "${T}/expect.sh" ${code} "${W}/${name}" -- ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli")
endfunction()
set(P $<TARGET_FILE:primitives>)
# The cases that need nothing made first: ctest/cli/bad_input.cases, one line each.
file(STRINGS "${T}/cli/bad_input.cases" _cases ENCODING UTF-8)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${T}/cli/bad_input.cases")
foreach(_case IN LISTS _cases)
  if(_case MATCHES "^#" OR _case STREQUAL "")
    continue()
  endif()
  if(NOT _case MATCHES "^([a-z0-9_]+) \\| ([0-9]) \\| (.+) \\| ([a-z]+) (.*)$")
    message(FATAL_ERROR "ctest/cli/bad_input.cases: cannot read the line '${_case}' (NAME | EXIT | MESSAGE | PROGRAM ARGS...)")
  endif()
  set(_name "${CMAKE_MATCH_1}")
  set(_exit "${CMAKE_MATCH_2}")
  set(_message "${CMAKE_MATCH_3}")
  set(_program "${CMAKE_MATCH_4}")
  string(REPLACE "@REF@" "${LAB_REFERENCE_ROOT}" _args "${CMAKE_MATCH_5}")
  separate_arguments(_args UNIX_COMMAND "${_args}")
  add_test(NAME cli.${_name} COMMAND "${T}/expect.sh" ${_exit} "${W}/${_name}" "${_message}" -- $<TARGET_FILE:${_program}> ${_args})
  set_tests_properties(cli.${_name} PROPERTIES LABELS "cli")
endforeach()
# An option given an empty value is refused (exit 2, one line, no file), not taken as "not given".
foreach(opt scene size time frames screenshot exercise example backend export-glut)
  set(_shot --screenshot out.png)
  if(opt STREQUAL "screenshot")
    set(_shot "")
  endif()
  add_test(NAME cli.empty_${opt} COMMAND "${T}/expect.sh" 2 "${W}/empty_${opt}" -- ${P} --headless --${opt} "" ${_shot})
  set_tests_properties(cli.empty_${opt} PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "empty value for --${opt}")
endforeach()
# Bad command lines found by generated arguments (issue 16): each one line, exit 2, no file.
string(REPEAT "a" 300 _long)
lab_bad_input(screenshot_long_name 2 ${P} --headless --screenshot ${_long}.png)
set_tests_properties(cli.screenshot_long_name PROPERTIES PASS_REGULAR_EXPRESSION "cannot write --screenshot '")
lab_bad_input(window_too_small 2 ${P} --window-size 640x480 --frames 1)
set_tests_properties(cli.window_too_small PROPERTIES PASS_REGULAR_EXPRESSION "invalid --window-size '640x480' [(]at least 800x560")
lab_bad_input(window_size_headless 2 ${P} --headless --window-size 900x600 --screenshot out.png)
set_tests_properties(cli.window_size_headless PROPERTIES PASS_REGULAR_EXPRESSION "--window-size sizes the window; with --headless, --size")
lab_bad_input(size_newline 2 ${P} --headless --size "64x64\n" --screenshot out.png)
# (escaped as \n: the dot stands for the backslash; a raw newline would make two lines)
set_tests_properties(cli.size_newline PROPERTIES PASS_REGULAR_EXPRESSION "invalid size '64x64.n' ")
# The twin draws in EGL's compatibility context in every build: OSMesa's core context cannot carry
# --legacy.
if(LAB_HAVE_OSMESA)
  lab_bad_input(legacy_backend_osmesa 2 ${P} --legacy --backend osmesa --screenshot out.png)
  # The OSMesa build where OSMesa cannot be loaded (Mesa 25.1+): auto falls back to EGL.
  add_test(NAME cli.osmesa_unloadable COMMAND "${T}/cli/osmesa_unloadable.sh" ${P} $<TARGET_FILE:labgrade>
           "${LAB_REFERENCE_ROOT}/primitives/intro.png" "${W}/osmesa-unloadable")
  set_tests_properties(cli.osmesa_unloadable PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "ok: auto fell back to EGL")
else()
  lab_bad_input(backend_osmesa_absent 2 ${P} --headless --backend osmesa --screenshot out.png)
endif()
# Messages quote values as typed.
# Texture files: missing, not an image, beyond GL_MAX_TEXTURE_SIZE (exit 2, one line, no PNG).
file(WRITE "${W}/not-an-image.png" "hello\n")
lab_bad_input(texture_not_an_image 2 $<TARGET_FILE:textures> --headless --scene texture2d --set image=${W}/not-an-image.png --screenshot out.png)
# A PNG cut in half: libpng's own complaint becomes part of our one line, never a line of its own.
add_test(NAME cli.make_truncated_png COMMAND Python3::Interpreter -c
         "import sys; d = open(sys.argv[1], 'rb').read(); open(sys.argv[2], 'wb').write(d[:len(d) // 2])"
         "${LAB_REFERENCE_ROOT}/primitives/intro.png" "${W}/truncated.png")
set_tests_properties(cli.make_truncated_png PROPERTIES LABELS "cli" FIXTURES_SETUP truncated_png)
lab_bad_input(texture_truncated 2 $<TARGET_FILE:textures> --headless --scene texture2d --set image=${W}/truncated.png --screenshot out.png)
lab_bad_input(labgrade_truncated 3 $<TARGET_FILE:labgrade> compare "${LAB_REFERENCE_ROOT}/primitives/intro.png" "${W}/truncated.png")
set_tests_properties(cli.texture_truncated cli.labgrade_truncated PROPERTIES FIXTURES_REQUIRED truncated_png
                     PASS_REGULAR_EXPRESSION "truncated or corrupt image data")
find_program(LAB_OIIOTOOL oiiotool)
if(LAB_OIIOTOOL)
  add_test(NAME cli.make_oversized_texture COMMAND "${LAB_OIIOTOOL}" --create 5000x4 3 -o "${W}/oversized.png")
  set_tests_properties(cli.make_oversized_texture PROPERTIES LABELS "cli" FIXTURES_SETUP oversized_texture)
  lab_bad_input(texture_too_large 2 $<TARGET_FILE:textures> --headless --scene texture2d --set image=${W}/oversized.png --screenshot out.png)
  set_tests_properties(cli.texture_too_large PROPERTIES FIXTURES_REQUIRED oversized_texture)
endif()
# A shader that does not compile: exit 3, naming the file and line.
file(MAKE_DIRECTORY "${W}/broken-shaders/common")
file(WRITE "${W}/broken-shaders/common/ff.vert" "#version 330 core\nvoid main() { gl_Position = vec4(undefined_thing); }\n")
file(COPY "${CMAKE_SOURCE_DIR}/shaders/common/ff.frag" "${CMAKE_SOURCE_DIR}/shaders/common/ff_lighting.glsl"
     DESTINATION "${W}/broken-shaders/common")
lab_bad_input(shader_compile_error 3 ${CMAKE_COMMAND} -E env LAB_SHADER_DIR=${W}/broken-shaders ${P} --headless --screenshot out.png)
set_tests_properties(cli.shader_compile_error PROPERTIES PASS_REGULAR_EXPRESSION "ff.vert:2:")

# The issue's own form: one scene, a real window under Xvfb, 30 frames, one PNG, equal to headless.
add_test(NAME window.single_scene COMMAND "${T}/cli/window_matches_headless.sh" $<TARGET_FILE:lighting> $<TARGET_FILE:labgrade>
         "${W}/single" -- --scene spot --frames 30)
set_tests_properties(window.single_scene PROPERTIES LABELS "image;lighting" SKIP_RETURN_CODE 77)
# Every chapter's window as a student meets it: F12's file name, its message and the scene's keys
# at the top of the panel without scrolling, colours as 0..1; the captures are kept in
# test-output/cli/panel/ (issue 30).
add_test(NAME window.panel_shots COMMAND Python3::Interpreter "${T}/window/panel_shots.py" "${CMAKE_SOURCE_DIR}" "${W}/panel"
         $<TARGET_FILE:primitives> $<TARGET_FILE:transforms> $<TARGET_FILE:viewing> $<TARGET_FILE:lighting>
         $<TARGET_FILE:blending> $<TARGET_FILE:fog> $<TARGET_FILE:textures> $<TARGET_FILE:quadrics> $<TARGET_FILE:bezier>)
set_tests_properties(window.panel_shots PROPERTIES LABELS "image;cli" SKIP_RETURN_CODE 77 TIMEOUT 600)
# Every chapter's window through the keys a student presses (issue 46): Right through every scene,
# L, Right, Left, L, L, Tab, R, F12, a resize, Esc; and from --legacy.
add_test(NAME window.key_sequence COMMAND Python3::Interpreter "${T}/window/key_sequence.py" "${CMAKE_SOURCE_DIR}" "${W}/keys"
         $<TARGET_FILE:primitives> $<TARGET_FILE:transforms> $<TARGET_FILE:viewing> $<TARGET_FILE:lighting>
         $<TARGET_FILE:blending> $<TARGET_FILE:fog> $<TARGET_FILE:textures> $<TARGET_FILE:quadrics> $<TARGET_FILE:bezier>)
set_tests_properties(window.key_sequence PROPERTIES LABELS "image;cli" SKIP_RETURN_CODE 77 TIMEOUT 600)
# The legacy twin shown in a window: its EGL compatibility context and the window's GLX
# context take turns on one thread, each released before the other is made current (it crashed in
# the window's swap when they did not). The window shows the same pixels as the offscreen twin.
foreach(pair "lighting;spot" "textures;sphere")
  list(GET pair 0 ch)
  list(GET pair 1 sc)
  add_test(NAME window.legacy_twin.${ch} COMMAND "${T}/cli/window_matches_headless.sh" $<TARGET_FILE:${ch}> $<TARGET_FILE:labgrade>
           "${W}/legacy-${ch}" -- --legacy --scene ${sc} --frames 3)
  set_tests_properties(window.legacy_twin.${ch} PROPERTIES LABELS "image;${ch}" SKIP_RETURN_CODE 77)
endforeach()

# A parameter that does nothing with the other values says so (the panel hides it): the bilinear
# net's m, fog's density in GL_LINEAR, a directional light's attenuation; and not otherwise.
add_test(NAME cli.list_params_no_effect.bezier COMMAND $<TARGET_FILE:bezier> --scene surface --set net=bilinear --list-params)
set_tests_properties(cli.list_params_no_effect.bezier PROPERTIES LABELS "cli;bezier" PASS_REGULAR_EXPRESSION
  "\n  m +3 +1..5 +the degree in u [^\n]*\\[no effect with these values: hidden in the panel\\]\n")
add_test(NAME cli.list_params_in_effect.bezier COMMAND $<TARGET_FILE:bezier> --scene surface --set net=dome --list-params)
set_tests_properties(cli.list_params_in_effect.bezier PROPERTIES LABELS "cli;bezier" FAIL_REGULAR_EXPRESSION "no effect")
add_test(NAME cli.list_params_no_effect.fog COMMAND $<TARGET_FILE:fog> --scene lit_textured --set mode=GL_LINEAR --list-params)
set_tests_properties(cli.list_params_no_effect.fog PROPERTIES LABELS "cli;fog" PASS_REGULAR_EXPRESSION "density [^\n]*no effect")
add_test(NAME cli.list_params_no_effect.lighting COMMAND $<TARGET_FILE:lighting> --scene defaults --list-params)
set_tests_properties(cli.list_params_no_effect.lighting PROPERTIES LABELS "cli;lighting" PASS_REGULAR_EXPRESSION
  "light0.spot_exponent [^\n]*no effect[^\n]*\n[^\n]*light0.spot_cutoff [^\n]*[(]degrees[)]\n  light0.constant [^\n]*no effect")
add_test(NAME cli.list_params_in_effect.lighting COMMAND $<TARGET_FILE:lighting> --scene defaults --set light0.w=1 --list-params)
set_tests_properties(cli.list_params_in_effect.lighting PROPERTIES LABELS "cli;lighting" FAIL_REGULAR_EXPRESSION "constant [^\n]*no effect")

# --list-exercises in the notes' order: Example 2.1, then 2.4.1, 2.4.2, 2.4.3, ... 2.4.16.
add_test(NAME cli.list_exercises_in_notes_order COMMAND ${P} --list-exercises)
set_tests_properties(cli.list_exercises_in_notes_order PROPERTIES LABELS "cli;primitives" PASS_REGULAR_EXPRESSION
  "^--example 1\\.1 .*\n--example 2\\.1 .*\n--example 2\\.2 .*\n--exercise 2\\.4\\.1 .*\n--exercise 2\\.4\\.2 .*\n--exercise 2\\.4\\.3 .*\n--exercise 2\\.4\\.4 .*--exercise 2\\.4\\.15 .*\n--exercise 2\\.4\\.16 [^\n]*\n$")
# --exercise all --json: one array with every exercise --list-exercises names, in its order.
add_test(NAME cli.exercise_all COMMAND Python3::Interpreter "${T}/cli/exercise_all.py" ${P})
set_tests_properties(cli.exercise_all PROPERTIES LABELS "cli;exercises" PASS_REGULAR_EXPRESSION "same-ids")
# The help text lists the shared keys; --list-scenes prints one line per scene.
add_test(NAME cli.help COMMAND ${P} --help)
set_tests_properties(cli.help PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "F12 +save a screenshot")
add_test(NAME cli.list_params COMMAND ${P} --scene stipple --list-params)
set_tests_properties(cli.list_params PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "pattern +0x00FF +0x0000..0xFFFF")

# ---- Grading: the comparator over every reference, and labgrade batch over a generated class.
add_executable(comparator_validation grading/validate_comparator.cpp)
target_link_libraries(comparator_validation PRIVATE lab::compare)
set(_fixtures "")
foreach(ch IN LISTS LAB_CHAPTERS)
  list(APPEND _fixtures ${ch}_softpipe ${ch}_egl)
endforeach()
add_test(NAME grading.comparator_validation
         COMMAND comparator_validation "${LAB_REFERENCE_ROOT}" "${CMAKE_BINARY_DIR}/test-output")
set_tests_properties(grading.comparator_validation PROPERTIES LABELS "grading" FIXTURES_REQUIRED "${_fixtures}")

set(G "${CMAKE_BINARY_DIR}/test-output/grading")
add_test(NAME grading.batch COMMAND Python3::Interpreter "${T}/grading/test_batch.py" $<TARGET_FILE:labgrade>
         $<TARGET_FILE:primitives> "${LAB_REFERENCE_ROOT}" "${G}/batch")
set_tests_properties(grading.batch PROPERTIES LABELS "grading" FIXTURES_SETUP grading_report)
add_test(NAME grading.hostile COMMAND Python3::Interpreter "${T}/grading/test_hostile.py" $<TARGET_FILE:labgrade>
         $<TARGET_FILE:primitives> "${LAB_REFERENCE_ROOT}" "${G}/hostile")
set_tests_properties(grading.hostile PROPERTIES LABELS "grading")
# labgrade run: students' programs compiled and run in the sandbox (the course's 1.1 program as
# printed and corrected, frames and keys, bad options, hostile programs).
add_test(NAME grading.run COMMAND Python3::Interpreter "${T}/run/test_run.py" $<TARGET_FILE:labgrade>
         $<TARGET_FILE:primitives> "${CMAKE_SOURCE_DIR}" "${G}/run")
set_tests_properties(grading.run PROPERTIES LABELS "grading;run")
# freeglut's solids (torus, polyhedra, cube, sphere, cone, cylinder, teapot; solid and wire) drawn by
# labgrade run as real freeglut draws them in a window under Xvfb.
add_test(NAME grading.run_freeglut_shapes COMMAND "${T}/run/freeglut_shapes.sh" $<TARGET_FILE:labgrade> "${G}/run-shapes" "${CMAKE_SOURCE_DIR}")
set_tests_properties(grading.run_freeglut_shapes PROPERTIES LABELS "grading;run" SKIP_RETURN_CODE 77
                     PASS_REGULAR_EXPRESSION "ok: shapes-solid.*ok: shapes-wire.*ok: teapot-solid.*ok: teapot-wire.*ok: fonts.*ok: strokes.*ok: the swapped torus.*ok: no display callback.*ok: the wrong font.*ok: the wrong stroke font")
# Every reference's labels readable: no two overlap, none cut by the picture's edge (issue 31).
add_test(NAME references.labels COMMAND Python3::Interpreter "${T}/grading/reference_labels.py" "${LAB_REFERENCE_ROOT}")
set_tests_properties(references.labels PROPERTIES LABELS "grading;image")
# labglut's bitmap fonts against freeglut's own tables, glyph by glyph (ctest/run/freeglut_fonts.c).
add_executable(freeglut_fonts run/freeglut_fonts.c)
target_include_directories(freeglut_fonts PRIVATE "${CMAKE_BINARY_DIR}/common/glut")
target_link_libraries(freeglut_fonts PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(freeglut_fonts labglut)  # its labglut_fonts.h
add_test(NAME grading.run_freeglut_fonts COMMAND freeglut_fonts)
set_tests_properties(grading.run_freeglut_fonts PROPERTIES LABELS "grading;run" SKIP_RETURN_CODE 77)
# A class of program submissions through labgrade batch: right, wrong colour, wrong primitive,
# not compiling, crashing, looping, beside a screenshot.
add_test(NAME grading.run_batch COMMAND Python3::Interpreter "${T}/run/test_run_batch.py" $<TARGET_FILE:labgrade>
         $<TARGET_FILE:primitives> "${LAB_REFERENCE_ROOT}" "${G}/run_batch")
set_tests_properties(grading.run_batch PROPERTIES LABELS "grading;run")
add_test(NAME grading.assignment COMMAND Python3::Interpreter "${T}/grading/test_assignment.py" $<TARGET_FILE:labgrade>
         "${CMAKE_BINARY_DIR}/bin" "${G}/assignment")
set_tests_properties(grading.assignment PROPERTIES LABELS "grading")
add_test(NAME grading.lang COMMAND Python3::Interpreter "${T}/grading/test_lang.py" $<TARGET_FILE:labgrade>
         "${CMAKE_BINARY_DIR}/bin" "${G}/lang")
set_tests_properties(grading.lang PROPERTIES LABELS "grading;i18n")
add_test(NAME grading.assignment_batch COMMAND Python3::Interpreter "${T}/grading/test_assignment_batch.py" $<TARGET_FILE:labgrade>
         "${CMAKE_BINARY_DIR}/bin" "${LAB_REFERENCE_ROOT}" "${G}/assignment-batch")
set_tests_properties(grading.assignment_batch PROPERTIES LABELS "grading")
add_test(NAME grading.reference_failure COMMAND Python3::Interpreter "${T}/grading/test_reference_failure.py" $<TARGET_FILE:labgrade>
         "${CMAKE_BINARY_DIR}/bin" "${G}/reference-failure")
set_tests_properties(grading.reference_failure PROPERTIES LABELS "grading")
add_test(NAME grading.gradescope_bundle COMMAND Python3::Interpreter "${T}/grading/test_gradescope.py" $<TARGET_FILE:labgrade>
         "${CMAKE_BINARY_DIR}/bin" "${G}/gradescope-bundle")
set_tests_properties(grading.gradescope_bundle PROPERTIES LABELS "grading")
# A class with a roster (issue 28): absent students, names as students write them, Windows-cased
# files, strangers, two folders for one student, task sheets run line by line, the report's pictures.
add_test(NAME grading.roster COMMAND Python3::Interpreter "${T}/grading/test_roster.py" $<TARGET_FILE:labgrade>
         "${CMAKE_BINARY_DIR}/bin" "${CMAKE_SOURCE_DIR}" "${G}/roster")
set_tests_properties(grading.roster PROPERTIES LABELS "grading")
# grading.trust.*: labgrade against submissions written to break it (issue 26), each hostile file
# in ctest/trust/ with a comment naming what it attacks.
foreach(_case long_lines long_names forged_picture exported embedded_data labglut_lines env_override memory
        processes hardening sigpipe control_chars bundle_out bundle_email assignment_files any_folder class
        folder_links descriptors look_alike name_collision xml_chars csv_semicolon png_bomb source_link many_programs
        nonce_cmdline same_source cache_trust low_items)
  add_test(NAME grading.trust.${_case} COMMAND Python3::Interpreter "${T}/trust/test_trust.py" ${_case}
           $<TARGET_FILE:labgrade> "${CMAKE_BINARY_DIR}/bin" "${CMAKE_SOURCE_DIR}" "${G}/trust/${_case}")
  set_tests_properties(grading.trust.${_case} PROPERTIES LABELS "grading;trust")
endforeach()
add_test(NAME browser.report COMMAND "${T}/grading/test_report_browser.sh" "${G}/batch/out/report.html" "${G}/report.png")
set_tests_properties(browser.report PROPERTIES LABELS "browser;grading" FIXTURES_REQUIRED grading_report SKIP_RETURN_CODE 77)

# The gallery of every scene, built by scripts/gallery.sh and opened in headless Chromium.
# The pictures are the chapters' own headless renders (their render fixtures), not made again.
if(LAB_HAVE_OSMESA)
  set(_headless osmesa)
else()
  set(_headless egl)
endif()
set(_renders "")
foreach(ch IN LISTS LAB_CHAPTERS)
  list(APPEND _renders ${ch}_${_headless})
endforeach()
add_test(NAME browser.gallery COMMAND "${T}/gallery_test.sh" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}" "${CMAKE_BINARY_DIR}/test-output/gallery"
         "${CMAKE_BINARY_DIR}/test-output/{chapter}/${_headless}")
set_tests_properties(browser.gallery PROPERTIES LABELS "browser" SKIP_RETURN_CODE 77 TIMEOUT 600 FIXTURES_REQUIRED "${_renders}")

add_test(NAME cli.readme_gallery COMMAND Python3::Interpreter "${T}/readme_gallery.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(cli.readme_gallery PROPERTIES LABELS "cli")

# GL-level mistakes made through scene parameters must fail against the reference. Each chapter
# renders all its mistakes in one process (--render-list, a fixture); each mistake is its own test.
set(_mistake_chapters "")
function(lab_mistake chapter scene)
  string(REPLACE ";" "_" _n "${ARGN}")
  string(REPLACE "=" "-" _n "${_n}")
  set(_png "${G}/mistakes/${chapter}/${scene}.${_n}.png")
  set(_line "--scene ${scene}")
  foreach(kv IN LISTS ARGN)
    string(APPEND _line " --set ${kv}")
  endforeach()
  set_property(GLOBAL APPEND PROPERTY lab_mistakes_${chapter} "${_line} --screenshot ${_png}")
  list(APPEND _mistake_chapters ${chapter})
  list(REMOVE_DUPLICATES _mistake_chapters)
  set(_mistake_chapters "${_mistake_chapters}" PARENT_SCOPE)
  add_test(NAME grading.mistake.${chapter}.${scene}.${_n}
           COMMAND "${T}/grading/mistake.sh" $<TARGET_FILE:labgrade> "${LAB_REFERENCE_ROOT}/${chapter}/${scene}.png"
                   "${_png}" "${scene} with ${ARGN}")
  set_tests_properties(grading.mistake.${chapter}.${scene}.${_n} PROPERTIES LABELS "grading;${chapter}"
                       FIXTURES_REQUIRED mistakes_${chapter})
endfunction()
lab_mistake(primitives faces front_face=GL_CW)        # front and back swapped
lab_mistake(primitives faces cull=true)               # back faces culled
lab_mistake(primitives faces back_mode=GL_FILL)       # wrong polygon mode
lab_mistake(primitives shading shade=GL_SMOOTH)       # wrong shade model
lab_mistake(primitives polygons mode=GL_LINE)
lab_mistake(primitives orientation reversed=true)     # vertex order reversed
lab_mistake(primitives nonconvex pieces=false)       # a non-convex polygon drawn as one GL_POLYGON
lab_mistake(primitives vertex_forms w=1)              # (2x, 2y, 0, 1): w left at 1 when x and y were doubled
lab_mistake(primitives stipple factor=3)              # wrong repeat factor (one row)
lab_mistake(primitives stipple pattern=0xFF00)        # pattern bit order reversed
lab_mistake(primitives lines width=2)                 # line width
lab_mistake(primitives lines vertices=4)              # a vertex missing
lab_mistake(primitives points point_size=7)           # point size
lab_mistake(primitives intro point_size=2)            # the first program's points too big
lab_mistake(primitives raster x1=21)                  # an endpoint moved by one pixel
lab_mistake(primitives polygon_stipple pattern=halftone)
lab_mistake(primitives polygon_stipple enabled=false)
lab_mistake(lighting defaults per_fragment=true)        # Phong where Gouraud is expected (smooth diffuse: subtle)
lab_mistake(lighting defaults slices=12)                # a coarser sphere
lab_mistake(lighting positional positional=false)       # w = 0 instead of 1
lab_mistake(lighting separate_specular right=GL_SINGLE_COLOR) # the specular term multiplied by the texel
lab_mistake(lighting positional light=0,0.6,2.0)         # the light moved
lab_mistake(lighting attenuation linear=0.3)            # attenuation a1 off by 20%
lab_mistake(lighting attenuation quadratic=0)
lab_mistake(lighting spot cutoff=38)                    # a cone 3 degrees wider
lab_mistake(lighting spot exponent=4)
lab_mistake(lighting materials diffuse=0.7,0.15,0.25)    # a wrong material colour
lab_mistake(lighting local_viewer local_viewer=false)
lab_mistake(lighting two_sided two_side=false)
lab_mistake(lighting emission emission=1,0.8,0.5)
lab_mistake(lighting coloured_lights count=2)           # a light missing
lab_mistake(lighting gouraud_phong shininess=40)
lab_mistake(lighting shadows light=-2.5,5.5,2)          # the shadow's light moved
lab_mistake(textures texture1d filter=GL_LINEAR)        # a wrong texture filter
lab_mistake(textures wrap filter=GL_NEAREST)
lab_mistake(textures subimage xoffset=6)                # the sub-image two texels off
lab_mistake(textures subimage yoffset=8)                # measured from the top instead of the bottom
lab_mistake(textures sphere angle=40)                   # the sphere turned 10 degrees
lab_mistake(textures affine point=10.5,11,0)
lab_mistake(textures texture1d texels=16)
lab_mistake(transforms composition swap=true)           # the composition order swapped (3.4.4)
lab_mistake(transforms matrices axis=1,0,0)             # a rotation about the wrong axis
lab_mistake(transforms matrices transform=rotate_y)     # Ox2 where the axis (1, 1, 0) was asked
lab_mistake(transforms projective transpose=true)       # A's rows passed as glMultMatrixf's columns
lab_mistake(transforms hierarchy forget_pop=true)       # a glPushMatrix without its glPopMatrix
lab_mistake(transforms hierarchy elbow=-50)             # a joint 10 degrees off
lab_mistake(transforms homogeneous angle=80)            # the rails' direction 5 degrees off
lab_mistake(transforms quaternions angle=110)           # the quaternion's angle 10 degrees off
lab_mistake(viewing look_at up=1,1,0)                   # the up vector wrong
lab_mistake(viewing ortho near=12.5 far=8.3)            # near and far swapped
lab_mistake(viewing ortho call=glFrustum)               # a perspective where glOrtho was asked
lab_mistake(viewing perspective left=0.6 right=-1.2)    # glFrustum's left and right swapped
lab_mistake(viewing perspective mode=glOrtho)           # glOrtho for the perspective
lab_mistake(viewing oblique factor=1)                   # a cabinet drawn with the cavalier factor 1
lab_mistake(viewing depth near_left=1)                  # the wrong near plane
lab_mistake(blending exercise swap=true alpha=0.4)      # one factor swapped (at alpha 0.5 it would not show)
lab_mistake(blending equations equation=GL_FUNC_SUBTRACT)  # SUBTRACT for REVERSE_SUBTRACT
lab_mistake(blending depth_test func=GL_LESS)           # the depth func off by one (LESS for LEQUAL)
lab_mistake(blending transparency mask=true)            # the depth mask left on for translucent objects
lab_mistake(blending factors equation=GL_FUNC_REVERSE_SUBTRACT)
lab_mistake(fog lit_textured mode=GL_EXP)                # another fog mode
lab_mistake(fog modes density=0.144)                     # density off by 20%
lab_mistake(fog modes start=20 end=2)                    # start and end swapped
lab_mistake(quadrics conics a22=9)                       # a conic coefficient changed (10 -> 9)
lab_mistake(quadrics canonical half=3)                   # each form drawn over the wrong window
lab_mistake(quadrics conics a13=1)                       # the sign of a linear term
lab_mistake(quadrics draw_styles style=GLU_LINE)         # GLU_LINE where GLU_SILHOUETTE was asked
lab_mistake(quadrics objects orientation=GLU_INSIDE)     # the normals inside instead of outside
lab_mistake(quadrics objects slices=16)                  # a coarser mesh
lab_mistake(quadrics quadric a33=1)                      # another quadric (an ellipsoid)
lab_mistake(bezier curve x1=2.8)                         # a control point moved
lab_mistake(bezier curve count=3)                        # the wrong degree (a quadratic)
lab_mistake(bezier surface m=2)                          # the surface's degree in u wrong
lab_mistake(bezier bernstein n=4)                        # the wrong degree
lab_mistake(bezier evaluators segments=6)                # a coarse glMapGrid1f
lab_mistake(bezier properties y1=5)                      # b_1 moved: every view's curve with it
foreach(ch IN LISTS _mistake_chapters)
  get_property(_lines GLOBAL PROPERTY lab_mistakes_${ch})
  string(REPLACE ";" "\n" _lines "${_lines}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/mistakes_${ch}.list" "# written by ctest/CMakeLists.txt: one render per mistake\n${_lines}\n")
  add_test(NAME grading.mistakes_render.${ch} COMMAND "${T}/render.sh" "${G}/mistakes/${ch}" $<TARGET_FILE:${ch}>
           --render-list "${CMAKE_CURRENT_BINARY_DIR}/mistakes_${ch}.list")
  set_tests_properties(grading.mistakes_render.${ch} PROPERTIES LABELS "grading;${ch}" FIXTURES_SETUP mistakes_${ch})
endforeach()

# GLU's own output, captured without a context (see ctest/glu/test_glu_quadrics.cpp).
add_executable(glu_quadric_tests glu/test_glu_quadrics.cpp)
target_include_directories(glu_quadric_tests PRIVATE "${CMAKE_SOURCE_DIR}")
target_link_libraries(glu_quadric_tests PRIVATE lab::math PkgConfig::GLU GTest::gtest_main)
set_target_properties(glu_quadric_tests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(glu_quadric_tests PROPERTIES LABELS "unit;glu")

# Every light, light-model and material property, set through the common parameters: the
# modern render must still agree with the fixed-function twin.
function(lab_twin chapter scene)
  string(REPLACE ";" "_" _n "${ARGN}")
  string(REGEX REPLACE "[=,]" "-" _n "${_n}")
  add_test(NAME ${chapter}.twin.${scene}.${_n}
           COMMAND "${T}/twin_agrees.sh" $<TARGET_FILE:labgrade> $<TARGET_FILE:${chapter}> "${G}/twins" ${scene} ${ARGN})
  set_tests_properties(${chapter}.twin.${scene}.${_n} PROPERTIES LABELS "image;${chapter}")
endfunction()
lab_twin(lighting defaults light0.ambient=0.3,0.1,0.1 light0.diffuse=0.2,0.9,0.4 light0.specular=1,0.5,0)
lab_twin(lighting defaults light0.position=2,3,4 light0.w=1 light0.linear=0.1 light0.quadratic=0.02)
lab_twin(lighting defaults light0.position=0,0,6 light0.w=1 light0.spot_direction=0.1,0,-1 light0.spot_cutoff=12 light0.spot_exponent=4)
lab_twin(lighting materials material.specular=1,1,1 material.shininess=12 model.separate_specular=true)
lab_twin(lighting defaults material.ambient=0.5,0.2,0.1 material.diffuse=0.1,0.3,0.9 material.emission=0.1,0.1,0 model.ambient=0.5,0.5,0.5)
lab_twin(lighting two_sided two_side=false model.local_viewer=true)
lab_twin(lighting coloured_lights count=8)

# The CPU probes, one shape for every chapter (ctest/probes/probes.hpp): ctest/probes/<chapter>.cpp
# is <chapter>_probes, whose suite <Chapter>Probes finds pixels predicted from the course's
# formulas in the chapter's committed references.
foreach(ch IN LISTS LAB_CHAPTERS)
  add_executable(${ch}_probes probes/${ch}.cpp)
  target_link_libraries(${ch}_probes PRIVATE ${ch}_scenes GTest::gtest_main)
  target_compile_definitions(${ch}_probes PRIVATE LAB_REFERENCE_DIR="${LAB_REFERENCE_ROOT}")
  gtest_discover_tests(${ch}_probes PROPERTIES LABELS "unit;probes;${ch}")
endforeach()

# ---- The fixed-function model: --print-gl, --export-glut, and the values in effect.
foreach(ch IN LISTS LAB_CHAPTERS)
  add_test(NAME model.print_gl.${ch} COMMAND $<TARGET_FILE:${ch}> --scene all --print-gl)
  set_tests_properties(model.print_gl.${ch} PROPERTIES LABELS "model;cli;${ch}" PASS_REGULAR_EXPRESSION "glClear \\(GL_COLOR_BUFFER_BIT")
endforeach()
# The spot scene's light as it is drawn: positional at (0, 3, 0) with a 35-degree cone, not GL's
# default light (0, 0, 1, 0) with cutoff 180 — in the printed code and in --list-params, where the
# cone is the scene's own `cutoff` and there is no second parameter (light0.spot_cutoff) for it.
add_test(NAME model.print_gl_in_effect COMMAND $<TARGET_FILE:lighting> --scene spot --print-gl)
set_tests_properties(model.print_gl_in_effect PROPERTIES LABELS "model;cli;lighting"
  PASS_REGULAR_EXPRESSION "light0_position\\[\\] = \\{0\\.0, 3\\.0, 0\\.0, 1\\.0\\}.*GL_SPOT_CUTOFF, 35\\.0")
add_test(NAME model.print_gl_set COMMAND $<TARGET_FILE:lighting> --scene spot --set cutoff=20 --print-gl)
set_tests_properties(model.print_gl_set PROPERTIES LABELS "model;cli;lighting" PASS_REGULAR_EXPRESSION "GL_SPOT_CUTOFF, 20\\.0")
add_test(NAME model.list_params_in_effect COMMAND $<TARGET_FILE:lighting> --scene spot --list-params)
set_tests_properties(model.list_params_in_effect PROPERTIES LABELS "model;cli;lighting"
  PASS_REGULAR_EXPRESSION "cutoff +35 .*light0.position +0,3,0 .*light0.w +1 " FAIL_REGULAR_EXPRESSION "light0\\.spot_cutoff")
add_test(NAME model.export_glut.lighting COMMAND "${T}/export_compiles.sh" $<TARGET_FILE:lighting> "${W}/export" spot)
add_test(NAME model.export_glut.textures COMMAND "${T}/export_compiles.sh" $<TARGET_FILE:textures> "${W}/export" sphere)
add_test(NAME model.export_glut.primitives COMMAND "${T}/export_compiles.sh" ${P} "${W}/export" intro)
add_test(NAME model.export_glut.transforms COMMAND "${T}/export_compiles.sh" $<TARGET_FILE:transforms> "${W}/export" hierarchy)
# glBlendFuncSeparate, glBlendEquation, glBlendColor: newer than 1.1, looked up with glutGetProcAddress.
add_test(NAME model.export_glut.blending COMMAND "${T}/export_compiles.sh" $<TARGET_FILE:blending> "${W}/export" equations)
set_tests_properties(model.export_glut.primitives model.export_glut.lighting model.export_glut.textures model.export_glut.transforms model.export_glut.blending PROPERTIES
  LABELS "model;cli" SKIP_RETURN_CODE 77)
# The export of 1.1's scene reads like the course's program: its points, strip and lines as printed.
add_test(NAME model.export_reads_like_1_1 COMMAND ${P} --scene intro --print-gl)
set_tests_properties(model.export_reads_like_1_1 PROPERTIES LABELS "model;cli;primitives" PASS_REGULAR_EXPRESSION
  "glClearColor \\(1\\.0, 1\\.0, 1\\.0, 0\\.0\\);.*gluOrtho2D \\(0\\.0, 1200\\.0, 0\\.0, 700\\.0\\);.*glColor3f \\(0\\.0, 0\\.0, 1\\.0\\);\nglBegin \\(GL_POINTS\\);\n    glVertex2i \\(20, 20\\);")
# Every scene with a twin, exported, graded as a student's program is (labgrade batch: labgrade
# run in the sandbox, then the comparator against the committed reference, its labels left out).
foreach(ch IN LISTS LAB_CHAPTERS)
  add_test(NAME model.export_matches.${ch} COMMAND Python3::Interpreter "${T}/export_matches.py" $<TARGET_FILE:${ch}>
           $<TARGET_FILE:labgrade> "${LAB_REFERENCE_ROOT}" "${W}/export-run/${ch}")
  set_tests_properties(model.export_matches.${ch} PROPERTIES LABELS "model;grading;${ch}" SKIP_RETURN_CODE 77)
endforeach()
# --render-list: an unreadable file, other options beside it, an empty list: one line, exit 2.
file(WRITE "${W}/render_list_empty.list" "# nothing\n")
lab_bad_input(render_list_empty 2 ${P} --render-list "${W}/render_list_empty.list")
# A list with a bad line: the other lines are rendered (and equal their own commands' pictures),
# the bad line says why and which line it was, and the exit status is the bad line's.
add_test(NAME cli.render_list COMMAND "${T}/cli/render_list.sh" ${P} "${W}")
set_tests_properties(cli.render_list PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "list-ok")
# A folder receives one program per scene, each the same as the scene's own export.
add_test(NAME model.export_glut_folder COMMAND "${T}/cli/export_folder.sh" $<TARGET_FILE:lighting> "${W}/export-folder")
set_tests_properties(model.export_glut_folder PROPERTIES LABELS "model;cli;lighting" PASS_REGULAR_EXPRESSION "^ok")
# One scene per chapter in a real freeglut window under Xvfb, built as the README says.
# (lighting's materials rather than spot: spot's 850 KB floor takes gcc 2 s; export_matches runs it.)
foreach(pair "primitives;intro" "transforms;composition" "viewing;perspective" "lighting;materials" "textures;sphere" "bezier;evaluators")
  list(GET pair 0 ch)
  list(GET pair 1 sc)
  add_test(NAME model.glut_window.${ch} COMMAND "${T}/glut_window.sh" $<TARGET_FILE:${ch}> $<TARGET_FILE:labgrade>
           "${W}/glut-window/${ch}" "${CMAKE_SOURCE_DIR}" ${sc})
  set_tests_properties(model.glut_window.${ch} PROPERTIES LABELS "model;${ch}" SKIP_RETURN_CODE 77)
endforeach()
# The screenshot's parameters (what the panel shows) report the value drawn under its one name.
add_test(NAME model.panel_follows_scene COMMAND "${T}/cli/screenshot_metadata.sh" $<TARGET_FILE:lighting> "${W}/spot20.png"
         --scene spot --set cutoff=20)
set_tests_properties(model.panel_follows_scene PROPERTIES LABELS "model;lighting" PASS_REGULAR_EXPRESSION "[^_]cutoff=20 " FAIL_REGULAR_EXPRESSION "spot_cutoff")

# ---- template: the scene a new one starts from (labs/_template/scene.cpp, scene_template) --------
# Checked as a chapter's scene is: its twin agrees (smooth and flat), its export is the course's
# shape and compiles; its words are in the po template and ro.po (i18n.catalogue). And
# scripts/new-scene.sh, run in a scratch copy: everything it lists, and the scene compiles.
foreach(_shade GL_SMOOTH GL_FLAT)
  add_test(NAME template.twin_agrees.${_shade} COMMAND "${T}/twin_agrees.sh" $<TARGET_FILE:labgrade> $<TARGET_FILE:scene_template>
           "${W}/template" template shade=${_shade})
  set_tests_properties(template.twin_agrees.${_shade} PROPERTIES LABELS "template;image" PASS_REGULAR_EXPRESSION "^PASS")
endforeach()
add_test(NAME template.export COMMAND "${T}/export_compiles.sh" $<TARGET_FILE:scene_template> "${W}/template-export" template)
set_tests_properties(template.export PROPERTIES LABELS "template;model" SKIP_RETURN_CODE 77)
add_test(NAME template.new_scene COMMAND Python3::Interpreter "${T}/template/new_scene.py" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}"
         "${W}/new-scene")
set_tests_properties(template.new_scene PROPERTIES LABELS "template;cli")

# ---- windows: the Windows build (scripts/package-windows.sh) under Wine -----------------------
# Each case skips with one line where wine, MinGW-w64 or the Windows build is missing; .ci/run
# builds the release first, so there they all run. One Xvfb screen and one Wine prefix serve them
# all (the windows.setup / windows.cleanup fixture).
set(LAB_WINDOWS_BUILD "${CMAKE_SOURCE_DIR}/build-windows" CACHE PATH "the Windows cross build the windows tests run (cmake --preset windows)")
set(LAB_WINDOWS_ZIP "${CMAKE_SOURCE_DIR}/dist/gl-course-labs-win64.zip" CACHE FILEPATH "the release zip the windows tests unpack")
set(_winenv "LAB_WIN_BIN=${LAB_WINDOWS_BUILD}/bin" "LAB_WIN_ZIP=${LAB_WINDOWS_ZIP}" "LAB_LINUX_BIN=${CMAKE_BINARY_DIR}/bin"
            "LAB_REFS=${LAB_REFERENCE_ROOT}" "LAB_SOURCE_DIR=${CMAKE_SOURCE_DIR}" "LAB_WIN_OUT=${CMAKE_BINARY_DIR}/test-output/windows")
set(_wt "${T}/windows/test_windows.py")
add_test(NAME windows.setup COMMAND Python3::Interpreter "${_wt}" setup)
add_test(NAME windows.cleanup COMMAND Python3::Interpreter "${_wt}" cleanup)
set_tests_properties(windows.setup PROPERTIES FIXTURES_SETUP wine LABELS windows ENVIRONMENT "${_winenv}" TIMEOUT 400)
set_tests_properties(windows.cleanup PROPERTIES FIXTURES_CLEANUP wine LABELS windows ENVIRONMENT "${_winenv}")
set(_wtests windows.bad_input windows.zip windows.lang)
add_test(NAME windows.bad_input COMMAND Python3::Interpreter "${_wt}" bad_input)
add_test(NAME windows.lang COMMAND Python3::Interpreter "${_wt}" lang)
add_test(NAME windows.zip COMMAND Python3::Interpreter "${_wt}" zip)
foreach(ch ${LAB_CHAPTERS})
  foreach(case scenes legacy exercises export)
    add_test(NAME windows.${case}.${ch} COMMAND Python3::Interpreter "${_wt}" ${case} ${ch})
    list(APPEND _wtests windows.${case}.${ch})
  endforeach()
endforeach()
set_tests_properties(${_wtests} PROPERTIES FIXTURES_REQUIRED wine LABELS windows SKIP_RETURN_CODE 77
                     ENVIRONMENT "${_winenv}" TIMEOUT 400)

# ---- web: the web edition (scripts/package-web.sh) in headless Chromium ----------------------
# Each case skips with one line where Chromium or dist/web/ is missing; .ci/run packages the site
# first, so there they all run. Each starts its own static server on a free port.
set(LAB_WEB_SITE "${CMAKE_SOURCE_DIR}/dist/web" CACHE PATH "the web site the web tests serve (scripts/package-web.sh)")
set(_webenv "LAB_WEB_SITE=${LAB_WEB_SITE}" "LAB_LINUX_BIN=${CMAKE_BINARY_DIR}/bin" "LAB_REFS=${LAB_REFERENCE_ROOT}"
            "LAB_WEB_OUT=${CMAKE_BINARY_DIR}/test-output/web")
set(_webt "${T}/web/test_web.py")
set(_webtests web.lang web.bad_input web.window web.keys)
add_test(NAME web.window COMMAND Python3::Interpreter "${_webt}" window)
add_test(NAME web.keys COMMAND Python3::Interpreter "${_webt}" keys)
add_test(NAME web.lang COMMAND Python3::Interpreter "${_webt}" lang)
add_test(NAME web.bad_input COMMAND Python3::Interpreter "${_webt}" bad_input)
foreach(ch ${LAB_CHAPTERS})
  foreach(case scenes exercises)
    add_test(NAME web.${case}.${ch} COMMAND Python3::Interpreter "${_webt}" ${case} ${ch})
    list(APPEND _webtests web.${case}.${ch})
  endforeach()
endforeach()
set_tests_properties(${_webtests} PROPERTIES LABELS web SKIP_RETURN_CODE 77 ENVIRONMENT "${_webenv}" TIMEOUT 300)

# cmake --install into a temporary prefix: the installed chapters and labgrade run from another
# folder, with the shaders installed beside them (and a broken installed shader breaks them).
add_test(NAME install.prefix COMMAND "${T}/install/test_install.sh" "${CMAKE_BINARY_DIR}" "${LAB_REFERENCE_ROOT}" "${W}/install")
set_tests_properties(install.prefix PROPERTIES LABELS "cli;install" PASS_REGULAR_EXPRESSION "^.*ok: installed into")

# Every test speaks English whatever the machine's locale (LANGUAGE wins over a Romanian LANG);
# the language tests set their own environment.
get_property(_all_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS _all_tests)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "LANGUAGE=en")
endforeach()
