# ctest example_install: installs this build into a prefix under the build folder,
# configures and builds examples/settle_depth against the installed SmcDepthControl
# package (no path into the source tree or this build), and runs it on the installed model.
# Variables: BUILD_DIR, EXAMPLE_DIR, WORK_DIR, GENERATOR, BUILD_TYPE, and the compiler and
# flags of this build, CXX_COMPILER, CXX_FLAGS, LINKER_FLAGS (a sanitizer build's libraries
# link only with the same sanitizer flags). With PYTHON and PYTHON_SITE (SMC_PYTHON), it also
# imports the installed Python module smc_depth from <prefix>/PYTHON_SITE and loads the
# installed model through it.
set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "example_install: ${what} failed (${rc}): ${ARGN}")
  endif()
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run_step("configure the example" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${example_build}
         -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
         -DCMAKE_CXX_COMPILER=${CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
         "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run_step("build the example" ${CMAKE_COMMAND} --build ${example_build})
run_step("run the example" ${example_build}/settle_depth
         ${prefix}/share/smc_depth_control/models/suboff_6kt.yaml)

if(PYTHON)
  run_step("import the installed smc_depth" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_SITE}
           PYTHONDONTWRITEBYTECODE=1 ${PYTHON} -c
           "import smc_depth, sys\np = smc_depth.default_model_path()\nassert smc_depth.__file__.startswith(sys.argv[1]) and p.startswith(sys.argv[1]), (smc_depth.__file__, p)\nprint(smc_depth.load_model())"
           ${prefix})
endif()
