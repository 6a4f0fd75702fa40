# The documentation's tests (tests/docs/, pytest from Debian), run from the source root:
#   docs/catalog_lists  the lists that repeat scenarios/catalog.def (the README's table, exercises.md,
#                       docs/derivations/check_all.py, docs/seed-answers.yaml), the relative links, the
#                       controller example of docs/user/own-controller.md
#   docs/doc_commands   every command of a ```sh block in README.md and docs/ runs as written (it uses
#                       build/: with another build folder its commands are skipped)
# Added by tests/CMakeLists.txt (add_subdirectory(docs)), after the Python interpreter is found there.
if(ROBOSIM_PYTHON_BUILT)
  set(_docs_python ${ROBOSIM_PYTHON_EXECUTABLE})
else()
  if(NOT Python3_EXECUTABLE)
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
  endif()
  set(_docs_python ${Python3_EXECUTABLE})
endif()
if(ROBOSIM_PYTHON_BUILT)
  set(_docs_python_built ON)
else()
  set(_docs_python_built OFF)
endif()

foreach(_name catalog_lists doc_commands)
  add_test(NAME docs/${_name}
           COMMAND ${_docs_python} -B -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${_name}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs/${_name} PROPERTIES LABELS docs TIMEOUT 600
    ENVIRONMENT "ROBOSIM_BINARY_DIR=${PROJECT_BINARY_DIR};ROBOSIM_PYTHON_BUILT=${_docs_python_built};MPLBACKEND=Agg;${ROBOSIM_TEST_ENVIRONMENT}")
endforeach()
# COST: the commands take about half a minute, mostly one core: started early, as the Python tests are,
# so that they overlap the suite rather than end it.
set_tests_properties(docs/doc_commands PROPERTIES COST 8500)
