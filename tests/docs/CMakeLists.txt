# The documentation's numbers and figures agree with the committed result files:
# every number marked on a page (docs/sync_numbers.py) is its result file's value, and
# the figures of the validation pages are what docs/make_figures.py makes from them; and no
# page narrates how the work went.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_numbers_match_results COMMAND ${Python3_EXECUTABLE} docs/sync_numbers.py --check
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME docs_figures_match_results COMMAND ${Python3_EXECUTABLE} docs/make_figures.py --check
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME docs_numbers_checker_fails_on_a_wrong_number
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sync_numbers_selftest.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME docs_pages_do_not_narrate_the_work
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/history_markers_test.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(TARGET freerun)
    add_test(NAME docs_readme_turning_circle_is_what_freerun_prints
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_example_test.py $<TARGET_FILE:freerun>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(docs_readme_turning_circle_is_what_freerun_prints PROPERTIES LABELS docs)
  endif()
  set_tests_properties(docs_numbers_match_results docs_figures_match_results
                       docs_numbers_checker_fails_on_a_wrong_number docs_pages_do_not_narrate_the_work
                       PROPERTIES LABELS docs)
endif()
