# Included by CTest (TEST_INCLUDE_FILES) for one chapter, after the build: asks the chapter for
# its scenes and registers, per scene, the reference-image test and the cross-checks.
#
# Inputs: LAB_CHAPTER, LAB_EXE, LAB_GRADE, LAB_REFS, LAB_OUT, LAB_SOURCE_DIR, LAB_HAVE_OSMESA.
cmake_policy(VERSION 3.20)  # this script runs inside ctest, which starts with old policies
set(CH "${LAB_CHAPTER}")
set(O "${LAB_OUT}/${CH}")
set(T "${LAB_SOURCE_DIR}/ctest")

execute_process(COMMAND "${LAB_EXE}" --list-scenes OUTPUT_VARIABLE _all RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  add_test(${CH}.list-scenes "${LAB_EXE}" --list-scenes)
  set_tests_properties(${CH}.list-scenes PROPERTIES LABELS "image;${CH}")
  return()
endif()
execute_process(COMMAND "${LAB_EXE}" --list-scenes --legacy OUTPUT_VARIABLE _legacy)

function(_lab_scenes text outvar)
  string(REPLACE "\n" ";" _lines "${text}")
  set(_names "")
  foreach(_l IN LISTS _lines)
    if(_l MATCHES "^([A-Za-z0-9_]+)")
      list(APPEND _names "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  set(${outvar} "${_names}" PARENT_SCOPE)
endfunction()
_lab_scenes("${_all}" SCENES)
_lab_scenes("${_legacy}" LEGACY_SCENES)

# One process per backend renders every scene (a context and the shaders are made once).
macro(_lab_render name fixture)
  add_test(${CH}.render.${name} "${T}/render.sh" "${O}/${name}" "${LAB_EXE}" ${ARGN} --scene all --screenshot "${O}/${name}/")
  set_tests_properties(${CH}.render.${name} PROPERTIES FIXTURES_SETUP ${fixture} LABELS "image;${CH}" SKIP_RETURN_CODE 77)
endmacro()
# B, the build's own headless backend, makes the pictures the references judge: OSMesa where the
# build has it (and then EGL must give the same pixels), else EGL.
if(LAB_HAVE_OSMESA)
  set(B osmesa)
  _lab_render(egl ${CH}_egl --headless --backend egl)
else()
  set(B egl)
endif()
_lab_render(${B} ${CH}_${B} --headless --backend ${B})
_lab_render(softpipe ${CH}_softpipe --headless --backend ${B})
set_tests_properties(${CH}.render.softpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe")
# The same render again, the scenes in the reverse order: identical bytes (the .deterministic
# tests) say that each picture depends on its scene only, not on the scene drawn before it.
add_test(${CH}.render.repeat "${T}/render_reversed.sh" "${O}/repeat" "${LAB_EXE}" --headless --backend ${B})
set_tests_properties(${CH}.render.repeat PROPERTIES FIXTURES_SETUP ${CH}_repeat LABELS "image;${CH}")
# A real window against headless after the same frames: 5 frames run the window loop's every
# stage, and animated scenes move on (t = 4/60 s); window.single_scene keeps the 30 frames.
_lab_render(frames5 ${CH}_frames5 --headless --backend ${B} --frames 5)
_lab_render(window ${CH}_window --window-under-xvfb --backend window --frames 5)
if(LEGACY_SCENES)
  _lab_render(legacy ${CH}_legacy --legacy)
endif()

foreach(S IN LISTS SCENES)
  set(P ${CH}.${S})
  add_test(${P}.reference "${T}/compare_ref.sh" "${LAB_GRADE}" "${LAB_REFS}/${CH}/${S}.png" "${O}/${B}/${S}.png" "${O}/diff/${S}.reference.png")
  set_tests_properties(${P}.reference PROPERTIES FIXTURES_REQUIRED ${CH}_${B})
  add_test(${P}.softpipe "${T}/compare_ref.sh" "${LAB_GRADE}" "${LAB_REFS}/${CH}/${S}.png" "${O}/softpipe/${S}.png" "${O}/diff/${S}.softpipe.png")
  set_tests_properties(${P}.softpipe PROPERTIES FIXTURES_REQUIRED ${CH}_softpipe)
  set(_tests ${P}.reference ${P}.softpipe ${P}.deterministic ${P}.window)
  if(LAB_HAVE_OSMESA)
    add_test(${P}.egl_identical "${LAB_GRADE}" identical "${O}/osmesa/${S}.png" "${O}/egl/${S}.png")
    set_tests_properties(${P}.egl_identical PROPERTIES FIXTURES_REQUIRED "${CH}_osmesa;${CH}_egl")
    list(APPEND _tests ${P}.egl_identical)
  endif()
  add_test(${P}.deterministic cmp "${O}/${B}/${S}.png" "${O}/repeat/${S}.png")  # cmp: a millisecond, not cmake's 30
  set_tests_properties(${P}.deterministic PROPERTIES FIXTURES_REQUIRED "${CH}_${B};${CH}_repeat")
  add_test(${P}.window "${T}/if_rendered.sh" "${O}/window/${S}.png" "${LAB_GRADE}" identical "${O}/frames5/${S}.png" "${O}/window/${S}.png")
  set_tests_properties(${P}.window PROPERTIES FIXTURES_REQUIRED "${CH}_frames5;${CH}_window" SKIP_RETURN_CODE 77)
  if(S IN_LIST LEGACY_SCENES)
    add_test(${P}.legacy "${T}/compare_ref.sh" "${LAB_GRADE}" "${O}/legacy/${S}.png" "${O}/${B}/${S}.png" "${O}/diff/${S}.legacy.png")
    set_tests_properties(${P}.legacy PROPERTIES FIXTURES_REQUIRED "${CH}_${B};${CH}_legacy")
    list(APPEND _tests ${P}.legacy)
  endif()
  set_tests_properties(${_tests} PROPERTIES LABELS "image;${CH}")
endforeach()
